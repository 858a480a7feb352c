#pragma once
// Smoothing kernels (MODEL.md section 1). `h` is the support radius (the cutoff).
#include <cmath>
#include <cstddef>
#include <string>

namespace rheo {

enum class KernelBase { quintic, wendland_c4 };

class Kernel {
 public:
  Kernel() = default;
  Kernel(KernelBase base, int dim, double support_radius);

  KernelBase base() const { return base_; }
  int dim() const { return dim_; }
  double support() const { return h_; }
  // The kernel's smoothing length: h/3 for the quintic spline, h/2 for Wendland C4. Time-step
  // bounds (MODEL.md section 11) are written in terms of it.
  double smoothing_length() const { return base_ == KernelBase::quintic ? h_ / 3.0 : h_ / 2.0; }

  double W(double r) const { return r >= h_ ? 0.0 : W_inside(r); }
  double dWdr(double r) const { return r >= h_ ? 0.0 : dWdr_inside(r); }
  double W0() const { return W(0.0); }

  // W and dW/dr for 0 <= r < h (no test of the support: for pairs of the neighbour list).
  double W_inside(double r) const {
    return base_ == KernelBase::quintic ? sigma_ * quintic_w(3.0 * r * inv_h_) : sigma_ * wendland_w(r * inv_h_);
  }
  double dWdr_inside(double r) const {
    return base_ == KernelBase::quintic ? 3.0 * inv_h_ * sigma_ * quintic_dw(3.0 * r * inv_h_)
                                        : sigma_ * inv_h_ * wendland_dw(r * inv_h_);
  }

  // factor[k] = dW/dr / r and, unless value is null, value[k] = W at r = sqrt(r2[k]), for
  // 0 < r < h and k < n (NeighborList::compact): one branch-free loop per kernel form, which
  // the compiler vectorises (kernels.cpp).
  void pair_values(const double* __restrict r2, float* __restrict factor, double* __restrict value,
                   std::size_t n) const;

  // max(x, 0) without a branch, exactly: (x + |x|)/2 is x or 0 with no rounding.
  static double pos(double x) { return 0.5 * (x + std::fabs(x)); }

 private:
  template <bool Quintic, bool Values>
  void fill(const double* __restrict r2, float* __restrict factor, double* __restrict value, std::size_t n) const;
  // The unnormalised forms: the quintic spline in s = 3 r / h, Wendland C4 in q = r / h (and
  // their derivatives in s or q), for s < 3, q < 1.
  static double quintic_w(double s) {
    // Branch-free: the clamped terms are exact zeros where they do not apply (branches on r,
    // or a std::max compiled to one, were mispredicted about every other pair).
    const double a = 3.0 - s, b = pos(2.0 - s), c = pos(1.0 - s);
    double w = a * a * a * a * a;
    w -= 6.0 * b * b * b * b * b;
    w += 15.0 * c * c * c * c * c;
    return w;
  }
  static double quintic_dw(double s) {
    const double a = 3.0 - s, b = pos(2.0 - s), c = pos(1.0 - s);
    double d = -5.0 * a * a * a * a;
    d += 30.0 * b * b * b * b;
    d -= 75.0 * c * c * c * c;
    return d;
  }
  static double wendland_w(double q) {
    const double u = 1.0 - q, u2 = u * u;
    return u2 * u2 * u2 * (1.0 + 6.0 * q + 35.0 / 3.0 * q * q);
  }
  static double wendland_dw(double q) {
    const double u = 1.0 - q, u2 = u * u;
    return -(56.0 / 3.0) * q * u2 * u2 * u * (1.0 + 5.0 * q);
  }

  KernelBase base_ = KernelBase::quintic;
  int dim_ = 2;
  double h_ = 1.0, inv_h_ = 1.0, sigma_ = 0.0;
};

}  // namespace rheo
