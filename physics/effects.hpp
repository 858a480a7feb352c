#pragma once
// The fluid-side effects (MODEL.md sections 3-7). Each class is the loop and declaration;
// the formulas they evaluate live in the small functions of physics/formulas.hpp.
#include <memory>
#include <string>
#include <vector>

#include "physics/material.hpp"
#include "physics/rk.hpp"
#include "solver/effect.hpp"

namespace rheo {

// ---- density ---------------------------------------------------------------------------
// Density by summation, rho_i = m_i W(0) + sum_j m_j W_ij (m_j -> m_i with same_mass).
struct SummationSettings {
  bool same_mass = false;  // Hu & Adams 2006, for large density ratios
};
class DensitySummation final : public Effect {
 public:
  bool reads_fixed_solid_rows(bool) const override { return false; }  // fluid i, W computed
  explicit DensitySummation(SummationSettings s) : s_(s) {}
  std::string name() const override { return "summation"; }
  unsigned stages() const override { return kPreForce; }
  void allocate(Particles& p) const override { p.allocate(Field::density); }
  void pre_force(State& st) override;

 private:
  SummationSettings s_;
};

// ---- reproducing kernel ----------------------------------------------------------------
class RKCorrection final : public Effect {
 public:
  explicit RKCorrection(RKSettings s) : s_(s) {}
  std::string name() const override { return "rk" + std::to_string(s_.order); }
  unsigned stages() const override { return kPreForce; }
  void allocate(Particles& p) const override { p.allocate(Field::rk); }
  void pre_force(State& st) override;
  void diagnostics(const State&, std::vector<double>& d) const override;

 private:
  RKSettings s_;
  std::size_t fallbacks_ = 0;
};

// ---- equation of state -------------------------------------------------------------------
// P of fluid particles from their density; each material's own law.
// With `corrected_gradient`, also the kernel-gradient correction L of every owned particle, read
// by the fluid force pass (FluidForces): for a fluid particle L_i = A_i^-1,
// A_i = -sum_j V_j grad W_ij x_ij^T over all its neighbours (Bonet & Lok 1999), where A_i is
// well conditioned (det A_i > 0.6: a full support or one completed by walls; a free-surface
// particle's A has det near 1/2 and keeps L = I), the identity elsewhere. The pressure pair
// i, j then uses L_ij grad W_ij with L_ij = (L_i + L_j) / 2 for two fluid particles and the fluid
// particle's L for a fluid-solid pair: symmetric in i and j, so the pair forces stay equal and
// opposite, and a linear pressure field is differentiated exactly where the supports are full
// (the plain sum leaks a vertical hydrostatic gradient into a horizontal force on a sheared
// lattice: configs/README.md, "Corrected pressure gradient", and configs/film_flow.yaml).
class Pressure final : public Effect {
 public:
  Pressure(std::vector<Material> materials, double cfl, bool corrected)
      : materials_(std::move(materials)), cfl_(cfl), corrected_(corrected) {}
  std::string name() const override { return "pressure"; }
  unsigned stages() const override { return kPreForce; }
  bool needs_neighbors() const override { return corrected_; }
  void allocate(Particles& p) const override {
    p.allocate(Field::pressure);
    if (corrected_) p.allocate(Field::grad_correction);
  }
  void pre_force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;

 private:
  template <int D>
  void correct(State& st);
  std::vector<Material> materials_;
  double cfl_;  // Courant number (c + v) dt / hh
  bool corrected_;
  std::vector<double> volume_;  // scratch: m/rho of every particle
};

// ---- gradients ---------------------------------------------------------------------------
// grad v and grad rho in difference form, sum_j V_j (f_j - f_i) grad W_ij, for the effects
// that read them (artificial viscosity, power-law viscosity, RK density diffusion, shifting).
// With `renormalise`, grad rho is corrected by the inverse of A_i = sum_j V_j grad W_ij (x_j - x_i)^T
// (Randles & Libersky 1996), so it is exact for linear fields with a plain kernel too; the
// RK kernels are exact for linear fields already.
class Gradients final : public Effect {
 public:
  bool reads_fixed_solid_rows(bool) const override { return false; }  // fluid i only
  Gradients(bool velocity, bool density, bool renormalise = false)
      : velocity_(velocity), density_(density), renormalise_(renormalise) {}
  std::string name() const override { return "gradients"; }
  unsigned stages() const override { return kPreForce; }
  void allocate(Particles& p) const override;
  void pre_force(State& st) override { compute(st); }
  void compute(State& st) const;
  // The same pass with a per-pair hook (physics/gradient_pass.hpp).
  template <int D, class Hook>
  void compute(State& st, Hook& hook) const;

 private:
  template <int D>
  void compute(State& st) const;
  bool velocity_, density_, renormalise_;
  mutable std::vector<double> volume_;  // scratch: m/rho of every particle
};

// ---- viscosity law -----------------------------------------------------------------------
class Viscosity final : public Effect {
 public:
  // thermal: each material's thermal law, for the liquid fraction of a mushy zone.
  Viscosity(std::vector<ViscosityLaw> laws, std::vector<ThermalLaw> thermal, double c_visc)
      : laws_(std::move(laws)), thermal_(std::move(thermal)), c_visc_(c_visc) {}
  std::string name() const override { return "viscosity"; }
  unsigned stages() const override { return kPreForce; }
  bool needs_neighbors() const override { return false; }
  void allocate(Particles& p) const override { p.allocate(Field::viscosity); }
  void pre_force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;

 private:
  std::vector<ViscosityLaw> laws_;  // per material
  std::vector<ThermalLaw> thermal_;  // per material
  double c_visc_;                   // viscous bound dt <= c_visc hh^2 rho / eta
};

// ---- walls: interface reconstruction -----------------------------------------------------
// Adami, Hu & Adams 2012 generalised wall boundary: solid particles next to fluid take a
// pressure extrapolated from their fluid neighbours and give them a no-slip ghost velocity.
class Walls final : public Effect {
 public:
  // body_acceleration: what the body forces give each material (the fluid's hydrostatic
  // gradient in the wall pressure).
  // buoyancy: with effect `buoyancy`, each material's expansion law (given = false where it does
  // not act) and the gravity it weighs: a fluid neighbour's acceleration is then its material's
  // plus (rho(T)/rho0 - 1) g, so the wall's hydrostatic correction follows the warm and cold fluid.
  Walls(std::vector<Material> materials, std::vector<Vec> body_acceleration, bool no_tension,
        std::vector<ExpansionLaw> buoyancy = {}, Vec gravity = Vec::Zero())
      : materials_(std::move(materials)), body_acceleration_(std::move(body_acceleration)), no_tension_(no_tension),
        buoyancy_(std::move(buoyancy)), gravity_(std::move(gravity)) {}
  std::string name() const override { return "walls"; }
  unsigned stages() const override { return kPreForce; }
  void allocate(Particles& p) const override {
    p.allocate(Field::interface);
    p.allocate(Field::pressure);
    p.allocate(Field::density);
  }
  void pre_force(State& st) override;
  // Its sums over a solid i's pairs take W from the list when the list keeps it, else compute it.
  bool reads_fixed_solid_rows(bool values_kept) const override { return values_kept; }

 private:
  std::vector<Material> materials_;
  std::vector<Vec> body_acceleration_;  // per material
  bool no_tension_;                     // wall pressure clamped at >= 0
  std::vector<ExpansionLaw> buoyancy_;  // per material; empty without effect buoyancy
  Vec gravity_;
};

// ---- momentum and continuity -------------------------------------------------------------
struct FluidForceSettings {
  bool pressure = false;               // -V_i V_j (P_i + P_j) grad W_ij
  bool viscous = false;                // Morris 1997 viscous term
  bool artificial_viscosity = false;
  double av_coefficient = 0.0;         // zeta
  bool av_reconstruct = true;          // RHEO: velocity difference reconstructed to the midpoint
  bool av_walls = false;               // also on fluid-solid pairs (wall friction, as in
                                       // dynamic-boundary WCSPH codes)
  bool continuity = false;             // drho/dt = -rho div v + D in this pass (update: split)
  double diffusion = -1.0;             // xi; < 0: delta-SPH default 0.1 h c / 3
  bool antuono = true;                 // diffusion with the linear part of rho removed
  bool walls = false;                  // ghost velocity for fluid-solid pairs
  // grad rho (renormalised with a plain kernel) summed in this pass, at x^{n+1} with rho^{n+1}:
  // what the Gradients effect would compute in its own pass before the forces, for a scene that
  // needs grad rho only for the next step's continuity (fluid_plan in fluid_declarations.cpp decides).
  bool density_gradient = false;
};
class FluidForces final : public Effect {
 public:
  FluidForces(FluidForceSettings s, std::vector<Material> materials) : s_(s), materials_(std::move(materials)) {}
  std::string name() const override { return "fluid_forces"; }
  unsigned stages() const override { return kForce | (s_.continuity ? kDensityRate : 0u); }
  void allocate(Particles& p) const override {
    if (s_.continuity || s_.density_gradient) p.allocate(Field::density);
    if (s_.density_gradient) p.allocate(Field::density_grad);
  }
  void force(State& st) override;
  // Free i, or fluid i for the density gradient.
  bool reads_fixed_solid_rows(bool) const override { return false; }
  const FluidForceSettings& settings() const { return s_; }

 private:
  template <int D>
  void force(State& st);
  FluidForceSettings s_;
  std::vector<Material> materials_;
  std::vector<double> volume_;  // scratch: m/rho of every particle
};

// ---- continuity at the drift -------------------------------------------------------------
// drho/dt = -rho div v + D after the first half kick, at x^n with v^{n+1/2}, and rho advanced
// the whole step there: rho^{n+1} = rho^n + dt drho, so the forces at x^{n+1} see the density
// that the velocity they kick produced (a leapfrog in rho and v). The split of MODEL.md
// section 10 (rho += dt/2 drho before and after the forces, drho from the force pass) lets the
// pressure lag one step behind the velocity; for an acoustic mode of frequency w that update
// is forward Euler, growing by sqrt(1 + (w dt)^2) a step unless diffusion damps it, which is
// what held the Taylor-Green vortex to dt = 0.1 dx / c (docs/performance.md).
struct ContinuitySettings {
  double diffusion = -1.0;  // xi; < 0: delta-SPH default 0.1 h c / 3
  bool antuono = true;
};
class Continuity final : public Effect {
 public:
  Continuity(ContinuitySettings s, std::vector<Material> materials) : s_(s), materials_(std::move(materials)) {}
  std::string name() const override { return "continuity"; }
  unsigned stages() const override { return kPreDrift; }
  void allocate(Particles& p) const override { p.allocate(Field::density); }
  void pre_drift(State& st) override;
  bool reads_fixed_solid_rows(bool) const override { return false; }  // free fluid i only

 private:
  template <int D>
  void advance(State& st);
  ContinuitySettings s_;
  std::vector<Material> materials_;
  std::vector<double> volume_;  // scratch: m/rho of every particle
};

// ---- free surface ------------------------------------------------------------------------
struct SurfaceSettings {
  double divr_threshold = -1.0;  // < 0: 1.5 in 2D, 2.5 in 3D
  int splash_coordination = -1;  // < 0: 4 in 2D, 8 in 3D
};
class SurfaceDetection final : public Effect {
 public:
  explicit SurfaceDetection(SurfaceSettings s) : s_(s) {}
  std::string name() const override { return "surface"; }
  unsigned stages() const override { return kPreForce; }
  void allocate(Particles& p) const override {
    p.allocate(Field::surface);
    p.allocate(Field::coordination);
  }
  void pre_force(State& st) override;
  void diagnostics(const State& st, std::vector<double>& d) const override;

 private:
  template <int D>
  void classify(State& st);
  SurfaceSettings s_;
  std::vector<double> volume_;  // scratch: m/rho of every particle
};

// ---- shifting ----------------------------------------------------------------------------
class Shifting final : public Effect {
 public:
  std::string name() const override { return "shifting"; }
  unsigned stages() const override { return kPreDrift | kPostDrift; }
  void allocate(Particles& p) const override;
  void pre_drift(State& st) override;
  void post_drift(State& st) override;

 private:
  template <int D>
  void shift_velocity(State& st);
  Gradients gradients_{true, true, true};
};

// ---- body forces -------------------------------------------------------------------------
struct BodyForceSettings {
  std::string label = "gravity";
  Vec acceleration = Vec::Zero();
  std::vector<int> materials;  // empty: every material
};
class BodyForce final : public Effect {
 public:
  explicit BodyForce(BodyForceSettings s) : s_(std::move(s)) {}
  std::string name() const override { return s_.label; }
  unsigned stages() const override { return kForce; }
  bool needs_neighbors() const override { return false; }
  void force(State& st) override;
  bool applies_to(int material) const;
  const BodyForceSettings& settings() const { return s_; }

 private:
  BodyForceSettings s_;
};

}  // namespace rheo
