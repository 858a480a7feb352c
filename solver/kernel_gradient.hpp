#pragma once
// The kernel gradient the pair loops use: the plain kernel's, or the reproducing-kernel
// corrected one (MODEL.md section 1) from the coefficients physics/rk.cpp computes.
// Corrected: -W_ij (M_i^-1 H(xi))_{1+a} / h, with the rows 0..d of M_i^-1 each particle keeps
// (RKCoefficients); RK0's is the gradient of the Shepard-normalised kernel W / S_i.
#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/dim.hpp"
#include "solver/kernels.hpp"
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace rheo {

// Fills H with the basis (1, xi, xi xi^T upper triangle) of the given order at the scaled offset
// xi and returns its size: 1, 1+D, 1+D+D(D+1)/2.
template <int D>
RHEO_INLINE int rk_basis(int order, const VecD<D>& xi, double* H) {
  H[0] = 1.0;
  if (order < 1) return 1;
  for (int a = 0; a < D; ++a) H[1 + a] = xi[a];
  int n = 1 + D;
  if (order < 2) return n;
  for (int a = 0; a < D; ++a)
    for (int b = a; b < D; ++b) H[n++] = xi[a] * xi[b];
  return n;
}

class KernelGradient {
 public:
  KernelGradient(const Kernel& k, int order, const std::vector<RKCoefficients>* coeffs,
                 const std::vector<std::uint8_t>* fallback, const NeighborList* list = nullptr)
      : k_(k), order_(coeffs ? order : -1), coeffs_(coeffs), fallback_(fallback),
        factors_(list && list->has_pair_values() ? list : nullptr),
        values_(list && list->has_kernel_values() ? list : nullptr) {}

  // The plain kernel's factor and value (below) for the pairs of `list`, for loops that need no
  // correction (RK moments, walls, shifting, surface, heat conduction).
  static KernelGradient plain_kernel(const Kernel& k, const NeighborList& list) {
    return KernelGradient(k, -1, nullptr, nullptr, &list);
  }

  // The plain kernel's dW/dr / r and W for the pair in neighbour-list slot `slot` at squared
  // distance r2 (0 < r2 < h^2): what the list stored for it (NeighborList::compact),
  // or computed.
  RHEO_INLINE double factor(std::size_t slot, double r2) const {
    if (factors_) return factors_->kernel_factor(slot);
    const double r = std::sqrt(r2);
    return k_.dWdr_inside(r) / r;
  }
  RHEO_INLINE double value(std::size_t slot, double r2) const {
    if (values_) return values_->kernel_value(slot);
    return k_.W_inside(std::sqrt(r2));
  }
  // Whether particle i's gradients are the plain kernel's, f x_ij with f = factor(slot, r2)
  // (no correction, or its fallback): then x_ij . grad W_ij / r^2 is f itself.
  RHEO_INLINE bool plain(std::size_t i) const { return order_ < 0 || (*fallback_)[i]; }
  // Gradient of W_ij with respect to x_i for the pair in list slot `slot`, x_ij = x_i - x_j,
  // r2 = |x_ij|^2 > 0 (the pair loops' form: no square root where the list has the values).
  template <int D>
  RHEO_INLINE VecD<D> at_slot(std::size_t i, std::size_t slot, const VecD<D>& xij, double r2) const {
    if (plain(i)) return factor(slot, r2) * xij;
    // RK1, RK2 need only W.
    return corrected<D>(i, xij, order_ == 0 ? factor(slot, r2) : 0.0, value(slot, r2));
  }

  // Gradient of W_ij with respect to x_i, for x_ij = x_i - x_j and r = |x_ij| > 0 (the
  // 3-component form of at<D>, for code outside the hot loops).
  Vec operator()(std::size_t i, const Vec& xij, double r) const {
    Vec g;
    dispatch_dim(k_.dim(), [&](auto d) {
      constexpr int D = decltype(d)::value;
      g = widen<D>(at<D>(i, head<D>(xij), r));
    });
    return g;
  }
  // On D-component vectors (solver/dim.hpp), for the dimension-specialised loops.
  template <int D>
  VecD<D> at(std::size_t i, const VecD<D>& xij, double r) const {
    if (order_ < 0 || (*fallback_)[i]) return (k_.dWdr(r) / r) * xij;
    return corrected<D>(i, xij, order_ == 0 ? k_.dWdr(r) / r : 0.0, k_.W(r));  // RK1, RK2 need only W
  }
  // Plain (uncorrected) gradient.
  Vec plain(const Vec& xij, double r) const { return (k_.dWdr(r) / r) * xij; }

 private:
  // (rk_basis fills H[0 .. nb-1]; inlined into a large pair loop, GCC cannot see that.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
  // The corrected gradient from the plain factor f = dW/dr / r (RK0 only) and w = W.
  template <int D>
  RHEO_INLINE VecD<D> corrected(std::size_t i, const VecD<D>& xij, double f, double w) const {
    const auto& c = (*coeffs_)[i].c;
    if (order_ == 0) {
      // Gradient of the Shepard kernel W/S: (grad W_ij - W_ij Gamma_i / S_i) / S_i.
      const double inv_s = c(0, 0);
      VecD<D> g = f * xij;
      for (int a = 0; a < D; ++a) g[a] = (g[a] - w * inv_s * c(1 + a, 1)) * inv_s;
      return g;
    }
    const double inv_h = 1.0 / k_.support();
    double H[10];
    const int nb = rk_basis<D>(order_, xij * inv_h, H);  // fills H[0 .. nb-1]
    VecD<D> g;
    for (int a = 0; a < D; ++a) {
      double s = 0.0;
      for (int col = 0; col < nb; ++col) s += c(1 + a, col) * H[col];
      g[a] = -w * s * inv_h;
    }
    return g;
  }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

  const Kernel& k_;
  int order_;
  const std::vector<RKCoefficients>* coeffs_;
  const std::vector<std::uint8_t>* fallback_;
  const NeighborList* factors_;
  const NeighborList* values_;
};

// The kernel-gradient correction of the pressure pair i, j (`pressure: {corrected_gradient:
// true}`; physics/effects.hpp, Pressure, says why): the mean of the two fluid particles' L, or the
// fluid one's for a fluid-solid pair; symmetric in i and j.
template <int D>
RHEO_INLINE MatD<D> pressure_correction(const Particles& p, std::size_t i, std::size_t j) {
  const bool fi = p.phase[i] == Phase::fluid, fj = p.phase[j] == Phase::fluid;
  if (fi && fj) return 0.5 * (corner<D>(p.L[i]) + corner<D>(p.L[j]));
  return corner<D>(p.L[fi ? i : j]);
}

}  // namespace rheo
