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
// RHEO_INLINE_LAMBDA goes after a lambda's parameter list, for a per-pair lambda called from
// more than one loop (GCC outlines such a lambda otherwise: a call per pair).
#if defined(__GNUC__)
#define RHEO_INLINE inline __attribute__((always_inline))
#define RHEO_INLINE_LAMBDA __attribute__((always_inline))
#else
#define RHEO_INLINE inline
#define RHEO_INLINE_LAMBDA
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
// Element by element, each written once: a zero fill followed by a block copy makes the compiler
// store overlapping 16-byte halves and load them back across two stores (a failed store
// forwarding).
template <int D>
RHEO_INLINE Vec widen(const VecD<D>& v) {
  Vec r;
  for (int a = 0; a < 3; ++a) r[a] = a < D ? v[a] : 0.0;
  return r;
}
template <int D>
RHEO_INLINE Mat widen(const MatD<D>& m) {
  Mat r;
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) r(a, b) = a < D && b < D ? m(a, b) : 0.0;
  return r;
}

}  // namespace rheo
