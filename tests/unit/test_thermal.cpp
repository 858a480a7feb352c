// Heat and phase formulas and rules (MODEL.md section 8), without the solver where possible.
#include <gtest/gtest.h>

#include <random>

#include "physics/effects.hpp"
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

// The scene is refused with a message containing `want`.
void refused(const std::string& text, const std::string& want) {
  try {
    load_scene_text(text, "scene.yaml");
    ADD_FAILURE() << "accepted: " << want;
  } catch (const SceneError& e) {
    bool found = false;
    for (const auto& m : e.messages) found = found || m.find(want) != std::string::npos;
    EXPECT_TRUE(found) << e.messages[0];
  }
}

TEST(Thermal, BuoyancyRules) {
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

// An anchored solid is freed when it melts; a free particle that freezes next to an anchored
// solid is anchored (velocity zeroed), one that freezes elsewhere stays free. Every decision reads
// the phases and motions the step started with: particle 2 freezes next to particle 1, which melts
// in the same step, and is anchored by it all the same.
TEST(Thermal, AnchoredSolidsAreFreedWhenTheyMeltAndCatchWhatFreezesOnThem) {
  State st;
  st.rest_density.assign(1, 1.0);
  const Motion motions[] = {Motion::anchored, Motion::anchored, Motion::free, Motion::free, Motion::free};
  const Phase phases[] = {Phase::solid, Phase::solid, Phase::fluid, Phase::fluid, Phase::fluid};
  for (int k = 0; k < 5; ++k)
    st.p.add(Vec(3.0 * k, 0, 0), Vec(0, 1, 0), 1.0, 0, phases[k], motions[k]);
  st.p.add(Vec(-1.0, 0, 0), Vec(0, 1, 0), 1.0, 0, Phase::fluid, Motion::free);  // next to 0
  st.p.allocate(Field::thermal);
  const double e[] = {12.0, 20.0, 1.0, 1.0, 20.0, 1.0};  // plateau 10-14
  for (std::size_t i = 0; i < st.p.n_local; ++i) st.p.e[i] = e[i];
  st.neighbors.build(st.p, 3.5);  // neighbours: 5-0, 0-1, 1-2, 2-3, 3-4
  st.mark_neighbourhoods();
  PhaseChange phase({wax()}, 0.0);
  phase.post_drift(st);
  EXPECT_EQ(st.p.phase[0], Phase::solid);  // on the plateau: stays anchored
  EXPECT_EQ(st.p.motion[0], Motion::anchored);
  EXPECT_EQ(st.p.phase[1], Phase::fluid);  // melted: freed
  EXPECT_EQ(st.p.motion[1], Motion::free);
  EXPECT_EQ(st.p.phase[2], Phase::solid);  // froze next to 1, anchored when the step began
  EXPECT_EQ(st.p.motion[2], Motion::anchored);
  EXPECT_EQ(st.p.motion[3], Motion::free);  // froze, no anchored neighbour
  EXPECT_EQ(st.p.phase[5], Phase::solid);   // froze next to 0: anchored, at rest
  EXPECT_EQ(st.p.motion[5], Motion::anchored);
  EXPECT_EQ(st.p.v[5], Vec::Zero());
  EXPECT_EQ(st.p.v[3], Vec(0, 1, 0));
  std::vector<double> d;
  phase.diagnostics(st, d);
  EXPECT_DOUBLE_EQ(d[0], 4.0 / 6.0);  // solid share of the free and anchored mass
  EXPECT_DOUBLE_EQ(d[2], 3.0);        // froze
  EXPECT_DOUBLE_EQ(d[3], 1.0);        // melted
}

TEST(Thermal, AnchoredBodyRules) {
  const std::string ok = R"(dimension: 2
domain: {lo: [0, 0], hi: [12, 12], boundary: [periodic, periodic]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  wax: {density: 1, sound_speed: 10, conductivity: 1, melt_temperature: 1, latent_heat: 1}
bodies:
  - {material: wax, phase: solid, motion: anchored, shape: {type: box, lo: [0, 0], hi: [12, 12]},
     lattice: {type: square, spacing: 1.0}}
effects:
  heat_conduction: {}
  phase_change: {}
time: {dt: 0.001, steps: 1}
)";
  EXPECT_NO_THROW(load_scene_text(ok, "a.yaml"));
  refused(test::replaced(ok, "  phase_change: {}\n", ""), "bodies[0].motion: anchored bodies are freed when they melt");
  refused(test::replaced(ok, "phase: solid, ", ""), "bodies[0].motion: anchored holds a solid until it melts");
  refused(test::replaced(ok, "motion: anchored,", "motion: anchored, velocity: [1, 0],"),
          "bodies[0].velocity: an anchored body is held where it is");
  refused(test::replaced(ok, "motion: anchored", "motion: anchord"), "bodies[0].motion");
  refused(test::replaced(ok, ", melt_temperature: 1", ""), "materials.wax: effect 'phase_change' needs melt_temperature");
}

// Temperature-dependent viscosity: each fluid particle's eta is its law at its own temperature
// and liquid fraction (a hot and a cold half of a periodic box, one freezing particle).
TEST(Thermal, ViscosityFollowsTemperatureAndLiquidFraction) {
  const std::string text = R"(dimension: 2
domain: {lo: [0, 0], hi: [12, 12], boundary: [periodic, periodic]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  melt: {density: 1, sound_speed: 10, conductivity: 0.01, melt_temperature: 1, latent_heat: 2,
         viscosity: {type: table, T: [1, 3], eta: [0.1, 0.01], mushy_ratio: 50}}
bodies:
  - {material: melt, shape: {type: box, lo: [0, 0], hi: [6, 12]}, lattice: {type: square, spacing: 1.0}, temperature: 3}
  - {material: melt, shape: {type: box, lo: [6, 0], hi: [12, 12]}, lattice: {type: square, spacing: 1.0}, temperature: 1.5}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  heat_conduction: {}
  phase_change: {}
time: {dt: 0.001, steps: 2}
)";
  const Scene sc = load_scene_text(text, "v.yaml");
  auto sim = test::run(sc);
  Particles& p = sim->state().p;
  const ViscosityLaw& law = sc.materials[0].viscosity;
  const ThermalLaw& th = sc.materials[0].thermal;
  int hot = 0, warm = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double expect = law.viscosity(0.0, p.T[i], th.liquid_fraction(p.e[i]));
    EXPECT_NEAR(p.eta[i], expect, 1e-12 * expect) << i;
    if (p.x[i][0] < 5) hot += std::abs(p.eta[i] - 0.01) < 1e-6;
    if (p.x[i][0] > 7 && p.x[i][0] < 11) warm += std::abs(p.eta[i] - std::pow(10.0, -1.25)) < 1e-4;
  }
  EXPECT_GE(hot, 48);   // T = 3: the table's end
  EXPECT_GE(warm, 48);  // T = 1.5: a quarter of the way in log(eta)
  // One particle in the band (liquid fraction 0.25) and at T_m: 50^0.75 times the table at T = 1.
  p.e[0] = th.specific_heat * th.melt_temperature + 0.25 * th.latent_heat;
  p.T[0] = th.temperature(p.e[0]);
  Viscosity({law}, {th}, 0.125).pre_force(sim->state());
  EXPECT_NEAR(p.eta[0], 0.1 * std::pow(50.0, 0.75), 1e-9);
}

TEST(Thermal, ViscosityLawRules) {
  const std::string ok = R"(dimension: 2
domain: {lo: [0, 0], hi: [12, 12], boundary: [periodic, periodic]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  melt: {density: 1, sound_speed: 10, conductivity: 1, melt_temperature: 1, latent_heat: 2,
         viscosity: {type: arrhenius, eta: 0.1, T_ref: 20, activation: 2000, T_zero: -273.15}}
bodies:
  - {material: melt, shape: {type: box, lo: [0, 0], hi: [12, 12]}, lattice: {type: square, spacing: 1.0}, temperature: 30}
effects:
  viscosity: {}
  heat_conduction: {}
  phase_change: {}
time: {dt: 0.001, steps: 1}
)";
  EXPECT_NO_THROW(load_scene_text(ok, "v.yaml"));
  const std::string table = test::replaced(ok, "type: arrhenius, eta: 0.1, T_ref: 20, activation: 2000, T_zero: -273.15",
                                           "type: table, T: [0, 10], eta: [2, 1], mushy_ratio: 10");
  EXPECT_NO_THROW(load_scene_text(table, "v.yaml"));
  const std::string cold = test::replaced(test::replaced(ok, "  heat_conduction: {}\n", ""), "  phase_change: {}\n", "");
  refused(cold, "materials.melt.viscosity.type: a viscosity that depends on temperature needs it");
  refused(test::replaced(ok, "eta: 0.1,", "eta: 0,"), "materials.melt.viscosity.eta: expected > 0");
  refused(test::replaced(ok, "T_ref: 20", "T_ref: -300"), "materials.melt.viscosity.T_ref: expected above T_zero");
  refused(test::replaced(ok, "activation: 2000", "activation: -1"), "materials.melt.viscosity.activation: expected >= 0");
  refused(test::replaced(ok, "T_zero: -273.15", "T_zero: -273.15, eta_max: 0.01"), "materials.melt.viscosity.eta_max");
  refused(test::replaced(ok, ", activation: 2000", ""), "materials.melt.viscosity.activation");
  refused(test::replaced(table, "T: [0, 10]", "T: [10, 0]"), "materials.melt.viscosity.T: expected strictly ascending");
  refused(test::replaced(table, "eta: [2, 1]", "eta: [2, 1, 3]"), "materials.melt.viscosity.eta: expected one viscosity per temperature");
  refused(test::replaced(table, "eta: [2, 1]", "eta: [2, 0]"), "materials.melt.viscosity.eta: expected every viscosity > 0");
  refused(test::replaced(table, "eta: [2, 1]", "eta: [2, hot]"), "materials.melt.viscosity.eta: expected a finite number");
  refused(test::replaced(table, "T: [0, 10]", "T: 5"), "materials.melt.viscosity.T: expected a list of numbers");
  refused(test::replaced(table, "T: [0, 10], ", ""), "materials.melt.viscosity.T: required");
  refused(test::replaced(table, "mushy_ratio: 10", "mushy_ratio: 0.5"), "materials.melt.viscosity.mushy_ratio: expected >= 1");
  refused(test::replaced(table, ", latent_heat: 2", ""), "materials.melt.viscosity.mushy_ratio: a mushy zone needs latent_heat > 0");
  refused(test::replaced(table, "  phase_change: {}\n", ""), "materials.melt.viscosity.mushy_ratio: a mushy zone needs effect 'phase_change'");
}

}  // namespace
}  // namespace rheo
