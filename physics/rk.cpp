#include "physics/rk.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/LU>

#include "solver/neighbors.hpp"

namespace rheo {

namespace {

// Inverse of the symmetric moment matrix m, or false where m is not positive definite or its
// reciprocal condition number in the 1-norm, 1 / (||m|| ||m^-1||), is below min_rcond.
// Cholesky decides definiteness (a zero pivot fails: a neighbourhood without spread along some
// basis direction); the inverse is the closed-form cofactor one for RK1 (3 x 3 in 2D, 4 x 4 in
// 3D) and the Cholesky solve for RK2, and the condition number is the exact one from it.
// Eigen's LDLT with its rcond estimate took three quarters of the RK1 moment pass (about
// 300 ns a particle), and accepted singular RK2 matrices: its solve treats a zero pivot as a
// pseudo-inverse, and the estimate built on that solve passed (particles on a line).
template <int NB>
bool invert_moments(const Eigen::Matrix<double, NB, NB>& m, double min_rcond,
                    Eigen::Matrix<double, NB, NB>& inv) {
  using M = Eigen::Matrix<double, NB, NB>;
  const Eigen::LLT<M> llt(m);
  if (llt.info() != Eigen::Success) return false;
  if constexpr (NB <= 4) inv = m.inverse();
  else inv = llt.solve(M::Identity());
  const double norm = m.cwiseAbs().colwise().sum().maxCoeff();
  const double inv_norm = inv.cwiseAbs().colwise().sum().maxCoeff();
  return std::isfinite(inv_norm) && norm * inv_norm * min_rcond <= 1.0;
}

template <int D, int NB>
bool moment_inverse(const Particles& p, const std::vector<double>& volume, const NeighborList& nbr,
                    const Kernel& k, const RKSettings& s, std::size_t i, Eigen::Matrix<double, 4, 10>& c) {
  using V = VecD<D>;
  using M = Eigen::Matrix<double, NB, NB>;
  const double inv_h = 1.0 / k.support();
  const auto kv = KernelGradient::plain_kernel(k, nbr);  // the list's stored W, or computed
  M m = M::Zero();
  // Self term: xi = 0, H = (1, 0, ...).
  m(0, 0) = volume[i] * k.W0();
  const V xi = head<D>(p.x[i]);
  if constexpr (NB == 1 + D) {
    // RK1: M = sum w [1, s; s, s s^T] over s = x_ij / h, summed in named locals (the generic
    // loop below kept the matrix in memory, a store and load per pair and entry).
    double w0 = 0.0;
    V w1 = V::Zero();
    MatD<D> w2 = MatD<D>::Zero();
    for (std::size_t q = nbr.begin(i); q < nbr.end(i); ++q) {
      const std::uint32_t j = nbr.j(i, q);
      const V xij = xi - head<D>(p.x[j]);
      const double w = volume[j] * kv.value(q, xij.squaredNorm());
      const V sc = xij * inv_h;
      w0 += w;
      w1 += w * sc;
      w2 += (w * sc) * sc.transpose();
    }
    m(0, 0) += w0;
    m.template block<1, D>(0, 1) = w1.transpose();
    m.template block<D, D>(1, 1) = w2;
  } else {
    double H[NB];
    for (std::size_t q = nbr.begin(i); q < nbr.end(i); ++q) {
      const std::uint32_t j = nbr.j(i, q);
      const V xij = xi - head<D>(p.x[j]);
      const double w = volume[j] * kv.value(q, xij.squaredNorm());
      rk_basis<D>(2, V(xij * inv_h), H);
      for (int a = 0; a < NB; ++a)
        for (int b = a; b < NB; ++b) m(a, b) += w * H[a] * H[b];
    }
  }
  for (int a = 0; a < NB; ++a)
    for (int b = 0; b < a; ++b) m(a, b) = m(b, a);
  M inv;
  if (!invert_moments<NB>(m, s.min_rcond, inv)) return false;
  for (int row = 0; row <= D; ++row)
    for (int col = 0; col < NB; ++col) c(row, col) = inv(row, col);
  return true;
}

template <int D>
std::size_t rk_coefficients(Particles& p, const std::vector<double>& volume, const NeighborList& nbr,
                            const Kernel& k, const RKSettings& s) {
  using V = VecD<D>;
  const auto n = static_cast<std::ptrdiff_t>(p.n_local);
  std::size_t fallbacks = 0;
  const auto kv = KernelGradient::plain_kernel(k, nbr);  // the list's stored W and dW/dr / r
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    auto& c = p.rk[i].c;
    c.setZero();
    p.rk_fallback[i] = 0;
    if (static_cast<int>(nbr.count(i)) < s.z_min) {
      p.rk_fallback[i] = 1;
      ++fallbacks;
      continue;
    }
    const V xi = head<D>(p.x[i]);
    if (s.surface_divr > 0.0) {
      // Free surface (see RKSettings::surface_divr): the plain kernel.
      double divr = 0.0;
      for (std::size_t q = nbr.begin(i); q < nbr.end(i); ++q) {
        const std::uint32_t j = nbr.j(i, q);
        const double r2 = (xi - head<D>(p.x[j])).squaredNorm();
        divr -= volume[j] * kv.factor(q, r2) * r2;
      }
      if (divr < s.surface_divr) {
        p.rk_fallback[i] = 1;
        ++fallbacks;
        continue;
      }
    }
    if (s.order == 0) {
      double S = volume[i] * k.W0();
      V gamma = V::Zero();
      for (std::size_t q = nbr.begin(i); q < nbr.end(i); ++q) {
        const std::uint32_t j = nbr.j(i, q);
        const V xij = xi - head<D>(p.x[j]);
        const double r2 = xij.squaredNorm();
        S += volume[j] * kv.value(q, r2);
        gamma += volume[j] * kv.factor(q, r2) * xij;
      }
      c(0, 0) = 1.0 / S;
      for (int a = 0; a < D; ++a) c(1 + a, 1) = gamma[a];
      continue;
    }
    const bool ok = s.order == 1 ? moment_inverse<D, 1 + D>(p, volume, nbr, k, s, i, c)
                                 : moment_inverse<D, 1 + D + D * (D + 1) / 2>(p, volume, nbr, k, s, i, c);
    if (!ok) {
      c.setZero();
      p.rk_fallback[i] = 1;
      ++fallbacks;
    }
  }
  return fallbacks;
}

}  // namespace

std::size_t compute_rk_coefficients(Particles& p, const std::vector<double>& volume,
                                    const NeighborList& nbr, const Kernel& k, const RKSettings& s) {
  std::size_t fallbacks = 0;
  dispatch_dim(p.dim, [&](auto d) { fallbacks = rk_coefficients<decltype(d)::value>(p, volume, nbr, k, s); });
  return fallbacks;
}

}  // namespace rheo
