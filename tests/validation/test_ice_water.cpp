// An ice block melting in a water bath (configs/ice_in_water.yaml), with water's density maximum
// at 3.98 C (rho / rho0 = 1 - 8e-6 (T - 3.98)^2): water at 0 C is as light as water at about
// 8 C, so the melt water sinks in a bath at 10 C and rises in one at 2 C. A law without the
// maximum (rho falling with T everywhere) would make it sink in both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

struct MeltFlow {
  double melt_vy = 0.0;   // mean vertical velocity of the former ice particles now fluid
  double cold_vy = 0.0;   // mean vertical velocity of the water below 1 C
  double fastest = 0.0;   // largest speed of any particle over the run
  long melt_samples = 0, cold_samples = 0;
  double melted = 0.0;    // ice mass fraction melted at the end
};

// Runs the bath at T_w to t_end; samples every 100 steps from t = 0.25 on.
MeltFlow bath(double t_w, double t_end) {
  const std::string t = std::to_string(t_w);
  const Scene sc = load_scene(test::config("ice_in_water.yaml"),
                              {"bodies.0.temperature=" + t, "bodies.2.temperature=" + t,
                               "time.end_time=" + std::to_string(t_end)});
  std::unordered_set<std::uint64_t> ice;
  std::size_t ice_count = 0;
  MeltFlow f;
  double melt_sum = 0.0, cold_sum = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    const Particles& p = s.state().p;
    if (ice.empty())
      for (std::size_t i = 0; i < p.n_local; ++i)
        if (p.motion[i] == Motion::anchored) ice.insert(p.id[i]);
    ice_count = ice.size();
    for (std::size_t i = 0; i < p.n_local; ++i) f.fastest = std::max(f.fastest, p.v[i].norm());
    if (s.state().time < 0.25 || s.state().step % 100 != 0) return;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] != Phase::fluid || p.material[i] != 0) continue;
      if (ice.count(p.id[i])) {
        melt_sum += p.v[i][1];
        ++f.melt_samples;
      }
      if (p.T[i] < 1.0) {
        cold_sum += p.v[i][1];
        ++f.cold_samples;
      }
    }
  });
  const Particles& p = sim->state().p;
  std::size_t melted = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) melted += ice.count(p.id[i]) && p.phase[i] == Phase::fluid;
  f.melted = static_cast<double>(melted) / static_cast<double>(ice_count);
  f.melt_vy = f.melt_samples ? melt_sum / static_cast<double>(f.melt_samples) : 0.0;
  f.cold_vy = f.cold_samples ? cold_sum / static_cast<double>(f.cold_samples) : 0.0;
  std::printf("ice in water at %g C: melted %.0f %%; melt water mean v_y %+.4f (%ld samples), water below 1 C %+.4f "
              "(%ld samples); fastest %.4f\n",
              t_w, 100 * f.melted, f.melt_vy, f.melt_samples, f.cold_vy, f.cold_samples, f.fastest);
  return f;
}

TEST(IceWaterValidation, MeltWaterSinksInAWarmBathAndRisesInACold) {
  const MeltFlow warm = bath(10.0, 2.0), cold = bath(2.0, 2.0);
  // Warm bath: the ice melts through and its water goes down, at a sizeable share of the flow.
  EXPECT_GT(warm.melted, 0.9);
  ASSERT_GT(warm.melt_samples, 100);
  EXPECT_LT(warm.melt_vy, -0.15 * warm.fastest);
  // Cold bath: the melt water, and the water the ice has chilled below 1 C, go up.
  ASSERT_GT(cold.melt_samples, 20);
  ASSERT_GT(cold.cold_samples, 1000);
  EXPECT_GT(cold.melt_vy, 0.1 * cold.fastest);
  EXPECT_GT(cold.cold_vy, 0.3 * cold.fastest);
}

// The main scene (configs/melt.yaml): the block in a 10 C bath over a floor held at -10 C, with
// and without buoyancy, to t = 3. With it the melt water sinks below the block, cold water
// collects on the floor and the block melts faster; without it nothing moves. The floor freezes
// water into an anchored crust in both.
struct MainScene {
  double melted = 0.0;    // share of the block's particles fluid at the end
  double plume_vy = 0.0;  // mean v_y of the fluid below the block (|x - 0.6| < 0.1, 0.3 < y < 0.7)
  double low_T = 0.0;     // mean T of the fluid below y = 0.4 at the end
  double fastest = 0.0;   // largest fluid speed at the end
  std::size_t crust = 0;  // particles that were water and are anchored solid at the end
};

MainScene main_scene(bool buoyancy) {
  std::vector<std::string> sets = {"time.end_time=3"};
  if (!buoyancy) sets.push_back("!effects.buoyancy");
  // The block's and the water's particles, from the first step (nothing has changed phase yet).
  std::unordered_set<std::int64_t> block, water;
  auto sim = test::run(load_scene(test::config("melt.yaml"), sets), [&](Simulation& s) {
    if (!block.empty()) return;
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.motion[i] == Motion::anchored && p.x[i][1] > 0.5) block.insert(p.id[i]);
      if (p.phase[i] == Phase::fluid) water.insert(p.id[i]);
    }
  });
  const Particles& p = sim->state().p;
  MainScene m;
  double vy = 0.0, t_low = 0.0;
  int n_plume = 0, n_low = 0, ice_fluid = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] == Phase::fluid) {
      ice_fluid += block.count(p.id[i]) > 0;
      m.fastest = std::max(m.fastest, p.v[i].norm());
      if (std::abs(p.x[i][0] - 0.6) < 0.1 && p.x[i][1] > 0.3 && p.x[i][1] < 0.7) vy += p.v[i][1], ++n_plume;
      if (p.x[i][1] < 0.4) t_low += p.T[i], ++n_low;
    } else if (water.count(p.id[i]) && p.motion[i] == Motion::anchored) {
      ++m.crust;
    }
  }
  EXPECT_EQ(block.size(), 100u);
  m.melted = static_cast<double>(ice_fluid) / static_cast<double>(block.size());
  m.plume_vy = vy / std::max(n_plume, 1);
  m.low_T = t_low / std::max(n_low, 1);
  std::printf("main scene %s buoyancy, t = 3: block melted %.0f %%, fluid below it v_y %+.4f, fluid below y = 0.4 "
              "at %.2f C, fastest %.4f, crust %zu particles\n",
              buoyancy ? "with" : "without", 100 * m.melted, m.plume_vy, m.low_T, m.fastest, m.crust);
  return m;
}

TEST(IceWaterValidation, MainSceneMeltWaterSinksAndFillsTheBathFromBelow) {
  const MainScene with = main_scene(true), without = main_scene(false);
  EXPECT_LT(with.plume_vy, -0.3 * with.fastest);  // the plume is the flow
  EXPECT_LT(without.fastest, 1e-3);               // conduction alone moves nothing
  EXPECT_GT(with.melted, without.melted + 0.05);
  EXPECT_LT(with.low_T, without.low_T - 0.3);     // cold water has collected at the bottom
  EXPECT_GT(without.crust, 100u);                 // the floor freezes the water above it
  EXPECT_GT(with.crust, 100u);
}

}  // namespace
}  // namespace rheo
