// Surface tension (effect surface_tension) against the Laplace pressure of a static drop:
// configs/laplace_drop.yaml, a 2D disc at rest in zero gravity, whose interior pressure must
// settle at sigma / R (R the radius of the disc of the drop's volume), with the spurious currents
// of the method measured as a capillary number Ca = mu u_max / sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

struct DropFigures {
  double laplace_error;  // mean interior pressure / (sigma / R) - 1, averaged over the settled part
  double capillary;      // mu max|v| / sigma over the settled part
  double radius;         // R of the drop's volume at the end
  double particles;
};

// The drop's centre of mass, and the radius of its volume sum m / rho.
Vec centre_and_radius(const Particles& p, int dim, double* R) {
  Vec c = Vec::Zero();
  double m = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    c += p.m[i] * p.x[i];
    m += p.m[i];
    volume += p.m[i] / p.rho[i];
  }
  *R = dim == 2 ? std::sqrt(volume / M_PI) : std::cbrt(3.0 * volume / (4.0 * M_PI));
  return c / m;
}

// The drop's volume radius and the mean pressure of the particles within R/2 of its centre.
void interior(const Particles& p, int dim, double* R, double* P) {
  const Vec c = centre_and_radius(p, dim, R);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if ((p.x[i] - c).norm() >= 0.5 * *R) continue;
    sum += p.P[i];
    ++n;
  }
  *P = sum / n;
}

// A static drop of laplace_drop.yaml (sigma = 1, mu = 2) in `dim` dimensions, run to its end:
// over t >= settle, the mean interior pressure against (dim - 1) sigma / R and the largest
// speed as a capillary number mu u_max / sigma.
DropFigures settle_drop(const Scene& sc, int dim, double settle) {
  const double sigma = 1.0, mu = 2.0;
  double error_sum = 0.0, u_max = 0.0;
  int samples = 0;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().time < settle || s.state().step % 10) return;
    const Particles& p = s.state().p;
    double R = 0.0, P = 0.0;
    interior(p, dim, &R, &P);
    error_sum += P / ((dim - 1) * sigma / R) - 1.0;
    ++samples;
    for (std::size_t i = 0; i < p.n_local; ++i) u_max = std::max(u_max, p.v[i].norm());
  });
  double R = 0.0, P = 0.0;
  interior(sim->state().p, dim, &R, &P);
  return {error_sum / samples, mu * u_max / sigma, R, static_cast<double>(sim->state().p.n_local)};
}

// laplace_drop.yaml with radius R, run to `end`; figures over t >= settle.
DropFigures static_drop(double radius, double settle, double end, const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"bodies.0.shape={type: disc, center: [0, 0], radius: " + std::to_string(radius) + "}",
                                   "domain.lo=[-" + std::to_string(2 * radius) + ", -" + std::to_string(2 * radius) + "]",
                                   "domain.hi=[" + std::to_string(2 * radius) + ", " + std::to_string(2 * radius) + "]",
                                   "time.end_time=" + std::to_string(end)};
  sets.insert(sets.end(), more.begin(), more.end());
  return settle_drop(load_scene(test::config("laplace_drop.yaml"), sets), 2, settle);
}

void expect_laplace(double radius, double settle, double end, bool check_capillary) {
  const DropFigures f = static_drop(radius, settle, end);
  std::printf("static drop, %g spacings (%g particles, R = %.3f at the end): interior pressure %+.2f %% of "
              "sigma/R over t in [%g, %g]; Ca = mu u_max / sigma = %.2e\n",
              radius, f.particles, f.radius, 100.0 * f.laplace_error, settle, end, f.capillary);
  EXPECT_LT(std::abs(f.laplace_error), 0.02);
  if (check_capillary) {
    EXPECT_LT(f.capillary, 1e-3);
  }
}

// 20 spacings: settled by t = 400 (the square lattice's n = 4 shape mode, period about 70,
// damped by mu = 2). 40 spacings: the pressure from t = 500; its shape mode (period about 200)
// takes to t = 2000 to die down below Ca = 1e-3, which the long form checks.
TEST(SurfaceTensionValidation, StaticDropHasTheLaplacePressure) {
  expect_laplace(20.0, 400.0, 600.0, true);
#if RHEO_VALIDATION_LONG
  expect_laplace(40.0, 2000.0, 2500.0, true);
#else
  expect_laplace(40.0, 500.0, 700.0, false);
#endif
}

// ---- oscillating drop -------------------------------------------------------------------------
// configs/drop_oscillation.yaml at radius R0: the period of the n = 2 mode against
// omega^2 = 6 sigma / (rho R^3) in 2D, n (n - 1) (n + 2) sigma / (rho R^3) = 8 sigma / (rho R^3)
// in 3D (a sphere from a cubic lattice), R the radius of the drop's volume at the start.
struct Oscillation {
  double period, theory, radius;
};

Oscillation oscillating_drop(int dim, double R0) {
  const double k = dim == 2 ? 6.0 : 8.0;  // omega^2 R^3 rho / sigma
  const double omega0 = std::sqrt(k / (R0 * R0 * R0)), a = 0.05 * omega0, T0 = 2.0 * M_PI / omega0;
  const std::string L = std::to_string((dim == 2 ? 2.0 : 1.6) * R0), A = std::to_string(a), r = std::to_string(R0);
  std::vector<std::string> sets = {"time.end_time=" + std::to_string(2.2 * T0), "output.every_time=" + std::to_string(T0)};
  if (dim == 2) {
    sets.insert(sets.end(), {"bodies.0.shape={type: disc, center: [0, 0], radius: " + r + "}",
                             "domain.lo=[-" + L + ", -" + L + "]", "domain.hi=[" + L + ", " + L + "]",
                             "bodies.0.velocity={expression: [\"" + A + " * x\", \"-" + A + " * y\"]}"});
  } else {
    sets.insert(sets.end(), {"dimension=3", "domain.boundary=[open, open, open]",
                             "domain.lo=[-" + L + ", -" + L + ", -" + L + "]", "domain.hi=[" + L + ", " + L + ", " + L + "]",
                             "bodies.0.lattice={type: cubic, spacing: 1.0}",
                             "bodies.0.shape={type: sphere, center: [0, 0, 0], radius: " + r + "}",
                             "bodies.0.velocity={expression: [\"" + A + " * x\", \"-" + A + " * y\", \"0\"]}"});
  }
  const Scene sc = load_scene(test::config("drop_oscillation.yaml"), sets);
  double prev_q = 0.0, prev_t = 0.0, R = 0.0;
  std::vector<double> zeros;
  test::run(sc, [&](Simulation& s) {
    const Particles& p = s.state().p;
    double R_now = 0.0;
    const Vec c = centre_and_radius(p, dim, &R_now);
    if (R == 0.0) R = R_now;
    double q = 0.0, r2 = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const Vec d = p.x[i] - c;
      q += p.m[i] * (d[0] * d[0] - d[1] * d[1]);
      r2 += p.m[i] * d.squaredNorm();
    }
    const double t = s.state().time, Q = q / r2;
    if (t > 0.01 * T0 && prev_q * Q < 0.0) zeros.push_back(prev_t + (t - prev_t) * prev_q / (prev_q - Q));
    prev_q = Q;
    prev_t = t;
  });
  EXPECT_GE(zeros.size(), 4u) << "radius " << R0;
  if (zeros.size() < 4) return {0.0, 1.0, R};
  // The mean of the two full periods between crossings 0-2 and 1-3.
  const double period = 0.5 * (zeros[2] - zeros[0] + zeros[3] - zeros[1]);
  return {period, 2.0 * M_PI / std::sqrt(k / (R * R * R)), R};
}

// The period converges to the theory as the drop is resolved: +2.43 % at radius 20, +1.66 % at
// 30, +1.17 % at 40 spacings (the shape's amplitude 5 % of R, nu = 0.2; the viscous shift of the
// period, (gamma / omega)^2 / 2 with gamma = 2 n (n - 1) nu / R^2, is 0.3 % at R = 20).
TEST(SurfaceTensionValidation, DropOscillatesInModeTwo) {
  double previous = 1.0;
  for (double R0 : {20.0, 30.0, 40.0}) {
    const Oscillation o = oscillating_drop(2, R0);
    const double error = o.period / o.theory - 1.0;
    std::printf("oscillating drop, radius %g (R = %.3f): period %.2f against %.2f: %+.2f %%\n", R0, o.radius, o.period,
                o.theory, 100.0 * error);
    EXPECT_LT(std::abs(error), 0.03) << "radius " << R0;
    EXPECT_LT(std::abs(error), std::abs(previous)) << "radius " << R0 << ": no closer than the coarser drop";
    previous = error;
  }
}

// ---- a square drop relaxes to a circle ----------------------------------------------------------
// laplace_drop.yaml with a square of the area of a disc of radius 20 (square lattice) instead of
// the disc, nu = 0.5, with shifting: by t = 500 the surface is a circle (the outer row's radii
// within 0.1 spacing of each other), every surface particle is in the outer row (none inside
// the drop: no holes), no splash particle, no two particles closer than 0.6 spacings, and the
// interior is at the Laplace pressure.
TEST(SurfaceTensionValidation, SquareDropRelaxesToACircle) {
  const double R0 = 20.0, h = 0.5 * std::sqrt(M_PI) * R0;
  const std::string H = std::to_string(h);
  const Scene sc = load_scene(test::config("laplace_drop.yaml"),
                              {"bodies.0.shape={type: box, lo: [-" + H + ", -" + H + "], hi: [" + H + ", " + H + "]}",
                               "materials.liquid.viscosity=0.5", "effects.shifting={}", "time.end_time=500"});
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  double R = 0.0, P = 0.0;
  interior(p, 2, &R, &P);
  Vec c = Vec::Zero();
  double m = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) c += p.m[i] * p.x[i], m += p.m[i];
  c /= m;
  double r_min = 1e300, r_max = 0.0, closest = 1e300;
  int surface = 0, splash = 0;
  const NeighborList& nb = sim->state().neighbors;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double r = (p.x[i] - c).norm();
    if (p.surface[i] == SurfaceClass::surface) {
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
      ++surface;
    }
    splash += p.surface[i] == SurfaceClass::splash;
    for (std::size_t q = nb.begin(i); q < nb.end(i); ++q) closest = std::min(closest, (p.x[i] - p.x[nb.j(i, q)]).norm());
  }
  std::printf("square drop at t = %g: R = %.3f, %d surface particles at r in [%.3f, %.3f], %d splash, closest pair "
              "%.3f spacings, interior pressure %+.2f %% of sigma / R\n",
              sim->state().time, R, surface, r_min, r_max, splash, closest, 100.0 * (P * R - 1.0));
  EXPECT_LT(r_max - r_min, 0.1);
  EXPECT_NEAR(r_max, R - 0.5, 0.1);  // the outer row, half a spacing inside the volume's radius
  EXPECT_EQ(splash, 0);
  EXPECT_GT(closest, 0.6);
  EXPECT_LT(std::abs(P * R - 1.0), 0.05);
}

// ---- 3D: a static sphere ----------------------------------------------------------------------
// laplace_drop.yaml in 3D: a sphere cut from a cubic lattice; its interior pressure settles at
// 2 sigma / R. Radius 10 here (4224 particles, to t = 160, averaged over t >= 120); radius 20
// (33 552 particles, to t = 500, averaged over t >= 250: the breathing mode rings down slowly)
// in the long form. Measured: -0.81 %, Ca 7.3e-4 (radius 10); -0.94 %, Ca 8.7e-4 (radius 20, 234 s).
TEST(SurfaceTensionValidation, StaticSphereHasTheLaplacePressure) {
#if RHEO_VALIDATION_LONG
  const double R0 = 20.0, settle = 250.0, end = 500.0;
#else
  const double R0 = 10.0, settle = 120.0, end = 160.0;
#endif
  const std::string L = std::to_string(1.6 * R0);
  const Scene sc = load_scene(test::config("laplace_drop.yaml"),
                              {"dimension=3", "domain.lo=[-" + L + ", -" + L + ", -" + L + "]",
                               "domain.hi=[" + L + ", " + L + ", " + L + "]", "domain.boundary=[open, open, open]",
                               "bodies.0.shape={type: sphere, center: [0, 0, 0], radius: " + std::to_string(R0) + "}",
                               "bodies.0.lattice={type: cubic, spacing: 1.0}", "time.end_time=" + std::to_string(end)});
  const DropFigures f = settle_drop(sc, 3, settle);
  std::printf("static sphere, radius %g (%g particles): interior pressure %+.2f %% of 2 sigma / R over t in [%g, %g]; "
              "Ca = %.2e\n", R0, f.particles, 100.0 * f.laplace_error, settle, end, f.capillary);
  EXPECT_LT(std::abs(f.laplace_error), 0.02);
  EXPECT_LT(f.capillary, 1e-3);
}

#if !RHEO_VALIDATION_LONG
// configs/thermocapillary_layer.yaml: the mean u of the liquid particles within half a depth of
// the middle, row by row, averaged over t in [600, 1200] (every 10 steps; settled after the
// surface has tilted, t = 500), against u(y) = (tau d / (4 mu)) (3 (y/d)^2 - 2 y/d), d = 20.
// Measured: worst row 2.07 % of U (y = 18.5); the net flux of the rows' means +0.007 U d; T within
// 0.11 of x within 4 d of the middle. Without the corrected pressure gradient the profile is
// 20-30 % of U off (configs/README.md).
TEST(SurfaceTensionValidation, ThermocapillaryLayerHasTheReturnFlowProfile) {
  const Scene sc = load_scene(test::config("thermocapillary_layer.yaml"));
  const double tau = -1e-3, mu = 2.0, d = 20.0, U = tau * d / (4.0 * mu);
  std::vector<double> u(20, 0.0), n(20, 0.0);
  double T_off = 0.0;  // the largest |T - x| of the liquid far from the ends: the linear field held
  test::run(sc, [&](Simulation& s) {
    if (s.state().time < 600.0 || s.state().step % 10) return;
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] != Phase::fluid) continue;
      if (std::abs(p.x[i][0] - 100.0) < 4.0 * d) T_off = std::max(T_off, std::abs(p.T[i] - p.x[i][0]));
      if (std::abs(p.x[i][0] - 100.0) > 0.5 * d) continue;
      const int row = std::min(19, std::max(0, static_cast<int>(std::floor(p.x[i][1]))));
      u[static_cast<std::size_t>(row)] += p.v[i][0];
      n[static_cast<std::size_t>(row)] += 1.0;
    }
  });
  double worst = 0.0, flux = 0.0;
  for (int row = 0; row < 20; ++row) {
    ASSERT_GT(n[static_cast<std::size_t>(row)], 0.0) << row;
    const double y = row + 0.5, eta = y / d, exact = U * (3.0 * eta * eta - 2.0 * eta);
    const double measured = u[static_cast<std::size_t>(row)] / n[static_cast<std::size_t>(row)];
    std::printf("  y = %4.1f: u / U = %+.4f, exact %+.4f\n", y, measured / U, exact / U);
    worst = std::max(worst, std::abs(measured - exact) / std::abs(U));
    flux += measured;
  }
  std::printf("thermocapillary layer: worst |u - exact| = %.4f U, net flux %+.4f U d; largest |T - x| within 4 d of "
              "the middle %.4f\n",
              worst, flux / (U * d), T_off);
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(T_off, 0.5);  // tau is dsigma_dT dT/dx: T = x to within a quarter of a percent of its range
  EXPECT_LT(std::abs(flux / (U * d)), 0.03);
}
#endif

#if RHEO_VALIDATION_LONG
// Long form only (33 552 particles, 141 s on 2 threads: +2.73 %). A sphere of radius 20
// spacings (cubic lattice, nu = 0.2) started in the n = 2 mode
// (u = a (x, -y, 0)): the period against omega^2 = n (n - 1) (n + 2) sigma / (rho R^3) = 8 / R^3,
// R the radius of the drop's volume at the start. Coarser drops are further off: +3.73 % at
// radius 15 (the same function), +5.3 % at 10 (a scratch harness, against the lattice radius).
TEST(SurfaceTensionValidation, Drop3DOscillatesInModeTwo) {
  const Oscillation o = oscillating_drop(3, 20.0);
  std::printf("3D oscillating drop, radius 20 (R = %.3f): period %.2f against %.2f: %+.2f %%\n", o.radius, o.period,
              o.theory, 100.0 * (o.period / o.theory - 1.0));
  EXPECT_LT(std::abs(o.period / o.theory - 1.0), 0.03);
}
#endif

}  // namespace
}  // namespace rheo
