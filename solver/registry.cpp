#include "solver/registry.hpp"

#include "io/generate.hpp"
#include "physics/effects.hpp"
#include "physics/solids.hpp"
#include "physics/thermal.hpp"

// RHEO_WITH_THERMAL_SOLIDS=0 (CMake option RHEO_WITH_THERMAL_SOLIDS=OFF) builds a fluid-only
// rheo: the heat and solid effects are not compiled into it. It exists to show that an effect a
// scene does not list costs nothing (docs/accuracy-cost.md compares the two builds).
#ifndef RHEO_WITH_THERMAL_SOLIDS
#define RHEO_WITH_THERMAL_SOLIDS 1
#endif

namespace rheo {

std::vector<std::unique_ptr<Effect>> make_effects(const Scene& sc, const std::vector<int>& body_of_id) {
  const EffectsSpec& fx = sc.effects;
  std::vector<std::unique_ptr<Effect>> e;
#if !RHEO_WITH_THERMAL_SOLIDS
  (void)body_of_id;
  if (fx.thermal() || fx.bonds || fx.rheo_solid)
    throw InputError(sc.path + ": error: effects: this rheo was built without heat and solids "
                     "(RHEO_WITH_THERMAL_SOLIDS=OFF)\n");
#endif
  // Pre-force order matters: density, then RK moments (they need volumes), then P, then the
  // wall state (needs fluid P), then gradients, surface, viscosity (needs grad v).
  if (fx.summation) e.push_back(std::make_unique<DensitySummation>(fx.summation_settings));
  const bool pair_effects = fx.continuity || fx.summation || fx.pressure || fx.viscosity ||
                            fx.walls || fx.surface || fx.shifting || fx.heat_conduction ||
                            fx.bonds || fx.rheo_solid;
  if (sc.rk_order >= 0 && pair_effects) {
    RKSettings rk;
    rk.order = sc.rk_order;
    rk.z_min = sc.z_min;
    // Free-surface particles use the plain kernel (RKSettings::surface_divr), with the
    // threshold the `surface` effect classes them by, plus 0.1: the RK moments see the wall
    // volumes of the previous step (walls update after them), so a margin keeps every particle
    // that `surface` classes as surface on the plain kernel. Not in a domain periodic along
    // every axis: there is no free surface there, and in a disordered bulk (Taylor-Green without
    // shifting) the test caught interior particles and cost accuracy (decay-rate error 0.6 % ->
    // 16.7 % at 30 x 30, docs/accuracy-cost.md).
    bool all_periodic = true;
    for (int a = 0; a < sc.dim; ++a) all_periodic = all_periodic && sc.domain.periodic(a);
    if (!all_periodic)
      rk.surface_divr = 0.1 + (fx.surface && fx.surface_settings.divr_threshold > 0.0
                                   ? fx.surface_settings.divr_threshold
                                   : (sc.dim == 2 ? 1.5 : 2.5));
    e.push_back(std::make_unique<RKCorrection>(rk));
  }
  if (fx.pressure) {
    auto p = std::make_unique<Pressure>();
    p->cfl = fx.cfl;
    e.push_back(std::move(p));
  }
  if (fx.walls) {
    auto w = std::make_unique<Walls>();
    w->no_tension = fx.wall_no_tension;
    e.push_back(std::move(w));
  }
  bool power_law = false;
  for (const auto& m : sc.materials) power_law = power_law || m.viscosity.type == ViscosityType::power_law;
  // grad v for the AV's midpoint reconstruction (not Monaghan's raw difference) and the
  // power-law shear rate.
  const bool need_grad_v = (fx.artificial_viscosity && fx.fluid.av_reconstruct) || (fx.viscosity && power_law);
  // The density gradient of the diffusion: at x^{n+1} for the next rates. With the leapfrog
  // continuity and shifting, shifting's own gradient pass at x^n (it runs first at the drift)
  // gives it, so no pass here.
  const bool need_grad_rho = fx.continuity && (sc.rk_order >= 1 || fx.fluid.antuono) &&
                             (fx.continuity_split || !fx.shifting);
  const bool force_pass = fx.pressure || fx.viscosity || fx.continuity_split;
  // Without grad v, and with the leapfrog continuity (the split's force pass reads the
  // neighbours' grad rho as it goes), grad rho is summed in the force pass: same positions, same
  // densities, one traversal fewer (bit-identical results).
  const bool grad_rho_in_forces = need_grad_rho && !need_grad_v && !fx.continuity_split && force_pass;
  if (need_grad_v || (need_grad_rho && !grad_rho_in_forces))
    e.push_back(std::make_unique<Gradients>(need_grad_v, need_grad_rho, true));
#if RHEO_WITH_THERMAL_SOLIDS
  if (fx.thermal()) e.push_back(std::make_unique<TemperatureFromEnergy>());
#endif
  if (fx.surface) e.push_back(std::make_unique<SurfaceDetection>(fx.surface_settings));
  if (fx.viscosity) {
    auto v = std::make_unique<Viscosity>();
    v->c_visc = fx.c_visc;
    e.push_back(std::move(v));
  }
  // The force pass; with the leapfrog continuity the density rate has its own pass.
  if (force_pass) {
    FluidForceSettings f = fx.fluid;
    f.density_gradient = grad_rho_in_forces;
    e.push_back(std::make_unique<FluidForces>(f));
  }
  for (const auto& bf : fx.body_forces) e.push_back(std::make_unique<BodyForce>(bf));
#if RHEO_WITH_THERMAL_SOLIDS
  if (fx.heat_conduction)
    e.push_back(std::make_unique<HeatConduction>(fx.harmonic_conductivity, fx.c_heat));
  if (fx.heating) e.push_back(std::make_unique<Heating>(fx.heating_rate, fx.heating_materials, fx.heating_surface_only));
#endif
  if (fx.shifting) e.push_back(std::make_unique<Shifting>());
  // Continuity joins the drift after shifting, whose gradient pass it reads.
  if (fx.continuity && !fx.continuity_split)
    e.push_back(std::make_unique<Continuity>(ContinuitySettings{fx.fluid.diffusion, fx.fluid.antuono}));
#if RHEO_WITH_THERMAL_SOLIDS
  // Phase after shifting: both join the post-drift stage, phase comes last (MODEL.md step 4).
  if (fx.phase_change) e.push_back(std::make_unique<PhaseChange>(fx.phase_band));
  // Bonds after phase change: they react to what froze or melted this step.
  if (fx.bonds) {
    BondSettings b;
    for (const auto& m : sc.materials) {
      BondLaw l;
      l.k = m.bond.stiffness;
      l.critical_strain = m.bond.critical_strain;
      l.gamma = m.bond.damping;
      l.smooth = m.bond.smooth;
      l.normalised = m.bond.normalised;
      b.laws.push_back(l);
      b.bond_radius.push_back(m.bond.radius);
      b.material_names.push_back(m.name);
    }
    b.initial_body = body_of_id;
    // Only free solid bodies start bonded; walls are boundaries.
    for (std::size_t k = 0; k < b.initial_body.size(); ++k) {
      const BodySpec& body = sc.bodies[static_cast<std::size_t>(b.initial_body[k])];
      if (body.motion != Motion::free || body.phase != Phase::solid) b.initial_body[k] = -1 - static_cast<int>(k);
    }
    b.thermal_bonding = fx.phase_change;
    e.push_back(std::make_unique<Bonds>(b));
  }
  if (fx.rheo_solid) e.push_back(std::make_unique<SolidContact>(fx.contact));
#endif
  return e;
}

std::unique_ptr<Simulation> make_simulation(const Scene& sc) {
  State st;
  Generated g = generate_particles(sc);
  st.p = std::move(g.particles);
  st.domain = sc.domain;
  st.kernel = Kernel(sc.kernel_base, sc.dim, sc.support_radius);
  st.rk_order = sc.rk_order;
  // The pair passes of reproducing kernels and shifting read W itself: the lists keep it per
  // pair (4 bytes a slot) next to dW/dr / r.
  st.neighbors.keep_kernel_values(sc.rk_order >= 0 || sc.effects.shifting);
  st.materials = sc.materials;
  st.body_acceleration.assign(sc.materials.size(), Vec::Zero());
  for (const auto& bf : sc.effects.body_forces)
    for (std::size_t m = 0; m < sc.materials.size(); ++m)
      if (BodyForce(bf).applies_to(static_cast<int>(m))) st.body_acceleration[m] += bf.acceleration;

  auto effects = make_effects(sc, g.body);
  auto sim = std::make_unique<Simulation>(std::move(st), std::move(effects), sc.time, sc.numerics);
  Particles& p = sim->state().p;
  if (p.has(Field::density))
    for (std::size_t i = 0; i < p.n_local; ++i) p.rho[i] = g.density[i];
  if (p.has(Field::thermal))
    for (std::size_t i = 0; i < p.n_local; ++i) {
      p.e[i] = g.energy[i];
      p.hold_T[i] = g.hold_temperature[i];
      p.T[i] = sc.materials[static_cast<std::size_t>(p.material[i])].thermal.temperature(p.e[i]);
    }
  if (p.has(Field::pressure))
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const Material& m = sc.materials[static_cast<std::size_t>(p.material[i])];
      p.P[i] = m.eos.pressure(g.density[i], p.e.empty() ? 0.0 : p.e[i]);
    }
  return sim;
}

}  // namespace rheo
