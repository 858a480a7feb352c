#pragma once
// Dimension-specialised pair loops. Particle data is stored with 3 components (types.hpp); the
// hot pair loops run on fixed-size D-component copies instead, so a 2D scene does 2D arithmetic
// (a 2-vector is one SSE register, a 2 x 2 gradient 4 multiply-adds instead of 9) and never
// touches the zero z component. Results are those of the 3-component code: the dropped terms
// are exact zeros.
#include <type_traits>

#include "solver/types.hpp"

// Forces inlining of the small per-pair accessors into the pair loops (GCC's heuristics gave
// up on them in the larger loops, a call per pair).
#if defined(__GNUC__)
#define RHEO_INLINE inline __attribute__((always_inline))
#else
#define RHEO_INLINE inline
#endif

namespace rheo {

template <int D>
using VecD = Eigen::Matrix<double, D, 1>;
template <int D>
using MatD = Eigen::Matrix<double, D, D>;

// Calls f(std::integral_constant<int, D>{}) with D = dim (2 or 3), so `decltype(d)::value` is a
// compile-time dimension inside f.
template <class F>
void dispatch_dim(int dim, F&& f) {
  if (dim == 2) f(std::integral_constant<int, 2>{});
  else f(std::integral_constant<int, 3>{});
}

template <int D>
RHEO_INLINE VecD<D> head(const Vec& v) { return v.template head<D>(); }
template <int D>
RHEO_INLINE MatD<D> corner(const Mat& m) { return m.template topLeftCorner<D, D>(); }
template <int D>
RHEO_INLINE Vec widen(const VecD<D>& v) {
  Vec r = Vec::Zero();
  r.template head<D>() = v;
  return r;
}
template <int D>
RHEO_INLINE Mat widen(const MatD<D>& m) {
  Mat r = Mat::Zero();
  r.template topLeftCorner<D, D>() = m;
  return r;
}

}  // namespace rheo
