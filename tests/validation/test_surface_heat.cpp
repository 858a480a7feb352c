// Heat through free surfaces (effect surface_heat) against exact solutions: lumped convective
// and radiative cooling of a block at Biot number 0.01, a slab heated by a prescribed flux
// (semi-infinite solution), and the energy balance thermal energy + heat out - heat in.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

// The block's mean temperature: its thermal energy over m c_v (c_v = 1, T = e).
double mean_temperature(const Simulation& s) {
  const Particles& p = s.state().p;
  double me = 0.0, m = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    me += p.m[i] * p.e[i];
    m += p.m[i];
  }
  return me / m;
}

// configs/cooling_block.yaml, with the exact lumped solution T(t) of the settings given; the
// worst error over the run, as a fraction of T0 - T_inf.
double lumped_error(const std::vector<std::string>& sets, double (*exact)(double), double* area) {
  const Scene sc = load_scene(test::config("cooling_block.yaml"), sets);
  double worst = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().step % 100) return;
    worst = std::max(worst, std::abs(mean_temperature(s) - exact(s.state().time)));
  });
  *area = test::column(sim->diagnostics(), "heated_area");
  return worst;
}

TEST(SurfaceHeatValidation, ConvectiveCoolingFollowsTheLumpedExponential) {
  double area = 0.0;
  const double worst = lumped_error({}, [](double t) { return std::exp(-t / 250.0); }, &area);
  std::printf("convective cooling, Bi = 0.01, t <= 500 (2 tau): worst |T - T_lumped| = %.4f of T0 - T_inf; "
              "area %.3f (perimeter 80)\n", worst, area);
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(area, 80.0, 0.8);  // the area the effect sees is the perimeter within 1 %
}

TEST(SurfaceHeatValidation, RadiativeCoolingFollowsTheExactLaw) {
  double area = 0.0;
  // dT/dt = -a T^4, a = emissivity sigma A / (rho c_v V) = 0.02 x 80 / 400.
  const double worst = lumped_error({"effects.surface_heat.h=0", "effects.surface_heat.emissivity=0.02"},
                                    [](double t) { return std::pow(1.0 + 3.0 * 0.004 * t, -1.0 / 3.0); }, &area);
  std::printf("radiative cooling, T_inf = 0, t <= 500: worst |T - T_exact| = %.4f of T0\n", worst);
  EXPECT_LT(worst, 0.01);
}

// A slab 400 thick, periodic along y, heated on both faces by q = 1 (kappa = rho = c_v = 1):
// while the faces do not feel each other, T(x, t) = T0 + 2 q / kappa sqrt(t) ierfc(x / (2 sqrt t))
// from each face, with ierfc(u) = exp(-u^2) / sqrt(pi) - u erfc(u).
TEST(SurfaceHeatValidation, PrescribedFluxMatchesTheSemiInfiniteSolution) {
  const Scene sc = load_scene(test::config("cooling_block.yaml"),
                              {"domain.lo=[-10, 0]", "domain.hi=[410, 6]", "domain.boundary=[open, periodic]",
                               "materials.metal.conductivity=1", "bodies.0.shape.hi=[400, 6]",
                               "effects.surface_heat.h=0", "effects.surface_heat.flux=1", "effects.heat_conduction.c_heat=0.1",
                               "time.dt=0.1", "time.end_time=900"});
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  const double t = sim->state().time;
  auto ierfc = [](double u) { return std::exp(-u * u) / std::sqrt(M_PI) - u * std::erfc(u); };
  const double rise = 2.0 * std::sqrt(t) * ierfc(0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double x = p.x[i][0];
    const double exact = 1.0 + 2.0 * std::sqrt(t) * (ierfc(x / (2 * std::sqrt(t))) + ierfc((400.0 - x) / (2 * std::sqrt(t))));
    worst = std::max(worst, std::abs(p.T[i] - exact));
  }
  std::printf("prescribed flux, t = %g: surface rise %.3f, worst |T - T_exact| = %.4f (%.2f %% of the rise)\n", t,
              rise, worst, 100 * worst / rise);
  EXPECT_EQ(t, 900.0);
  EXPECT_LT(worst, 0.01 * rise);
}

// Flux, convection, radiation and conduction at once: what the surface let in and out accounts
// for every change of the thermal energy, to round-off.
TEST(SurfaceHeatValidation, EnergyBalanceCloses) {
  const Scene sc = load_scene(test::config("cooling_block.yaml"),
                              {"effects.surface_heat.flux=0.01", "effects.surface_heat.T_inf=0.2",
                               "effects.surface_heat.emissivity=0.5", "time.end_time=100"});
  double e0 = 0.0, worst = 0.0, in = 0.0, out = 0.0;
  auto balance = [](const Diagnostics& d) {
    return test::column(d, "thermal_energy") + test::column(d, "heat_out") - test::column(d, "heat_in");
  };
  auto sim = test::run(sc, [&](Simulation& s) {
    const Diagnostics d = s.diagnostics();
    if (s.state().step == 1) e0 = balance(d);
    worst = std::max(worst, std::abs(balance(d) - e0) / std::abs(e0));
    in = test::column(d, "heat_in");
    out = test::column(d, "heat_out");
  });
  std::printf("energy balance over %lld steps: heat in %.4f, out %.4f, worst relative drift %.3g\n",
              static_cast<long long>(sim->state().step), in, out, worst);
  EXPECT_GT(in, 1.0);
  EXPECT_GT(out, 10.0);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace rheo
