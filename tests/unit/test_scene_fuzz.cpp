// Regression cases for the defects the scene fuzzer found (tests/fuzz/README.md): each input
// once crashed, hung or was accepted; now it is refused with a message naming the key.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/scene.hpp"

namespace rheo {
namespace {

const char* kScene = R"(dimension: 2
domain:
  lo: [0, 0]
  hi: [10, 10]
  boundary: [periodic, periodic]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  water:
    density: 1.0
    sound_speed: 1.0
bodies:
  - material: water
    shape: {type: box, lo: [0, 0], hi: [10, 10]}
    lattice: {type: square, spacing: 1.0}
effects:
  continuity: {}
  pressure: {}
time:
  dt: 0.1
  adaptive: true
  steps: 10
)";

std::vector<std::string> errors_of(const std::vector<std::string>& sets) {
  try {
    load_scene_text(kScene, "scene.yaml", sets);
  } catch (const SceneError& e) {
    return e.messages;
  }
  return {};
}

bool has(const std::vector<std::string>& errors, const std::string& line) {
  return std::find(errors.begin(), errors.end(), line) != errors.end();
}

TEST(SceneFuzz, BaseSceneIsValid) { EXPECT_TRUE(errors_of({}).empty()); }

// dt_min above dt made the adaptive step collapse before the first step.
TEST(SceneFuzz, DtMinAboveDtIsRefused) {
  const auto e = errors_of({"time.dt_min=1"});
  EXPECT_TRUE(has(e, "scene.yaml: error: --set time.dt_min: expected 0 <= dt_min <= dt (0.1), got 1")) << e[0];
  EXPECT_FALSE(errors_of({"time.dt_min=-1"}).empty());
}

}  // namespace
}  // namespace rheo
