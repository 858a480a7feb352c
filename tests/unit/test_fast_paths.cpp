// The bulk fast paths of the pair passes (force, continuity, gradients: a second copy of each
// pair loop for particles whose neighbours are all fluid of their own material) give the same
// results as the general loops, bit for bit, on every class of shipped scene and every variant
// of the passes: both diffusion forms, both density updates, shifting, plain and RK0/RK1/RK2
// kernels. numerics.bulk_fast_path: false forces the general loops everywhere.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

struct Case {
  const char* scene;
  std::vector<std::string> overrides;
};

// Every field a step advances or derives, compared by their bits.
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_runs(const Case& c, int steps) {
  std::vector<std::string> fast = c.overrides, general = c.overrides;
  fast.push_back("time.steps=" + std::to_string(steps));
  general.push_back("time.steps=" + std::to_string(steps));
  general.push_back("numerics.bulk_fast_path=false");
  std::string what = c.scene;
  for (const auto& o : c.overrides) what += " " + o;
  auto a = test::run(load_scene(test::config(c.scene), fast));
  auto b = test::run(load_scene(test::config(c.scene), general));
  const Particles &p = a->state().p, &q = b->state().p;
  ASSERT_EQ(p.n_local, q.n_local) << what;
  EXPECT_TRUE(same_bits(p.x, q.x)) << what << ": positions differ";
  EXPECT_TRUE(same_bits(p.v, q.v)) << what << ": velocities differ";
  EXPECT_TRUE(same_bits(p.rho, q.rho)) << what << ": densities differ";
  EXPECT_TRUE(same_bits(p.grad_rho, q.grad_rho)) << what << ": density gradients differ";
  EXPECT_TRUE(same_bits(p.grad_v, q.grad_v)) << what << ": velocity gradients differ";
  EXPECT_TRUE(same_bits(p.e, q.e)) << what << ": energies differ";
  const Diagnostics da = a->diagnostics(), db = b->diagnostics();
  ASSERT_EQ(da.size(), db.size());
  for (std::size_t k = 0; k < da.size(); ++k) EXPECT_EQ(da[k].second, db[k].second) << what << ": " << da[k].first;
  // The fast path must have been taken at all: some bulk particle in the first run.
  std::size_t bulk = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) bulk += a->state().uniform_fluid(i);
  EXPECT_GT(bulk, 0u) << what << ": no particle took the fast path";
}

TEST(FastPaths, DamBreakBothDiffusionFormsAndUpdates) {
  for (const Case& c : std::vector<Case>{{"dam_break.yaml", {}},
                                         {"dam_break.yaml", {"effects.continuity.form=fluctuation"}},
                                         {"dam_break.yaml", {"effects.continuity.update=split"}},
                                         {"dam_break.yaml", {"effects.artificial_viscosity={coefficient: 0.02}"}}})
    expect_same_runs(c, 60);
}

TEST(FastPaths, TaylorGreenKernelsAndShifting) {
  for (const Case& c : std::vector<Case>{{"taylor_green.yaml", {}},  // RK1 with shifting
                                         {"taylor_green.yaml", {"kernel.type=rk0"}},
                                         {"taylor_green.yaml", {"kernel.type=rk2"}},
                                         {"taylor_green.yaml", {"kernel.type=quintic", "effects.continuity.form=fluctuation"}},
                                         {"taylor_green.yaml", {"kernel.type=quintic", "!effects.shifting"}},
                                         {"taylor_green.yaml", {"effects.continuity.update=split"}}})
    expect_same_runs(c, 30);
}

TEST(FastPaths, PoiseuilleIceCubesMelt) {
  for (const Case& c : std::vector<Case>{{"poiseuille.yaml", {}}, {"ice_cubes.yaml", {}}, {"ice_drop.yaml", {}}, {"melt.yaml", {"!time.end_time"}}})
    expect_same_runs(c, 40);
}

}  // namespace
}  // namespace rheo
