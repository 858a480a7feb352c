#include "physics/thermal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/loops.hpp"

namespace rheo {

namespace {
const ThermalLaw& law(const State& st, std::size_t i) {
  return st.materials[static_cast<std::size_t>(st.p.material[i])].thermal;
}
}  // namespace

void TemperatureFromEnergy::pre_force(State& st) {
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) { p.T[i] = law(st, i).temperature(p.e[i]); });
}

void HeatConduction::force(State& st) {
  Particles& p = st.p;
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  // Every pair conducts, solid-solid included; the plain kernel keeps the sum antisymmetric.
  for_each_owned(p, [&](std::size_t i) {
    if (p.hold_T[i]) return;
    const double Vi = st.volume(i);
    const double ki = law(st, i).conductivity;
    double q = 0.0;
    for (std::size_t n = st.neighbors.begin(i); n < st.neighbors.end(i); ++n) {
      const std::uint32_t j = st.neighbors.j(i, n);
      const double r2 = (p.x[i] - p.x[j]).squaredNorm();
      const double kij = formula::pair_conductivity(ki, law(st, j).conductivity, harmonic_);
      q += formula::heat_flow(Vi, st.volume(j), kij, p.T[i], p.T[j], grad.factor(n, r2));
    }
    p.de[i] += q / p.m[i];
  });
}

void HeatConduction::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  const Particles& p = st.p;
  const double hh = st.kernel.smoothing_length();
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const ThermalLaw& t = law(st, i);
    if (t.conductivity <= 0.0) continue;
    const double rho = p.rho.empty() ? st.rho0(i) : p.rho[i];
    bound = std::min(bound, c_heat_ * hh * hh * rho * t.specific_heat / t.conductivity);
  }
  if (std::isfinite(bound)) b.push_back({"conduction", bound});
}

void HeatConduction::diagnostics(const State& st, Diagnostics& d) const {
  const Particles& p = st.p;
  double energy = 0.0, t_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    energy += p.m[i] * p.e[i];
    t_max = std::max(t_max, law(st, i).temperature(p.e[i]));
  }
  d.emplace_back("thermal_energy", energy);
  d.emplace_back("max_temperature", t_max);
}

int PhaseChange::update(State& st, std::size_t i) const {
  Particles& p = st.p;
  const ThermalLaw& t = law(st, i);
  const double e_solid = t.specific_heat * t.melt_temperature;
  const double band = t.latent_heat > 0.0 ? t.latent_heat : t.specific_heat * band_T_;
  if (p.phase[i] == Phase::fluid && p.e[i] < e_solid) {
    p.phase[i] = Phase::solid;
    return -1;
  }
  if (p.phase[i] == Phase::solid && p.e[i] > e_solid + band) {
    p.phase[i] = Phase::fluid;
    return 1;
  }
  return 0;
}

void PhaseChange::post_drift(State& st) {
  Particles& p = st.p;
  std::size_t froze = 0, melted = 0;
  // Walls (fixed or driven solids) never melt: they are boundaries, not material.
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.motion[i] != Motion::free) continue;
    const int change = update(st, i);
    froze += change < 0;
    melted += change > 0;
  }
  froze_ += froze;
  melted_ += melted;
  // The neighbourhood marks (uniform fluid, same phase) were made for the old phases.
  if (froze + melted > 0) st.forget_neighbourhoods();
}

void PhaseChange::diagnostics(const State& st, Diagnostics& d) const {
  const Particles& p = st.p;
  double solid_mass = 0.0, mass = 0.0, liquid = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.motion[i] != Motion::free) continue;
    mass += p.m[i];
    if (p.phase[i] == Phase::solid) solid_mass += p.m[i];
    liquid += p.m[i] * law(st, i).liquid_fraction(p.e[i]);
  }
  d.emplace_back("solid_fraction", mass > 0.0 ? solid_mass / mass : 0.0);
  d.emplace_back("liquid_mass", liquid);
  d.emplace_back("froze_total", static_cast<double>(froze_));
  d.emplace_back("melted_total", static_cast<double>(melted_));
}

void PhaseChange::save_state(Diagnostics& d) const {
  d.emplace_back("froze", static_cast<double>(froze_));
  d.emplace_back("melted", static_cast<double>(melted_));
}

void PhaseChange::load_state(const Diagnostics& d) {
  for (const auto& [key, value] : d) {
    if (key == "froze") froze_ = static_cast<std::size_t>(value);
    if (key == "melted") melted_ = static_cast<std::size_t>(value);
  }
}

void Heating::force(State& st) {
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) {
    if (p.hold_T[i]) return;
    if (surface_only_ && (p.surface.empty() || p.surface[i] != SurfaceClass::surface)) return;
    if (materials_.empty() ||
        std::find(materials_.begin(), materials_.end(), p.material[i]) != materials_.end())
      p.de[i] += rate_;
  });
}

}  // namespace rheo
