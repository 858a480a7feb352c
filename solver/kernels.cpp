#include "solver/kernels.hpp"

#include <cmath>
#include <stdexcept>

#include "solver/dim.hpp"

namespace rheo {

Kernel::Kernel(KernelBase base, int dim, double support_radius)
    : base_(base), dim_(dim), h_(support_radius), inv_h_(1.0 / support_radius) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("kernel dimension must be 2 or 3");
  const double h = support_radius;
  if (base == KernelBase::quintic) {
    // Quintic spline with smoothing length h/3 (Morris, Fox & Zhu 1997).
    sigma_ = dim == 2 ? 63.0 / (478.0 * M_PI * h * h) : 27.0 / (120.0 * M_PI * h * h * h);
  } else {
    // Wendland C4 (Wendland 1995; Dehnen & Aly 2012 normalisation).
    sigma_ = dim == 2 ? 9.0 / (M_PI * h * h) : 495.0 / (32.0 * M_PI * h * h * h);
  }
}

// One square root and one division a pair, for the factor and W together.
template <bool Quintic, bool Values>
RHEO_INLINE void Kernel::fill(const double* __restrict r2, float* __restrict factor, double* __restrict value,
                  std::size_t n) const {
  const double ih = inv_h_, sg = sigma_;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = std::sqrt(r2[k]);
    if constexpr (Quintic) {
      const double s = 3.0 * r * ih;
      factor[k] = static_cast<float>(3.0 * ih * sg * quintic_dw(s) / r);
      if constexpr (Values) value[k] = sg * quintic_w(s);
    } else {
      const double q = r * ih;
      factor[k] = static_cast<float>(sg * ih * wendland_dw(q) / r);
      if constexpr (Values) value[k] = sg * wendland_w(q);
    }
  }
}

// Compiled for AVX2 as well as the baseline, chosen at run time: square roots and divisions
// four wide instead of two (docs/design-measurements.md). AVX2 without FMA
// rounds every operation as the baseline does, so both give the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void Kernel::pair_values(const double* __restrict r2, float* __restrict factor, double* __restrict value,
                         std::size_t n) const {
  if (base_ == KernelBase::quintic) {
    if (value) fill<true, true>(r2, factor, value, n);
    else fill<true, false>(r2, factor, value, n);
  } else {
    if (value) fill<false, true>(r2, factor, value, n);
    else fill<false, false>(r2, factor, value, n);
  }
}

}  // namespace rheo
