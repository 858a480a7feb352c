// Declarations of the fluid effects (physics/effects.hpp, physics/fluid.cpp): density,
// reproducing kernels, pressure, gradients, viscosity, the fluid force pass and continuity.
#include <memory>

#include "physics/effects.hpp"
#include "physics/registry.hpp"

namespace rheo {

namespace {
// What the fluid passes of a scene compute, decided once from its listed effects and read by
// the declarations of gradients, fluid_forces and continuity.
struct FluidPlan {
  bool split = false;       // continuity.update: split (drho from the force pass)
  bool force_pass = false;  // a pressure, viscous or split-continuity term to sum
  bool need_grad_v = false, need_grad_rho = false;
  bool grad_rho_in_forces = false;  // the force pass sums grad rho (no Gradients pass for it)
  FluidForceSettings forces;
};

FluidPlan fluid_plan(const SceneFacts& sc) {
  FluidPlan f;
  const OptionValues* continuity = sc.options("continuity");
  const OptionValues* av = sc.options("artificial_viscosity");
  f.split = continuity && continuity->word("update") == "split";
  FluidForceSettings& s = f.forces;
  s.pressure = sc.has("pressure");
  s.viscous = sc.has("viscosity");
  s.walls = sc.has("walls");
  s.continuity = f.split;
  if (continuity) {
    const OptionValue& d = continuity->at("diffusion");
    s.diffusion = d.automatic ? -1.0 : d.number;
    s.antuono = continuity->word("form") != "fluctuation";
  }
  if (av) {
    s.artificial_viscosity = true;
    s.av_coefficient = av->number("coefficient");
    s.av_reconstruct = av->flag("reconstruct");
    s.av_walls = av->flag("walls");
  }
  bool power_law = false;
  for (const auto& m : sc.materials) power_law = power_law || m.viscosity.type == ViscosityType::power_law;
  // grad v for the AV's midpoint reconstruction (not Monaghan's raw difference) and the
  // power-law shear rate.
  f.need_grad_v = (s.artificial_viscosity && s.av_reconstruct) || (s.viscous && power_law);
  // The density gradient of the diffusion: at x^{n+1} for the next rates. With the leapfrog
  // continuity and shifting, shifting's own gradient pass at x^n (it runs first at the drift)
  // gives it, so no pass here.
  f.need_grad_rho = continuity && (sc.rk_order >= 1 || s.antuono) && (f.split || !sc.has("shifting"));
  f.force_pass = s.pressure || s.viscous || f.split;
  // Without grad v, and with the leapfrog continuity (the split's force pass reads the
  // neighbours' grad rho as it goes), grad rho is summed in the force pass: same positions, same
  // densities, one traversal fewer (bit-identical results).
  f.grad_rho_in_forces = f.need_grad_rho && !f.need_grad_v && !f.split && f.force_pass;
  s.density_gradient = f.grad_rho_in_forces;
  return f;
}

bool any_pair_sums(const SceneFacts& sc) {
  for (const ListedEffect& e : sc.effects)
    if (const EffectSpec* s = find_effect(e.name); s && s->pair_sums) return true;
  return false;
}

void need(bool ok, RuleReport& report, const std::string& path, const std::string& message) {
  if (!ok) report.add(path, message);
}

// Fluid and solid bodies meet, and a fluid force acts: walls must push back. Reported once,
// by pressure, or by viscosity when pressure is off.
void check_fluid_meets_solid(const SceneFacts& sc, RuleReport& report) {
  need(!(sc.has_body(Phase::fluid) && sc.has_body(Phase::solid) && !sc.has("walls")), report, "effects",
       "fluid meets solid bodies: add effect 'walls' so solids push back on the fluid");
}
}  // namespace

EffectSpec summation_spec() {
  EffectSpec s;
  s.name = "summation";
  s.summary = "Density of fluid particles by summation, `rho_i = m_i W(0) + sum_j m_j W_ij`.";
  s.options = {boolean_option("same_mass", false,
                              "Use `m_i` for `m_j` in the sum (Hu & Adams 2006, for large density ratios).")};
  s.stages = kPreForce;
  s.allocates = {Field::density};
  s.pair_sums = true;
  s.rules = {{"`continuity` and `summation` both on", "`effects.summation`",
              "density comes from either 'continuity' or 'summation', not both"}};
  s.check = [](const SceneFacts& sc, const OptionValues&, RuleReport& r) {
    need(!sc.has("continuity"), r, "effects.summation", "density comes from either 'continuity' or 'summation', not both");
  };
  s.create = [](const SceneFacts&, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<DensitySummation>(SummationSettings{o->flag("same_mass")});
  };
  return s;
}

EffectSpec rk_spec() {
  EffectSpec s;
  s.name = "rk";
  s.internal = true;
  s.summary = "Reproducing-kernel coefficients of every particle (kernel types `rk0`, `rk1`, `rk2`).";
  s.created_when = "the kernel is `rk0`, `rk1` or `rk2` and an effect sums over neighbours";
  s.stages = kPreForce;
  s.allocates = {Field::rk};
  s.reads_kernel_values = true;
  s.reads_from_neighbours = {Field::density};
  s.columns = {{"rk_fallbacks", "", "particles on the plain kernel (too few neighbours, singular moments, free surface)"}};
  s.wanted = [](const SceneFacts& sc) { return sc.rk_order >= 0 && any_pair_sums(sc); };
  s.create = [](const SceneFacts& sc, const OptionValues*, const std::vector<int>&) {
    RKSettings rk;
    rk.order = sc.rk_order;
    rk.z_min = sc.z_min;
    // Free-surface particles use the plain kernel (RKSettings::surface_divr), with the
    // threshold the `surface` effect classes them by, plus 0.1: the RK moments see the wall
    // volumes of the previous step (walls update after them), so a margin keeps every particle
    // that `surface` classes as surface on the plain kernel. Not in a domain periodic along
    // every axis: there is no free surface there, and in a disordered bulk (Taylor-Green without
    // shifting) the test caught interior particles and cost accuracy (docs/accuracy-cost.md).
    bool all_periodic = true;
    for (int a = 0; a < sc.dim; ++a) all_periodic = all_periodic && sc.domain.periodic(a);
    if (!all_periodic) {
      const OptionValues* surface = sc.options("surface");
      rk.surface_divr = 0.1 + (surface && surface->number("divr_threshold") > 0.0 ? surface->number("divr_threshold")
                                                                                   : (sc.dim == 2 ? 1.5 : 2.5));
    }
    return std::make_unique<RKCorrection>(rk);
  };
  return s;
}

EffectSpec pressure_spec() {
  EffectSpec s;
  s.name = "pressure";
  s.summary = "Fluid pressure from each material's equation of state, and the pressure force "
              "`-V_i V_j (P_i + P_j) grad W_ij`.";
  s.options = {number_option("cfl", "", "0.25", "Time-step bound `cfl hh / (c_max + v_max)` over fluid particles.")
                   .above(0)
                   .at_most(1),
               boolean_option("corrected_gradient", false,
                              "Correct the kernel gradient of the pressure pairs, `L_ij grad W_ij` with `L_i = (sum_j V_j "
                              "grad W_ij (x_j - x_i)^T)^-1` (Bonet & Lok 1999), symmetrised so momentum is conserved: a "
                              "linear pressure is then differentiated exactly on a disordered or sheared lattice. For slow "
                              "viscous flow under gravity (a film, a melt layer), where the plain sum turns the hydrostatic "
                              "gradient into a spurious shear force; see [corrected pressure gradient]"
                              "(#corrected-pressure-gradient). Plain kernels only.")};
  s.stages = kPreForce;  // its force term is summed in the fluid force pass
  s.allocates = {Field::pressure, Field::grad_correction};  // the second with corrected_gradient
  s.reads_from_neighbours = {Field::pressure, Field::density, Field::grad_correction};
  s.pair_sums = true;
  s.dt_bounds = {"cfl"};
  s.columns = {{"max_density_error", "", "largest |rho / rho0 - 1| over fluid particles"}};
  s.rules = {{"`pressure` without `continuity` or `summation`", "`effects.pressure`",
              "needs a density: add effect 'continuity' or 'summation'"},
             {"fluid and solid bodies, `pressure` or `viscosity` on, no `walls`", "`effects`",
              "fluid meets solid bodies: add effect 'walls' so solids push back on the fluid"},
             {"`corrected_gradient: true` with an `rk` kernel", "`effects.pressure.corrected_gradient`",
              "corrects the plain kernel's gradient: the rk kernels are exact for linear fields already"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    need(sc.has("continuity") || sc.has("summation"), r, "effects.pressure",
         "needs a density: add effect 'continuity' or 'summation'");
    check_fluid_meets_solid(sc, r);
    if (o.flag("corrected_gradient") && sc.rk_order >= 0)
      r.add("effects.pressure.corrected_gradient",
            "corrects the plain kernel's gradient: the rk kernels are exact for linear fields already");
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<Pressure>(sc.materials, o->number("cfl"), o->flag("corrected_gradient"));
  };
  return s;
}

EffectSpec gradients_spec() {
  EffectSpec s;
  s.name = "gradients";
  s.internal = true;
  s.summary = "grad v and the renormalised grad rho in difference form, for the effects that read them.";
  s.created_when = "grad v is needed (`artificial_viscosity` with `reconstruct`, `viscosity` with a power-law "
                   "material) or grad rho is needed by `continuity` and no other pass sums it";
  s.stages = kPreForce;
  s.allocates = {Field::velocity_grad, Field::density_grad};
  s.reads_from_neighbours = {Field::density};
  s.wanted = [](const SceneFacts& sc) {
    const FluidPlan f = fluid_plan(sc);
    return f.need_grad_v || (f.need_grad_rho && !f.grad_rho_in_forces);
  };
  s.create = [](const SceneFacts& sc, const OptionValues*, const std::vector<int>&) {
    const FluidPlan f = fluid_plan(sc);
    return std::make_unique<Gradients>(f.need_grad_v, f.need_grad_rho, true);
  };
  return s;
}

EffectSpec viscosity_spec() {
  EffectSpec s;
  s.name = "viscosity";
  s.summary = "Per-particle viscosity from the material's law, and the viscous force of Morris et al. 1997.";
  s.options = {number_option("c_visc", "", "0.125", "Time-step bound `c_visc hh^2 rho / eta` over fluid particles.")
                   .above(0)
                   .at_most(1)};
  s.stages = kPreForce;  // its force term is summed in the fluid force pass
  s.allocates = {Field::viscosity};
  s.reads_from_neighbours = {Field::viscosity, Field::density};
  s.pair_sums = true;
  s.dt_bounds = {"viscous"};
  s.rules = {{"fluid and solid bodies, `viscosity` on (and `pressure` off), no `walls`", "`effects`",
              "fluid meets solid bodies: add effect 'walls' so solids push back on the fluid"}};
  s.check = [](const SceneFacts& sc, const OptionValues&, RuleReport& r) {
    if (!sc.has("pressure")) check_fluid_meets_solid(sc, r);
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<Viscosity>(sc.laws(&Material::viscosity), sc.laws(&Material::thermal), o->number("c_visc"));
  };
  return s;
}

EffectSpec artificial_viscosity_spec() {
  EffectSpec s;
  s.name = "artificial_viscosity";
  s.summary = "Adds a term `q (rho_i + rho_j)` to the pressure of fluid-fluid pairs, with the velocity "
              "difference reconstructed to the pair midpoint.";
  s.options = {required_number("coefficient", "", "`zeta`.").at_least(0),
               boolean_option("reconstruct", true,
                              "`false`: the raw velocity difference `v_ij` (Monaghan's form; its effective viscosity "
                              "is about `zeta h c / 8`), as in most WCSPH codes."),
               boolean_option("walls", false,
                              "Also on fluid-solid pairs, with the raw velocity difference: a friction on walls (the "
                              "dynamic-boundary treatment of WCSPH codes).")};
  s.reads_from_neighbours = {Field::velocity_grad, Field::density};
  s.pair_sums = true;
  s.rules = {{"`artificial_viscosity` without `pressure`", "`effects.artificial_viscosity`",
              "acts through the pressure term: add effect 'pressure'"}};
  s.check = [](const SceneFacts& sc, const OptionValues&, RuleReport& r) {
    need(sc.has("pressure"), r, "effects.artificial_viscosity", "acts through the pressure term: add effect 'pressure'");
  };
  // Its term is summed in the fluid force pass.
  s.create = [](const SceneFacts&, const OptionValues*, const std::vector<int>&) { return std::unique_ptr<Effect>(); };
  return s;
}

EffectSpec fluid_forces_spec() {
  EffectSpec s;
  s.name = "fluid_forces";
  s.internal = true;
  s.summary = "The fluid pair forces in one pass: pressure, artificial and physical viscosity, and with "
              "`continuity: {update: split}` the density rate.";
  s.created_when = "`pressure` or `viscosity` is on, or `continuity` has `update: split`";
  s.stages = kForce | kDensityRate;
  s.allocates = {Field::density, Field::density_grad};
  s.reads_from_neighbours = {Field::pressure, Field::density, Field::viscosity, Field::velocity_grad,
                             Field::density_grad, Field::interface};
  s.wanted = [](const SceneFacts& sc) { return fluid_plan(sc).force_pass; };
  s.create = [](const SceneFacts& sc, const OptionValues*, const std::vector<int>&) {
    return std::make_unique<FluidForces>(fluid_plan(sc).forces, sc.materials);
  };
  return s;
}

EffectSpec continuity_spec() {
  EffectSpec s;
  s.name = "continuity";
  s.summary = "Density from `drho/dt = -rho div v + D`, where `D` is density diffusion.";
  OptionSpec diffusion;
  diffusion.key = "diffusion";
  diffusion.type = OptionType::auto_or_number;
  diffusion.unit = "length^2/time";
  diffusion.default_value = "auto";
  diffusion.auto_means = "0.1 h c / 3 per material";
  diffusion.default_doc = "`auto`: `0.1 h c / 3`, with `c` the particle's material sound speed";
  diffusion.doc = "Diffusion coefficient `xi`; 0 switches diffusion off.";
  diffusion.at_least(0);
  OptionSpec form = choice_option(
      "form", {"antuono", "fluctuation"},
      "`antuono`: Antuono et al. form with the linear part of rho removed, using the density gradient "
      "(renormalised, or from the RK1/RK2 kernel). `fluctuation`: diffuses `rho - rho0`. `fluctuation` is "
      "refused with `rk1` and `rk2` kernels. Either form acts between particles of one material only, and the "
      "density gradient leaves out fluid neighbours of other materials (walls count, their density scaled to "
      "the particle's rest density).");
  form.default_doc = "`fluctuation` for plain kernels without `gravity`/`body_force`; else `antuono`";
  // The fluctuation form for plain kernels (MODEL.md section 3), except under a body force,
  // where diffusing rho - rho0 works against the hydrostatic density (the tank's bottom pressure
  // drifts 10 % in 100 periods); RK kernels always use the Antuono form.
  form.default_of = [](const SceneFacts& sc) {
    return sc.rk_order >= 1 || sc.has("gravity") || sc.has("body_force") ? "antuono" : "fluctuation";
  };
  OptionSpec update = choice_option(
      "update", {"leapfrog", "split"},
      "When the density advances. `leapfrog`: after the first half kick, `drho` at `x^n` with the kicked "
      "velocity `v^{n+1/2}`, and `rho += dt drho` the whole step, so the next forces see the density of the "
      "velocity they kick (stable to about twice the Courant number; ARCHITECTURE.md says why). `split`: "
      "MODEL.md section 10 as written and the reference's, `rho += dt/2 drho` at the drift and again after the "
      "forces, `drho` from the force pass; the pressure then lags the velocity a step, and the Taylor-Green "
      "vortex needs `dt <= 0.1 dx / c`.");
  s.options = {diffusion, form, update};
  s.stages = kPreDrift;
  s.allocates = {Field::density, Field::density_grad};
  s.reads_from_neighbours = {Field::density, Field::density_grad};
  s.pair_sums = true;
  s.rules = {{"`continuity: {form: fluctuation}` with kernel `rk1` or `rk2`", "`effects.continuity.form`",
              "RK1/RK2 kernels use the antuono form"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    need(!(o.word("form") == "fluctuation" && sc.rk_order >= 1), r, "effects.continuity.form",
         "RK1/RK2 kernels use the antuono form");
  };
  // With update: split the rate is summed in the force pass.
  s.create = [](const SceneFacts& sc, const OptionValues*, const std::vector<int>&) -> std::unique_ptr<Effect> {
    const FluidPlan f = fluid_plan(sc);
    if (f.split) return nullptr;
    return std::make_unique<Continuity>(ContinuitySettings{f.forces.diffusion, f.forces.antuono}, sc.materials);
  };
  return s;
}

}  // namespace rheo
