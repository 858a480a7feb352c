// Surface tension (effect surface_tension) against the Laplace pressure of a static drop:
// configs/laplace_drop.yaml, a 2D disc at rest in zero gravity, whose interior pressure must
// settle at sigma / R (R the radius of the disc of the drop's volume), with the spurious currents
// of the method measured as a capillary number Ca = mu u_max / sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

struct DropFigures {
  double laplace_error;  // mean interior pressure / (sigma / R) - 1, averaged over the settled part
  double capillary;      // mu max|v| / sigma over the settled part
  double radius;         // R of the drop's volume at the end
  double particles;
};

// The drop's volume radius and the mean pressure of the particles within R/2 of its centre.
void interior(const Particles& p, int dim, double* R, double* P) {
  Vec c = Vec::Zero();
  double m = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    c += p.m[i] * p.x[i];
    m += p.m[i];
    volume += p.m[i] / p.rho[i];
  }
  c /= m;
  *R = dim == 2 ? std::sqrt(volume / M_PI) : std::cbrt(3.0 * volume / (4.0 * M_PI));
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if ((p.x[i] - c).norm() >= 0.5 * *R) continue;
    sum += p.P[i];
    ++n;
  }
  *P = sum / n;
}

// laplace_drop.yaml (sigma = 1, mu = 2) with radius R, run to `end`; figures over t >= settle.
DropFigures static_drop(double radius, double settle, double end, const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"bodies.0.shape={type: disc, center: [0, 0], radius: " + std::to_string(radius) + "}",
                                   "domain.lo=[-" + std::to_string(2 * radius) + ", -" + std::to_string(2 * radius) + "]",
                                   "domain.hi=[" + std::to_string(2 * radius) + ", " + std::to_string(2 * radius) + "]",
                                   "time.end_time=" + std::to_string(end)};
  sets.insert(sets.end(), more.begin(), more.end());
  const Scene sc = load_scene(test::config("laplace_drop.yaml"), sets);
  const double sigma = 1.0, mu = 2.0;
  double error_sum = 0.0, u_max = 0.0;
  int samples = 0;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().time < settle || s.state().step % 10) return;
    const Particles& p = s.state().p;
    double R = 0.0, P = 0.0;
    interior(p, p.dim, &R, &P);
    error_sum += P / (sigma / R) - 1.0;
    ++samples;
    for (std::size_t i = 0; i < p.n_local; ++i) u_max = std::max(u_max, p.v[i].norm());
  });
  double R = 0.0, P = 0.0;
  interior(sim->state().p, 2, &R, &P);
  return {error_sum / samples, mu * u_max / sigma, R, static_cast<double>(sim->state().p.n_local)};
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

}  // namespace
}  // namespace rheo
