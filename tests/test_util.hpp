#pragma once
// Helpers shared by the tests: run a scene in-process, find configs.
#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <vector>

#include "io/scene.hpp"
#include "io/setup.hpp"
#include "solver/thread_governor.hpp"

namespace rheo::test {

// A thermo column by name (a test fails when the simulation has no such column).
inline double column(const Diagnostics& d, const std::string& name) {
  for (const auto& [n, v] : d)
    if (n == name) return v;
  ADD_FAILURE() << "no thermo column " << name;
  return 0.0;
}

inline bool has_column(const Diagnostics& d, const std::string& name) {
  for (const auto& kv : d)
    if (kv.first == name) return true;
  return false;
}

// A minimal valid scene: a periodic box of water, continuity and pressure, 10 steps.
inline const char* const kMinimalScene = R"(dimension: 2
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
    viscosity: 0.1
bodies:
  - material: water
    shape: {type: box, lo: [0, 0], hi: [10, 10]}
    lattice: {type: square, spacing: 1.0}
effects:
  continuity: {}
  pressure: {}
time:
  dt: 0.1
  steps: 10
)";

// `s` with its first `from` replaced by `to` (a test fails when there is none).
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

inline std::string config(const std::string& name) {
  return std::string(RHEO_SOURCE_DIR) + "/configs/" + name;
}

// Expects configs/`name` with `sets` to be refused with exactly one message that contains `want`
// and names the file (file:line:column).
inline void expect_refused(const std::string& name, const std::vector<std::string>& sets, const std::string& want) {
  try {
    load_scene(config(name), sets);
    ADD_FAILURE() << "accepted: " << want;
  } catch (const SceneError& e) {
    ASSERT_EQ(e.messages.size(), 1u) << e.what();
    EXPECT_NE(e.messages[0].find(want), std::string::npos) << e.messages[0];
    EXPECT_NE(e.messages[0].find(name + ":"), std::string::npos) << e.messages[0];
  }
}

// Runs the scene to its end (or `max_steps`), calling `each(sim)` after every step. Like
// `rheo run`, with fewer threads while the cores are shared (ThreadGovernor; results do not
// depend on the thread count), so a loaded machine slows a test down but does not stall it;
// `adapt_threads` false keeps the current count.
template <class Each>
std::unique_ptr<Simulation> run(const Scene& sc, Each&& each, std::int64_t max_steps = -1,
                                bool adapt_threads = true) {
  const int before = omp_get_max_threads();
  ThreadGovernor governor(before, adapt_threads);
  auto sim = make_simulation(sc);
  sim->setup();
  while (!sim->finished() && (max_steps < 0 || sim->state().step < max_steps)) {
    sim->step();
    each(*sim);
    governor.after_step();
  }
  omp_set_num_threads(before);
  return sim;
}

inline std::unique_ptr<Simulation> run(const Scene& sc, std::int64_t max_steps = -1) {
  return run(sc, [](Simulation&) {}, max_steps);
}

// Runs the scene on exactly the given OpenMP thread count, restoring the previous count after.
inline std::unique_ptr<Simulation> run_with_threads(const Scene& sc, int threads,
                                                    std::int64_t max_steps = -1) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto sim = run(sc, [](Simulation&) {}, max_steps, false);
  omp_set_num_threads(before);
  return sim;
}

}  // namespace rheo::test
