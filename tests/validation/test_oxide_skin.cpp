// Oxide skins (effect oxide_skin) on configs/oxidised_drop.yaml: a drop of radius 12 on a plate
// under gravity keeps its height with a skin, where the same drop without one spreads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

struct Shape {
  double height = 0.0, width = 0.0, broken = 0.0;
};

// The drop's height above the plate (top at y = 0) and width at the end of the scene.
Shape settle(const std::vector<std::string>& sets) {
  const Scene sc = load_scene(test::config("oxidised_drop.yaml"), sets);
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  double top = -1e300, lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    top = std::max(top, p.x[i][1]);
    lo = std::min(lo, p.x[i][0]);
    hi = std::max(hi, p.x[i][0]);
  }
  const Diagnostics d = sim->diagnostics();
  return {top, hi - lo, test::has_column(d, "skin_broken") ? test::column(d, "skin_broken") : 0.0};
}

// Measured: with the skin the top ends at 0.85 of its start (24.3 -> 20.6, t = 1000, still
// settling by 0.1 in 200 time units) and no skin bond breaks; without it the drop spreads to a
// layer 4.8 high and 106 wide (0.20 of its height).
TEST(OxideSkinValidation, OxidisedDropKeepsItsHeightWhereACleanDropSpreads) {
  const double h0 = 12.6 + 12.0 - 0.3;  // the top row of the hex lattice at the start
  const Shape skin = settle({});
  const Shape clean = settle({"!effects.oxide_skin", "output.bonds_as_lines=false"});
  std::printf("oxidised drop: height %.2f (%.3f of the start), width %.2f, %g skin bonds broken; clean drop: "
              "height %.2f (%.3f), width %.2f\n",
              skin.height, skin.height / h0, skin.width, skin.broken, clean.height, clean.height / h0, clean.width);
  EXPECT_GT(skin.height, 0.7 * h0);  // 0.79 at 20 particles per radius (docs/accuracy-cost.md)
  EXPECT_LT(clean.height, 0.3 * h0);
  EXPECT_LT(skin.width, 1.2 * 24.0);
  EXPECT_GT(clean.width, 3.0 * 24.0);
  EXPECT_EQ(skin.broken, 0.0);
}

}  // namespace
}  // namespace rheo
