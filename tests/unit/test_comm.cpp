// Exact sums (what makes thermo.csv independent of the rank and thread counts) and the pair
// order by particle id (what makes every per-particle sum independent of storage).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "solver/comm.hpp"
#include "solver/neighbors.hpp"

namespace rheo {
namespace {

double exact(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s += x;
  return s.value();
}

TEST(ExactSum, CancellationThatPlainSumsLose) {
  EXPECT_EQ(exact({1e100, 1.0, -1e100}), 1.0);
  EXPECT_EQ(exact({1e100, 1.0, -1e100, 1e-300}), 1.0);  // 1 + 1e-300 rounds to 1
  // 0.1 + 0.2 - 0.3 of the doubles themselves, exactly (a plain sum gives 5.55e-17).
  EXPECT_EQ(exact({0.1, 0.2, -0.3}), 2.7755575615628914e-17);
  EXPECT_EQ(exact({-0.3, 0.2, 0.1}), 2.7755575615628914e-17);
  EXPECT_EQ(exact({}), 0.0);
  EXPECT_EQ(exact({-2.5}), -2.5);
  EXPECT_EQ(exact({std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::denorm_min()}),
            2.0 * std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(exact({std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 3.0}), 3.0);
}

TEST(ExactSum, SameBitsForAnyOrderAndAnySplit) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(20000);
  for (auto& x : v) x = u(rng) * std::pow(10.0, static_cast<int>(u(rng) * 12));
  const double first = exact(v);
  long double reference = 0.0L;  // 64-bit mantissa: close, not exact
  for (double x : v) reference += x;
  EXPECT_NEAR(first, static_cast<double>(reference), 1e-9 * std::abs(first) + 1e-3);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    EXPECT_EQ(exact(v), first);
    // As ranks would: partial sums of uneven pieces, merged, and through the canonical digits.
    ExactSum a, b, c;
    for (std::size_t k = 0; k < v.size(); ++k) (k % 7 == 0 ? a : k % 3 == 0 ? b : c) += v[k];
    auto digits = a.canonical();
    const auto db = b.canonical(), dc = c.canonical();
    for (std::size_t k = 0; k < digits.size(); ++k) digits[k] += db[k] + dc[k];
    EXPECT_EQ(ExactSum::from(digits).value(), first);
    a.merge(b);
    a.merge(c);
    EXPECT_EQ(a.value(), first);
  }
  // A plain sum is not order-independent on these values (else the test above shows nothing).
  double plain1 = 0.0, plain2 = 0.0;
  for (double x : v) plain1 += x;
  std::reverse(v.begin(), v.end());
  for (double x : v) plain2 += x;
  EXPECT_NE(plain1, plain2);
}

TEST(ExactSum, InfinitiesAndNaN) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(exact({1.0, inf}), inf);
  EXPECT_EQ(exact({1.0, -inf}), -inf);
  EXPECT_TRUE(std::isnan(exact({inf, -inf})));
  EXPECT_TRUE(std::isnan(exact({1.0, std::numeric_limits<double>::quiet_NaN()})));
}

TEST(ExactSum, ManyTermsCarry) {
  // A term whose middle digit gets 2^33 per addition (the most) would overflow it after 2^30
  // additions without the carries: 2^30 + 5 of them.
  const double x = std::ldexp(std::ldexp(1.0, 53) - 1.0, 13);
  ExactSum s;
  const std::int64_t n = (std::int64_t{1} << 30) + 5;
  for (std::int64_t k = 0; k < n; ++k) s.add(x);
  EXPECT_NEAR(s.value(), x * static_cast<double>(n), 1e-15 * x * static_cast<double>(n));
  EXPECT_GT(s.value(), 0.0);
}

// The pairs of every particle come in ascending id whatever the storage order: the same
// particles stored in two orders give the same neighbour ids in the same order.
TEST(NeighborOrder, PairsInIdOrderForAnyStorage) {
  Domain d;
  d.dim = 2;
  d.hi = Vec(12, 12, 0);
  d.boundary = {Boundary::periodic, Boundary::periodic, Boundary::open};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 12.0);
  Particles a;
  a.dim = 2;
  for (int k = 0; k < 300; ++k) a.add(Vec(u(rng), u(rng), 0), Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
  Particles b = a;
  std::vector<std::size_t> order(b.n_local);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), rng);
  b.reorder(order);
  auto ids = [&](Particles& p) {
    Halo halo;
    halo.build(p, d, 2.0);
    NeighborList list;
    list.set_order(halo.order_keys(p));
    list.build(p, 2.0);
    std::vector<std::vector<std::int64_t>> out(p.n_local);
    for (std::size_t i = 0; i < p.n_local; ++i) {
      auto& row = out[static_cast<std::size_t>(p.id[i])];
      for (std::size_t q = list.begin(i); q < list.end(i); ++q) row.push_back(p.id[list.j(i, q)]);
    }
    return out;
  };
  const auto ra = ids(a), rb = ids(b);
  EXPECT_EQ(ra, rb);
  std::size_t pairs = 0;
  for (const auto& row : ra) pairs += row.size();
  EXPECT_GT(pairs, 1000u);
}

}  // namespace
}  // namespace rheo
