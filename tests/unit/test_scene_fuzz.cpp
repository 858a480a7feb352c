// Regression cases for the defects the scene fuzzer found (tests/fuzz/README.md): each input
// once crashed, hung or was accepted; now it is refused with a message naming the key.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/scene.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

// A periodic box of water, with an adaptive step (tests/test_util.hpp's minimal scene).
const std::string kScene = test::replaced(test::kMinimalScene, "  steps: 10", "  adaptive: true\n  steps: 10");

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

// --set values have positions in the --set text, not in the file: their messages name the --set,
// also below a list index (bodies.0 is bodies[0] in messages) and under a numeric map key.
TEST(SceneFuzz, SetErrorsBelowAnIndexNameTheSet) {
  auto e = errors_of({"bodies.0.velocity={expression: ['1e999', 'x']}"});
  EXPECT_TRUE(has(e, "scene.yaml: error: --set bodies[0].velocity.expression: cannot parse '1e999': "
                     "number out of range at character 1")) << e[0];
  e = errors_of({"materials.0=[1, 2]"});
  EXPECT_TRUE(has(e, "scene.yaml: error: --set materials.0: expected a map of keys, got a list")) << e[0];
}

// Deep nesting and long operator chains overflowed the stack of the recursive parser.
TEST(SceneFuzz, LongExpressionIsRefused) {
  const std::string deep = std::string(20000, '(') + "1" + std::string(20000, ')');
  const auto e = errors_of({"bodies.0.velocity={expression: ['" + deep + "', 'x']}"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("cannot parse '((((("), std::string::npos) << e[0];
  EXPECT_NE(e[0].find("... (40001 characters)': longer than 1000 characters"), std::string::npos) << e[0];
  EXPECT_TRUE(errors_of({"bodies.0.velocity={expression: ['" + std::string(400, '-') + "x', 'x']}"}).empty());
}

}  // namespace
}  // namespace rheo
