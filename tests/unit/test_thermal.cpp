// Heat and phase formulas and rules (MODEL.md section 8), without the solver where possible.
#include <gtest/gtest.h>

#include <random>

#include "physics/thermal.hpp"
#include "tests/scenes.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

ThermalLaw wax() {
  ThermalLaw t;
  t.specific_heat = 2.0;
  t.conductivity = 0.3;
  t.melt_temperature = 5.0;
  t.latent_heat = 4.0;
  return t;
}

TEST(Thermal, TemperatureFromEnergyHasTheLatentPlateau) {
  const ThermalLaw t = wax();  // plateau e in (10, 14)
  EXPECT_DOUBLE_EQ(t.temperature(6.0), 3.0);
  EXPECT_DOUBLE_EQ(t.temperature(10.0), 5.0);
  EXPECT_DOUBLE_EQ(t.temperature(12.0), 5.0);
  EXPECT_DOUBLE_EQ(t.temperature(14.0), 5.0);
  EXPECT_DOUBLE_EQ(t.temperature(18.0), 7.0);
  EXPECT_DOUBLE_EQ(t.liquid_fraction(9.0), 0.0);
  EXPECT_DOUBLE_EQ(t.liquid_fraction(11.0), 0.25);
  EXPECT_DOUBLE_EQ(t.liquid_fraction(20.0), 1.0);
  // energy() inverts temperature() on either side, and picks the plateau end by phase at T_m.
  for (double T : {1.0, 4.9, 5.1, 9.0}) EXPECT_DOUBLE_EQ(t.temperature(t.energy(T, T > 5.0)), T);
  EXPECT_DOUBLE_EQ(t.energy(5.0, false), 10.0);
  EXPECT_DOUBLE_EQ(t.energy(5.0, true), 14.0);
}

// The neighbourhood marks (State::mark_neighbourhoods) that the pair loops' bulk fast paths read
// hold for the lists and phases they were made from: a particle that freezes must clear them,
// or its fluid neighbours would still take the all-fluid loop. A new list clears them too.
TEST(Thermal, PhaseChangeForgetsTheNeighbourhoodMarks) {
  State st;
  st.rest_density.assign(1, 1.0);
  for (int k = 0; k < 5; ++k) st.p.add(Vec(k, 0, 0), Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
  st.p.allocate(Field::thermal);
  for (std::size_t i = 0; i < st.p.n_local; ++i) st.p.e[i] = 20.0;  // liquid (plateau 10-14)
  st.neighbors.build(st.p, 1.5);
  st.mark_neighbourhoods();
  for (std::size_t i = 0; i < st.p.n_local; ++i) {
    EXPECT_TRUE(st.uniform_fluid(i));
    EXPECT_TRUE(st.same_phase_neighbourhood(i));
  }
  st.p.e[2] = 1.0;  // freezes
  PhaseChange({wax()}, 0.0).post_drift(st);
  ASSERT_EQ(st.p.phase[2], Phase::solid);
  for (std::size_t i : {1u, 2u, 3u}) {
    EXPECT_FALSE(st.uniform_fluid(i)) << i;
    EXPECT_FALSE(st.same_phase_neighbourhood(i)) << i;
  }
  EXPECT_TRUE(st.uniform_fluid(0));
  EXPECT_TRUE(st.uniform_fluid(4));
  // Marked again, then the phase is set back by hand and the list rebuilt: the marks are stale
  // for the new list and are not used.
  st.mark_neighbourhoods();
  EXPECT_FALSE(st.uniform_fluid(1));
  st.p.phase[2] = Phase::fluid;
  st.neighbors.build(st.p, 1.5);
  EXPECT_TRUE(st.uniform_fluid(1));
  EXPECT_TRUE(st.same_phase_neighbourhood(2));
}

// After a refilter the marks are scanned again only for particles whose pairs changed
// (NeighborList::pairs_changed); over many refilters of a moving cloud of two fluids and a solid
// they must stay those of a fresh scan, and must have changed along the way.
TEST(Thermal, RefilteredMarksEqualAFreshScan) {
  State st;
  st.rest_density.assign(2, 1.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double r = u(rng);
    st.p.add(Vec(12.0 * u(rng), 10.0 * u(rng), 0), Vec::Zero(), 1.0, r < 0.1 ? 1 : 0,
             r > 0.9 ? Phase::solid : Phase::fluid, Motion::free);
  }
  const double h = 1.2, cutoff = 2.2;
  st.neighbors.build(st.p, cutoff, h);
  st.mark_neighbourhoods();
  std::normal_distribution<double> step(0.0, 0.04);
  auto answers = [&] {
    std::vector<int> a;
    for (std::size_t i = 0; i < st.p.n_local; ++i)
      a.push_back(st.uniform_fluid(i) + 2 * st.same_phase_neighbourhood(i) + 4 * st.no_fluid_neighbour(i));
    return a;
  };
  const std::vector<int> first = answers();
  std::size_t changed = 0;
  for (int s = 0; s < 12; ++s) {
    for (std::size_t i = 0; i < st.p.n_local; ++i)
      for (int a = 0; a < 2; ++a) st.p.x[i][a] += step(rng);
    st.neighbors.compact(st.p, h);
    ASSERT_NE(st.neighbors.refiltered_from(), 0u);
    st.mark_neighbourhoods();  // updated from the last refilter's marks
    const std::vector<int> marked = answers();
    State fresh = st;
    fresh.forget_neighbourhoods();
    std::vector<int> scanned;  // no marks: each answer scans i's list
    for (std::size_t i = 0; i < fresh.p.n_local; ++i)
      scanned.push_back(fresh.uniform_fluid(i) + 2 * fresh.same_phase_neighbourhood(i) +
                        4 * fresh.no_fluid_neighbour(i));
    ASSERT_EQ(marked, scanned) << "refilter " << s;
    for (std::size_t i = 0; i < first.size(); ++i) changed += marked[i] != first[i];
  }
  EXPECT_GT(changed, 20u) << "the cloud must change some neighbourhoods";
  st.neighbors.build(st.p, cutoff, h);
  EXPECT_EQ(st.neighbors.refiltered_from(), 0u);  // after a build: nothing to update from
}

TEST(Thermal, PairConductivityMeans) {
  EXPECT_DOUBLE_EQ(formula::pair_conductivity(1.0, 3.0, false), 4.0);
  EXPECT_DOUBLE_EQ(formula::pair_conductivity(1.0, 3.0, true), 3.0);  // 2 x harmonic mean 1.5
  EXPECT_DOUBLE_EQ(formula::pair_conductivity(0.0, 3.0, true), 0.0);
  // Antisymmetric flow: what i gains, j loses.
  const double q_ij = formula::heat_flow(0.7, 1.1, 2.0, 3.0, 5.0, -0.2 / 0.9);
  const double q_ji = formula::heat_flow(1.1, 0.7, 2.0, 5.0, 3.0, -0.2 / 0.9);
  EXPECT_GT(q_ij, 0.0);
  EXPECT_DOUBLE_EQ(q_ij, -q_ji);
}

TEST(Thermal, PlateauParticleNeverFlipsAndTheBandDecides) {
  State st;
  st.rest_density.assign(1, 1.0);
  st.p.add(Vec::Zero(), Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
  st.p.add(Vec::Ones(), Vec::Zero(), 1.0, 0, Phase::solid, Motion::free);
  st.p.allocate(Field::thermal);
  const PhaseChange phase({wax()}, 0.0);
  for (double e = 10.0; e <= 14.0; e += 0.01) {  // the whole plateau, ends included
    st.p.e[0] = st.p.e[1] = e;
    EXPECT_EQ(phase.update(st, 0), 0) << e;
    EXPECT_EQ(phase.update(st, 1), 0) << e;
    EXPECT_EQ(st.p.phase[0], Phase::fluid);
    EXPECT_EQ(st.p.phase[1], Phase::solid);
  }
  st.p.e[0] = 9.99;
  EXPECT_EQ(phase.update(st, 0), -1);
  EXPECT_EQ(st.p.phase[0], Phase::solid);
  st.p.e[1] = 14.01;
  EXPECT_EQ(phase.update(st, 1), 1);
  EXPECT_EQ(st.p.phase[1], Phase::fluid);
}

// Hot liquid against cold solid in an insulated periodic box, at rest (the energy check on it
// is in tests/validation/test_thermal_validation.cpp).
const char* const kBox = test::kInsulatedBox;

TEST(Thermal, ResultsDoNotDependOnThreadCount) {
  const Scene sc = load_scene_text(kBox, "box.yaml", {"time.steps=200"});
  auto one = test::run_with_threads(sc, 1);
  auto two = test::run_with_threads(sc, 2);
  const Particles &a = one->state().p, &b = two->state().p;
  ASSERT_EQ(a.n_local, b.n_local);
  for (std::size_t i = 0; i < a.n_local; ++i) {
    ASSERT_EQ(a.e[i], b.e[i]);
    ASSERT_EQ(a.phase[i], b.phase[i]);
  }
}

TEST(Thermal, SceneWithoutThermalEffectsAllocatesNoThermalFields) {
  auto sim = make_simulation(load_scene(test::config("dam_break.yaml")));
  EXPECT_FALSE(sim->state().p.has(Field::thermal));
  EXPECT_EQ(sim->state().p.e.capacity(), 0u);
  EXPECT_EQ(sim->state().p.T.capacity(), 0u);
}

// surface_heat only where listed: a thermal scene without it has no such effect, no heat_in or
// heated_area column, and the effect allocates nothing beyond the thermal fields (not even the
// surface classes it reads when `surface` is listed).
TEST(Thermal, SurfaceHeatOnlyWhereListed) {
  auto without = make_simulation(load_scene(test::config("stefan.yaml")));
  for (const auto& e : without->effects()) EXPECT_NE(e->name(), "surface_heat");
  EXPECT_FALSE(test::has_column(without->diagnostics(), "heat_in"));
  auto with = make_simulation(load_scene(test::config("cooling_rod.yaml")));
  bool found = false;
  for (const auto& e : with->effects()) found = found || e->name() == "surface_heat";
  EXPECT_TRUE(found);
  EXPECT_TRUE(test::has_column(with->diagnostics(), "heated_area"));
  EXPECT_FALSE(with->state().p.has(Field::surface));
  EXPECT_EQ(with->state().p.surface.capacity(), 0u);
  EXPECT_EQ(with->state().p.rho.capacity(), 0u);
}

// Its rules: something to exchange, absolute temperatures with radiation, and surface detection
// on a body that flows.
TEST(Thermal, SurfaceHeatRules) {
  auto refused = [](const std::vector<std::string>& sets, const std::string& want) {
    try {
      load_scene(test::config("cooling_rod.yaml"), sets);
      ADD_FAILURE() << "accepted: " << want;
    } catch (const SceneError& e) {
      ASSERT_EQ(e.messages.size(), 1u);
      EXPECT_NE(e.messages[0].find(want), std::string::npos) << e.messages[0];
    }
  };
  refused({"effects.surface_heat.h=0"}, "effects.surface_heat: flux, h and emissivity are all 0");
  refused({"effects.surface_heat.emissivity=0.5", "effects.surface_heat.T_inf=-1"},
          "effects.surface_heat.T_inf: radiation needs absolute temperatures");
  refused({"bodies.0.motion=free", "bodies.0.phase=fluid", "materials.metal.sound_speed=1"},
          "effects.surface_heat: material 'metal' flows");
  refused({"effects.surface_heat.emissivity=2"}, "effects.surface_heat.emissivity");
  refused({"effects.surface_heat.h=-1"}, "effects.surface_heat.h");
  refused({"effects.surface_heat.sigma=0"}, "effects.surface_heat.sigma");
  refused({"effects.surface_heat.c_surface=0"}, "effects.surface_heat.c_surface");
  refused({"effects.surface_heat.materials=[steel]"}, "effects.surface_heat.materials");
  refused({"effects.surface_heat.flux=abc"}, "effects.surface_heat.flux");
}

// Buoyancy: a free fluid particle at temperature T gets (rho(T) / rho0 - 1) g on top of gravity,
// rho(T) / rho0 = 1 - beta (T - T_ref) - beta2 (T - T_ref)^2; walls and solids get nothing.
// Water's density maximum (beta2 alone, T_ref = 3.98): fluid at 0 C and 8 C is lighter than at 4 C.
TEST(Thermal, BuoyancyFollowsTheExpansionLaw) {
  const char* scene = R"(dimension: 2
domain: {lo: [0, 0], hi: [12, 12], boundary: [periodic, periodic]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  water: {density: 1000, sound_speed: 10, specific_heat: 4200, conductivity: 0.6,
          expansion: {beta: 2.0e-4, beta2: 8.0e-6, T_ref: 3.98}}
  rock: {density: 2000, sound_speed: 10}
bodies:
  - {material: water, shape: {type: box, lo: [0, 0], hi: [12, 6]}, lattice: {type: square, spacing: 1.0},
     temperature: {expression: 'x'}}
  - {material: rock, phase: solid, shape: {type: box, lo: [0, 6], hi: [12, 12]}, lattice: {type: square, spacing: 1.0}}
effects:
  gravity: {acceleration: [0, -9.81]}
  buoyancy: {}
  heat_conduction: {}
time: {dt: 0.001, steps: 1}
)";
  auto sim = make_simulation(load_scene_text(scene, "buoyancy.yaml"));
  sim->setup();
  const Particles& p = sim->state().p;
  int checked = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double d = p.T[i] - 3.98;
    const double want = p.material[i] == 0 ? -9.81 * (1.0 - 2.0e-4 * d - 8.0e-6 * d * d) : -9.81;
    EXPECT_NEAR(p.a[i][1], want, 1e-12) << "particle " << i << " at T = " << p.T[i];
    EXPECT_EQ(p.a[i][0], 0.0);
    checked += p.material[i] == 0;
  }
  EXPECT_EQ(checked, 72);
  // beta2 alone: the heaviest fluid is at the density maximum.
  ExpansionLaw water{true, 0.0, 8.0e-6, 3.98};
  EXPECT_GT(water.density_ratio(3.98), water.density_ratio(0.0));
  EXPECT_GT(water.density_ratio(3.98), water.density_ratio(8.0));
  EXPECT_NEAR(water.density_ratio(0.0), water.density_ratio(7.96), 1e-15);
}

TEST(Thermal, BuoyancyRules) {
  auto refused = [](const std::string& text, const std::string& want) {
    try {
      load_scene_text(text, "b.yaml");
      ADD_FAILURE() << "accepted: " << want;
    } catch (const SceneError& e) {
      bool found = false;
      for (const auto& m : e.messages) found = found || m.find(want) != std::string::npos;
      EXPECT_TRUE(found) << e.messages[0];
    }
  };
  const std::string ok = R"(dimension: 2
domain: {lo: [0, 0], hi: [12, 12], boundary: [periodic, periodic]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  water: {density: 1, sound_speed: 10, expansion: {beta: 0.1, T_ref: 0}}
bodies:
  - {material: water, shape: {type: box, lo: [0, 0], hi: [12, 12]}, lattice: {type: square, spacing: 1.0}}
effects:
  gravity: {acceleration: [0, -1]}
  buoyancy: {}
time: {dt: 0.001, steps: 1}
)";
  EXPECT_NO_THROW(load_scene_text(ok, "b.yaml"));
  refused(test::replaced(ok, "  gravity: {acceleration: [0, -1]}\n", ""), "effects.buoyancy: needs effect 'gravity'");
  refused(test::replaced(ok, ", expansion: {beta: 0.1, T_ref: 0}", ""), "effects.buoyancy: none of its materials");
  refused(test::replaced(ok, "beta: 0.1", "beta: 0"), "materials.water.expansion.beta: beta and beta2 are both 0");
  refused(test::replaced(ok, "beta: 0.1, T_ref: 0", "beta: 0.1"), "materials.water.expansion.T_ref");
  refused(test::replaced(ok, "beta: 0.1", "beta: hot"), "materials.water.expansion.beta");
  refused(test::replaced(ok, "beta: 0.1", "betta: 0.1"), "materials.water.expansion.betta");
}

TEST(Thermal, PhaseChangeWithoutLatentHeatOrBandIsRefused) {
  const std::string text = std::string(kBox);
  const auto pos = text.find(", latent_heat: 0.5");
  std::string no_latent = text;
  no_latent.erase(pos, std::string(", latent_heat: 0.5").size());
  try {
    load_scene_text(no_latent, "box.yaml");
    FAIL();
  } catch (const SceneError& e) {
    ASSERT_EQ(e.messages.size(), 1u);
    EXPECT_NE(e.messages[0].find("effects.phase_change: material 'wax' has no latent heat"), std::string::npos);
  }
  EXPECT_NO_THROW(load_scene_text(no_latent, "box.yaml", {"effects.phase_change.temperature_band=0.01"}));
}

}  // namespace
}  // namespace rheo
