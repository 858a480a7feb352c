#pragma once
// Smoothing kernels (MODEL.md section 1). `h` is the support radius (the cutoff).
#include <cmath>
#include <cstddef>
#include <string>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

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

  double W(double r) const {
    if (r >= h_) return 0.0;
    if (base_ == KernelBase::quintic) {
      const double s = 3.0 * r * inv_h_;
      // Branch-free: the clamped terms are exact zeros where they do not apply (branches on r,
      // or a std::max compiled to one, were mispredicted about every other pair).
      const double a = 3.0 - s, b = pos(2.0 - s), c = pos(1.0 - s);
      double w = a * a * a * a * a;
      w -= 6.0 * b * b * b * b * b;
      w += 15.0 * c * c * c * c * c;
      return sigma_ * w;
    }
    const double q = r * inv_h_, u = 1.0 - q;
    const double u2 = u * u;
    return sigma_ * u2 * u2 * u2 * (1.0 + 6.0 * q + 35.0 / 3.0 * q * q);
  }

  double dWdr(double r) const {
    if (r >= h_) return 0.0;
    if (base_ == KernelBase::quintic) {
      const double s = 3.0 * r * inv_h_;
      const double a = 3.0 - s, b = pos(2.0 - s), c = pos(1.0 - s);
      double d = -5.0 * a * a * a * a;
      d += 30.0 * b * b * b * b;
      d -= 75.0 * c * c * c * c;
      return 3.0 * inv_h_ * sigma_ * d;
    }
    const double q = r * inv_h_, u = 1.0 - q;
    const double u2 = u * u;
    return -(56.0 / 3.0) * sigma_ * inv_h_ * q * u2 * u2 * u * (1.0 + 5.0 * q);
  }

  double W0() const { return W(0.0); }

  // dW/dr for 0 <= r < h (no test of the support: for pairs of the neighbour list).
  double dWdr_inside(double r) const {
    if (base_ == KernelBase::quintic) {
      const double s = 3.0 * r * inv_h_;
      const double a = 3.0 - s, b = pos(2.0 - s), c = pos(1.0 - s);
      double d = -5.0 * a * a * a * a;
      d += 30.0 * b * b * b * b;
      d -= 75.0 * c * c * c * c;
      return 3.0 * inv_h_ * sigma_ * d;
    }
    const double q = r * inv_h_, u = 1.0 - q;
    const double u2 = u * u;
    return -(56.0 / 3.0) * sigma_ * inv_h_ * q * u2 * u2 * u * (1.0 + 5.0 * q);
  }

  // out[k] = dW/dr / r at r = sqrt(r2[k]) for 0 < r < h, k < n: the loop is vectorised (both
  // kernel forms are branch-free polynomials).
  void gradient_factors(const double* __restrict r2, float* __restrict out, std::size_t n) const {
    const double ih = inv_h_, sg = sigma_;
    if (base_ == KernelBase::quintic) {
      for (std::size_t k = 0; k < n; ++k) {
        const double r = std::sqrt(r2[k]);
        const double s = 3.0 * r * ih;
        const double a = 3.0 - s, b = pos(2.0 - s), c = pos(1.0 - s);
        double d = -5.0 * a * a * a * a;
        d += 30.0 * b * b * b * b;
        d -= 75.0 * c * c * c * c;
        out[k] = static_cast<float>(3.0 * ih * sg * d / r);
      }
      return;
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double r = std::sqrt(r2[k]);
      const double q = r * ih, u = 1.0 - q;
      const double u2 = u * u;
      out[k] = static_cast<float>(-(56.0 / 3.0) * sg * ih * u2 * u2 * u * (1.0 + 5.0 * q) * ih);
    }
  }

  // 1/sqrt(x) for x > 0 to a relative 1e-12 or better, without a square root or a division: the
  // processor's single-precision estimate (12 bits) refined by three Newton steps in double
  // (each doubles the bits: 24, 48, beyond 52). Where there is no SSE, 1 / std::sqrt(x).
  static double inverse_sqrt(double x) {
#if defined(__SSE__)
    double y = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(static_cast<float>(x))));
    const double hx = 0.5 * x;
    y = y * (1.5 - hx * y * y);
    y = y * (1.5 - hx * y * y);
    y = y * (1.5 - hx * y * y);
    return y;
#else
    return 1.0 / std::sqrt(x);
#endif
  }

  // max(x, 0) without a branch, exactly: (x + |x|)/2 is x or 0 with no rounding.
  static double pos(double x) { return 0.5 * (x + std::fabs(x)); }

 private:
  KernelBase base_ = KernelBase::quintic;
  int dim_ = 2;
  double h_ = 1.0, inv_h_ = 1.0, sigma_ = 0.0;
};

}  // namespace rheo
