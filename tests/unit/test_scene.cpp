// Scene reading: defaults, overrides, and errors in the user's terms.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/generate.hpp"
#include "io/scene.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

const char* const kMinimal = test::kMinimalScene;

std::vector<std::string> errors_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    load_scene_text(text, "scene.yaml", sets);
  } catch (const SceneError& e) {
    return e.messages;
  }
  return {};
}

std::string replace(const std::string& s, const std::string& from, const std::string& to) {
  return test::replaced(s, from, to);
}

TEST(Scene, MinimalSceneReadsWithDefaults) {
  const Scene sc = load_scene_text(kMinimal, "scene.yaml");
  EXPECT_EQ(sc.dim, 2);
  EXPECT_EQ(sc.materials.size(), 1u);
  EXPECT_EQ(sc.bodies.size(), 1u);
  EXPECT_TRUE(sc.effect("continuity"));
  EXPECT_TRUE(sc.effect("pressure"));
  EXPECT_FALSE(sc.effect("viscosity"));
  // Defaults are written into the resolved scene.
  EXPECT_EQ(sc.resolved["materials"]["water"]["eos"]["type"].as<std::string>(), "linear");
  EXPECT_EQ(sc.resolved["effects"]["pressure"]["cfl"].as<double>(), 0.25);
  EXPECT_EQ(sc.resolved["output"]["thermo_every"].as<int>(), 10);
}

// bodies[k].pressure: the initial density is the material's inverse law at background + P(x),
// the mass rho x cell volume (unless given), a number applies everywhere; with the Tait law and
// a background pressure as well, so neither the law nor the gauge is assumed linear or zero.
TEST(Scene, InitialPressureSetsTheDensityThroughTheEquationOfState) {
  const std::string tait = replace(kMinimal, "    viscosity: 0.1", "    viscosity: 0.1\n    eos: {type: tait_general, gamma: 7, background_pressure: 0.2}");
  const Scene sc = load_scene_text(tait, "scene.yaml", {"bodies.0.pressure={expression: \"0.001*x - 0.002*y\"}"});
  const Generated g = generate_particles(sc);
  ASSERT_EQ(g.particles.n_local, 100u);
  const EquationOfState& eos = sc.materials[0].eos;
  for (std::size_t i = 0; i < g.particles.n_local; ++i) {
    const Vec& x = g.particles.x[i];
    const double rho = eos.density(0.2 + 0.001 * x[0] - 0.002 * x[1]);
    EXPECT_NEAR(g.density[i], rho, 1e-14) << "particle at " << x.transpose();
    EXPECT_NEAR(g.particles.m[i], rho * 1.0, 1e-14);
    EXPECT_NEAR(eos.pressure(g.density[i]), 0.2 + 0.001 * x[0] - 0.002 * x[1], 1e-12);
  }
  EXPECT_NE(g.density[0], g.density[99]);  // the field is applied, not a constant
  const Generated c = generate_particles(load_scene_text(tait, "scene.yaml", {"bodies.0.pressure=0.05", "bodies.0.mass=2"}));
  for (std::size_t i = 0; i < c.particles.n_local; ++i) {
    EXPECT_NEAR(c.density[i], eos.density(0.25), 1e-14);
    EXPECT_EQ(c.particles.m[i], 2.0);
  }
  EXPECT_NE(c.density[0], 1.0);
  // Without the key: the rest density.
  EXPECT_EQ(generate_particles(load_scene_text(tait, "scene.yaml")).density[0], 1.0);
}

TEST(Scene, OverridesApplyAndShowInResolvedScene) {
  const Scene sc = load_scene_text(kMinimal, "scene.yaml",
                                   {"time.steps=25", "materials.water.viscosity=0.5",
                                    "bodies.0.lattice.jitter=0.1", "effects.viscosity={}"});
  EXPECT_EQ(sc.time.steps, 25);
  EXPECT_DOUBLE_EQ(sc.materials[0].viscosity.eta, 0.5);
  EXPECT_DOUBLE_EQ(sc.bodies[0].lattice.jitter, 0.1);
  EXPECT_TRUE(sc.effect("viscosity"));
  EXPECT_EQ(sc.resolved["time"]["steps"].as<int>(), 25);
}

// `--unset key.path` (an override "!key.path") removes a key after the --set before it: an
// effect switched off, a default restored; a key that is not there is a located error.
TEST(Scene, UnsetRemovesAKeyAndRefusesOneThatIsNotThere) {
  const std::string with_shifting = replace(kMinimal, "  pressure: {}", "  pressure: {}\n  shifting: {}");
  EXPECT_TRUE(load_scene_text(with_shifting, "scene.yaml").effect("shifting"));
  const Scene sc = load_scene_text(with_shifting, "scene.yaml",
                                   {"materials.water.viscosity=0.5", "!effects.shifting", "!materials.water.viscosity"});
  EXPECT_FALSE(sc.effect("shifting"));
  EXPECT_FALSE(sc.resolved["effects"]["shifting"].IsDefined());
  EXPECT_DOUBLE_EQ(sc.materials[0].viscosity.eta, 0.0);
  auto e = errors_of(kMinimal, {"!effects.buoyancy"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml: error: --unset effects.buoyancy: there is no key 'buoyancy' to remove");
  e = errors_of(kMinimal, {"!bodies.0"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml: error: --unset bodies.0: there is no key '0' to remove (list items cannot be removed)");
  // Through a list item to one of its keys.
  const Scene jittered = load_scene_text(kMinimal, "scene.yaml", {"bodies.0.lattice.jitter=0.1", "!bodies.0.lattice.jitter"});
  EXPECT_DOUBLE_EQ(jittered.bodies[0].lattice.jitter, 0.0);
  e = errors_of(kMinimal, {"!bodies.3.lattice"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml: error: --unset bodies.3.lattice: index 3 is past the end of the list");
  // The scene must still be whole: removing what a scene needs is refused like a missing key.
  e = errors_of(kMinimal, {"!time"});
  ASSERT_GE(e.size(), 1u);
}

TEST(Scene, UnknownKeyNamesLineColumnAndSuggestion) {
  const auto e = errors_of(replace(kMinimal, "    viscosity: 0.1", "    viscosty: 0.1"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml:13:5: error: materials.water.viscosty: unknown key (did you mean 'viscosity'?)");
}

TEST(Scene, OutOfRangeValueNamesItsPosition) {
  const auto e = errors_of(replace(kMinimal, "    density: 1.0", "    density: -2"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml:11:14: error: materials.water.density: expected > 0, got -2");
}

TEST(Scene, EveryErrorAtOnce) {
  std::string s = replace(kMinimal, "  support_radius: 3.0", "  support_radius: abc");
  s = replace(s, "  dt: 0.1", "  dt: 0");
  s = replace(s, "    lattice: {type: square, spacing: 1.0}", "    lattice: {type: squar, spacing: 1.0}");
  const auto e = errors_of(s);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0], "scene.yaml:8:19: error: kernel.support_radius: expected a number, got 'abc'");
  EXPECT_EQ(e[1], "scene.yaml:17:21: error: bodies[0].lattice.type: expected one of square, hex, cubic, got 'squar' (did you mean 'square'?)");
  EXPECT_EQ(e[2], "scene.yaml:22:7: error: time.dt: expected > 0, got 0");
}

TEST(Scene, DuplicateKeyIsAnError) {
  const auto e = errors_of(replace(kMinimal, "time:\n  dt: 0.1", "time:\n  dt: 0.1\n  dt: 0.2"));
  ASSERT_GE(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml:23:3: error: time.dt: duplicate key (first given on line 22)");
}

TEST(Scene, ContradictionsAndMissingInputsAreRefused) {
  auto e = errors_of(replace(kMinimal, "  continuity: {}", "  continuity: {}\n  summation: {}"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("effects.summation: density comes from either 'continuity' or 'summation', not both"), std::string::npos);
  e = errors_of(replace(kMinimal, "  continuity: {}\n", ""));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("effects.pressure: needs a density"), std::string::npos);
  e = errors_of(replace(kMinimal, "  pressure: {}", "  pressure: {}\n  shifting: {}\n  wals: {}"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml:22:3: error: effects.wals: unknown effect (did you mean 'walls'?)");
}

TEST(Scene, OverrideIntoAScalarIsAClearError) {
  const auto e = errors_of(kMinimal, {"materials.water.viscosity.eta=0.3"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "scene.yaml: error: --set materials.water.viscosity.eta: 'viscosity' holds the value '0.1', "
                  "not a map of keys; set it as a whole (e.g. --set materials.water.viscosity={eta: ...})");
  const auto bad = errors_of(kMinimal, {"time.steps"});
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0], "scene.yaml: error: --set time.steps: expected key.path=value");
}

// A --set that names an unknown key or a bad value is reported as the --set it came from, with
// no line and column (the key is not in the file).
TEST(Scene, OverrideErrorsNameTheSet) {
  const auto e = errors_of(kMinimal, {"materials.water.viscosty=0.3", "time.dt=-1"});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(std::find(e.begin(), e.end(),
                      "scene.yaml: error: --set materials.water.viscosty: unknown key (did you mean 'viscosity'?)"),
            e.end())
      << e[0] << "\n" << e[1];
  bool dt = false;
  for (const auto& m : e) dt = dt || m.rfind("scene.yaml: error: --set time.dt: expected > 0", 0) == 0;
  EXPECT_TRUE(dt) << e[0] << "\n" << e[1];
}

TEST(Scene, YamlSyntaxErrorHasPosition) {
  const auto e = errors_of("dimension: 2\ndomain: [1, 2\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("scene.yaml:", 0), 0u);
  EXPECT_NE(e[0].find("error"), std::string::npos);
}

TEST(Scene, EveryShippedConfigLoads) {
  for (const char* name : {"taylor_green.yaml", "poiseuille.yaml", "couette.yaml", "hydrostatic.yaml",
                           "dam_break.yaml", "dam_break_water.yaml", "dam_break_3d.yaml",
                           "conduction_step.yaml", "stefan.yaml", "ice_cubes.yaml", "ice_drop.yaml", "melt.yaml",
                           "balloon.yaml", "melt_bar.yaml"}) {
    EXPECT_NO_THROW(load_scene(test::config(name))) << name;
  }
}

// A lattice far too fine for its body is refused before a single point is made: the message is
// at the spacing and gives the particle count, the memory it needs and the memory there is.
TEST(Scene, LatticeThatDoesNotFitInMemoryIsRefusedAtTheSpacing) {
  const std::string fine = replace(kMinimal, "spacing: 1.0}", "spacing: 1e-5}");
  const auto e = errors_of(fine);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("scene.yaml:17:38: error: bodies[0].lattice.spacing: the bodies' lattices would make up to 1e+12 "
                       "particles, needing about ",
                       0),
            0u)
      << e[0];
  EXPECT_NE(e[0].find("of memory; this machine has "), std::string::npos) << e[0];
  // 1e6 particles with three spacings per support radius (about 1 GB) fit.
  const auto fits = errors_of(replace(replace(kMinimal, "spacing: 1.0}", "spacing: 0.01}"), "support_radius: 3.0",
                                      "support_radius: 0.03"));
  EXPECT_TRUE(fits.empty()) << fits[0];
}

// The resolved scene of a scene that leaves every default to the reader reads back as the same
// scene (continuity.diffusion's default is the word auto, not a number).
TEST(Scene, ResolvedSceneReadsBackWithTheSameValues) {
  const Scene sc = load_scene_text(kMinimal, "scene.yaml");
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << sc.resolved;
  const Scene again = load_scene_text(out.c_str(), "scene.resolved.yaml");
  EXPECT_TRUE(sc.effect("continuity")->at("diffusion").automatic);  // auto: per material
  EXPECT_TRUE(again.effect("continuity")->at("diffusion").automatic);
  YAML::Emitter twice;
  twice.SetDoublePrecision(17);
  twice << again.resolved;
  EXPECT_EQ(std::string(twice.c_str()), std::string(out.c_str()));
}

}  // namespace
}  // namespace rheo
