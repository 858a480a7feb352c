// The solid reference scenes (MODEL.md section 12) against what issue 3 asks of them.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

// configs/balloon.yaml: a bonded skin full of fluid in free flight keeps its kinetic energy
// until it reaches the floor (first contact after about step 1900).
TEST(SolidScenes, BalloonKineticEnergyConstantInFreeFlight) {
  const Scene sc = load_scene(test::config("balloon.yaml"), {"time.steps=1500"});
  double ke0 = -1.0, worst = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    const double ke = test::column(s.diagnostics(), "kinetic_energy");
    if (ke0 < 0) ke0 = ke;
    worst = std::max(worst, std::abs(ke / ke0 - 1.0));
  });
  std::printf("balloon: free-flight kinetic energy constant to %.3g relative over 1500 steps\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(test::column(sim->diagnostics(), "bonds_broken"), 0.0);
}

TEST(SolidScenes, BalloonPopsWithBrittleSkin) {
  const Scene tough = load_scene(test::config("balloon.yaml"), {"time.steps=4500"});
  const Scene brittle = load_scene(test::config("balloon.yaml"),
                                   {"time.steps=4500", "materials.skin.bond.critical_strain=0.05"});
  auto t = test::run(tough);
  auto b = test::run(brittle);
  const double broken_tough = test::column(t->diagnostics(), "bonds_broken");
  const double broken_brittle = test::column(b->diagnostics(), "bonds_broken");
  std::printf("balloon: bonds broken by step 4500: %g with eps_c = 1, %g with eps_c = 0.05 (of %g)\n",
              broken_tough, broken_brittle, test::column(b->diagnostics(), "bonds") + broken_brittle);
  EXPECT_EQ(broken_tough, 0.0);
  EXPECT_GT(broken_brittle, 10.0);
}

// configs/ice_cubes.yaml: the cubes melt completely and the solid fraction falls after contact.
TEST(SolidScenes, IceCubesMeltCompletely) {
  const Scene sc = load_scene(test::config("ice_cubes.yaml"));
  double solid0 = -1.0, solid_at_contact = -1.0;
  std::int64_t contact_step = -1;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().step % 100) return;
    const auto d = s.diagnostics();
    const double solid = test::column(d, "solid_fraction");
    if (solid0 < 0) solid0 = solid;
    if (contact_step < 0 && test::column(d, "melted_total") > 0) {
      contact_step = s.state().step;
      solid_at_contact = solid;
    }
  });
  const auto d = sim->diagnostics();
  std::printf("ice cubes: solid fraction %.4f at start, first melt at step %lld, %.4f at the end; "
              "%g particles melted, %g froze, %g bonds left\n",
              solid0, static_cast<long long>(contact_step), test::column(d, "solid_fraction"),
              test::column(d, "melted_total"), test::column(d, "froze_total"), test::column(d, "bonds"));
  EXPECT_GT(contact_step, 0);
  EXPECT_LT(test::column(d, "solid_fraction"), 0.5 * solid_at_contact);
  EXPECT_EQ(test::column(d, "solid_fraction"), 0.0);
  EXPECT_EQ(test::column(d, "bonds"), 0.0);
}

}  // namespace
}  // namespace rheo
