#include "physics/thermal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/loops.hpp"
#include "physics/registry.hpp"

namespace rheo {

void TemperatureFromEnergy::pre_force(State& st) {
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) { p.T[i] = law(p, i).temperature(p.e[i]); });
}

void HeatConduction::force(State& st) {
  Particles& p = st.p;
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  // Every pair conducts, solid-solid included; the plain kernel keeps the sum antisymmetric.
  for_each_owned(p, [&](std::size_t i) {
    if (p.hold_T[i]) return;
    const double Vi = st.volume(i);
    const double ki = law(p, i).conductivity;
    double q = 0.0;
    for (std::size_t n = st.neighbors.begin(i); n < st.neighbors.end(i); ++n) {
      const std::uint32_t j = st.neighbors.j(i, n);
      const double r2 = (p.x[i] - p.x[j]).squaredNorm();
      const double kij = formula::pair_conductivity(ki, law(p, j).conductivity, harmonic_);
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
    const ThermalLaw& t = law(p, i);
    if (t.conductivity <= 0.0) continue;
    const double rho = p.rho.empty() ? st.rho0(i) : p.rho[i];
    bound = std::min(bound, c_heat_ * hh * hh * rho * t.specific_heat / t.conductivity);
  }
  b.push_back({"conduction", st.comm->min(bound)});
}

void HeatConduction::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  ExactSum energy;
  double t_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    energy += p.m[i] * p.e[i];
    t_max = std::max(t_max, law(p, i).temperature(p.e[i]));
  }
  d.push_back(st.comm->sum(energy));
  d.push_back(st.comm->max(t_max));
}

int PhaseChange::update(State& st, std::size_t i) const {
  Particles& p = st.p;
  const ThermalLaw& t = law(p, i);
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
  // The neighbourhood marks (uniform fluid, same phase) were made for the old phases: on every
  // rank, since a particle's neighbours may be another rank's.
  if (st.comm->any(froze + melted > 0)) st.forget_neighbourhoods();
}

void PhaseChange::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  ExactSum solid_sum, mass_sum, liquid_sum;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.motion[i] != Motion::free) continue;
    mass_sum += p.m[i];
    if (p.phase[i] == Phase::solid) solid_sum += p.m[i];
    liquid_sum += p.m[i] * law(p, i).liquid_fraction(p.e[i]);
  }
  const Comm& comm = *st.comm;
  const double mass = comm.sum(mass_sum), solid_mass = comm.sum(solid_sum);
  d.push_back(mass > 0.0 ? solid_mass / mass : 0.0);
  d.push_back(comm.sum(liquid_sum));
  d.push_back(static_cast<double>(comm.sum(static_cast<std::int64_t>(froze_))));
  d.push_back(static_cast<double>(comm.sum(static_cast<std::int64_t>(melted_))));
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

// ---- declarations ------------------------------------------------------------------------
EffectSpec temperature_spec() {
  EffectSpec s;
  s.name = "temperature";
  s.internal = true;
  s.summary = "T from e with the latent plateau, for every particle, before the forces.";
  s.created_when = "a listed effect allocates the specific energy (`heat_conduction`, `phase_change`, `heating`)";
  s.stages = kPreForce;
  s.allocates = {Field::thermal};
  s.wanted = [](const SceneFacts& sc) { return sc.needs(Field::thermal); };
  s.create = [](const SceneFacts& sc, const OptionValues*, const std::vector<int>&) {
    return std::make_unique<TemperatureFromEnergy>(sc.laws(&Material::thermal));
  };
  return s;
}

EffectSpec heat_conduction_spec() {
  EffectSpec s;
  s.name = "heat_conduction";
  s.summary = "Temperature from energy for every particle, and conduction between every pair of neighbours "
              "(fluid, solid and wall alike); see [thermal effects](#thermal-effects).";
  s.options = {choice_option("mean", {"arithmetic", "harmonic"},
                             "Pair conductivity `k_ij = kappa_i + kappa_j` (`arithmetic`), or `4 kappa_i kappa_j / "
                             "(kappa_i + kappa_j)` (`harmonic`, for flux continuity at material jumps)."),
               number_option("c_heat", "", "0.1", "Time-step bound `c_heat hh^2 rho c_v / kappa`.").above(0).at_most(1)};
  s.stages = kForce;
  s.allocates = {Field::thermal};
  s.reads_from_neighbours = {Field::thermal, Field::density};
  s.pair_sums = true;
  s.dt_bounds = {"conduction"};
  s.columns = {{"thermal_energy", "mass length^2/time^2", "sum of m e", true},
               {"max_temperature", "temperature", "largest T"}};
  s.rules = {{"`heat_conduction`, and no material has `conductivity > 0`", "`effects.heat_conduction`",
              "no material has conductivity > 0, so nothing would conduct: give a material's conductivity"}};
  s.check = [](const SceneFacts& sc, const OptionValues&, RuleReport& r) {
    bool conducts = sc.materials.empty();
    for (const auto& m : sc.materials) conducts = conducts || m.thermal.conductivity > 0.0;
    if (!conducts)
      r.add("effects.heat_conduction",
            "no material has conductivity > 0, so nothing would conduct: give a material's conductivity");
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<HeatConduction>(sc.laws(&Material::thermal), o->word("mean") == "harmonic", o->number("c_heat"));
  };
  return s;
}

EffectSpec heating_spec() {
  EffectSpec s;
  s.name = "heating";
  s.summary = "A constant volumetric heating rate.";
  s.options = {required_number("rate", "energy/(mass x time)", "`de/dt` added to each heated particle."),
               materials_option("materials", "Materials it heats."),
               boolean_option("surface_only", false,
                              "Heat only particles that `surface` classes as surface (not layer, splash or bulk).")};
  s.options.back().range_doc = "needs effect `surface`";
  s.options.front().range_doc = "any";
  s.stages = kForce;
  s.allocates = {Field::thermal};
  s.rules = {{"`heating: {surface_only: true}` without `surface`", "`effects.heating.surface_only`",
              "needs effect 'surface' to know which particles are on the surface"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    if (o.flag("surface_only") && !sc.has("surface"))
      r.add("effects.heating.surface_only", "needs effect 'surface' to know which particles are on the surface");
  };
  s.create = [](const SceneFacts&, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<Heating>(o->number("rate"), o->at("materials").materials, o->flag("surface_only"));
  };
  return s;
}

EffectSpec phase_change_spec() {
  EffectSpec s;
  s.name = "phase_change";
  s.summary = "Free particles freeze and melt according to their energy, with a hysteresis band.";
  s.options = {number_option("temperature_band", "temperature", "0",
                             "Width of the band, as a temperature, for materials with `latent_heat: 0` (ignored "
                             "where `latent_heat > 0`).")
                   .at_least(0)};
  s.stages = kPostDrift;
  s.allocates = {Field::thermal};
  s.columns = {{"solid_fraction", "", "solid share of the free particles' mass"},
               {"liquid_mass", "mass", "sum of m x liquid fraction over free particles"},
               {"froze_total", "", "freezing events so far"},
               {"melted_total", "", "melting events so far"}};
  s.rules = {{"`phase_change`, and the material of a free body has no `melt_temperature`", "`materials.NAME`",
              "effect 'phase_change' needs melt_temperature for every material of a free body"},
             {"`phase_change`, the material of a free body has `latent_heat: 0`, and `temperature_band` is 0",
              "`effects.phase_change`",
              "material 'NAME' has no latent heat: give latent_heat > 0 or temperature_band > 0 (the hysteresis "
              "band that keeps particles from flipping back and forth)"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    const std::vector<bool> free_material = sc.free_materials();
    for (std::size_t k = 0; k < sc.materials.size(); ++k) {
      if (!free_material[k]) continue;
      const Material& m = sc.materials[k];
      if (!sc.melt_temperature_given[k])
        r.add("materials." + m.name, "effect 'phase_change' needs melt_temperature for every material of a free body");
      if (m.thermal.latent_heat <= 0.0 && o.number("temperature_band") <= 0.0)
        r.add("effects.phase_change", "material '" + m.name +
                                          "' has no latent heat: give latent_heat > 0 or temperature_band > 0 "
                                          "(the hysteresis band that keeps particles from flipping back and forth)");
    }
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<PhaseChange>(sc.laws(&Material::thermal), o->number("temperature_band"));
  };
  return s;
}

}  // namespace rheo
