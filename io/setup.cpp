#include "io/setup.hpp"

#include <algorithm>

#include "io/generate.hpp"
#include "physics/registry.hpp"

namespace rheo {

std::unique_ptr<Simulation> make_simulation(const Scene& sc) {
  State st;
  Generated g = generate_particles(sc);
  st.p = std::move(g.particles);
  st.domain = sc.domain;
  st.kernel = Kernel(sc.kernel_base, sc.dim, sc.support_radius);
  st.rk_order = sc.rk_order;
  const SceneFacts facts = scene_facts(sc);
  st.neighbors.keep_kernel_values(keeps_kernel_values(facts));
  st.halo.set_fields(halo_fields(facts));
  for (const auto& m : sc.materials) st.rest_density.push_back(m.rho0);

  auto effects = create_effects(facts, g.body);
  NumericsSettings numerics = sc.numerics;
  if (numerics.max_speed < 0.0 && facts.has("pressure")) {
    double c = 0.0;
    for (const auto& m : sc.materials) c = std::max(c, m.c);
    numerics.max_speed = 10.0 * c;
  }
  auto sim = std::make_unique<Simulation>(std::move(st), std::move(effects), sc.time, numerics);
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
