// Buoyancy against an exact solution and a benchmark: natural convection in a vertical slot
// between a hot and a cold wall (periodic along the slot), and in a square cavity (de Vahl Davis
// 1983, configs/cavity_convection.yaml). The temperature is conductive, T = 1 - x, and the flow
// parallel to the walls, nu v'' = -g beta (T - T_ref), so with T_ref = 1/2 and no-slip walls a
// distance w apart (centred at x = 1/2, s = (x - 1/2) / w):
//   v(x) = g beta w^3 / (6 nu) (s^3 - s / 4),   largest 0.00802 g beta w^3 / nu.
// The held wall rows sit at x = 0 and x = 1 (they impose T there); the no-slip plane lies half a
// spacing inside them, where the `walls` mirror puts it, so w = 1 - dx. Along a periodic slot the
// fluid's weight has no floor to rest on: a body force takes it off and leaves the buoyancy (the
// reduced pressure of the Boussinesq equations).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

const char* const kSlot = R"(dimension: 2
domain: {lo: [-0.175, 0], hi: [1.175, 0.5], boundary: [open, periodic]}
kernel: {type: quintic, support_radius: 0.15}
materials:
  air: {density: 1.0, sound_speed: 100, viscosity: 0.71, specific_heat: 1.0, conductivity: 1.0,
        expansion: {beta: 1.0, T_ref: 0.5}}
  wall: {density: 1.0, sound_speed: 100, specific_heat: 1.0, conductivity: 1.0}
bodies:
  - {name: air, material: air, shape: {type: box, lo: [0.025, 0], hi: [0.975, 0.5]},
     lattice: {type: square, spacing: 0.05, origin: [0, 0], offset: 0.0}, temperature: {expression: '1 - x'}}
  - {name: hot, material: wall, phase: solid, motion: fixed, shape: {type: box, lo: [-0.125, 0], hi: [0.025, 0.5]},
     lattice: {type: square, spacing: 0.05, origin: [0, 0], offset: 0.0}, temperature: 1.0, hold_temperature: true}
  - {name: cold, material: wall, phase: solid, motion: fixed, shape: {type: box, lo: [0.975, 0], hi: [1.125, 0.5]},
     lattice: {type: square, spacing: 0.05, origin: [0, 0], offset: 0.0}, temperature: 0.0, hold_temperature: true}
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -710]}
  body_force: {acceleration: [0, 710], materials: [air]}
  buoyancy: {}
  heat_conduction: {}
time: {dt: 1.0, adaptive: true, end_time: 1.0}
)";

#if !RHEO_VALIDATION_LONG
TEST(BuoyancyValidation, VerticalSlotFollowsTheCubicProfile) {
  auto sim = test::run(load_scene_text(kSlot, "slot.yaml"));
  const Particles& p = sim->state().p;
  const double g = 710.0, beta = 1.0, nu = 0.71, w = 1.0 - 0.05;
  double err2 = 0.0, ex2 = 0.0, v_max = 0.0, t_err = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.motion[i] != Motion::free) continue;
    const double s = (p.x[i][0] - 0.5) / w;
    const double exact = g * beta * w * w * w / (6.0 * nu) * (s * s * s - s / 4.0);
    err2 += (p.v[i][1] - exact) * (p.v[i][1] - exact);
    ex2 += exact * exact;
    v_max = std::max(v_max, std::abs(p.v[i][1]));
    t_err = std::max(t_err, std::abs(p.T[i] - (1.0 - p.x[i][0])));
    ++n;
  }
  const double l2 = std::sqrt(err2 / ex2), exact_max = 0.0080188 * g * beta * w * w * w / nu;
  std::printf("vertical slot, 20 across, t = %g: L2 error of v %.2f %%, largest |v| %.3f against %.3f; "
              "T within %.4f of 1 - x; %d particles\n",
              sim->state().time, 100 * l2, v_max, exact_max, t_err, n);
  EXPECT_EQ(n, 190);
  EXPECT_LT(l2, 0.03);
  EXPECT_NEAR(v_max / exact_max, 1.0, 0.03);
  EXPECT_LT(t_err, 0.01);
}

#endif

// configs/cavity_convection.yaml at n particles across (the walls three rows thick at spacing
// 1/n), at Ra: the time averages over the second half of the run (steady from about 0.4 of it) of
//   Nu = 1 + sum_fluid V u_x T (alpha = Delta T = L = 1),
// the largest u_x on the vertical centreline and the largest u_y on the horizontal one.
struct CavityResult {
  double nu = 0.0, u_max = 0.0, v_max = 0.0;
};

CavityResult cavity(int n, double ra, double t_end) {
  const double dx = 1.0 / n, w = 3.0 * dx;
  // Ra = g / 0.71. Sound speed 3 sqrt(g L): the fastest flow is at most 0.26 sqrt(g L) at every
  // Ra here (de Vahl Davis' v_max), so the Mach number stays below 0.09. A faster sound speed
  // is slower and, measured, no closer: at Ra = 1e4, 40 across, 10 sqrt(g L) gave Nu -1.12 %,
  // u_max -2.86 %, v_max -2.22 % in 3 times the steps, against -0.39 %, -1.50 %, -0.69 %.
  const double g = 0.71 * ra, c = 3.0 * std::sqrt(g);
  auto num = [](double v) { return std::to_string(v); };
  auto box = [&](double x0, double y0, double x1, double y1) {
    return "{type: box, lo: [" + num(x0) + ", " + num(y0) + "], hi: [" + num(x1) + ", " + num(y1) + "]}";
  };
  std::vector<std::string> sets = {"domain.lo=[" + num(-w - 0.5 * dx) + ", " + num(-w - 0.5 * dx) + "]",
                                   "domain.hi=[" + num(1 + w + 0.5 * dx) + ", " + num(1 + w + 0.5 * dx) + "]",
                                   "kernel.support_radius=" + num(3 * dx),
                                   "bodies.1.shape=" + box(-w, -w, 0, 1 + w), "bodies.2.shape=" + box(1, -w, 1 + w, 1 + w),
                                   "bodies.3.shape=" + box(0, -w, 1, 0), "bodies.4.shape=" + box(0, 1, 1, 1 + w)};
  for (int b = 0; b < 5; ++b) sets.push_back("bodies." + std::to_string(b) + ".lattice.spacing=" + num(dx));
  for (const char* m : {"air", "wall", "insulator"}) sets.push_back(std::string("materials.") + m + ".sound_speed=" + num(c));
  sets.push_back("effects.gravity.acceleration=[0, " + num(-g) + "]");
  sets.push_back("effects.body_force.acceleration=[0, " + num(g) + "]");
  sets.push_back("time.end_time=" + num(t_end));
  if (ra > 1e5) sets.push_back("time.dt_min=1e-9");  // Ra = 1e6: dt about 1e-6 by the CFL bound
  const Scene sc = load_scene(test::config("cavity_convection.yaml"), sets);
  CavityResult sum;
  int samples = 0;
  double next = 0.5 * t_end;
  test::run(sc, [&](Simulation& s) {
    if (s.state().time < next) return;
    next += 0.025 * t_end;
    const Particles& p = s.state().p;
    double nu = 1.0, u_max = 0.0, v_max = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.motion[i] != Motion::free) continue;
      nu += s.state().volume(i) * p.v[i][0] * p.T[i];
      if (std::abs(p.x[i][0] - 0.5) < 0.51 * dx) u_max = std::max(u_max, p.v[i][0]);
      if (std::abs(p.x[i][1] - 0.5) < 0.51 * dx) v_max = std::max(v_max, p.v[i][1]);
    }
    sum.nu += nu;
    sum.u_max += u_max;
    sum.v_max += v_max;
    ++samples;
  });
  EXPECT_GE(samples, 15);
  return {sum.nu / samples, sum.u_max / samples, sum.v_max / samples};
}

void report(const char* ra, int n, const CavityResult& r, double nu_ref, double u_ref, double v_ref) {
  std::printf("cavity Ra = %s, %d across: Nu %.4f (%+.2f %%), u_max %.3f (%+.2f %%), v_max %.3f (%+.2f %%)\n", ra, n,
              r.nu, 100 * (r.nu / nu_ref - 1), r.u_max, 100 * (r.u_max / u_ref - 1), r.v_max,
              100 * (r.v_max / v_ref - 1));
}

// A ladder of three resolutions at Ra, each run to t_end and averaged over its second half: the
// finest within 2 % (Nu) and 3 % (u_max, v_max) of the benchmark, and the largest of the three
// errors (in units of those tolerances) falling at every step.
void ladder(const char* ra_text, double ra, std::vector<int> resolutions, double t_end, double nu_ref, double u_ref,
            double v_ref) {
  auto worst = [&](const CavityResult& r) {
    return std::max({std::abs(r.nu / nu_ref - 1) / 0.02, std::abs(r.u_max / u_ref - 1) / 0.03,
                     std::abs(r.v_max / v_ref - 1) / 0.03});
  };
  double previous = 1e9;
  CavityResult finest;
  for (int n : resolutions) {
    finest = cavity(n, ra, t_end);
    report(ra_text, n, finest, nu_ref, u_ref, v_ref);
    EXPECT_LT(worst(finest), previous) << n << " across must be closer than the coarser run";
    previous = worst(finest);
  }
  EXPECT_NEAR(finest.nu / nu_ref, 1.0, 0.02);
  EXPECT_NEAR(finest.u_max / u_ref, 1.0, 0.03);
  EXPECT_NEAR(finest.v_max / v_ref, 1.0, 0.03);
}

// Benchmark values: ../shared/data/natural_convection_cavity.csv (de Vahl Davis 1983).
#if RHEO_VALIDATION_LONG
// Long form (label validation_long): Ra = 1e6, to t = 0.1 (steady from about 0.05).
TEST(BuoyancyValidation, CavityAtRa1e6ConvergesToDeVahlDavis) {
  ladder("1e6", 1e6, {60, 80, 100}, 0.1, 8.800, 64.63, 219.36);
}
#else
TEST(BuoyancyValidation, CavityAtRa1e3ConvergesToDeVahlDavis) { ladder("1e3", 1e3, {20, 30, 40}, 1.0, 1.118, 3.649, 3.697); }

TEST(BuoyancyValidation, CavityAtRa1e4ConvergesToDeVahlDavis) {
  ladder("1e4", 1e4, {20, 30, 40}, 0.5, 2.243, 16.178, 19.617);
}

// Ra = 1e5 to t = 0.2 (steady from about 0.1; averaged over 0.06-0.12 instead, u_max is 3 % high).
TEST(BuoyancyValidation, CavityAtRa1e5ConvergesToDeVahlDavis) {
  ladder("1e5", 1e5, {30, 45, 60}, 0.2, 4.519, 34.73, 68.59);
}
#endif

}  // namespace
}  // namespace rheo
