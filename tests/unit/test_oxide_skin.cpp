// Effect oxide_skin: how its bonds form (after the formation time, only between particles near
// the free surface, stored alike on both ends), tear (beyond the critical strain, and only
// there), that it costs nothing where a scene leaves it out, and its rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

// configs/oxidised_drop.yaml without gravity, to `steps` steps, with `sets` on top.
Scene drop(std::vector<std::string> sets) {
  sets.insert(sets.begin(), "!effects.gravity");
  return load_scene(test::config("oxidised_drop.yaml"), sets);
}

// Every skin entry of every holder, by (id, partner id): (rest length, age).
std::map<std::pair<std::int64_t, std::int64_t>, std::pair<double, double>> entries(const Particles& p) {
  std::map<std::pair<std::int64_t, std::int64_t>, std::pair<double, double>> e;
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (int k = 0; k < p.skin[i].count; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      e[{p.id[i], p.skin[i].partner[kk]}] = {p.skin[i].rest[kk], p.skin[i].age[kk]};
    }
  return e;
}

TEST(OxideSkin, BondsFormAfterTheFormationTimeNearTheSurfaceAndBothEndsAgree) {
  const double t_form = 2.0;
  const Scene sc = drop({"effects.oxide_skin.formation_time=2.0", "time.end_time=6"});
  std::int64_t checked = 0;
  double first_formed = -1.0, dt_then = 0.0;
  test::run(sc, [&](Simulation& s) {
    const Particles& p = s.state().p;
    std::map<std::int64_t, std::size_t> at;
    for (std::size_t i = 0; i < p.n_local; ++i) at[p.id[i]] = i;
    const auto e = entries(p);
    for (const auto& [key, value] : e) {
      const std::size_t i = at[key.first], j = at[key.second];
      const bool wall = p.motion[j] != Motion::free;
      // The fluid end of every bond is within depth of the surface while it forms.
      if (value.first <= 0.0) {
        EXPECT_LT(value.second, t_form) << "id " << key.first;
        EXPECT_LE(p.skin[i].depth, 1.5) << "id " << key.first;
      }
      if (wall) continue;
      // The other end holds the same bond: the same rest length and age, bit for bit.
      const auto other = e.find({key.second, key.first});
      ASSERT_NE(other, e.end()) << key.first << "-" << key.second << " on one end only";
      EXPECT_EQ(other->second, value);
      ++checked;
    }
    const double formed = test::column(s.diagnostics(), "skin_bonds");
    if (formed > 0 && first_formed < 0) first_formed = s.state().time, dt_then = s.state().dt;
  });
  EXPECT_GT(checked, 1000);
  // The first bonds form at the end of the first step at which their age (the sum of the steps'
  // dt since they started, at t = 0) reaches t_form: within one step of it.
  EXPECT_GE(first_formed, t_form - 1e-9);
  EXPECT_LT(first_formed, t_form + dt_then + 1e-9);
  std::printf("skin: %lld bond ends matched on the other end; first formed at t = %.4f\n",
              static_cast<long long>(checked), first_formed);
}

// A drop with a skin formed at t = 0, away from the plate, stretched by an extensional flow u = (a x, -a y): a skin
// whose critical strain is exceeded tears (and no bond survives past it), one with a large
// critical strain holds.
TEST(OxideSkin, SkinStretchedBeyondItsCriticalStrainTears) {
  auto stretch = [](double critical) {
    const Scene sc = drop({"effects.oxide_skin.formation_time=0", "effects.oxide_skin.stiffness=0.2",
                           "effects.oxide_skin.critical_strain=" + std::to_string(critical), "time.end_time=100",
                           "bodies.0.shape={type: disc, center: [0, 25], radius: 12}",
                           "bodies.0.velocity={expression: [\"0.01 * x\", \"-0.01 * (y - 25)\"]}"});
    double worst = 0.0;
    auto sim = test::run(sc, [&](Simulation& s) {
      const Particles& p = s.state().p;
      std::map<std::int64_t, std::size_t> at;
      for (std::size_t i = 0; i < p.n_local; ++i) at[p.id[i]] = i;
      for (std::size_t i = 0; i < p.n_local; ++i)
        for (int k = 0; k < p.skin[i].count; ++k) {
          const auto kk = static_cast<std::size_t>(k);
          const double r0 = p.skin[i].rest[kk];
          if (r0 <= 0.0) continue;
          const double r = (p.x[i] - p.x[at[p.skin[i].partner[kk]]]).norm();
          worst = std::max(worst, std::abs(r - r0) / r0);
        }
    });
    const Diagnostics d = sim->diagnostics();
    return std::make_pair(test::column(d, "skin_broken"), worst);
  };
  const auto [torn, worst_torn] = stretch(0.05);
  const auto [held, worst_held] = stretch(10.0);
  std::printf("skin stretched: critical strain 0.05: %g bonds broken, largest strain of a bond left %.4f; "
              "critical strain 10: %g broken, largest strain %.4f\n",
              torn, worst_torn, held, worst_held);
  EXPECT_GT(torn, 20);
  EXPECT_LE(worst_torn, 0.05);  // no bond lives past its critical strain (checked after each step)
  EXPECT_EQ(held, 0);
  EXPECT_GT(worst_held, 0.05);  // the same flow strains the held skin past 0.05
}

TEST(OxideSkin, AllocatesItsFieldOnlyWhenListed) {
  const Scene with = load_scene(test::config("oxidised_drop.yaml"), {});
  const Scene without =
      load_scene(test::config("oxidised_drop.yaml"), {"!effects.oxide_skin", "output.bonds_as_lines=false"});
  auto a = make_simulation(with), b = make_simulation(without);
  EXPECT_TRUE(a->state().p.has(Field::skin));
  EXPECT_FALSE(b->state().p.has(Field::skin));
  EXPECT_FALSE(test::has_column(b->diagnostics(), "skin_bonds"));
}

TEST(OxideSkin, Rules) {
  auto refused = [](const std::vector<std::string>& sets, const std::string& want) {
    test::expect_refused("oxidised_drop.yaml", sets, want);
  };
  refused({"effects.oxide_skin.cutoff=3.5"}, "effects.oxide_skin.cutoff: expected <= kernel.support_radius");
  refused({"effects.oxide_skin.cutoff=0"}, "effects.oxide_skin.cutoff: expected > 0");
  refused({"effects.oxide_skin.depth=3"}, "effects.oxide_skin.depth: expected < kernel.support_radius");
  refused({"effects.oxide_skin.depth=-1"}, "effects.oxide_skin.depth: expected >= 0");
  refused({"effects.oxide_skin.stiffness=0"}, "effects.oxide_skin.stiffness: expected > 0");
  refused({"effects.oxide_skin.critical_strain=-0.1"}, "effects.oxide_skin.critical_strain: expected > 0");
  refused({"effects.oxide_skin.formation_time=-1"}, "effects.oxide_skin.formation_time: expected >= 0");
  refused({"effects.oxide_skin.damping=-1"}, "effects.oxide_skin.damping: expected >= 0");
  refused({"!effects.oxide_skin.stiffness"}, "effects.oxide_skin.stiffness");
  refused({"!effects.surface"}, "effects.oxide_skin: needs effect 'surface'");
  refused({"effects.oxide_skin.materials=[plate]"}, "effects.oxide_skin: no free body of its materials that is fluid or can melt");
  refused({"!effects.oxide_skin"}, "output.bonds_as_lines: needs effect 'bonds' or 'oxide_skin'");
}

}  // namespace
}  // namespace rheo
