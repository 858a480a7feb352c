// The hard-cases suite (issue 5): each case is a scene under configs/stability/ plus assertions
// that the run finishes with no NaN and no lost particle, with bounded energy and bounded
// density, and the case's own accuracy check where one exists. What makes each case hard and
// what it asserts is written at the top of its scene file; tests/stability/README.md lists them
// with their measured times.
//
// Short form (label `stability`, part of scripts/test.sh): the scene as written. Long form
// (label `stability_long`, the same tests with RHEO_STABILITY_LONG=1): ten times the steps, plus
// the per-case long settings named in each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

bool long_form() {
  const char* v = std::getenv("RHEO_STABILITY_LONG");
  return v != nullptr && std::string(v) != "0" && std::string(v) != "";
}

// The scene of a case: short form as written; long form with ten times the steps and the
// case's long settings.
// `settings` apply to both forms, `long_settings` to the long form only.
Scene stability_scene(const std::string& name, std::vector<std::string> long_settings = {},
                      const std::vector<std::string>& settings = {}) {
  const std::string path = test::config("stability/" + name + ".yaml");
  if (!long_form()) return load_scene(path, settings);
  const Scene short_form = load_scene(path, settings);
  long_settings.insert(long_settings.begin(), settings.begin(), settings.end());
  long_settings.push_back("time.steps=" + std::to_string(10 * short_form.time.steps));
  return load_scene(path, long_settings);
}

// Mechanical energy: kinetic + gravitational potential (measured from domain.lo, free
// particles) + the elastic energy of the weakly compressible fluid + spring + contact + skin
// energy.
// For the linear law P = c^2 (rho - rho0) + Pb, with drho/dt = -rho div v, the stored energy
// per unit mass is int_rho0^rho P / rho'^2 drho' = c^2 [ln(rho/rho0) + rho0/rho - 1]
// + Pb (1/rho0 - 1/rho): the part of the work of the pressure that comes back.
double mechanical_energy(const Simulation& s, const std::vector<Material>& materials, const Vec& g) {
  const State& st = s.state();
  const Particles& p = st.p;
  double pe = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.motion[i] != Motion::free) continue;
    pe -= p.m[i] * g.dot(p.x[i] - st.domain.lo);
    if (p.phase[i] != Phase::fluid || p.rho.empty()) continue;
    const EquationOfState& eos = materials[static_cast<std::size_t>(p.material[i])].eos;
    if (eos.type != EosType::linear) continue;
    const double r = p.rho[i] / eos.rho0;
    pe += p.m[i] * (eos.c * eos.c * (std::log(r) + 1.0 / r - 1.0) +
                    eos.background * (1.0 / eos.rho0 - 1.0 / p.rho[i]));
  }
  const Diagnostics d = s.diagnostics();
  double e = test::column(d, "kinetic_energy") + pe;
  if (test::has_column(d, "spring_energy")) e += test::column(d, "spring_energy");
  if (test::has_column(d, "contact_energy")) e += test::column(d, "contact_energy");
  if (test::has_column(d, "skin_energy")) e += test::column(d, "skin_energy");
  return e;
}

// The checks every case makes after every step: positions and velocities finite (the solver's
// health check also throws on these, failing the test with its message), the particle count
// unchanged, no particle outside the domain on a non-periodic axis, the fluid density ratio
// inside [lo, hi] per material (band), and the mechanical energy never above its initial value
// plus `slack` times its initial value plus the work supplied (`add_work`), when `slack` >= 0.
// Worst values are kept and reported once at the end, so one bad step gives one failure line.
class Guard {
 public:
  Guard(const Scene& sc, Vec g, double lo, double hi, double slack)
      : materials_(sc.materials), g_(std::move(g)), lo_(lo), hi_(hi), slack_(slack) {
    auto sim = make_simulation(sc);
    sim->setup();
    n0_ = sim->state().p.n_local;
    e0_ = mechanical_energy(*sim, materials_, g_);
    e_max_ = e0_;
  }
  void set_band(int material, double lo, double hi) { bands_[material] = {lo, hi}; }
  void add_work(double w) { work_ += w; }
  double initial_energy() const { return e0_; }
  double work() const { return work_; }

  void operator()(const Simulation& s) {
    const State& st = s.state();
    const Particles& p = st.p;
    ++steps_;
    if (p.n_local != n0_ && lost_step_ < 0) lost_step_ = st.step;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if ((!p.x[i].allFinite() || !p.v[i].allFinite()) && nan_step_ < 0) nan_step_ = st.step;
      for (int a = 0; a < st.domain.dim; ++a)
        if (!st.domain.periodic(a) && (p.x[i][a] < st.domain.lo[a] || p.x[i][a] > st.domain.hi[a]) &&
            out_step_ < 0)
          out_step_ = st.step;
      if (p.phase[i] != Phase::fluid || p.rho.empty()) continue;
      const double ratio = p.rho[i] / st.rho0(i);
      double lo = lo_, hi = hi_;
      auto b = bands_.find(p.material[i]);
      if (b != bands_.end()) std::tie(lo, hi) = b->second;
      rho_min_ = std::min(rho_min_, ratio);
      rho_max_ = std::max(rho_max_, ratio);
      if ((ratio < lo || ratio > hi) && band_step_ < 0) {
        band_step_ = st.step;
        band_value_ = ratio;
      }
    }
    if (slack_ >= 0.0) {
      const double e = mechanical_energy(s, materials_, g_);
      const double excess = (e - e0_ - work_) / std::abs(e0_);
      if (excess > worst_excess_) {
        worst_excess_ = excess;
        worst_excess_step_ = st.step;
      }
      e_max_ = std::max(e_max_, e);
      e_end_ = e;
    }
  }

  // Reports the figures and asserts the bounds.
  void finish(const char* name) const {
    std::printf("%s: %lld steps, %zu particles; rho/rho0 in [%.4f, %.4f]", name,
                static_cast<long long>(steps_), n0_, rho_min_, rho_max_);
    if (slack_ >= 0.0)
      std::printf("; energy start %.6g, max %.6g, end %.6g, work in %.3g, worst excess %.3g of start "
                  "(bound %.3g)",
                  e0_, e_max_, e_end_, work_, worst_excess_, slack_);
    std::printf("\n");
    EXPECT_GT(steps_, 0);
    EXPECT_LT(nan_step_, 0) << name << ": non-finite position or velocity at step " << nan_step_;
    EXPECT_LT(lost_step_, 0) << name << ": particle count changed at step " << lost_step_;
    EXPECT_LT(out_step_, 0) << name << ": a particle left the domain at step " << out_step_;
    EXPECT_LT(band_step_, 0) << name << ": density ratio " << band_value_ << " outside its band at step "
                             << band_step_;
    if (slack_ >= 0.0) {
      EXPECT_LE(worst_excess_, slack_) << name << ": mechanical energy above start + work by "
                                       << worst_excess_ << " of the start at step " << worst_excess_step_;
    }
  }

 private:
  std::vector<Material> materials_;
  Vec g_;
  double lo_, hi_, slack_;
  std::map<int, std::pair<double, double>> bands_;
  std::size_t n0_ = 0;
  double e0_ = 0.0, e_max_ = 0.0, e_end_ = 0.0, work_ = 0.0;
  std::int64_t steps_ = 0, nan_step_ = -1, lost_step_ = -1, out_step_ = -1, band_step_ = -1;
  double band_value_ = 0.0, rho_min_ = std::numeric_limits<double>::infinity(),
         rho_max_ = -std::numeric_limits<double>::infinity();
  double worst_excess_ = -std::numeric_limits<double>::infinity();
  std::int64_t worst_excess_step_ = -1;
};

Vec gravity_of(const Scene& sc) {
  const OptionValues* g = sc.effect("gravity");
  return g ? g->at("acceleration").vec : Vec::Zero();
}

Vec vec2(double x, double y) {
  Vec v = Vec::Zero();
  v[0] = x;
  v[1] = y;
  return v;
}

std::unordered_map<std::int64_t, std::size_t> index_by_id(const Particles& p) {
  std::unordered_map<std::int64_t, std::size_t> idx;
  for (std::size_t i = 0; i < p.n_local; ++i) idx[p.id[i]] = i;
  return idx;
}

// Mean pressure of the bottom fluid row against the weight of the whole column per unit width
// (half the bottom row's own weight rests above its centre), as in Validation.HydrostaticTank.
std::pair<double, double> bottom_pressure(const Particles& p, double g, double width, double bottom_y) {
  double weight = 0.0, P = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    if (p.x[i][1] < bottom_y) {
      P += p.P[i];
      ++n;
      weight += 0.5 * p.m[i] * g;
    } else {
      weight += p.m[i] * g;
    }
  }
  return {P / n, weight / width};
}

// ---- still tank ---------------------------------------------------------------------------
TEST(Stability, StillTank) {
  const Scene sc = stability_scene("still_tank");
  const double g = 1e-3, dx = 1.0, width = 10.0;
  Guard guard(sc, vec2(0, -g), 0.98, 1.02, 0.0);
  double ke_max = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    ke_max = std::max(ke_max, test::column(s.diagnostics(), "kinetic_energy"));
  });
  guard.finish("still tank");
  const Particles& p = sim->state().p;
  std::vector<double> ys;
  double pe = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (p.phase[i] == Phase::fluid) {
      ys.push_back(p.x[i][1]);
      pe += p.m[i] * g * p.x[i][1];
    }
  std::sort(ys.begin(), ys.end());
  const double spread = ys.back() - ys[ys.size() - 10];
  const auto [P_bottom, P_exact] = bottom_pressure(p, g, width, 1.0);
  const double ke_end = test::column(sim->diagnostics(), "kinetic_energy");
  std::printf("still tank: t = %g (%g acoustic periods); surface spread %.4f dx, top %.4f; KE end %.3g, "
              "end/peak %.3g, end/PE %.3g; bottom pressure %.6g vs weight %.6g: %.3f %%\n",
              sim->state().time, sim->state().time / 10.0, spread / dx, ys.back(), ke_end, ke_end / ke_max,
              ke_end / pe, P_bottom, P_exact, 100 * (P_bottom / P_exact - 1));
  EXPECT_GE(sim->state().time, 100 * 10.0);
  EXPECT_LT(spread, 0.5 * dx);
  EXPECT_LT(std::abs(ys.back() - 9.5), 0.5 * dx);
  EXPECT_LT(ke_end, 0.2 * ke_max);
  EXPECT_LT(ke_end, 1e-6 * pe);
  EXPECT_LT(std::abs(P_bottom / P_exact - 1.0), 0.01);
}

// ---- high-speed dam-break impact ------------------------------------------------------------
void dam_break_impact(const std::vector<std::string>& sets, const char* label) {
  const Scene sc = stability_scene("dam_break_impact", {}, sets);
  const double g = 2e-3, c = 1.0, rho0 = 1.0, H = 20.0;
  const double u_impact = 0.15 + std::sqrt(2 * g * H);  // throw + free-fall collapse speed
  // Density band from acoustics: a sudden change of speed u changes the density by at most
  // rho0 u / c (Joukowsky), here u_impact, plus the hydrostatic compression g H / c^2.
  const double band = u_impact / c + g * H / (c * c);
  Guard guard(sc, vec2(0, -g), 1 - band, 1 + band, 0.01);
  double p_peak = 0.0;
  std::int64_t peak_step = -1;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    // The inner row of the right wall (x = 60.5), where the jet hits.
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.phase[i] == Phase::solid && p.x[i][0] > 60.0 && p.x[i][0] < 61.0 && p.x[i][1] > 0.0 &&
          p.P[i] > p_peak) {
        p_peak = p.P[i];
        peak_step = s.state().step;
      }
  });
  guard.finish(label);
  const double joukowsky = rho0 * c * u_impact + rho0 * g * H, stagnation = 0.5 * rho0 * u_impact * u_impact;
  std::printf("%s: u_impact %.3f; peak wall pressure %.4g at step %lld = %.3f rho u^2; "
              "bounds: > %.4g (0.5 rho u^2), < %.4g (rho c u + rho g H)\n",
              label, u_impact, p_peak, static_cast<long long>(peak_step), p_peak / (rho0 * u_impact * u_impact),
              stagnation, joukowsky);
  EXPECT_GT(p_peak, stagnation);
  EXPECT_LT(p_peak, joukowsky);
}

TEST(Stability, DamBreakImpact) { dam_break_impact({}, "dam-break impact"); }

// The same impact with the corrected pressure gradient: splashes and the jet's thin tip have
// poorly conditioned moments (they keep L = I), the bulk is corrected; the same bounds hold.
TEST(Stability, DamBreakImpactCorrectedGradient) {
  dam_break_impact({"effects.pressure.corrected_gradient=true"}, "dam-break impact, corrected gradient");
}

// ---- violent sloshing -----------------------------------------------------------------------
TEST(Stability, ViolentSloshing) {
  const Scene sc = stability_scene("sloshing");
  // Density band from acoustics (Joukowsky, as for the dam-break impact): the fluid is stopped
  // from u0 = 0.2 by the wall and gains up to sqrt(2 g H) = 0.2 falling from the run-up;
  // |rho/rho0 - 1| <= u / c + g H / c^2 with u = 0.4 and H = 10.
  const double band = 0.4 + 2e-3 * 10.0;
  Guard guard(sc, vec2(0, -2e-3), 1 - band, 1 + band, 0.01);
  double e_end = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) { guard(s); });
  guard.finish("sloshing");
  e_end = mechanical_energy(*sim, sc.materials, vec2(0, -2e-3));
  std::printf("sloshing: mechanical energy start %.6g, end %.6g (%.2f %% dissipated)\n", guard.initial_energy(),
              e_end, 100 * (1 - e_end / guard.initial_energy()));
  EXPECT_LT(e_end, guard.initial_energy());
}

// ---- fluid falling onto a stiff solid -------------------------------------------------------
TEST(Stability, FluidOntoStiffSolid) {
  const Scene sc = stability_scene("fluid_on_stiff_solid");
  // Density band from acoustics (Joukowsky): impact speed 0.1 + sqrt(2 g 8) = 0.28 (thrown down
  // at 0.1, falling 8 onto the block), |rho/rho0 - 1| <= 0.28 / c + g H / c^2 = 0.30.
  const double band = 0.1 + std::sqrt(2 * 2e-3 * 8.0) + 2e-3 * 10.0;
  Guard guard(sc, vec2(0, -2e-3), 1 - band, 1 + band, 0.01);
  // Bodies in order: column (ids 0..99), block (100..131), tank.
  const std::int64_t block_lo = 100, block_hi = 132;
  double y_min = 1e9, bonds0 = -1;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.id[i] >= block_lo && p.id[i] < block_hi) y_min = std::min(y_min, p.x[i][1]);
    if (bonds0 < 0) bonds0 = test::column(s.diagnostics(), "bonds");
  });
  guard.finish("fluid onto stiff solid");
  const auto d = sim->diagnostics();
  std::printf("fluid onto stiff solid: block lowest y %.4f (floor row at -0.5, contact cutoff 1); bonds %g -> %g, "
              "broken %g; final dt %.4g (%s)\n",
              y_min, bonds0, test::column(d, "bonds"), test::column(d, "bonds_broken"), sim->state().dt,
              sim->active_bound().c_str());
  EXPECT_GT(y_min, -0.5 + 0.5 * 1.0);
  EXPECT_EQ(test::column(d, "bonds_broken"), 0.0);
  EXPECT_EQ(test::column(d, "bonds"), bonds0);
}

// ---- stiff rheo/solid collision at the spring time-step limit --------------------------------
TEST(Stability, StiffCollisionAtSpringLimit) {
  const Scene sc = stability_scene("stiff_collision");
  Guard guard(sc, vec2(0, 0), 0.5, 2.0, 0.02);
  double e0 = -1.0, worst = 0.0, r_min = 1e9, ke_min = 1e9;
  const std::int64_t n_left = 36;
  auto sim = make_simulation(sc);
  sim->setup();
  // The scene's dt is the spring bound itself.
  for (const auto& b : sim->dt_bounds()) {
    if (b.name == "contact" || b.name == "bonds") {
      EXPECT_NEAR(b.dt, sc.time.dt, 1e-12) << b.name;
    }
  }
  auto run = test::run(sc, [&](Simulation& s) {
    guard(s);
    const auto d = s.diagnostics();
    const double e = test::column(d, "total_energy");
    if (e0 < 0) e0 = test::column(d, "total_energy");
    worst = std::max(worst, std::abs(e / e0 - 1.0));
    ke_min = std::min(ke_min, test::column(d, "kinetic_energy"));
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.id[i] >= n_left) continue;
      for (std::size_t j = 0; j < p.n_local; ++j)
        if (p.id[j] >= n_left) r_min = std::min(r_min, (p.x[i] - p.x[j]).norm());
    }
  });
  guard.finish("stiff collision");
  const Particles& p = run->state().p;
  double vl = 0.0, vr = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) (p.id[i] < n_left ? vl : vr) += p.v[i][0] / n_left;
  const auto d = run->diagnostics();
  std::printf("stiff collision: dt %.4g; total energy within %.3g relative (bound 0.02); KE min %.4g of %.4g; "
              "closest pair across the blocks %.4f (bound 0.5 r_c); centre velocities after %.4f, %.4f; "
              "bonds broken %g\n",
              run->state().dt, worst, ke_min, e0, r_min, vl, vr, test::column(d, "bonds_broken"));
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(r_min, 0.5);
  EXPECT_LT(ke_min, 0.9 * e0);  // they really collided
  EXPECT_LT(vl, 0.0);
  EXPECT_GT(vr, 0.0);
  EXPECT_EQ(test::column(d, "bonds_broken"), 0.0);
}

// ---- rapid melting with a large latent heat -------------------------------------------------
TEST(Stability, RapidMeltingLargeLatentHeat) {
  const Scene sc = stability_scene("rapid_melt");
  Guard guard(sc, vec2(0, 0), 0.95, 1.05, -1.0);
  double e0 = 0.0, worst = 0.0, liquid_prev = -1.0, liquid0 = -1.0, drop = 0.0, ke_ratio = 0.0;
  double ice_mass = 0.0;
  {
    auto s0 = make_simulation(sc);
    s0->setup();
    e0 = test::column(s0->diagnostics(), "thermal_energy");
    liquid0 = liquid_prev = test::column(s0->diagnostics(), "liquid_mass");
    const Particles& p = s0->state().p;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.phase[i] == Phase::solid) ice_mass += p.m[i];
  }
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const auto d = s.diagnostics();
    const double e = test::column(d, "thermal_energy"), liquid = test::column(d, "liquid_mass");
    worst = std::max(worst, std::abs(e / e0 - 1.0));
    drop = std::max(drop, liquid_prev - liquid);
    liquid_prev = liquid;
    ke_ratio = std::max(ke_ratio, test::column(d, "kinetic_energy") / e);
  });
  guard.finish("rapid melting");
  const auto d = sim->diagnostics();
  const double melted = (test::column(d, "liquid_mass") - liquid0) / ice_mass;
  std::printf("rapid melting: sum m e conserved to %.3g relative; largest fall of the liquid mass %.3g; "
              "ice melted %.1f %% (liquid mass %.6g -> %.6g, ice %.0f); solid fraction %.4f; max KE / thermal %.3g\n",
              worst, drop, 100 * melted, liquid0, test::column(d, "liquid_mass"), ice_mass,
              test::column(d, "solid_fraction"), ke_ratio);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LE(drop, 1e-12 * ice_mass);
  EXPECT_GT(melted, 0.5);
  EXPECT_LT(ke_ratio, 1e-3);
}

// ---- freezing front moving through a flowing fluid ------------------------------------------
TEST(Stability, FreezingFrontInFlowingFluid) {
  const Scene sc = stability_scene("freezing_flow");
  const double f = 2e-4, width = 30.0;
  Guard guard(sc, vec2(0, -1e-3), 0.9, 1.1, 0.0);
  double front0 = -1.0, front_max = 0.0, recede = 0.0, u_max = 0.0;
  std::int64_t bad_bond_step = -1;
  auto sim = test::run(sc, [&](Simulation& s) {
    const State& st = s.state();
    const Particles& p = st.p;
    // Work of the driving force over this step: dt sum m f . v over the driven (free water)
    // particles.
    double w = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.motion[i] == Motion::free && p.material[i] == 0) w += p.m[i] * f * p.v[i][0];
    guard.add_work(st.dt * w);
    guard(s);
    double solid = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.motion[i] != Motion::free) continue;
      if (p.phase[i] == Phase::solid) solid += p.m[i];
      else u_max = std::max(u_max, p.v[i][0]);
    }
    const double front = solid / (1.0 * width);
    if (front0 < 0) front0 = front;
    front_max = std::max(front_max, front);
    recede = std::max(recede, front_max - front);
    if (st.step % 50 == 0 && bad_bond_step < 0) {
      const auto idx = index_by_id(p);
      for (std::size_t i = 0; i < p.n_local && bad_bond_step < 0; ++i) {
        const BondList& b = p.bonds[i];
        for (int k = 0; k < b.count; ++k) {
          const auto j = idx.at(b.partner[static_cast<std::size_t>(k)]);
          if (p.phase[i] != Phase::solid || p.phase[j] != Phase::solid) bad_bond_step = st.step;
        }
      }
    }
  });
  guard.finish("freezing flow");
  const auto d = sim->diagnostics();
  double front_end = 0.0;
  for (std::size_t i = 0; i < sim->state().p.n_local; ++i)
    if (sim->state().p.motion[i] == Motion::free && sim->state().p.phase[i] == Phase::solid)
      front_end += sim->state().p.m[i] / width;
  std::printf("freezing flow: front %.3f -> %.3f rows (largest recession %.3f); froze %g, melted %g, bonds %g; "
              "fastest fluid u %.4f; work of the driving %.4g\n",
              front0, front_end, recede, test::column(d, "froze_total"), test::column(d, "melted_total"), test::column(d, "bonds"),
              u_max, guard.work());
  EXPECT_GT(front_end, front0 + 1.0);
  EXPECT_LT(recede, 1.0);
  EXPECT_LT(bad_bond_step, 0) << "a bond with a fluid end at step " << bad_bond_step;
  EXPECT_GT(u_max, 0.01);  // the fluid really flows
}

// ---- power-law fluid with a high viscosity contrast -----------------------------------------
TEST(Stability, PowerLawHighViscosityContrast) {
  const Scene sc = stability_scene("power_law_contrast");
  // Density band from acoustics (Joukowsky): water that hits the walls or the paste moves at most
  // at the dam-break front speed of shallow-water theory (Ritter), 2 sqrt(g H) = 0.358 for H = 16,
  // so |rho/rho0 - 1| <= 0.358 / c + g H / c^2 = 0.39. (The band first used the free-fall speed
  // sqrt(2 g H) = 0.25, which the collapsing water exceeds: 0.387 by step 5000, and a water jet
  // plunging onto the spread paste at 0.37 then reached rho/rho0 = 1.31.)
  const double band = 2 * std::sqrt(2e-3 * 16.0) + 2e-3 * 16.0;
  Guard guard(sc, vec2(0, -2e-3), 1 - band, 1 + band, 0.01);
  const double eta0 = 2.0, eta_water = 0.002;
  double contrast = 0.0, paste_min = eta0, paste_max = 0.0, water_dev = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    double lo = 1e30, hi = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] != Phase::fluid) continue;
      lo = std::min(lo, p.eta[i]);
      hi = std::max(hi, p.eta[i]);
      if (p.material[i] == 0) {
        paste_min = std::min(paste_min, p.eta[i]);
        paste_max = std::max(paste_max, p.eta[i]);
      } else {
        water_dev = std::max(water_dev, std::abs(p.eta[i] - eta_water));
      }
    }
    contrast = std::max(contrast, hi / lo);
  });
  guard.finish("power law");
  std::printf("power law: largest viscosity contrast %.4g; paste eta in [%.4g, %.4g] (eta0 %g); water eta off "
              "by %.3g; final dt %.4g (%s)\n",
              contrast, paste_min, paste_max, eta0, water_dev, sim->state().dt, sim->active_bound().c_str());
  EXPECT_GE(contrast, 100.0);
  EXPECT_LT(paste_min, eta0 / 10);
  EXPECT_LE(paste_max, eta0 * (1 + 1e-12));
  EXPECT_GT(paste_min, 0.0);
  EXPECT_LT(water_dev, 1e-15);
}

// ---- two fluids with a density ratio of 100 --------------------------------------------------
TEST(Stability, DensityRatio100) {
  const Scene sc = stability_scene("density_ratio_100");
  const double g = 1e-3, width = 20.0;
  Guard guard(sc, vec2(0, -g), 0.95, 1.05, 0.01);
  auto sim = test::run(sc, [&](Simulation& s) { guard(s); });
  guard.finish("density ratio 100");
  const Particles& p = sim->state().p;
  double heavy_top = -1e9, light_bottom = 1e9;
  int light_below = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    if (p.material[i] == 0) heavy_top = std::max(heavy_top, p.x[i][1]);
    else light_bottom = std::min(light_bottom, p.x[i][1]);
  }
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (p.phase[i] == Phase::fluid && p.material[i] == 1 && p.x[i][1] < heavy_top) ++light_below;
  const auto [P_bottom, P_exact] = bottom_pressure(p, g, width, 1.0);
  std::printf("density ratio 100: heavy top %.4f, light bottom %.4f, light particles below the heavy top %d; "
              "bottom pressure %.6g vs weight %.6g: %.3f %%\n",
              heavy_top, light_bottom, light_below, P_bottom, P_exact, 100 * (P_bottom / P_exact - 1));
  EXPECT_EQ(light_below, 0);
  EXPECT_GT(light_bottom, heavy_top - 0.5);
  EXPECT_LT(std::abs(P_bottom / P_exact - 1.0), 0.02);
}

// ---- a nearly coincident pair in the initial state -------------------------------------------
TEST(Stability, NearlyCoincidentPair) {
  const Scene sc = stability_scene("coincident_pair");
  const double u0 = 0.05, dx = 1.0;
  Guard guard(sc, vec2(0, 0), 0.9, 1.1, 0.01);
  std::int64_t twin = -1, partner = -1;
  double r0 = 0.0;
  {
    auto s0 = make_simulation(sc);
    const Particles& p = s0->state().p;
    twin = static_cast<std::int64_t>(p.n_local) - 1;
    double best = 1e9;
    const auto idx = index_by_id(p);
    const Vec xt = p.x[idx.at(twin)];
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.id[i] != twin && (p.x[i] - xt).norm() < best) {
        best = (p.x[i] - xt).norm();
        partner = p.id[i];
      }
    r0 = best;
  }
  double v_max = 0.0, r_end = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    const auto idx = index_by_id(p);
    const std::size_t a = idx.at(twin), b = idx.at(partner);
    v_max = std::max({v_max, p.v[a].norm(), p.v[b].norm()});
    Vec d = p.x[a] - p.x[b];
    for (int k = 0; k < 2; ++k) d[k] -= 20.0 * std::round(d[k] / 20.0);  // periodic box of 20
    r_end = d.norm();
  });
  guard.finish("coincident pair");
  std::printf("coincident pair: distance %.3g -> %.4f dx; fastest of the pair %.4f (bound 3 u0 = %.3f)\n", r0,
              r_end / dx, v_max, 3 * u0);
  EXPECT_LT(r0, 2e-3 * dx);
  EXPECT_GT(r_end, 0.3 * dx);
  EXPECT_LT(v_max, 3 * u0);
}

// ---- an isolated splash particle -------------------------------------------------------------
TEST(Stability, IsolatedSplashParticleIsBallistic) {
  // Long form: gravity 1e-4, so that the particle stays inside the domain for 15000 steps.
  const Scene sc = stability_scene("splash_particle", {"effects.gravity.acceleration=[0, -1.0e-4]"});
  const Vec g = gravity_of(sc);
  Guard guard(sc, g, 0.9, 1.1, -1.0);
  Vec x0, v0;
  double rho_start = 0.0;
  std::int64_t drop = -1;
  {
    auto s0 = make_simulation(sc);
    const Particles& p = s0->state().p;
    drop = static_cast<std::int64_t>(p.n_local) - 1;
    const std::size_t i = index_by_id(p).at(drop);
    x0 = p.x[i];
    v0 = p.v[i];
    rho_start = p.rho[i];
  }
  double err_x = 0.0, err_v = 0.0, rho_dev = 0.0;
  bool always_splash = true, always_fallback = true;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const State& st = s.state();
    const Particles& p = st.p;
    const std::size_t i = index_by_id(p).at(drop);
    const double t = st.time;
    const Vec xe = x0 + t * v0 + 0.5 * t * t * g, ve = v0 + t * g;
    err_x = std::max(err_x, (p.x[i] - xe).norm() / (xe - x0).norm());
    err_v = std::max(err_v, (p.v[i] - ve).norm() / std::max((ve - v0).norm(), 1e-300));
    rho_dev = std::max(rho_dev, std::abs(p.rho[i] - rho_start));
    always_splash = always_splash && p.surface[i] == SurfaceClass::splash;
    always_fallback = always_fallback && p.rk_fallback[i] == 1;
  });
  guard.finish("splash particle");
  std::printf("splash particle: t = %g; ballistic position error %.3g, velocity error %.3g (relative to the "
              "displacement and to the speed change); density change %.3g\n",
              sim->state().time, err_x, err_v, rho_dev);
  EXPECT_LT(err_x, 1e-6);
  EXPECT_LT(err_v, 1e-6);
  EXPECT_LT(rho_dev, 1e-12);
  EXPECT_TRUE(always_splash);
  EXPECT_TRUE(always_fallback);
}

// ---- a body with fewer neighbours than z_min -------------------------------------------------
TEST(Stability, BodyBelowZMinFallsBack) {
  const Scene sc = stability_scene("few_neighbours");
  const Vec g = gravity_of(sc);
  Guard guard(sc, g, 0.8, 1.25, 0.01);
  const int n_drop = 9;
  std::int64_t first = -1;
  Vec c0 = Vec::Zero(), u0 = Vec::Zero();
  {
    auto s0 = make_simulation(sc);
    const Particles& p = s0->state().p;
    first = static_cast<std::int64_t>(p.n_local) - n_drop;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.id[i] >= first) {
        c0 += p.x[i] / n_drop;
        u0 += p.v[i] / n_drop;
      }
  }
  std::int64_t free_steps = 0, unmarked_step = -1;
  double fallbacks_min = 1e9, err_c = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const State& st = s.state();
    const Particles& p = st.p;
    double y_min = 1e9;
    Vec c = Vec::Zero();
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.id[i] >= first) {
        y_min = std::min(y_min, p.x[i][1]);
        c += p.x[i] / n_drop;
      }
    // Out of the pool's reach: more than h above its top row (y = 7.5) and the tank walls' top.
    if (y_min < 7.5 + 3.0 + 0.5) return;
    ++free_steps;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.id[i] >= first && !p.rk_fallback[i] && unmarked_step < 0) unmarked_step = st.step;
    fallbacks_min = std::min(fallbacks_min, test::column(s.diagnostics(), "rk_fallbacks"));
    const double t = st.time;
    const Vec ce = c0 + t * u0 + 0.5 * t * t * g;
    err_c = std::max(err_c, (c - ce).norm() / (ce - c0).norm());
  });
  guard.finish("few neighbours");
  std::printf("few neighbours: %lld steps out of reach; rk_fallbacks at least %g then; droplet centre "
              "ballistic to %.3g relative\n",
              static_cast<long long>(free_steps), fallbacks_min, err_c);
  EXPECT_GT(free_steps, 100);
  EXPECT_LT(unmarked_step, 0) << "a droplet particle used the RK correction at step " << unmarked_step;
  EXPECT_GE(fallbacks_min, n_drop);
  EXPECT_LT(err_c, 1e-3);
}

// ---- RK2 on a free surface -------------------------------------------------------------------
TEST(Stability, RK2FreeSurfaceLosesNoParticle) {
  const Scene sc = stability_scene("rk2_free_surface");
  Guard guard(sc, gravity_of(sc), 0.85, 1.2, 0.01);
  std::int64_t unmarked_step = -1, undercount_step = -1;
  double surface_max = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    std::size_t surface = 0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] != Phase::fluid) continue;
      const bool surf = p.surface[i] == SurfaceClass::surface || p.surface[i] == SurfaceClass::splash;
      surface += surf;
      if (surf && !p.rk_fallback[i] && unmarked_step < 0) unmarked_step = s.state().step;
    }
    surface_max = std::max(surface_max, static_cast<double>(surface));
    if (test::column(s.diagnostics(), "rk_fallbacks") < static_cast<double>(surface) && undercount_step < 0)
      undercount_step = s.state().step;
  });
  guard.finish("rk2 free surface");
  std::printf("rk2 free surface: up to %g surface particles, all on the plain kernel; rk_fallbacks at the end %g\n",
              surface_max, test::column(sim->diagnostics(), "rk_fallbacks"));
  EXPECT_LT(unmarked_step, 0) << "a surface particle used the RK2 correction at step " << unmarked_step;
  EXPECT_LT(undercount_step, 0) << "rk_fallbacks below the surface count at step " << undercount_step;
}

// ---- a radiating, splashing melt --------------------------------------------------------------
TEST(Stability, RadiatingSplashingMelt) {
  const Scene sc = stability_scene("radiating_splash");
  const double g = 2e-3, H = 20.0, u_impact = 0.15 + std::sqrt(2 * g * H), band = u_impact + g * H;
  const double T_inf = 1.0, T0 = 10.0;
  Guard guard(sc, vec2(0, -g), 1 - band, 1 + band, -1.0);
  auto balance = [](const Diagnostics& d) {
    return test::column(d, "thermal_energy") + test::column(d, "heat_out") - test::column(d, "heat_in");
  };
  double b0 = 0.0, drift = 0.0, t_min = T0, t_max = T_inf, melt_heat0 = 0.0;
  std::string first_bound;
  {
    auto s0 = make_simulation(sc);
    s0->setup();
    b0 = balance(s0->diagnostics());
    first_bound = s0->active_bound();
    const Particles& p = s0->state().p;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.motion[i] == Motion::free) melt_heat0 += p.m[i] * (p.T[i] - T_inf);
  }
  double melt_heat = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    drift = std::max(drift, std::abs(balance(s.diagnostics()) / b0 - 1.0));
    const Particles& p = s.state().p;
    melt_heat = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      t_min = std::min(t_min, p.T[i]);
      t_max = std::max(t_max, p.T[i]);
      if (p.motion[i] == Motion::free) melt_heat += p.m[i] * (p.T[i] - T_inf);
    }
  });
  guard.finish("radiating splash");
  const Diagnostics d = sim->diagnostics();
  std::printf("radiating splash: first dt bound '%s'; T in [%.6f, %.6f] (bounds [%g, %g]); energy balance drift "
              "%.3g; heat out %.4g, in %.4g; the melt kept %.1f %% of its heat above T_inf; t = %.3g\n",
              first_bound.c_str(), t_min, t_max, T_inf, T0, drift, test::column(d, "heat_out"),
              test::column(d, "heat_in"), 100 * melt_heat / melt_heat0, sim->state().time);
  EXPECT_EQ(first_bound, "surface_heat");
  EXPECT_GE(t_min, T_inf - 1e-9);
  EXPECT_LE(t_max, T0 + 1e-9);
  EXPECT_LT(drift, 1e-10);
  EXPECT_LT(melt_heat, 0.9 * melt_heat0);
}

// ---- Rayleigh-Benard convection, strong buoyancy ---------------------------------------------
TEST(Stability, RayleighBenardStrongBuoyancy) {
  const Scene sc = stability_scene("rayleigh_benard");
  const double g = 0.71e6 / 27000.0, L = 30.0, u_scale = std::sqrt(g * L);  // beta Delta T = 1
  Guard guard(sc, vec2(0, -g), 0.95, 1.05, -1.0);
  double t_min = 1.0, t_max = 0.0, fastest = 0.0, mean_lo = 1.0, mean_hi = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      t_min = std::min(t_min, p.T[i]);
      t_max = std::max(t_max, p.T[i]);
      if (p.motion[i] != Motion::free) continue;
      fastest = std::max(fastest, p.v[i].norm());
      sum += p.T[i];
      ++n;
    }
    mean_lo = std::min(mean_lo, sum / n);
    mean_hi = std::max(mean_hi, sum / n);
  });
  guard.finish("rayleigh-benard");
  std::printf("rayleigh-benard: T in [%.6f, %.6f]; fluid mean T in [%.4f, %.4f]; fastest %.3f = %.3f sqrt(g beta dT L); "
              "t = %.3g\n", t_min, t_max, mean_lo, mean_hi, fastest, fastest / u_scale, sim->state().time);
  EXPECT_GE(t_min, -1e-9);
  EXPECT_LE(t_max, 1.0 + 1e-9);
  EXPECT_GT(fastest, 0.1 * u_scale);
  EXPECT_GT(mean_lo, 0.25);
  EXPECT_LT(mean_hi, 0.75);
}

TEST(Stability, AnchoredSolidMeltingIntoAThinLayer) {
  const Scene sc = stability_scene("melting_wall");
  const double t_cold = (28.3 - 29.78) / 8.22;
  Guard guard(sc, vec2(0, 0), 0.95, 1.05, -1.0);
  std::unordered_map<std::uint64_t, Vec> start;  // the anchored particles' first positions, by id
  double t_min = 1.0, t_max = 0.0, moved = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.material[i] != 0) continue;  // the held walls' mirrored T lies outside on purpose
      t_min = std::min(t_min, p.T[i]);
      t_max = std::max(t_max, p.T[i]);
      if (p.motion[i] != Motion::anchored) continue;
      auto [it, first] = start.emplace(p.id[i], p.x[i]);
      if (!first) moved = std::max(moved, (p.x[i] - it->second).norm());
    }
  });
  guard.finish("melting-wall");
  const Particles& p = sim->state().p;
  const ThermalLaw& th = sc.materials[0].thermal;
  double liquid = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.material[i] != 0) continue;
    liquid += p.m[i] * th.liquid_fraction(p.e[i]);
    mass += p.m[i];
  }
  std::printf("melting-wall: T in [%.6f, %.6f]; anchored particles moved at most %g; melted fraction %.4f; t = %.4g\n",
              t_min, t_max, moved, liquid / mass, sim->state().time);
  EXPECT_GE(t_min, t_cold - 1e-9);
  EXPECT_LE(t_max, 1.0 + 1e-9);
  EXPECT_EQ(moved, 0.0);
  EXPECT_GT(liquid / mass, long_form() ? 0.15 : 0.05);
}

// ---- strong surface tension, low viscosity ----------------------------------------------------
// Reported, not asserted: kinetic + elastic + surface energy (sigma times the area
// surface_tension sees), which the continuum surface force does not conserve (it is not derived
// from that area).
TEST(Stability, StrongSurfaceTensionLowViscosity) {
  const Scene sc = stability_scene("strong_tension_drop");
  const double sigma = 1.0, R = 15.0;
  Guard guard(sc, Vec::Zero(), 0.95, 1.05, -1.0);
  auto energy = [&](const Simulation& s) {
    return mechanical_energy(s, sc.materials, Vec::Zero()) + test::column(s.diagnostics(), "surface_energy");
  };
  double e0 = 0.0, e_max = 0.0, ke_max = 0.0, u_cm = 0.0, P_sum = 0.0;
  int P_samples = 0;
  {
    auto s0 = make_simulation(sc);
    s0->setup();
    e0 = e_max = energy(*s0);
  }
  const std::int64_t steps = sc.time.steps;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Diagnostics d = s.diagnostics();
    ke_max = std::max(ke_max, test::column(d, "kinetic_energy"));
    e_max = std::max(e_max, energy(s));
    const Particles& p = s.state().p;
    Vec c = Vec::Zero(), mom = Vec::Zero();
    double m = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      c += p.m[i] * p.x[i];
      mom += p.m[i] * p.v[i];
      m += p.m[i];
    }
    c /= m;
    u_cm = std::max(u_cm, mom.norm() / m);
    if (s.state().step < steps - steps / 4) return;
    double P = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if ((p.x[i] - c).norm() < 0.5 * R) P += p.P[i], ++n;
    P_sum += P / n;
    ++P_samples;
  });
  guard.finish("strong surface tension");
  const double surface = sigma * 2.0 * M_PI * R, laplace = P_sum / P_samples / (sigma / R) - 1.0;
  std::printf("strong surface tension: t = %g; energy start %.5g, max %.5g (%+.2e of start); KE max %.3g = "
              "%.2e of sigma 2 pi R; centre-of-mass speed max %.2e; interior pressure over the last quarter "
              "%+.2f %% of sigma/R\n",
              sim->state().time, e0, e_max, e_max / e0 - 1.0, ke_max, ke_max / surface, u_cm, 100.0 * laplace);
  const double ke_end = test::column(sim->diagnostics(), "kinetic_energy");
  std::printf("strong surface tension: KE at the end %.3g (%.3g of its peak)\n", ke_end, ke_end / ke_max);
  EXPECT_LT(ke_end, 0.2 * ke_max);
  EXPECT_LT(ke_max, 0.02 * surface);
  EXPECT_LT(u_cm, 5e-3);
  EXPECT_LT(std::abs(laplace), 0.05);
}

// ---- a drop in a stiff oxide skin thrown at a plate ------------------------------------------
TEST(Stability, StiffOxideSkinTearsOnImpact) {
  const Scene sc = stability_scene("skin_impact");
  Guard guard(sc, vec2(0, -1.0e-3), 0.9, 1.1, 0.01);
  double worst_strain = 0.0, lowest = 1e9, bonds0 = -1.0;
  std::int64_t unmatched = 0, matched = 0;
  auto sim = test::run(sc, [&](Simulation& s) {
    guard(s);
    const Particles& p = s.state().p;
    if (bonds0 < 0) bonds0 = test::column(s.diagnostics(), "skin_bonds");
    const auto at = index_by_id(p);
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] == Phase::fluid) lowest = std::min(lowest, p.x[i][1]);
      const SkinList& l = p.skin[i];
      for (int k = 0; k < l.count; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        const std::size_t j = at.at(l.partner[kk]);
        if (l.rest[kk] > 0.0)
          worst_strain = std::max(worst_strain, std::abs((p.x[i] - p.x[j]).norm() / l.rest[kk] - 1.0));
        if (p.motion[j] != Motion::free) continue;
        const int back = p.skin[j].find(p.id[i]);
        const bool same = back >= 0 && p.skin[j].rest[static_cast<std::size_t>(back)] == l.rest[kk] &&
                          p.skin[j].age[static_cast<std::size_t>(back)] == l.age[kk];
        (same ? matched : unmatched) += 1;
      }
    }
  });
  guard.finish("stiff oxide skin");
  const Diagnostics d = sim->diagnostics();
  const double broken = test::column(d, "skin_broken"), bonds = test::column(d, "skin_bonds");
  std::printf("stiff oxide skin: skin bonds %g at the start, %g at the end, %g broken; largest strain of a formed "
              "bond after a step %.4f (critical 0.05); bond ends matched %lld, unmatched %lld; lowest fluid y %.3f\n",
              bonds0, bonds, broken, worst_strain, static_cast<long long>(matched),
              static_cast<long long>(unmatched), lowest);
  EXPECT_GT(broken, 0.0);
  EXPECT_GT(bonds, 0.5 * bonds0);
  EXPECT_LE(worst_strain, 0.05);
  EXPECT_EQ(unmatched, 0);
  EXPECT_GT(matched, 0);
  EXPECT_GT(lowest, 0.0);
}

}  // namespace
}  // namespace rheo
