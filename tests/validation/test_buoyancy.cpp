// Buoyancy against an exact solution: natural convection in a vertical slot between a hot and a
// cold wall (periodic along the slot). The temperature is conductive, T = 1 - x, and the flow
// parallel to the walls, nu v'' = -g beta (T - T_ref), so with T_ref = 1/2 and no-slip walls a
// distance w apart (centred at x = 1/2, s = (x - 1/2) / w):
//   v(x) = g beta w^3 / (6 nu) (s^3 - s / 4),   largest 0.00802 g beta w^3 / nu.
// The held wall rows sit at x = 0 and x = 1 (they impose T there); the no-slip plane lies half a
// spacing inside them, where the `walls` mirror puts it, so w = 1 - dx. Along a periodic slot the
// fluid's weight has no floor to rest on: a body force takes it off and leaves the buoyancy (the
// reduced pressure of the Boussinesq equations).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

}  // namespace
}  // namespace rheo
