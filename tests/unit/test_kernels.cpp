// Kernels and reproducing-kernel corrections (MODEL.md section 1).
#include <gtest/gtest.h>

#include <random>

#include "solver/kernels.hpp"
#include "physics/rk.hpp"
#include "solver/neighbors.hpp"

namespace rheo {
namespace {

struct KernelCase {
  KernelBase base;
  int dim;
  const char* name;
};

class KernelTest : public ::testing::TestWithParam<KernelCase> {};

// Lattice points with spacing dx covering the support around the origin.
template <class F>
void for_lattice(int dim, double h, double dx, F&& f) {
  const int n = static_cast<int>(std::ceil(h / dx)) + 1;
  for (int k = (dim == 3 ? -n : 0); k <= (dim == 3 ? n : 0); ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) f(Vec(i * dx, j * dx, k * dx));
}

TEST_P(KernelTest, IntegratesToOne) {
  const auto c = GetParam();
  const double h = 1.3;
  const Kernel k(c.base, c.dim, h);
  const double dx = h / 40.0;
  double sum = 0.0;
  for_lattice(c.dim, h, dx, [&](const Vec& x) { sum += k.W(x.norm()); });
  sum *= std::pow(dx, c.dim);
  EXPECT_NEAR(sum, 1.0, 1e-3) << c.name;
}

TEST_P(KernelTest, NonNegativeAndZeroAtSupport) {
  const auto c = GetParam();
  const Kernel k(c.base, c.dim, 2.0);
  for (int s = 0; s <= 1000; ++s) EXPECT_GE(k.W(2.0 * s / 1000.0), 0.0);
  EXPECT_EQ(k.W(2.0), 0.0);
  EXPECT_EQ(k.W(2.5), 0.0);
  EXPECT_NEAR(k.W(2.0 * (1.0 - 1e-6)), 0.0, 1e-20);
  EXPECT_GT(k.W0(), k.W(0.5));
}

TEST_P(KernelTest, DerivativeMatchesFiniteDifference) {
  const auto c = GetParam();
  const double h = 3.0;
  const Kernel k(c.base, c.dim, h);
  for (int s = 1; s < 300; ++s) {
    const double r = h * s / 300.0;
    const double e = 1e-6;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dWdr(r), fd, 1e-6 * std::abs(k.dWdr(h / 3.0))) << c.name << " r = " << r;
  }
  EXPECT_LE(k.dWdr(h * 0.5), 0.0);
}

TEST_P(KernelTest, GradientSumsVanishAndFirstMomentIsIdentityInBulk) {
  const auto c = GetParam();
  const double h = 3.0, dx = 0.25;  // h = 12 dx, a fine lattice
  const Kernel k(c.base, c.dim, h);
  Vec sum = Vec::Zero();
  Mat moment = Mat::Zero();
  const double V = std::pow(dx, c.dim);
  for_lattice(c.dim, h, dx, [&](const Vec& xj) {
    const Vec xij = -xj;  // particle i at the origin
    const double r = xij.norm();
    if (r == 0.0 || r >= h) return;
    const Vec g = (k.dWdr(r) / r) * xij;
    sum += V * g;
    moment += V * (xj * g.transpose());  // sum_j V_j (x_j - x_i) grad W_ij = I
  });
  EXPECT_LT(sum.norm(), 1e-12) << c.name;
  for (int a = 0; a < c.dim; ++a) {
    EXPECT_NEAR(moment(a, a), 1.0, 1e-3) << c.name;
    for (int b = 0; b < c.dim; ++b)
      if (a != b) {
        EXPECT_NEAR(moment(a, b), 0.0, 1e-12);
      }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Values(KernelCase{KernelBase::quintic, 2, "quintic2d"},
                                           KernelCase{KernelBase::quintic, 3, "quintic3d"},
                                           KernelCase{KernelBase::wendland_c4, 2, "wendland2d"},
                                           KernelCase{KernelBase::wendland_c4, 3, "wendland3d"}),
                         [](const ::testing::TestParamInfo<KernelCase>& c) { return std::string(c.param.name); });

// ---- reproducing kernels -------------------------------------------------------------------

struct Cloud {
  Particles p;
  NeighborList nbr;
  Kernel k;
  std::vector<double> V;
  std::size_t centre = 0;
};

// Jittered square/cubic lattice of spacing 1 with jitter 0.3; the particle nearest the centre
// is the one tested.
Cloud jittered_cloud(int dim, int order, double h = 3.0) {
  Cloud c;
  c.p.dim = dim;
  c.k = Kernel(KernelBase::quintic, dim, h);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const int n = 9;
  double best = 1e300;
  for (int z = 0; z < (dim == 3 ? n : 1); ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        Vec pos(x + u(rng), y + u(rng), dim == 3 ? z + u(rng) : 0.0);
        c.p.add(pos, Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
        const double d = (pos - Vec(4, 4, dim == 3 ? 4 : 0)).norm();
        if (d < best) { best = d; c.centre = c.p.n_local - 1; }
      }
  c.p.allocate(Field::rk);
  c.nbr.build(c.p, h);
  c.V.assign(c.p.size(), 1.0);
  for (std::size_t i = 0; i < c.V.size(); ++i) c.V[i] = 0.8 + 0.4 * std::sin(double(i));  // uneven volumes
  RKSettings s;
  s.order = order;
  s.z_min = 0;
  EXPECT_EQ(compute_rk_coefficients(c.p, c.V, c.nbr, c.k, s), 0u);
  return c;
}

template <class F>
Vec rk_gradient(const Cloud& c, int order, F&& f) {
  const KernelGradient grad(c.k, order, &c.p.rk, &c.p.rk_fallback);
  const std::size_t i = c.centre;
  Vec g = Vec::Zero();
  for (std::size_t q = c.nbr.begin(i); q < c.nbr.end(i); ++q) {
    const std::size_t j = c.nbr.j(i, q);
    const Vec xij = c.p.x[i] - c.p.x[j];
    g += c.V[j] * (f(c.p.x[j]) - f(c.p.x[i])) * grad(i, xij, xij.norm());
  }
  return g;
}

class RKTest : public ::testing::TestWithParam<int> {};

TEST_P(RKTest, RK1ReproducesLinearGradients) {
  const int dim = GetParam();
  const Cloud c = jittered_cloud(dim, 1);
  const Vec b(0.7, -1.3, dim == 3 ? 2.1 : 0.0);
  const Vec g = rk_gradient(c, 1, [&](const Vec& x) { return 5.0 + b.dot(x); });
  EXPECT_LT((g - b).norm(), 1e-10) << g.transpose();
  // The plain kernel on the same cloud is visibly wrong, so the check above has teeth.
  const KernelGradient plain(c.k, -1, nullptr, nullptr);
  Vec gp = Vec::Zero();
  for (std::size_t q = c.nbr.begin(c.centre); q < c.nbr.end(c.centre); ++q) {
    const std::size_t j = c.nbr.j(c.centre, q);
    const Vec xij = c.p.x[c.centre] - c.p.x[j];
    gp += c.V[j] * b.dot(c.p.x[j] - c.p.x[c.centre]) * plain(c.centre, xij, xij.norm());
  }
  EXPECT_GT((gp - b).norm(), 1e-2);
}

TEST_P(RKTest, RK2ReproducesQuadraticGradients) {
  const int dim = GetParam();
  const Cloud c = jittered_cloud(dim, 2);
  auto f = [&](const Vec& x) {
    return 1.0 + 0.5 * x[0] - x[1] + 0.3 * x[0] * x[0] + 0.7 * x[0] * x[1] - 0.2 * x[1] * x[1] +
           (dim == 3 ? 0.4 * x[2] * x[2] - 0.6 * x[1] * x[2] + 0.1 * x[2] : 0.0);
  };
  const Vec& xi = c.p.x[c.centre];
  Vec exact(0.5 + 0.6 * xi[0] + 0.7 * xi[1], -1.0 + 0.7 * xi[0] - 0.4 * xi[1], 0.0);
  if (dim == 3) {
    exact[1] += -0.6 * xi[2];
    exact[2] = 0.8 * xi[2] - 0.6 * xi[1] + 0.1;
  }
  const Vec g = rk_gradient(c, 2, f);
  EXPECT_LT((g - exact).norm(), 1e-10 * exact.norm()) << g.transpose() << " vs " << exact.transpose();
  // RK1 is exact only to first order here.
  const Cloud c1 = jittered_cloud(dim, 1);
  const Vec g1 = rk_gradient(c1, 1, f);
  EXPECT_GT((g1 - exact).norm(), 1e-6);
}

TEST_P(RKTest, RK0GradientOfConstantVanishes) {
  const int dim = GetParam();
  const Cloud c = jittered_cloud(dim, 0);
  const KernelGradient grad(c.k, 0, &c.p.rk, &c.p.rk_fallback);
  Vec sum = Vec::Zero();
  for (std::size_t q = c.nbr.begin(c.centre); q < c.nbr.end(c.centre); ++q) {
    const std::size_t j = c.nbr.j(c.centre, q);
    const Vec xij = c.p.x[c.centre] - c.p.x[j];
    sum += c.V[j] * grad(c.centre, xij, xij.norm());
  }
  // The Shepard kernel W~ = W / S is a partition of unity, so its gradients sum to zero once the
  // particle's own term V_i grad W~_ii = -V_i W(0) Gamma_i / S_i^2 is added.
  const auto& coeff = c.p.rk[c.centre].c;
  const double inv_s = coeff(0, 0);
  Vec gamma = Vec::Zero();
  for (int a = 0; a < dim; ++a) gamma[a] = coeff(1 + a, 1);
  const Vec self = -c.V[c.centre] * c.k.W0() * inv_s * inv_s * gamma;
  EXPECT_GT(sum.norm(), 1e-3);
  EXPECT_LT((sum + self).norm(), 1e-12);
  // And it sums to one: S_i = sum_j V_j W_ij with the self term.
  double S = c.V[c.centre] * c.k.W0();
  for (std::size_t q = c.nbr.begin(c.centre); q < c.nbr.end(c.centre); ++q) {
    const std::size_t j = c.nbr.j(c.centre, q);
    S += c.V[j] * c.k.W((c.p.x[c.centre] - c.p.x[j]).norm());
  }
  EXPECT_NEAR(S * inv_s, 1.0, 1e-14);
}

TEST_P(RKTest, FewNeighboursFallBackToPlainKernel) {
  const int dim = GetParam();
  Cloud c = jittered_cloud(dim, 1);
  RKSettings s;
  s.order = 1;
  s.z_min = 10000;  // nobody has that many
  EXPECT_EQ(compute_rk_coefficients(c.p, c.V, c.nbr, c.k, s), c.p.n_local);
  const KernelGradient grad(c.k, 1, &c.p.rk, &c.p.rk_fallback);
  const Vec xij(0.9, 0.4, 0.0);
  EXPECT_LT((grad(c.centre, xij, xij.norm()) - grad.plain(xij, xij.norm())).norm(), 1e-15);
}

// Particles on a line (a plane in 3D): the moment matrix is singular (no spread across it), so
// no coefficients can be trusted and every particle falls back; one particle lifted off the line
// by a little makes the matrices of its neighbours merely ill-conditioned, which the condition
// bound (RKSettings::min_rcond) must catch as well, while a well-spread cloud passes.
TEST_P(RKTest, DegenerateNeighbourhoodsFallBack) {
  const int dim = GetParam();
  for (int order : {1, 2}) {
    for (double lift : {0.0, 1e-7}) {
      Particles p;
      p.dim = dim;
      const Kernel k(KernelBase::quintic, dim, 3.0);
      for (int y = 0; y < (dim == 3 ? 7 : 1); ++y)
        for (int x = 0; x < 7; ++x) p.add(Vec(x, dim == 3 ? y : 0.0, 0.0), Vec::Zero(), 1.0, 0, Phase::fluid, Motion::free);
      p.x[3][dim - 1] += lift;
      p.allocate(Field::rk);
      NeighborList nbr;
      nbr.build(p, 3.0);
      const std::vector<double> V(p.size(), 1.0);
      RKSettings s;
      s.order = order;
      s.z_min = 0;
      EXPECT_EQ(compute_rk_coefficients(p, V, nbr, k, s), p.n_local) << "order " << order << ", lift " << lift;
    }
  }
  RKSettings s;
  s.order = 1;
  s.min_rcond = 1e-3;  // the jittered lattice's matrices are far better conditioned than that
  Cloud c = jittered_cloud(dim, 1);
  EXPECT_EQ(compute_rk_coefficients(c.p, c.V, c.nbr, c.k, s), 0u);
}

INSTANTIATE_TEST_SUITE_P(Dims, RKTest, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& c) { return std::to_string(c.param) + "d"; });

}  // namespace
}  // namespace rheo
