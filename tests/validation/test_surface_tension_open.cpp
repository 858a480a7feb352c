// Surface-tension checks that do not pass yet (label validation_open): the thermocapillary
// layer's velocity profile.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

// configs/thermocapillary_layer.yaml: the mean u of the liquid particles within half a depth of
// the middle, row by row, averaged over t in [1000, 2000], against
// u(y) = (tau d / (4 mu)) (3 (y/d)^2 - 2 y/d), d = 20 the depth of the liquid. Measured: worst
// 0.214 U (the return flow peaks at -0.54 U at y = 5.5 against -U/3 at y = 6.7; the surface at
// +0.98 U against +0.90 U; net flux zero), 68 s.
TEST(SurfaceTensionOpen, ThermocapillaryLayerHasTheReturnFlowProfile) {
  const Scene sc = load_scene(test::config("thermocapillary_layer.yaml"));
  const double tau = -1e-3, mu = 2.0, d = 20.0, U = tau * d / (4.0 * mu);
  std::vector<double> u(20, 0.0), n(20, 0.0);
  test::run(sc, [&](Simulation& s) {
    if (s.state().time < 1000.0 || s.state().step % 10) return;
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] != Phase::fluid || std::abs(p.x[i][0] - 100.0) > 0.5 * d) continue;
      const int row = std::min(19, std::max(0, static_cast<int>(std::floor(p.x[i][1]))));
      u[static_cast<std::size_t>(row)] += p.v[i][0];
      n[static_cast<std::size_t>(row)] += 1.0;
    }
  });
  double worst = 0.0;
  for (int row = 0; row < 20; ++row) {
    if (n[static_cast<std::size_t>(row)] == 0.0) continue;
    const double y = row + 0.5, eta = y / d, exact = U * (3.0 * eta * eta - 2.0 * eta);
    const double measured = u[static_cast<std::size_t>(row)] / n[static_cast<std::size_t>(row)];
    std::printf("  y = %4.1f: u / U = %+.4f, exact %+.4f\n", y, measured / U, exact / U);
    worst = std::max(worst, std::abs(measured - exact) / std::abs(U));
  }
  std::printf("thermocapillary layer: worst |u - exact| = %.3f U\n", worst);
  EXPECT_LT(worst, 0.03);
}

}  // namespace
}  // namespace rheo
