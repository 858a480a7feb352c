#pragma once
// Surface tension on free surfaces: the continuum surface force (Brackbill, Kothe & Zemach
// 1992; in SPH Morris 2000) on the free-surface area of `surface_heat`, with the curvature of a
// local least-squares fit of the surface particles.
//
// The force on a free fluid particle i of the chosen materials that `surface` classes as surface
// or layer is
//   F_i = sigma kappa_i A_i (-n_i) = 2 sigma kappa_i V_i g_i,   g_i = sum_j V_j grad W_ij,
// with A_i = 2 V_i |g_i| the area i represents (as in SurfaceHeat) and n_i = -g_i / |g_i| the
// outward normal (`surface`'s normal). The pressure force of a uniform pressure P on the same
// particle is -V_i sum_j V_j (P + P) grad W_ij = -2 P V_i g_i, so each particle is in balance
// where P = sigma kappa_i: the Laplace pressure, with kappa_i the curvature (the sum of the
// principal curvatures, positive for a convex drop) of the surface near i.
//
// kappa: at each surface particle, a weighted least-squares fit (weights W_ij) of the heights of
// its surface neighbours above the tangent plane of n_i, h(s) = a + b.s + s.C.s / 2, gives the
// curvature of the graph at s = 0 (parabola in 2D, quadric in 3D; the height-function estimate
// of e.g. Cummins, Francois & Kothe 2005, here on the particles), refitted without the points
// the first fit misses by a quarter spacing. A surface particle with another more than a quarter
// spacing above it within 1.5 spacings is buried (just under the outer row): it gets no fit and
// is left out of the others'. Fits sharper than a radius of half the support are clipped
// (2 (d - 1) / h). The Adami, Hu & Adams (2010) divergence of the unit normal, tried first (over
// surface and layer neighbours), read about 4 times 1/R on a lattice disc and was not pursued.
// The particles' centres lie about half a spacing inside the surface a fluid of their volume
// fills, so each principal curvature k is moved out to that parallel surface, k / (1 + k dx / 2),
// dx = V_i^(1/d). Every
// particle then takes the kernel-weighted mean of the surface particles' kappa around it
// (itself included when it is one): this smooths the lattice noise of single fits and gives
// the layer particles, which carry about half of the area, the curvature of the surface above
// them rather than that of their own level set. (A weighted median was tried: the same Laplace
// pressure, but the low-viscosity drop of the stability suite blew up at t = 65 instead of 400.)
//
// Momentum: sum_i kappa_i V_i g_i vanishes for a uniform kappa only, so the net force of the
// particles' forces (the noise of kappa over the surface) is taken back from each particle in
// proportion to its area A_i: the tension moves no momentum into the scene. Forms tried and left
// (measured on configs/laplace_drop.yaml, radius 20): the pairwise tension pressure
// sum_j V_i V_j sigma (kappa_i + kappa_j) grad W_ij with kappa extended into the liquid
// conserves momentum by itself but cancels the fluid's own pressure pair by pair (the effective
// pressure is 0 inside the drop), so nothing keeps the particles ordered: half the surface
// particles ended buried and the mean curvature read 0.78 / R; with the mean curvature as a
// force on the surface and only the rest pairwise, a settled drop stays settled but a lattice
// start does not settle.
//
// Marangoni (dsigma_dT != 0): sigma_i = max(0, sigma + dsigma_dT (T_i - T_ref)) in the normal
// force, and each particle acted on gets A_i (I - n_i n_i) dsigma_dT grad T_i along the surface,
// grad T_i = B_i^-1 sum_j V_j (T_j - T_i) grad W_ij over the fluid neighbours of the chosen
// materials, B_i = sum_j V_j grad W_ij (x_j - x_i)^T (exact for a linear T where the kernel is
// cut). It is not taken back: a tension gradient does push the liquid along a wall.
#include <vector>

#include "solver/effect.hpp"

namespace rheo {

struct SurfaceTensionSettings {
  double sigma = 0.0;  // energy per area: force/length (3D), force (2D)
  double c_st = 0.25;  // dt bound: c_st sqrt(rho dx^3 / (2 pi sigma))
  double dsigma_dT = 0.0, T_ref = 0.0;  // sigma(T) = max(0, sigma + dsigma_dT (T - T_ref))
  std::vector<int> materials;  // empty: every material
};

// The curvature of the fitted surface graph at s = 0 from its slope b and Hessian C in the
// tangent frame (2D: b, C scalars, 3D: 2-vectors and a 2 x 2 matrix), moved out by `offset`
// along the normal to the parallel surface. Positive for a surface that curves away from its
// normal (a convex drop).
double graph_curvature_2d(double b, double c, double offset);
double graph_curvature_3d(double b1, double b2, double c11, double c12, double c22, double offset);

// The time-step bound of capillary waves (Brackbill et al. 1992, Morris 2000):
// c_st sqrt(rho dx^3 / (2 pi sigma)).
double capillary_dt(double c_st, double rho, double dx, double sigma);

class SurfaceTension final : public Effect {
 public:
  explicit SurfaceTension(SurfaceTensionSettings s) : s_(std::move(s)) {}
  std::string name() const override { return "surface_tension"; }
  unsigned stages() const override { return kPreForce | kForce; }
  bool reads_fixed_solid_rows(bool) const override { return false; }
  void allocate(Particles& p) const override;
  void pre_force(State& st) override;
  void force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;

 private:
  template <int D>
  void mark_buried(State& st);
  template <int D>
  void fit_curvatures(State& st);
  template <int D>
  void apply_forces(State& st);
  bool acted_on(const Particles& p, std::size_t i) const;
  double sigma_at(const Particles& p, std::size_t i) const;
  SurfaceTensionSettings s_;
  // Of the owned particles at the last force pass: the area A_i and the curvature used (0 where
  // no force acted).
  std::vector<double> area_, kappa_;
  std::vector<Vec> force_;       // the normal force before the net force is taken back
  std::vector<Vec> tangential_;  // the Marangoni force (with dsigma_dT)
  std::vector<double> fitted_;  // this step's fits, before they replace the buried marks
};

}  // namespace rheo
