#pragma once
// Pure pair formulas of the fluid model, testable without the solver.
#include <algorithm>
#include <cmath>

#include "solver/dim.hpp"
#include "solver/types.hpp"

namespace rheo::formula {

// Distance from the fluid-solid interface estimated from the same-phase fraction chi
// (MODEL.md section 6): d = 2h(chi - 1/2).
inline double interface_distance(double chi, double h) { return 2.0 * h * (chi - 0.5); }

// No-slip ghost velocity of solid s seen by fluid f: v_s + (d_s/d_f)(v_s - v_f)
// (MODEL.md section 6). d_f is floored at sqrt(3) h / 12, which also bounds the ratio
// (d_s <= h gives d_s/d_f <= 6.9). The ratio is not capped (as Morris et al. do at 0.5): a cap
// moves the effective wall (docs/design-measurements.md).
// (Templated on the vector type: the pair loops use 2- or 3-component vectors.)
template <class V>
RHEO_INLINE V ghost_velocity(const V& v_s, const V& v_f, double chi_s, double chi_f, double h) {
  const double d_s = std::max(0.0, interface_distance(chi_s, h));
  const double d_f = std::max(std::sqrt(3.0) * h / 12.0, interface_distance(chi_f, h));
  return v_s + (d_s / d_f) * (v_s - v_f);
}

// Artificial viscosity pressure term q (MODEL.md section 6), with the velocity difference
// reconstructed to the pair midpoint. Returns q, to be multiplied by (rho_i + rho_j).
template <class V>
RHEO_INLINE double artificial_viscosity_q(const V& u_tilde, const V& xij, double r2, double hh,
                                     double c_mean, double zeta) {
  // min(0, t) without a branch (exactly: (t - |t|)/2 is t or 0 with no rounding); approaching
  // and receding pairs are mixed about evenly, so a branch here is mispredicted half the time.
  const double t = hh * u_tilde.dot(xij) / (r2 + 0.01 * hh * hh);
  const double mu = 0.5 * (t - std::fabs(t));
  return zeta * (-2.0 * c_mean * mu + mu * mu);
}

// Morris et al. 1997 viscous force factor 2 eta V_i V_j (x_ij . grad W_ij) / r^2, times v_ij,
// from xg_over_r2 = (x_ij . grad W_ij) / r^2 (for the plain kernel that is dW/dr / r itself, the
// stored pair factor: no division).
RHEO_INLINE double morris_factor(double eta, double Vi, double Vj, double xg_over_r2) {
  return 2.0 * eta * Vi * Vj * xg_over_r2;
}

// Shear rate sqrt(2 D:D) from the velocity gradient.
inline double shear_rate(const Mat& grad_v) {
  const Mat D = 0.5 * (grad_v + grad_v.transpose());
  return std::sqrt(2.0 * (D.array() * D.array()).sum());
}

}  // namespace rheo::formula
