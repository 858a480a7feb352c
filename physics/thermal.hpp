#pragma once
// Heat and phase (MODEL.md section 8): conduction, temperature from energy with the latent
// plateau, freezing and melting with the full latent band, volumetric heating, and heat through
// free surfaces (a prescribed flux, convection, radiation).
#include <string>
#include <vector>

#include "physics/material.hpp"
#include "solver/effect.hpp"

namespace rheo {

namespace formula {
// Heat flow rate into i from j (Cleary & Monaghan 1999, Brookshaw 1985), per unit mass of i
// after division by m_i:  V_i V_j k_ij (T_j - T_i) (-x_ij . grad W_ij) / r^2, where k_ij is
// kappa_i + kappa_j (arithmetic) or 4 kappa_i kappa_j / (kappa_i + kappa_j) (harmonic, twice the
// harmonic mean, for flux continuity at material jumps). Antisymmetric in i and j, so the
// summed energy is conserved to round-off.
inline double pair_conductivity(double ki, double kj, bool harmonic) {
  if (!harmonic) return ki + kj;
  const double s = ki + kj;
  return s > 0.0 ? 4.0 * ki * kj / s : 0.0;
}
// `factor` is the kernel's dW/dr / r at the pair's distance (-x.gradW / r^2 = -dW/dr / r).
inline double heat_flow(double Vi, double Vj, double kij, double Ti, double Tj, double factor) {
  return Vi * Vj * kij * (Tj - Ti) * (-factor);
}
}  // namespace formula

// The base of the effects that evaluate each material's energy-temperature law.
class ThermalEffect : public Effect {
 protected:
  explicit ThermalEffect(std::vector<ThermalLaw> laws) : laws_(std::move(laws)) {}
  const ThermalLaw& law(const Particles& p, std::size_t i) const {
    return laws_[static_cast<std::size_t>(p.material[i])];
  }

 private:
  std::vector<ThermalLaw> laws_;  // per material
};

// T(e) with the latent plateau for every particle, whenever a scene has thermal effects.
class TemperatureFromEnergy final : public ThermalEffect {
 public:
  explicit TemperatureFromEnergy(std::vector<ThermalLaw> laws) : ThermalEffect(std::move(laws)) {}
  std::string name() const override { return "temperature"; }
  unsigned stages() const override { return kPreForce; }
  bool needs_neighbors() const override { return false; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void pre_force(State& st) override;
};

// The conduction sum and its time-step bound.
class HeatConduction final : public ThermalEffect {
 public:
  // mirrored: a held particle with conducting neighbours that are not held takes T = 2 T_held -
  // (their kernel-weighted mean T), so that T_held sits on the plane between them and it (the
  // face of a wall of held rows), as the walls' mirrored velocity puts the no-slip plane there;
  // otherwise a held particle imposes T_held at its own centre. Neighbours of conductivity 0 (an
  // insulating wall meeting the held one at a corner) carry no temperature and are left out.
  HeatConduction(std::vector<ThermalLaw> laws, bool harmonic, double c_heat, bool mirrored = false)
      : ThermalEffect(std::move(laws)), harmonic_(harmonic), c_heat_(c_heat), mirrored_(mirrored) {}
  std::string name() const override { return "heat_conduction"; }
  unsigned stages() const override { return mirrored_ ? kPreForce | kForce : kForce; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void pre_force(State& st) override;
  void force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;

 private:
  bool harmonic_;
  double c_heat_;
  bool mirrored_;
};

// Freezing when e < c_v T_m, melting when e > c_v T_m + band, band = L (or c_v x a small
// temperature band when L = 0): a particle on the plateau keeps its phase.
class PhaseChange final : public ThermalEffect {
 public:
  PhaseChange(std::vector<ThermalLaw> laws, double temperature_band)
      : ThermalEffect(std::move(laws)), band_T_(temperature_band) {}
  std::string name() const override { return "phase_change"; }
  unsigned stages() const override { return kPostDrift; }
  bool needs_neighbors() const override { return false; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void post_drift(State& st) override;
  void diagnostics(const State& st, std::vector<double>& d) const override;
  // The running totals of froze_total and melted_total go into checkpoints.
  void save_state(Diagnostics& d) const override;
  void load_state(const Diagnostics& d) override;
  // The phase rule for particle i: +1 melts, -1 freezes, 0 unchanged; update() also applies it.
  int decide(const State& st, std::size_t i) const;
  int update(State& st, std::size_t i) const;

 private:
  struct Change {
    std::size_t i;
    int change;   // as decide()
    bool anchor;  // a freezing free particle next to an anchored solid
  };
  static bool touches_anchored_solid(const State& st, std::size_t i);
  double band_T_;
  std::size_t froze_ = 0, melted_ = 0;
  std::vector<Change> changes_;  // this step's, reused
};

// Volumetric heating: de/dt += rate for particles of the listed materials (all if empty), or
// only for those on the free surface (surface detection's class) with surface_only.
class Heating final : public Effect {
 public:
  Heating(double rate, std::vector<int> materials, bool surface_only)
      : rate_(rate), materials_(std::move(materials)), surface_only_(surface_only) {}
  std::string name() const override { return "heating"; }
  unsigned stages() const override { return kForce; }
  bool needs_neighbors() const override { return false; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void force(State& st) override;

 private:
  double rate_;
  std::vector<int> materials_;
  bool surface_only_;
};

// Heat through the free surface of chosen materials: per unit area
//   q = flux + h (T_inf - T) + emissivity sigma (T_inf^4 - T^4)   (positive: into the body),
// given to particle i as de_i += q A_i / m_i. A_i, the area i represents, is twice its volume
// times the gradient of the smoothed colour of all particles,
//   A_i = 2 V_i | sum_j V_j grad W_ij |,
// which vanishes where i is surrounded (the lattice sum of grad W is zero) and, across a flat
// free surface, adds up to the surface's area: the smoothed colour falls from 1 inside to 1/2 at
// the surface, and the particles inside sample that half of its gradient (the other half lies
// outside, where no particle is). Particles that touch other particles (a wall, another body)
// have no area there: heat crosses such contacts by conduction. With `surface` in the scene, its
// bulk particles have no area (a disordered fluid's colour gradient is not exactly zero), and
// its splash particles (too few neighbours) that of a circle or sphere of their volume.
// The exchange with the surroundings is linearly implicit over the step (divided by 1 + dt A k /
// (m c_v), k the largest slope of q), so no step carries a particle past T_inf.
// The heat that entered and left is added up as the integrator applies it (half from this
// step's rate, half from the last: velocity Verlet), so that thermal energy + heat_out - heat_in
// stays constant to round-off.
struct SurfaceHeatSettings {
  double flux = 0.0, h = 0.0, T_inf = 0.0, emissivity = 0.0, sigma = 5.670374419e-8;
  double c_surface = 0.25;  // dt bound: c m c_v / (A (h + 4 eps sigma T^3))
  std::vector<int> materials;  // empty: every material
};

class SurfaceHeat final : public ThermalEffect {
 public:
  SurfaceHeat(std::vector<ThermalLaw> laws, SurfaceHeatSettings s) : ThermalEffect(std::move(laws)), s_(std::move(s)) {}
  std::string name() const override { return "surface_heat"; }
  unsigned stages() const override { return kForce; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;
  void save_state(Diagnostics& d) const override;
  void load_state(const Diagnostics& d) override;
  void resume(State&) override { started_ = true; }

 private:
  bool heated(const Particles& p, std::size_t i) const;
  SurfaceHeatSettings s_;
  std::vector<double> area_;  // A_i of the owned particles at the last force pass
  // Totals over all ranks, kept on the root rank (0 elsewhere, so a checkpoint's sum over
  // ranks is the total): the heat that entered and left so far, and the last pass's rates.
  double heat_in_ = 0.0, heat_out_ = 0.0, rate_in_ = 0.0, rate_out_ = 0.0;
  bool started_ = false;
};

// Buoyancy (Boussinesq): the fluid keeps its rest density in the equation of state (no thermal
// expansion of volume, so no acoustic noise from heating) and feels the weight of its density
// change instead: a_i += (rho(T_i) / rho0 - 1) g for free fluid particles of materials with an
// expansion law, g the scene's gravity. Warm fluid (rho(T) < rho0) rises.
class Buoyancy final : public Effect {
 public:
  Buoyancy(std::vector<ExpansionLaw> laws, Vec g, std::vector<int> materials)
      : laws_(std::move(laws)), g_(std::move(g)), materials_(std::move(materials)) {}
  std::string name() const override { return "buoyancy"; }
  unsigned stages() const override { return kForce; }
  bool needs_neighbors() const override { return false; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void force(State& st) override;

 private:
  std::vector<ExpansionLaw> laws_;  // per material
  Vec g_;
  std::vector<int> materials_;  // empty: every material with an expansion law
};

}  // namespace rheo
