// Engine invariants: what a scene does not ask for does not exist; conservation; thread
// independence; blow-ups caught.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "io/scene.hpp"
#include "physics/effects.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

const char* kDrift = R"(dimension: 2
domain: {lo: [0, 0], hi: [20, 20], boundary: [open, open]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  stuff: {density: 1.0}
bodies:
  - material: stuff
    shape: {type: box, lo: [5, 5], hi: [10, 10]}
    lattice: {type: square, spacing: 1.0}
    velocity: [0.01, -0.02]
time: {dt: 0.5, steps: 200}
)";

TEST(Engine, SceneWithoutEffectsDriftsAndAllocatesNothingElse) {
  const Scene sc = load_scene_text(kDrift, "drift.yaml");
  auto sim = make_simulation(sc);
  const Particles start = sim->state().p;
  sim->setup();
  while (!sim->finished()) sim->step();
  const Particles& p = sim->state().p;
  EXPECT_FALSE(sim->uses_neighbors());
  EXPECT_TRUE(sim->effects().empty());
  for (Field f : {Field::density, Field::pressure, Field::velocity_grad, Field::density_grad,
                  Field::viscosity, Field::surface, Field::coordination, Field::shifting,
                  Field::interface, Field::rk})
    EXPECT_FALSE(p.has(f)) << static_cast<int>(f);
  EXPECT_EQ(p.rho.capacity(), 0u);
  EXPECT_EQ(p.P.capacity(), 0u);
  EXPECT_EQ(sim->state().neighbors.pairs(), 0u);
  ASSERT_EQ(p.n_local, start.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) {
    EXPECT_LT((p.x[i] - (start.x[i] + 100.0 * start.v[i])).norm(), 1e-12);
    EXPECT_EQ(p.v[i], start.v[i]);
  }
}

// A fluid scene with pressure, viscosity, walls, surface and shifting but no thermal effect
// (configs/stability/still_tank.yaml plus surface and shifting) carries no thermal field: e, de,
// T and hold_T stay unallocated through set-up and steps (issue 5).
TEST(Engine, FluidSceneWithoutThermalEffectsAllocatesNoThermalFields) {
  const Scene sc = load_scene(test::config("stability/still_tank.yaml"),
                              {"time.steps=20", "effects.surface={}", "effects.shifting={}"});
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  EXPECT_TRUE(p.has(Field::density));
  EXPECT_TRUE(p.has(Field::pressure));
  EXPECT_TRUE(p.has(Field::surface));
  EXPECT_FALSE(p.has(Field::thermal));
  EXPECT_EQ(p.e.capacity(), 0u);
  EXPECT_EQ(p.de.capacity(), 0u);
  EXPECT_EQ(p.T.capacity(), 0u);
  EXPECT_EQ(p.hold_T.capacity(), 0u);
  EXPECT_EQ(sim->state().step, 20);
  for (const auto& [name, value] : sim->diagnostics()) EXPECT_NE(name, "thermal_energy");
}

const char* kPeriodic = R"yaml(dimension: 2
domain: {lo: [0, 0], hi: [16, 16], boundary: [periodic, periodic]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  fluid: {density: 1.0, sound_speed: 1.0, viscosity: 0.05, eos: {type: linear, background_pressure: 0.02}}
bodies:
  - material: fluid
    shape: {type: box, lo: [0, 0], hi: [16, 16]}
    lattice: {type: square, spacing: 1.0, offset: 0.0, jitter: 0.2, seed: 5}
    velocity: {expression: ["0.02 * sin(2*pi*y/16) + 0.01", "0.03 * cos(2*pi*x/16)"]}
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  artificial_viscosity: {coefficient: 0.5}
time: {dt: 0.1, steps: 400}
)yaml";

// Momentum to round-off over 400 steps of a jittered periodic box (plain kernel: every pair force
// is antisymmetric), with the plain or the corrected pressure gradient.
void expect_momentum_conserved(const std::vector<std::string>& sets) {
  const Scene sc = load_scene_text(kPeriodic, "periodic.yaml", sets);
  auto momentum = [](const Particles& p) {
    Vec m = Vec::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      m += p.m[i] * p.v[i];
      scale += p.m[i] * p.v[i].norm();
    }
    return std::make_pair(m, scale);
  };
  auto sim = make_simulation(sc);
  sim->setup();
  const auto [m0, scale] = momentum(sim->state().p);
  double mass0 = 0.0;
  for (std::size_t i = 0; i < sim->state().p.n_local; ++i) mass0 += sim->state().p.m[i];
  double worst = 0.0, ke_change = 0.0;
  const double ke0 = test::column(sim->diagnostics(), "kinetic_energy");
  while (!sim->finished()) {
    sim->step();
    worst = std::max(worst, (momentum(sim->state().p).first - m0).norm() / scale);
  }
  ke_change = std::abs(test::column(sim->diagnostics(), "kinetic_energy") - ke0) / ke0;
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(ke_change, 1e-3);  // the flow really evolved (viscosity acted)
  double mass = 0.0;
  for (std::size_t i = 0; i < sim->state().p.n_local; ++i) mass += sim->state().p.m[i];
  EXPECT_EQ(mass, mass0);
  EXPECT_EQ(sim->state().p.n_local, 256u);
}

TEST(Engine, PlainKernelConservesMomentumInAPeriodicBox) { expect_momentum_conserved({}); }

// (L_i + L_j) / 2 is symmetric in i, j: the corrected pressure pairs are equal and opposite too.
TEST(Engine, CorrectedPressureGradientConservesMomentum) {
  expect_momentum_conserved({"effects.pressure.corrected_gradient=true"});
}

// Bulk particles of the jittered box get a correction L_i away from the identity (the lattice is
// disordered), whose inverse is A_i; the correction field exists only when asked for; with an
// rk kernel it is refused, with the file and key named.
TEST(Engine, CorrectedPressureGradientIsAllocatedOnlyWhenAskedAndInvertsTheMoments) {
  auto plain = make_simulation(load_scene_text(kPeriodic, "periodic.yaml"));
  plain->setup();
  EXPECT_FALSE(plain->state().p.has(Field::grad_correction));
  auto sim = make_simulation(load_scene_text(kPeriodic, "periodic.yaml", {"effects.pressure.corrected_gradient=true"}));
  sim->setup();
  const State& st = sim->state();
  const Particles& p = st.p;
  ASSERT_TRUE(p.has(Field::grad_correction));
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  double off_identity = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const Eigen::Vector2d xij = (p.x[i] - p.x[j]).head<2>();
      A -= st.volume(j) * grad.factor(q, xij.squaredNorm()) * xij * xij.transpose();
    }
    const Eigen::Matrix2d L = p.L[i].topLeftCorner<2, 2>();
    off_identity = std::max(off_identity, (L - Eigen::Matrix2d::Identity()).norm());
    worst = std::max(worst, (L * A - Eigen::Matrix2d::Identity()).norm());
  }
  EXPECT_GT(off_identity, 0.01);
  EXPECT_LT(worst, 1e-12);
  try {
    load_scene_text(kPeriodic, "periodic.yaml", {"effects.pressure.corrected_gradient=true", "kernel.type=rk1"});
    ADD_FAILURE() << "accepted with rk1";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.messages.size(), 1u) << e.what();
    EXPECT_NE(e.messages[0].find("periodic.yaml:"), std::string::npos) << e.messages[0];
    EXPECT_NE(e.messages[0].find("effects.pressure.corrected_gradient: corrects the plain kernel's gradient"),
              std::string::npos)
        << e.messages[0];
  }
}

TEST(Engine, RKKernelDoesNotConserveMomentumExactly) {
  // The documented trade-off (MODEL.md section 1): corrected gradients are not antisymmetric.
  const Scene sc = load_scene_text(kPeriodic, "periodic.yaml", {"kernel.type=rk1", "time.steps=50"});
  auto sim = make_simulation(sc);
  sim->setup();
  Vec m0 = Vec::Zero();
  for (std::size_t i = 0; i < sim->state().p.n_local; ++i) m0 += sim->state().p.m[i] * sim->state().p.v[i];
  while (!sim->finished()) sim->step();
  Vec m = Vec::Zero();
  for (std::size_t i = 0; i < sim->state().p.n_local; ++i) m += sim->state().p.m[i] * sim->state().p.v[i];
  EXPECT_GT((m - m0).norm(), 1e-12);
}

// Every field, bit for bit.
void expect_identical(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.n_local, b.n_local);
  for (std::size_t i = 0; i < a.n_local; ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.v[i], b.v[i]) << i;
    ASSERT_EQ(a.a[i], b.a[i]) << i;
    if (!a.rho.empty()) {
      ASSERT_EQ(a.rho[i], b.rho[i]) << i;
    }
    if (!a.P.empty()) {
      ASSERT_EQ(a.P[i], b.P[i]) << i;
    }
  }
}

TEST(Engine, ResultsDoNotDependOnThreadCount) {
  for (const char* name : {"dam_break.yaml", "taylor_green.yaml", "poiseuille.yaml"}) {
    const Scene sc = load_scene(test::config(name), {"effects.surface={}"});
    auto one = test::run_with_threads(sc, 1, 60);
    auto two = test::run_with_threads(sc, 2, 60);
    SCOPED_TRACE(name);
    expect_identical(one->state().p, two->state().p);
    const auto d1 = one->diagnostics(), d2 = two->diagnostics();
    ASSERT_EQ(d1.size(), d2.size());
    for (std::size_t k = 0; k < d1.size(); ++k) EXPECT_EQ(d1[k].second, d2[k].second) << d1[k].first;
  }
}

// numerics.lost: a block shot through the open top is removed particle by particle and counted
// (thermo column lost_particles) while a block at rest runs on; with the default (error) the
// first particle past the face stops the run, naming it.
TEST(Engine, ParticlesLeavingThroughAnOpenFaceAreRemovedOrStopTheRun) {
  const std::string scene = R"(dimension: 2
domain: {lo: [0, 0], hi: [20, 20], boundary: [periodic, open]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  stuff: {density: 1.0, sound_speed: 1.0}
bodies:
  - {material: stuff, shape: {type: box, lo: [0, 0], hi: [5, 5]}, lattice: {type: square, spacing: 1.0}}
  - material: stuff
    shape: {type: box, lo: [10, 12], hi: [15, 17]}
    lattice: {type: square, spacing: 1.0}
    velocity: [0, 2]
effects: {continuity: {}, pressure: {}}
time: {dt: 0.05, steps: 200}
)";
  const Scene removing = load_scene_text(scene, "lost.yaml", {"numerics.lost=remove"});
  auto sim = make_simulation(removing);
  const std::size_t start = sim->state().p.n_local;
  sim->setup();
  std::size_t seen = 0;
  while (!sim->finished()) {
    sim->step();
    EXPECT_GE(sim->lost_particles(), seen);  // counts only up
    seen = sim->lost_particles();
    for (std::size_t i = 0; i < sim->state().p.n_local; ++i) EXPECT_LE(sim->state().p.x[i][1], 20.0);
  }
  EXPECT_EQ(sim->lost_particles(), 25u);  // the whole moving block, 5 x 5
  EXPECT_EQ(sim->state().p.n_local, start - 25);
  const auto d = sim->diagnostics();
  bool column = false;
  for (const auto& [name, value] : d)
    if (name == "lost_particles") column = value == 25.0;
  EXPECT_TRUE(column);

  const Scene stopping = load_scene_text(scene, "lost.yaml");
  auto stop = make_simulation(stopping);
  stop->setup();
  try {
    while (!stop->finished()) stop->step();
    ADD_FAILURE() << "the run went on with a particle outside the domain";
  } catch (const NumericalFailure& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain: position y = "), std::string::npos) << e.what();
  }
}

// Removing particles removes their bonds on the ends that stay, and keeps the others' bonds.
TEST(Engine, KeepOwnedDropsTheBondsOfRemovedParticles) {
  Particles p;
  p.allocate(Field::bonds);
  for (int k = 0; k < 4; ++k) p.add(Vec(k, 0, 0), Vec::Zero(), 1.0, 0, Phase::solid, Motion::free);
  auto bond = [&](std::size_t i, std::size_t j) {
    for (auto [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
      BondList& l = p.bonds[a];
      l.partner[static_cast<std::size_t>(l.count)] = p.id[b];
      l.rest[static_cast<std::size_t>(l.count++)] = 1.0;
    }
  };
  bond(0, 1);
  bond(1, 2);
  bond(2, 3);
  bond(0, 3);
  p.keep_owned({0, 2, 3});  // particle 1 (id 1) leaves
  ASSERT_EQ(p.n_local, 3u);
  EXPECT_EQ(p.id[1], 2);
  EXPECT_EQ(p.bonds[0].count, 1);  // 0-3 stays, 0-1 went
  EXPECT_EQ(p.bonds[0].partner[0], 3);
  EXPECT_EQ(p.bonds[1].count, 1);  // id 2: 2-3 stays
  EXPECT_EQ(p.bonds[1].partner[0], 3);
  EXPECT_EQ(p.bonds[2].count, 2);  // id 3: 3-2 and 3-0
  EXPECT_EQ(p.bonds[1].find(1), -1);
}

// The thread governor changes the thread count between steps while other processes share the
// cores; a run whose count changes every step ends bit-identical to a run on one thread.
TEST(Engine, ThreadCountChangedBetweenStepsGivesTheSameResults) {
  for (const char* name : {"dam_break.yaml", "ice_drop.yaml"}) {
    const Scene sc = load_scene(test::config(name));
    auto one = test::run_with_threads(sc, 1, 40);
    const int before = omp_get_max_threads();
    auto mixed = make_simulation(sc);
    mixed->setup();
    for (int s = 0; s < 40; ++s) {
      omp_set_num_threads(1 + s % 2);
      mixed->step();
    }
    omp_set_num_threads(before);
    SCOPED_TRACE(name);
    expect_identical(one->state().p, mixed->state().p);
  }
}

// The lists skip the kernel values of fixed solid particles' own pairs when no effect reads
// them (Effect::reads_fixed_solid_rows): a dam break's tank rows hold NaN, its fluid rows the
// kernel's values, and the results are those of a run that computes every row (the effects
// that do read such rows, heat conduction in the ice cubes, keep them all).
TEST(Engine, FixedSolidRowsWithoutReadersSkipTheirKernelValues) {
  auto rows = [](const Scene& sc, std::size_t& nan_rows, std::size_t& value_rows) {
    auto sim = make_simulation(sc);
    sim->setup();
    for (int s = 0; s < 5; ++s) sim->step();
    const State& st = sim->state();
    nan_rows = value_rows = 0;
    for (std::size_t i = 0; i < st.p.n_local; ++i) {
      if (st.neighbors.count(i) == 0) continue;
      const bool wall = st.p.phase[i] == Phase::solid && st.p.motion[i] == Motion::fixed;
      bool all_nan = true, all_finite = true;
      for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
        const float f = st.neighbors.kernel_factor(q);
        all_nan = all_nan && std::isnan(f);
        all_finite = all_finite && std::isfinite(f);
      }
      if (wall) {
        nan_rows += all_nan;
      } else {
        EXPECT_TRUE(all_finite) << "particle " << i;
      }
      value_rows += all_finite;
    }
    return sim;
  };
  std::size_t nan_rows = 0, value_rows = 0;
  rows(load_scene(test::config("dam_break.yaml")), nan_rows, value_rows);
  EXPECT_GT(nan_rows, 900u);  // the tank: about 1000 particles
  EXPECT_GT(value_rows, 1900u);
  rows(load_scene(test::config("ice_cubes.yaml")), nan_rows, value_rows);
  EXPECT_EQ(nan_rows, 0u);
}

TEST(Engine, BlowUpIsCaughtWithStepParticleAndQuantity) {
  // dt 30 x the acoustic bound: the run must stop with a NumericalFailure, not NaN output.
  const Scene sc = load_scene(test::config("dam_break.yaml"), {"time.dt=3.0", "time.steps=200"});
  auto sim = make_simulation(sc);
  sim->setup();
  try {
    while (!sim->finished()) sim->step();
    FAIL() << "no failure detected";
  } catch (const NumericalFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step "), std::string::npos) << what;
    EXPECT_NE(what.find("particle id "), std::string::npos) << what;
  }
  const Particles& good = sim->last_good();
  for (std::size_t i = 0; i < good.n_local; ++i) {
    ASSERT_TRUE(good.x[i].allFinite());
    ASSERT_TRUE(good.v[i].allFinite());
    ASSERT_TRUE(std::isfinite(good.rho[i]));
  }
}

TEST(Engine, FixedWallsStayPutAndPrescribedWallsMove) {
  const Scene sc = load_scene(test::config("couette.yaml"), {"time.steps=100"});
  auto sim = make_simulation(sc);
  const Particles start = sim->state().p;
  sim->setup();
  while (!sim->finished()) sim->step();
  const Particles& p = sim->state().p;
  // Reordering permutes particles; compare by id.
  std::vector<std::size_t> at(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) at[static_cast<std::size_t>(p.id[i])] = i;
  for (std::size_t k = 0; k < start.n_local; ++k) {
    const std::size_t i = at[static_cast<std::size_t>(start.id[k])];
    if (start.motion[k] == Motion::fixed) {
      EXPECT_EQ(p.x[i], start.x[k]);
    }
    if (start.motion[k] == Motion::prescribed) {
      Vec expect = start.x[k] + 10.0 * start.v[k];
      expect[0] = std::fmod(expect[0], 20.0);
      EXPECT_NEAR((p.x[i] - expect).norm(), 0.0, 1e-9);
      EXPECT_EQ(p.v[i], start.v[k]);
    }
  }
}

// Artificial viscosity on fluid-wall pairs (`walls: true`) is a wall friction: a layer sliding
// over a fixed floor slows down; with it on fluid pairs only, the uniform sliding layer keeps its
// momentum (no velocity differences between fluid particles, and walls do not act along x).
TEST(Engine, ArtificialViscosityOnWallPairsIsAFriction) {
  const std::string base = R"yaml(dimension: 2
domain: {lo: [0, -0.35], hi: [2, 1.2], boundary: [periodic, open]}
kernel: {type: quintic, support_radius: 0.3}
materials:
  water: {density: 1, sound_speed: 10}
  wall: {density: 1, sound_speed: 10}
bodies:
  - {name: layer, material: water, shape: {type: box, lo: [0, 0], hi: [2, 1]}, lattice: {spacing: 0.1}, velocity: [1, 0]}
  - {name: floor, material: wall, phase: solid, motion: fixed, shape: {type: box, lo: [0, -0.3], hi: [2, 0]}, lattice: {spacing: 0.1}}
effects: {continuity: {}, pressure: {}, walls: {}, artificial_viscosity: {coefficient: 0.1, reconstruct: false}}
time: {dt: 0.002, steps: 200}
)yaml";
  auto mean_vx = [](const Simulation& sim) {
    const Particles& p = sim.state().p;
    double m = 0.0, mv = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.phase[i] == Phase::fluid) {
        m += p.m[i];
        mv += p.m[i] * p.v[i][0];
      }
    return mv / m;
  };
  const double free_slip = mean_vx(*test::run(load_scene_text(base, "slide.yaml")));
  const double friction =
      mean_vx(*test::run(load_scene_text(base, "slide.yaml", {"effects.artificial_viscosity.walls=true"})));
  EXPECT_NEAR(free_slip, 1.0, 1e-5);
  EXPECT_LT(friction, 0.99) << "free slip " << free_slip;
  EXPECT_GT(friction, 0.5);
}

// Where grad rho is the only gradient (leapfrog continuity with the Antuono diffusion, no grad
// v), the force pass sums it, in its bulk loop too: the same numbers as the gradient pass.
TEST(Engine, ForcePassDensityGradientEqualsTheGradientPass) {
  auto sim = make_simulation(load_scene_text(
      kPeriodic, "periodic.yaml",
      {"effects.continuity.form=antuono", "effects.artificial_viscosity.reconstruct=false", "time.steps=20"}));
  sim->setup();
  while (!sim->finished()) sim->step();
  const State& st = sim->state();
  ASSERT_FALSE(st.p.grad_rho.empty());
  for (std::size_t i = 0; i < st.p.n_local; ++i) ASSERT_TRUE(st.uniform_fluid(i));  // all bulk
  State again = st;
  Gradients(false, true, true).compute(again);
  double scale = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < st.p.n_local; ++i) {
    scale = std::max(scale, st.p.grad_rho[i].norm());
    worst = std::max(worst, (st.p.grad_rho[i] - again.p.grad_rho[i]).norm());
  }
  EXPECT_GT(scale, 1e-6);  // the density is not uniform
  EXPECT_LE(worst, 1e-14 * scale);
}

}  // namespace
}  // namespace rheo

namespace rheo {
namespace {

TEST(Engine, SurfaceDetectionFindsTheRimOfABlock) {
  const char* text = R"yaml(dimension: 2
domain: {lo: [0, 0], hi: [30, 30], boundary: [open, open]}
kernel: {type: quintic, support_radius: 3.0}
materials:
  w: {density: 1.0}
bodies:
  - material: w
    shape: {type: box, lo: [5, 5], hi: [25, 25]}
    lattice: {type: square, spacing: 1.0}
effects:
  surface: {}
time: {dt: 0.1, steps: 0}
)yaml";
  auto sim = make_simulation(load_scene_text(text, "block.yaml"));
  sim->setup();
  const Particles& p = sim->state().p;
  int wrong = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    // Distance in rows from the rim: 0 for the outer row.
    const double d = std::min({p.x[i][0] - 5.5, 24.5 - p.x[i][0], p.x[i][1] - 5.5, 24.5 - p.x[i][1]});
    const SurfaceClass expect = d < 0.5 ? SurfaceClass::surface : d < 1.5 ? SurfaceClass::layer : SurfaceClass::bulk;
    if (d >= 2.5 || d < 0.5) wrong += p.surface[i] != expect;  // rows 1-2 may be either
    if (d < 0.5) {
      // Outward normal on the rim's straight edges.
      const Vec c(15, 15, 0);
      EXPECT_GT(p.normal[i].dot(p.x[i] - c), 0.0);
    }
    if (d >= 2.5) {
      EXPECT_NEAR(p.divr[i], 2.0, 0.02);
    }
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace rheo
