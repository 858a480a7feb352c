#pragma once
// Heat and phase (MODEL.md section 8): conduction, temperature from energy with the latent
// plateau, freezing and melting with the full latent band, volumetric heating.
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
  HeatConduction(std::vector<ThermalLaw> laws, bool harmonic, double c_heat)
      : ThermalEffect(std::move(laws)), harmonic_(harmonic), c_heat_(c_heat) {}
  std::string name() const override { return "heat_conduction"; }
  unsigned stages() const override { return kForce; }
  void allocate(Particles& p) const override { p.allocate(Field::thermal); }
  void force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;

 private:
  bool harmonic_;
  double c_heat_;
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
  // Applies the phase rule to particle i; returns +1 melted, -1 froze, 0 unchanged.
  int update(State& st, std::size_t i) const;

 private:
  double band_T_;
  std::size_t froze_ = 0, melted_ = 0;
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

}  // namespace rheo
