// Cell-list neighbour search and periodic halo against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "solver/neighbors.hpp"

namespace rheo {
namespace {

using PairSet = std::set<std::pair<std::int64_t, std::int64_t>>;

// Brute force over owned particles with minimum-image distances on periodic axes; pairs are
// recorded by particle id, with multiplicity folded (one image at most since L >= 2 h).
PairSet brute_force(const Particles& p, const Domain& d, double h) {
  PairSet s;
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (std::size_t j = 0; j < p.n_local; ++j) {
      if (i == j) continue;
      Vec x = p.x[i] - p.x[j];
      for (int a = 0; a < d.dim; ++a)
        if (d.periodic(a)) {
          const double L = d.hi[a] - d.lo[a];
          x[a] -= L * std::round(x[a] / L);
        }
      if (x.norm() < h) s.insert({p.id[i], p.id[j]});
    }
  return s;
}

PairSet from_list(const Particles& p, const NeighborList& n) {
  PairSet s;
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (std::size_t q = n.begin(i); q < n.end(i); ++q) {
      const auto inserted = s.insert({p.id[i], p.id[n.j(i, q)]});
      EXPECT_TRUE(inserted.second) << "duplicate neighbour";
    }
  return s;
}

void check(int dim, bool periodic, bool clustered, unsigned seed) {
  Domain d;
  d.dim = dim;
  d.lo = Vec::Zero();
  d.hi = Vec(10, 8, dim == 3 ? 9 : 0);
  for (int a = 0; a < 3; ++a) d.boundary[a] = periodic ? Boundary::periodic : Boundary::open;
  Particles p;
  p.dim = dim;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 0.4);
  const int count = dim == 2 ? 600 : 1200;
  for (int k = 0; k < count; ++k) {
    Vec x = Vec::Zero();
    for (int a = 0; a < dim; ++a) {
      x[a] = clustered ? 2.0 + 0.3 * (k % 3) * d.hi[a] + n(rng) : u(rng) * d.hi[a];
      x[a] = std::clamp(x[a], 0.0, d.hi[a] - 1e-9);
    }
    p.add(x, Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
  }
  const double h = 1.7;
  Halo halo;
  halo.build(p, d, h);
  NeighborList list;
  list.build(p, h);
  EXPECT_EQ(from_list(p, list), brute_force(p, d, h));
  // Reordering by cell keeps the pairs.
  p.reorder(NeighborList::cell_order(p, h));
  halo.build(p, d, h);
  list.build(p, h);
  EXPECT_EQ(from_list(p, list), brute_force(p, d, h));
}

// Two clusters 1e12 apart (bodies far apart, or a huge periodic domain's images): a grid of
// cells of the cutoff would need 1e23 cells; the grid's cells grow instead, and the pairs are
// still exactly those within the support.
TEST(NeighborSearch, ClustersFarApartNeedNoHugeGrid) {
  Domain d;
  d.dim = 2;
  d.lo = Vec(-1e12, -1e12, 0);
  d.hi = Vec(1e12, 1e12, 0);
  Particles p;
  p.dim = 2;
  for (int k = 0; k < 50; ++k) {
    const double far = k % 2 ? 1e12 - 10.0 : -1e12 + 1.0;
    p.add(Vec(far + 0.5 * (k % 7), far + 0.5 * (k / 7), 0), Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
  }
  const double h = 1.7;
  Halo halo;
  halo.build(p, d, h);
  NeighborList list;
  list.build(p, h);
  EXPECT_EQ(from_list(p, list), brute_force(p, d, h));
  EXPECT_FALSE(brute_force(p, d, h).empty());
  p.reorder(NeighborList::cell_order(p, h));
  list.build(p, h);
  EXPECT_EQ(from_list(p, list), brute_force(p, d, h));
}

TEST(NeighborSearch, RandomCloud2D) { check(2, false, false, 1); }
TEST(NeighborSearch, RandomCloud3D) { check(3, false, false, 2); }
TEST(NeighborSearch, ClusteredCloud2D) { check(2, false, true, 3); }
TEST(NeighborSearch, ClusteredCloud3D) { check(3, false, true, 4); }
TEST(NeighborSearch, PeriodicCloud2D) { check(2, true, false, 5); }
TEST(NeighborSearch, PeriodicCloud3D) { check(3, true, false, 6); }
TEST(NeighborSearch, PeriodicClustered3D) { check(3, true, true, 7); }

// The pairs are kept in the candidate slices, partitioned in place at each refilter. After many
// refilters of a moving cloud the lists must hold exactly the pairs within the support, in
// ascending j, and equal those of a list built at the first positions and refiltered once at
// the last: the order may depend on the positions, never on the refilter history.
TEST(NeighborList, RefiltersInPlaceKeepAscendingHistoryFreeOrder) {
  for (int dim : {2, 3}) {
    Domain d;
    d.dim = dim;
    d.hi = Vec(8, 7, dim == 3 ? 6 : 0);
    Particles p;
    p.dim = dim;
    std::mt19937_64 rng(11 + dim);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < (dim == 2 ? 400 : 900); ++k) {
      Vec x = Vec::Zero();
      for (int a = 0; a < dim; ++a) x[a] = u(rng) * d.hi[a];
      // A fixed slab at x < 4: rows deep in it are static (not refiltered), the others see
      // free particles come and go.
      p.add(x, Vec::Zero(), 1.0, 0, Phase::fluid, x[0] < 4.0 ? Motion::fixed : Motion::free);
    }
    const double h = 1.5, cutoff = 2.5;  // skin 1: no particle moves half of it below
    const Particles at_build = p;
    NeighborList moving;
    moving.build(p, cutoff, h);
    std::normal_distribution<double> step(0.0, 0.03);
    std::size_t crossings = 0;
    for (int s = 0; s < 12; ++s) {
      for (std::size_t i = 0; i < p.n_local; ++i)
        for (int a = 0; a < dim; ++a)
          if (p.motion[i] == Motion::free) p.x[i][a] += step(rng);
      const std::size_t before = moving.pairs();
      moving.compact(p, h);
      crossings += before != moving.pairs();
    }
    ASSERT_GT(crossings, 6u) << "the cloud must move pairs across the support";
    std::size_t static_rows = 0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      static_rows += moving.static_row(i);
      if (moving.static_row(i)) {
        EXPECT_EQ(p.motion[i], Motion::fixed);
      }
    }
    EXPECT_GT(static_rows, p.n_local / 40) << "some rows must be static";
    NeighborList fresh;
    fresh.build(at_build, cutoff, h);
    fresh.compact(p, h);
    EXPECT_EQ(from_list(p, moving), brute_force(p, d, h));
    ASSERT_EQ(moving.pairs(), fresh.pairs());
    for (std::size_t i = 0; i < p.n_local; ++i) {
      ASSERT_EQ(moving.begin(i), fresh.begin(i));
      ASSERT_EQ(moving.end(i), fresh.end(i));
      const std::uint32_t* js = moving.js(i);
      for (std::size_t q = moving.begin(i); q < moving.end(i); ++q) {
        EXPECT_EQ(js[q], moving.j(i, q));
        EXPECT_EQ(js[q], fresh.j(i, q)) << "particle " << i << " slot " << q;
        if (q > moving.begin(i)) {
          EXPECT_LT(js[q - 1], js[q]);
        }
      }
    }
  }
}

TEST(Halo, CopiesCarryShiftedPositionsAndFields) {
  Domain d;
  d.dim = 2;
  d.hi = Vec(10, 10, 0);
  d.boundary = {Boundary::periodic, Boundary::periodic, Boundary::open};
  Particles p;
  p.dim = 2;
  p.add(Vec(0.5, 0.5, 0), Vec(1, 2, 0), 3.0, 0, Phase::fluid, Motion::free);
  p.allocate(Field::pressure);
  p.P[0] = 7.0;
  Halo halo;
  halo.build(p, d, 1.0);
  ASSERT_EQ(halo.size(), 3u);  // images across x, y and the corner
  for (std::size_t g = p.n_local; g < p.size(); ++g) {
    EXPECT_EQ(p.P[g], 7.0);
    EXPECT_EQ(p.m[g], 3.0);
  }
  p.P[0] = 9.0;
  p.x[0] = Vec(0.25, 0.5, 0);
  halo.refresh(p);
  for (std::size_t g = p.n_local; g < p.size(); ++g) {
    EXPECT_EQ(p.P[g], 9.0);
    const Vec s = p.x[g] - p.x[0];
    EXPECT_NEAR(std::abs(s[0]) + std::abs(s[1]), s[0] != 0 && s[1] != 0 ? 20.0 : 10.0, 1e-12);
  }
}

}  // namespace
}  // namespace rheo
