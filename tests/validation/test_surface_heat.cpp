// Heat through free surfaces (effect surface_heat) against exact solutions: lumped convective
// and radiative cooling of a rod at Biot number 0.01, a slab heated by a prescribed flux
// (semi-infinite solution), the area the effect sees on a disc and a square, and the energy
// balance thermal energy + heat out - heat in.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

// The body's mean temperature: its thermal energy over m c_v (c_v = 1, T = e).
double mean_temperature(const Simulation& s) {
  const Particles& p = s.state().p;
  double me = 0.0, m = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    me += p.m[i] * p.e[i];
    m += p.m[i];
  }
  return me / m;
}

// configs/cooling_rod.yaml, with the exact lumped solution T(t) of the settings given; the
// worst error over the run, as a fraction of T0 - T_inf.
double lumped_error(const std::vector<std::string>& sets, double (*exact)(double), double* area) {
  const Scene sc = load_scene(test::config("cooling_rod.yaml"), sets);
  double worst = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().step % 100) return;
    worst = std::max(worst, std::abs(mean_temperature(s) - exact(s.state().time)));
  });
  *area = test::column(sim->diagnostics(), "heated_area");
  return worst;
}

// The disc of the rod's volume (316 particles of unit volume): radius sqrt(316 / pi), perimeter A.
const double kRodVolume = 316.0, kRodArea = 2.0 * std::sqrt(M_PI * kRodVolume);

TEST(SurfaceHeatValidation, ConvectiveCoolingFollowsTheLumpedExponential) {
  double area = 0.0;
  const double worst = lumped_error(
      {}, [](double t) { return std::exp(-t * 0.02 * kRodArea / kRodVolume); }, &area);
  std::printf("convective cooling, Bi = 0.01, t <= 500 (2 tau): worst |T - T_lumped| = %.4f of T0 - T_inf; "
              "area %.3f (perimeter %.3f, %.2f %% short)\n", worst, area, kRodArea, 100 * (1 - area / kRodArea));
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(area / kRodArea, 1.0, 0.02);
}

TEST(SurfaceHeatValidation, RadiativeCoolingFollowsTheExactLaw) {
  double area = 0.0;
  // dT/dt = -a T^4, a = emissivity sigma A / (rho c_v V).
  const double worst = lumped_error({"effects.surface_heat.h=0", "effects.surface_heat.emissivity=0.02"},
                                    [](double t) {
                                      const double a = 0.02 * kRodArea / kRodVolume;
                                      return std::pow(1.0 + 3.0 * a * t, -1.0 / 3.0);
                                    },
                                    &area);
  std::printf("radiative cooling, T_inf = 0, t <= 500: worst |T - T_exact| = %.4f of T0\n", worst);
  EXPECT_LT(worst, 0.01);
}

// A square body's area: flat faces exact, each convex corner rounded off over about a spacing
// (the smoothed colour there falls below 1/2 at the surface).
TEST(SurfaceHeatValidation, SquareAreaRoundsItsCorners) {
  const Scene sc = load_scene(test::config("cooling_rod.yaml"),
                              {"bodies.0.shape={type: box, lo: [-10, -10], hi: [10, 10]}", "time.steps=50"});
  auto sim = test::run(sc);
  const double area = test::column(sim->diagnostics(), "heated_area");
  std::printf("20 x 20 square: area %.3f of 80 (%.2f %% short: %.2f spacings per corner)\n", area,
              100 * (1 - area / 80), (80 - area) / 4);
  EXPECT_NEAR(area, 75.91, 0.1);
}

// A slab 200 thick, periodic along y, heated on both faces by q = 1 (kappa = rho = c_v = 1):
// T(x, t) = T0 + 2 q / kappa sqrt(t) [ierfc(x / (2 sqrt t)) + ierfc((200 - x) / (2 sqrt t))], with
// ierfc(u) = exp(-u^2) / sqrt(pi) - u erfc(u), to 1e-12 at t = 400 (the next images are 400 away).
TEST(SurfaceHeatValidation, PrescribedFluxMatchesTheSemiInfiniteSolution) {
  const Scene sc = load_scene(test::config("cooling_rod.yaml"),
                              {"domain.lo=[-10, 0]", "domain.hi=[210, 6]", "domain.boundary=[open, periodic]",
                               "materials.metal.conductivity=1", "bodies.0.shape={type: box, lo: [0, 0], hi: [200, 6]}",
                               "effects.surface_heat.h=0", "effects.surface_heat.flux=1", "effects.heat_conduction.c_heat=0.1",
                               "time.dt=0.1", "time.steps=4000"});
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  const double t = sim->state().time;
  auto ierfc = [](double u) { return std::exp(-u * u) / std::sqrt(M_PI) - u * std::erfc(u); };
  const double rise = 2.0 * std::sqrt(t) * ierfc(0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double x = p.x[i][0];
    const double exact = 1.0 + 2.0 * std::sqrt(t) * (ierfc(x / (2 * std::sqrt(t))) + ierfc((200.0 - x) / (2 * std::sqrt(t))));
    worst = std::max(worst, std::abs(p.T[i] - exact));
  }
  std::printf("prescribed flux, t = %g: surface rise %.3f, worst |T - T_exact| = %.4f (%.2f %% of the rise)\n", t,
              rise, worst, 100 * worst / rise);
  EXPECT_EQ(t, 400.0);
  EXPECT_LT(worst, 0.01 * rise);
}

// Flux, convection, radiation and conduction at once: what the surface let in and out accounts
// for every change of the thermal energy, to round-off; cooling (surroundings colder) and
// heating (hotter).
// (Each run stops before the rod nears its equilibrium temperature, where the flow of heat
// through a surface particle would change sign.)
void energy_balance(const std::string& T_inf, const std::string& steps, const char* label, bool heating) {
  const Scene sc = load_scene(test::config("cooling_rod.yaml"),
                              {"effects.surface_heat.flux=0.01", "effects.surface_heat.T_inf=" + T_inf,
                               "effects.surface_heat.emissivity=0.1", "time.steps=" + steps});
  auto balance = [](const Diagnostics& d) {
    return test::column(d, "thermal_energy") + test::column(d, "heat_out") - test::column(d, "heat_in");
  };
  auto s0 = make_simulation(sc);
  s0->setup();
  const double e0 = balance(s0->diagnostics());
  double worst = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) { worst = std::max(worst, std::abs(balance(s.diagnostics()) / e0 - 1.0)); });
  const Diagnostics d = sim->diagnostics();
  const double in = test::column(d, "heat_in"), out = test::column(d, "heat_out");
  std::printf("energy balance, %s, %lld steps: heat in %.4f, out %.4f, thermal energy %.4f -> %.4f, worst relative "
              "drift %.3g\n", label, static_cast<long long>(sim->state().step), in, out,
              test::column(s0->diagnostics(), "thermal_energy"), test::column(d, "thermal_energy"), worst);
  EXPECT_GT(heating ? in : out, 10.0);
  EXPECT_EQ(heating ? out : in, 0.0);
  EXPECT_LT(worst, 1e-12);
}

TEST(SurfaceHeatValidation, EnergyBalanceClosesWhileCooling) { energy_balance("0.2", "5000", "cooling", false); }
TEST(SurfaceHeatValidation, EnergyBalanceClosesWhileHeating) { energy_balance("2", "100", "heating", true); }

}  // namespace
}  // namespace rheo
