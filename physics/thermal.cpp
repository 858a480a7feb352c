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

void HeatConduction::pre_force(State& st) {
  Particles& p = st.p;
  const auto kv = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  // Reads the temperatures of particles that are not held and writes those of held ones only.
  for_each_owned(p, [&](std::size_t i) {
    if (!p.hold_T[i]) return;
    double num = 0.0, den = 0.0;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (p.hold_T[j] || law(p, j).conductivity <= 0.0) continue;
      const double w = kv.value(q, (p.x[i] - p.x[j]).squaredNorm());
      num += w * p.T[j];
      den += w;
    }
    const double held = law(p, i).temperature(p.e[i]);
    p.T[i] = den > 0.0 ? 2.0 * held - num / den : held;
  });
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

int PhaseChange::decide(const State& st, std::size_t i) const {
  const Particles& p = st.p;
  const ThermalLaw& t = law(p, i);
  const double e_solid = t.specific_heat * t.melt_temperature;
  const double band = t.latent_heat > 0.0 ? t.latent_heat : t.specific_heat * band_T_;
  if (p.phase[i] == Phase::fluid && p.e[i] < e_solid) return -1;
  if (p.phase[i] == Phase::solid && p.e[i] > e_solid + band) return 1;
  return 0;
}

int PhaseChange::update(State& st, std::size_t i) const {
  const int change = decide(st, i);
  if (change != 0) st.p.phase[i] = change < 0 ? Phase::solid : Phase::fluid;
  return change;
}

bool PhaseChange::touches_anchored_solid(const State& st, std::size_t i) {
  const Particles& p = st.p;
  if (st.neighbors.rows() <= i) return false;  // no effect needs neighbours: nothing to anchor to
  for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
    const std::uint32_t j = st.neighbors.j(i, q);
    if (p.phase[j] == Phase::solid && p.motion[j] == Motion::anchored) return true;
  }
  return false;
}

void PhaseChange::post_drift(State& st) {
  Particles& p = st.p;
  // Walls (fixed or driven solids) never melt: they are boundaries, not material. Every decision
  // reads the phases and motions the step started with (owned and halo copies alike), so it does
  // not depend on the order of the loop or on the ranks: first decide, then apply.
  changes_.clear();
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (changes_phase(p.motion[i]))
      if (const int change = decide(st, i); change != 0) changes_.push_back({i, change, false});
  // A free particle that freezes against an anchored solid is anchored too (it solidifies onto
  // the solid attached to the container); elsewhere it stays free (a crystal in the melt).
  for (Change& c : changes_) c.anchor = c.change < 0 && p.motion[c.i] == Motion::free && touches_anchored_solid(st, c.i);
  std::size_t froze = 0, melted = 0;
  for (const Change& c : changes_) {
    p.phase[c.i] = c.change < 0 ? Phase::solid : Phase::fluid;
    if (c.change > 0 && p.motion[c.i] == Motion::anchored) p.motion[c.i] = Motion::free;
    if (c.anchor) {
      p.motion[c.i] = Motion::anchored;
      p.v[c.i].setZero();
    }
    froze += c.change < 0;
    melted += c.change > 0;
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
    if (!changes_phase(p.motion[i])) continue;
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
    if (picks(materials_, p.material[i])) p.de[i] += rate_;
  });
}

bool SurfaceHeat::heated(const Particles& p, std::size_t i) const {
  if (p.hold_T[i]) return false;
  if (!p.surface.empty() && p.surface[i] == SurfaceClass::bulk) return false;
  return picks(s_.materials, p.material[i]);
}

void SurfaceHeat::force(State& st) {
  Particles& p = st.p;
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  area_.assign(p.n_local, 0.0);
  std::vector<double> q_in(p.n_local, 0.0), q_out(p.n_local, 0.0);
  for_each_owned(p, [&](std::size_t i) {
    if (!heated(p, i)) return;
    Vec g = Vec::Zero();
    for (std::size_t n = st.neighbors.begin(i); n < st.neighbors.end(i); ++n) {
      const std::uint32_t j = st.neighbors.j(i, n);
      const Vec xij = p.x[i] - p.x[j];
      g += st.volume(j) * grad.factor(n, xij.squaredNorm()) * xij;
    }
    const double Vi = st.volume(i);
    // A splash particle (too few neighbours for a colour gradient) is a droplet: the surface of
    // a circle or sphere of its volume.
    const bool splash = !p.surface.empty() && p.surface[i] == SurfaceClass::splash;
    const double A = !splash ? 2.0 * Vi * g.norm()
                     : p.dim == 2 ? 2.0 * std::sqrt(M_PI * Vi) : std::cbrt(36.0 * M_PI * Vi * Vi);
    const double T = p.T[i], T4 = T * T * T * T, Tinf4 = s_.T_inf * s_.T_inf * s_.T_inf * s_.T_inf;
    // The exchange with the surroundings, linearly implicit over the step: divided by 1 + dt
    // lambda, lambda = A k / (m c_v) with k = h + 4 eps sigma max(T, T_inf)^3, at least the
    // secant slope of q, so a step never carries T past T_inf (a hot particle the flow has just
    // brought to the surface, at a dt set while it was inside). First order in dt: the dt bound
    // keeps dt lambda <= c_surface where the surface is known.
    const double Tmax = std::max(T, s_.T_inf);
    const double k = s_.h + 4.0 * s_.emissivity * s_.sigma * Tmax * Tmax * Tmax;
    const double lambda = A * k / (p.m[i] * law(p, i).specific_heat);
    const double exchange = (s_.h * (s_.T_inf - T) + s_.emissivity * s_.sigma * (Tinf4 - T4)) / (1.0 + st.dt * lambda);
    const double Q = (s_.flux + exchange) * A;
    area_[i] = A;
    p.de[i] += Q / p.m[i];
    (Q > 0.0 ? q_in[i] : q_out[i]) = std::abs(Q);
  });
  ExactSum in, out;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    in += q_in[i];
    out += q_out[i];
  }
  const double rate_in = st.comm->sum(in), rate_out = st.comm->sum(out);
  if (!st.comm->root()) return;
  // The rates of this pass enter e in this step's second half kick and the next step's first:
  // the step's heat is dt/2 (last pass's rate + this one's). The pass at set-up only records.
  if (started_) {
    heat_in_ += 0.5 * st.dt * (rate_in_ + rate_in);
    heat_out_ += 0.5 * st.dt * (rate_out_ + rate_out);
  }
  started_ = true;
  rate_in_ = rate_in;
  rate_out_ = rate_out;
}

void SurfaceHeat::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  const Particles& p = st.p;
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < std::min(p.n_local, area_.size()); ++i) {
    if (area_[i] <= 0.0) continue;
    const double T = std::max(p.T[i], s_.T_inf);
    const double stiffness = s_.h + 4.0 * s_.emissivity * s_.sigma * T * T * T;  // d(-q)/dT
    if (stiffness > 0.0) bound = std::min(bound, s_.c_surface * p.m[i] * law(p, i).specific_heat / (area_[i] * stiffness));
  }
  b.push_back({"surface_heat", st.comm->min(bound)});
}

void SurfaceHeat::diagnostics(const State& st, std::vector<double>& d) const {
  ExactSum area, in, out;
  for (std::size_t i = 0; i < std::min(st.p.n_local, area_.size()); ++i) area += area_[i];
  in += heat_in_;
  out += heat_out_;
  d.push_back(st.comm->sum(in));
  d.push_back(st.comm->sum(out));
  d.push_back(st.comm->sum(area));
}

void SurfaceHeat::save_state(Diagnostics& d) const {
  d.emplace_back("heat_in", heat_in_);
  d.emplace_back("heat_out", heat_out_);
  d.emplace_back("rate_in", rate_in_);
  d.emplace_back("rate_out", rate_out_);
}

void SurfaceHeat::load_state(const Diagnostics& d) {
  for (const auto& [key, value] : d) {
    if (key == "heat_in") heat_in_ = value;
    if (key == "heat_out") heat_out_ = value;
    if (key == "rate_in") rate_in_ = value;
    if (key == "rate_out") rate_out_ = value;
  }
}

void Buoyancy::force(State& st) {
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) {
    if (p.motion[i] != Motion::free || p.phase[i] != Phase::fluid) return;
    const ExpansionLaw& law = laws_[static_cast<std::size_t>(p.material[i])];
    if (!law.given) return;
    if (!picks(materials_, p.material[i])) return;
    p.a[i] += (law.density_ratio(p.T[i]) - 1.0) * g_;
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
               number_option("c_heat", "", "0.1", "Time-step bound `c_heat hh^2 rho c_v / kappa`.").above(0).at_most(1),
               choice_option("held", {"centre", "mirrored"},
                             "Where a held particle's temperature applies: at its centre, or (`mirrored`) on the "
                             "plane between it and its free neighbours, the face of a wall of held rows: it takes "
                             "`2 T_held` minus their kernel-weighted mean temperature.")};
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
    return std::make_unique<HeatConduction>(sc.laws(&Material::thermal), o->word("mean") == "harmonic", o->number("c_heat"),
                                            o->word("held") == "mirrored");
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

EffectSpec surface_heat_spec() {
  EffectSpec s;
  s.name = "surface_heat";
  s.summary = "Heat through the free surface of chosen materials: a prescribed flux, convection to a surrounding "
              "temperature and radiation; see [thermal effects](#thermal-effects).";
  s.options = {number_option("flux", "power/length^2", "0", "Prescribed heat flux into the body per unit area."),
               number_option("h", "power/(length^2 temperature)", "0",
                             "Convection coefficient: `h (T_inf - T)` per unit area.").at_least(0),
               number_option("T_inf", "temperature", "0", "Temperature of the surroundings (convection and radiation)."),
               number_option("emissivity", "", "0", "Radiation `emissivity sigma (T_inf^4 - T^4)` per unit area; "
                                                     "temperatures absolute.").at_least(0).at_most(1),
               number_option("sigma", "power/(length^2 temperature^4)", "5.670374419e-8",
                             "Stefan-Boltzmann constant in the scene's units (the default is SI).").above(0),
               materials_option("materials", "Materials whose free surface exchanges heat."),
               number_option("c_surface", "", "0.25",
                             "Time-step bound `c_surface m c_v / (A (h + 4 emissivity sigma T^3))`.").above(0).at_most(1)};
  s.options[0].range_doc = "any";
  s.options[2].range_doc = "any; `>= 0` with radiation";
  s.stages = kForce;
  s.allocates = {Field::thermal};
  s.reads_from_neighbours = {Field::density};
  s.pair_sums = true;
  s.dt_bounds = {"surface_heat"};
  s.columns = {{"heat_in", "mass length^2/time^2", "heat that entered through the surface so far"},
               {"heat_out", "mass length^2/time^2", "heat that left through the surface so far"},
               {"heated_area", "length^(dim-1)", "free-surface area of the chosen materials, sum of A_i"}};
  s.rules = {{"`surface_heat` with nothing to exchange (flux, h and emissivity all 0)", "`effects.surface_heat`",
              "flux, h and emissivity are all 0: no heat would cross the surface"},
             {"`surface_heat` with radiation and `T_inf < 0`", "`effects.surface_heat.T_inf`",
              "radiation needs absolute temperatures: T_inf must be >= 0"},
             {"`surface_heat` on the material of a free fluid body (or of any free body with `phase_change`) "
              "without effect `surface`", "`effects.surface_heat`",
              "material 'NAME' flows (a free fluid body, or one that can melt): add effect 'surface' so that only "
              "surface particles exchange heat"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    if (o.number("flux") == 0.0 && o.number("h") == 0.0 && o.number("emissivity") == 0.0)
      r.add("effects.surface_heat", "flux, h and emissivity are all 0: no heat would cross the surface");
    if (o.number("emissivity") > 0.0 && o.number("T_inf") < 0.0)
      r.add("effects.surface_heat.T_inf", "radiation needs absolute temperatures: T_inf must be >= 0");
    if (sc.has("surface")) return;
    // Particles that flow leave their lattice: a free fluid body, or a free body that can melt.
    const std::vector<int>& chosen = o.at("materials").materials;
    for (const BodyFacts& b : sc.bodies) {
      const bool picked = picks(chosen, b.material);
      const bool flows = (b.motion == Motion::free && b.phase == Phase::fluid) ||
                         (changes_phase(b.motion) && sc.has("phase_change"));
      if (picked && flows) {
        r.add("effects.surface_heat", "material '" + sc.materials[static_cast<std::size_t>(b.material)].name +
                                          "' flows (a free fluid body, or one that can melt): add effect 'surface' "
                                          "so that only surface particles exchange heat");
        return;
      }
    }
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    SurfaceHeatSettings set;
    set.flux = o->number("flux");
    set.h = o->number("h");
    set.T_inf = o->number("T_inf");
    set.emissivity = o->number("emissivity");
    set.sigma = o->number("sigma");
    set.c_surface = o->number("c_surface");
    set.materials = o->at("materials").materials;
    return std::make_unique<SurfaceHeat>(sc.laws(&Material::thermal), set);
  };
  return s;
}

EffectSpec buoyancy_spec() {
  EffectSpec s;
  s.name = "buoyancy";
  s.summary = "Buoyancy of warm and cold fluid (Boussinesq): `(rho(T) / rho0 - 1) g` on free fluid particles of "
              "materials with `expansion`; see [thermal effects](#thermal-effects).";
  s.options = {materials_option("materials", "Materials it acts on (of those, only materials with `expansion`).")};
  s.stages = kForce;
  s.allocates = {Field::thermal};
  // The wall pass weighs each fluid neighbour with its buoyancy: it reads their temperature.
  s.reads_from_neighbours = {Field::thermal};
  s.rules = {{"`buoyancy` without `gravity`", "`effects.buoyancy`",
              "needs effect 'gravity': buoyancy is the weight of the density change"},
             {"`buoyancy`, and none of its materials has `expansion`", "`effects.buoyancy`",
              "none of its materials has an expansion law: give materials.NAME.expansion"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    if (!sc.has("gravity")) r.add("effects.buoyancy", "needs effect 'gravity': buoyancy is the weight of the density change");
    const std::vector<int>& chosen = o.at("materials").materials;
    bool any = false;
    for (std::size_t k = 0; k < sc.materials.size(); ++k)
      any = any || (sc.materials[k].expansion.given &&
                    picks(chosen, static_cast<int>(k)));
    if (!any) r.add("effects.buoyancy", "none of its materials has an expansion law: give materials.NAME.expansion");
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    const OptionValues* g = sc.options("gravity");
    return std::make_unique<Buoyancy>(sc.laws(&Material::expansion), g ? g->at("acceleration").vec : Vec(Vec::Zero()),
                                      o->at("materials").materials);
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
  s.columns = {{"solid_fraction", "", "solid share of the mass of the free and anchored particles"},
               {"liquid_mass", "mass", "sum of m x liquid fraction over the free and anchored particles"},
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
