// Google Benchmark of the neighbour build and of every stage of a step, on the reference scenes
// (docs/performance.md; run by postprocess/benchmark.py, or by hand:
//   build/tests/rheo_bench --benchmark_filter=dam_break --benchmark_repetitions=3).
//
// Each scene is set up and run for a few steps so that the state is a real one (densities,
// pressures, surface classes, bonds), then each stage hook of each effect is called on that
// state again and again. Force hooks add into the accelerations and rates, which is harmless
// here: nothing integrates them. Rates are reported per particle (items_per_second: particles
// processed per second by that stage) and, for pair loops, per neighbour-list entry (pairs/s).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <memory>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "io/setup.hpp"

namespace {

using namespace rheo;

std::string config(const std::string& name) { return std::string(RHEO_SOURCE_DIR) + "/configs/" + name + ".yaml"; }

struct Prepared {
  std::unique_ptr<Simulation> sim;
  double pairs_per_particle = 0.0;
};

// A scene after `warm` steps (shared by the benchmarks of that scene).
Prepared& prepared(const std::string& scene) {
  static std::vector<std::pair<std::string, std::unique_ptr<Prepared>>> cache;
  for (auto& [name, p] : cache)
    if (name == scene) return *p;
  auto prep = std::make_unique<Prepared>();
  prep->sim = make_simulation(load_scene(config(scene.substr(0, scene.find('#')))));
  prep->sim->setup();
  for (int k = 0; k < 20; ++k) prep->sim->step();
  const State& st = prep->sim->state();
  prep->pairs_per_particle = static_cast<double>(st.neighbors.pairs()) / static_cast<double>(st.p.n_local);
  cache.emplace_back(scene, std::move(prep));
  return *cache.back().second;
}

void report(benchmark::State& bs, const Prepared& prep, bool pair_loop) {
  const double n = static_cast<double>(prep.sim->state().p.n_local);
  bs.SetItemsProcessed(static_cast<std::int64_t>(bs.iterations()) * static_cast<std::int64_t>(n));
  bs.counters["particles"] = n;
  if (pair_loop)
    bs.counters["pairs/s"] = benchmark::Counter(n * prep.pairs_per_particle, benchmark::Counter::kIsIterationInvariantRate);
  bs.counters["threads"] = omp_get_max_threads();
}

void neighbor_build(benchmark::State& bs, const std::string& scene) {
  Prepared& prep = prepared(scene);
  State& st = prep.sim->state();
  const double h = st.kernel.support(), cutoff = 1.15 * h;
  for (auto _ : bs) {
    st.halo.build(st.p, st.domain, cutoff);
    st.neighbors.build(st.p, cutoff, h, prep.sim->kernel_factors());
  }
  report(bs, prep, true);
}

void neighbor_refilter(benchmark::State& bs, const std::string& scene) {
  Prepared& prep = prepared(scene);
  State& st = prep.sim->state();
  const double h = st.kernel.support();
  // With the kernel values, as in a step (the stage benchmarks after it read them).
  const auto values = prep.sim->kernel_factors();
  for (auto _ : bs) st.neighbors.compact(st.p, h, values);
  report(bs, prep, true);
}

void whole_step(benchmark::State& bs, const std::string& scene) {
  // Its own copy of the scene: the stage benchmarks leave garbage accelerations behind.
  Prepared& prep = prepared(scene + "#step");
  for (auto _ : bs) prep.sim->step();
  report(bs, prep, true);
}

void stage(benchmark::State& bs, const std::string& scene, std::size_t effect, unsigned which) {
  Prepared& prep = prepared(scene);
  Effect& e = *prep.sim->effects()[effect];
  State& st = prep.sim->state();
  for (auto _ : bs) {
    if (which == kPreDrift) e.pre_drift(st);
    else if (which == kPreForce) e.pre_force(st);
    else e.force(st);
    benchmark::ClobberMemory();
  }
  report(bs, prep, e.needs_neighbors());
}

// The scenes of configs/ whose counterparts the reference implementation publishes figures for
// (dam break, Taylor-Green with RK1, ice cubes with heat, phase change and bonds), and the 3D
// dam break.
const char* const kScenes[] = {"dam_break", "taylor_green", "ice_cubes", "dam_break_3d"};

void register_all() {
  for (const char* scene : kScenes) {
    const std::string s = scene;
    benchmark::RegisterBenchmark((s + "/neighbors/build").c_str(), neighbor_build, s)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((s + "/neighbors/refilter").c_str(), neighbor_refilter, s)->Unit(benchmark::kMicrosecond);
    Prepared& prep = prepared(s);
    const auto& effects = prep.sim->effects();
    for (std::size_t k = 0; k < effects.size(); ++k) {
      const unsigned stages = effects[k]->stages();
      // Post-drift hooks move particles (shifting): left out, their cost is in the whole step.
      for (unsigned which : {unsigned{kPreDrift}, unsigned{kPreForce}, unsigned{kForce}}) {
        if (!(stages & which)) continue;
        const char* tag = which == kPreDrift ? "pre_drift" : which == kPreForce ? "pre_force" : "force";
        benchmark::RegisterBenchmark((s + "/" + effects[k]->name() + "/" + tag).c_str(), stage, s, k, which)
            ->Unit(benchmark::kMicrosecond);
      }
    }
    benchmark::RegisterBenchmark((s + "/whole_step").c_str(), whole_step, s)->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
