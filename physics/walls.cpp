// Interface reconstruction for solid particles next to fluid (Adami, Hu & Adams 2012, eq. 27-28,
// generalised to every solid particle, as in RHEO).
#include <algorithm>
#include <vector>

#include "physics/effects.hpp"
#include "solver/loops.hpp"
#include "physics/registry.hpp"

namespace rheo {

namespace {
bool same_law(const EquationOfState& a, const EquationOfState& b) {
  return a.type == b.type && a.rho0 == b.rho0 && a.c == b.c && a.A3 == b.A3 && a.gamma == b.gamma &&
         a.P_b == b.P_b && a.background == b.background;
}
}  // namespace

// long: the wall pressure, ghost density and interface fraction of a solid particle come from
// one traversal of its fluid neighbours.
void Walls::pre_force(State& st) {
  Particles& p = st.p;
  const Kernel& k = st.kernel;
  const auto kv = KernelGradient::plain_kernel(k, st.neighbors);  // the list's stored W, or computed
  // Same-phase fraction chi for every particle (self included), used for the ghost velocity.
  for_each_owned(p, [&](std::size_t i) {
    // Away from the interface every neighbour has i's phase and chi is exactly 1: no kernel
    // evaluations needed (most particles of a tank scene).
    if (st.same_phase_neighbourhood(i)) {
      p.chi[i] = 1.0;
      return;
    }
    double all = k.W0(), same = k.W0();
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const double w = kv.value(q, (p.x[i] - p.x[j]).squaredNorm());
      all += w;
      if (p.phase[j] == p.phase[i]) same += w;
    }
    p.chi[i] = same / all;
  });
  // Whether materials a and b share one equation of state, for every pair (a table: the test
  // compares seven numbers, once per fluid neighbour of every wall particle before).
  const std::size_t nm = materials_.size();
  std::vector<char> same_eos(nm * nm);
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) same_eos[a * nm + b] = same_law(materials_[a].eos, materials_[b].eos);
  // Wall pressure from the fluid neighbours, including the hydrostatic and wall-acceleration
  // correction rho_f (a_f - a_s).(x_s - x_f); wall density from the fluid's law (below).
  for_each_owned(p, [&](std::size_t i) {
    if (p.phase[i] != Phase::solid) return;
    const Material& mi = materials_[static_cast<std::size_t>(p.material[i])];
    if (st.no_fluid_neighbour(i)) {  // what the sums below give without a fluid neighbour
      p.P[i] = 0.0;
      p.rho[i] = mi.rho0;
      return;
    }
    const Vec a_s = p.motion[i] == Motion::free
                        ? body_acceleration_[static_cast<std::size_t>(p.material[i])]
                        : Vec::Zero();
    double num = 0.0, den = 0.0;
    bool other_law = false;  // a fluid neighbour whose law is not the wall's own
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (p.phase[j] != Phase::fluid) continue;
      if (!same_eos[static_cast<std::size_t>(p.material[j]) * nm + static_cast<std::size_t>(p.material[i])]) other_law = true;
      const Vec xsf = p.x[i] - p.x[j];
      const double w = kv.value(q, xsf.squaredNorm());
      Vec a_f = body_acceleration_[static_cast<std::size_t>(p.material[j])];
      if (!buoyancy_.empty() && buoyancy_[static_cast<std::size_t>(p.material[j])].given)
        a_f += (buoyancy_[static_cast<std::size_t>(p.material[j])].density_ratio(p.T[j]) - 1.0) * gravity_;
      num += w * (p.P[j] + p.rho[j] * (a_f - a_s).dot(xsf));
      den += w;
    }
    if (den > 0.0) {
      // Walls push, never pull: a reconstructed tension (fluid at negative pressure, or a wall
      // particle above the free surface) is clamped to the material's background pressure.
      // Without this, a tensile surface particle next to a wall is drawn into it (seen in the
      // SI dam break: the top-left corner particle shot through the left wall at t = 0.09 s).
      p.P[i] = num / den;
      if (no_tension_) p.P[i] = std::max(p.P[i], mi.eos.background);
      if (!other_law) {
        p.rho[i] = std::max(mi.rho0, mi.eos.density(p.P[i]));
      } else {
        // The wall is compressed by as much as its fluid neighbours would be at P_s (Adami, Hu &
        // Adams 2012 take the wall density from the fluid's equation of state):
        // rho_s = rho0_s <rho_f(P_s) / rho0_f>, weighted like P_s. With its own law, a wall
        // under a fluid much denser than the wall material (rho0 = 100 on walls of rho0 = 1 and
        // the same c, configs/stability/density_ratio_100.yaml) is compressed 60 % at the
        // bottom: its volume m/rho shrinks by as much, the pressure force it exerts with it, and
        // the heavy fluid sinks through the floor.
        double ratio = 0.0;
        for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
          const std::uint32_t j = st.neighbors.j(i, q);
          if (p.phase[j] != Phase::fluid) continue;
          const Material& mf = materials_[static_cast<std::size_t>(p.material[j])];
          ratio += kv.value(q, (p.x[i] - p.x[j]).squaredNorm()) * mf.eos.density(p.P[i]) / mf.rho0;
        }
        p.rho[i] = mi.rho0 * std::max(1.0, ratio / den);
      }
    } else {
      p.P[i] = 0.0;
      p.rho[i] = mi.rho0;
    }
  });
}

// ---- declaration -------------------------------------------------------------------------
EffectSpec walls_spec() {
  EffectSpec s;
  s.name = "walls";
  s.summary = "Solid particles next to fluid take a pressure extrapolated from their fluid neighbours (with the "
              "body-force correction) and a density from their material's inverse law (at least its `density`); "
              "where a fluid neighbour has another law, the wall is compressed by as much as the fluid's laws give "
              "at that pressure, `rho = density x <rho_f(P) / rho0_f>` (at least `density`); fluid-solid pairs in "
              "the viscous term use a no-slip ghost velocity.";
  s.options = {boolean_option("no_tension", true,
                              "Clamp the wall pressure from below at the wall material's `background_pressure`, so "
                              "walls push but never pull.")};
  s.stages = kPreForce;
  s.allocates = {Field::interface, Field::pressure, Field::density};
  s.reads_from_neighbours = {Field::pressure, Field::density};
  s.pair_sums = true;
  s.rules = {{"`walls` without `pressure` and without `viscosity`", "`effects.walls`",
              "needs 'pressure' or 'viscosity' to act on"},
             {"`walls` and no body with `phase: solid`", "`effects.walls`",
              "the scene has no solid body to act as a wall"}};
  s.check = [](const SceneFacts& sc, const OptionValues&, RuleReport& r) {
    if (!sc.has("pressure") && !sc.has("viscosity")) r.add("effects.walls", "needs 'pressure' or 'viscosity' to act on");
    if (!sc.has_body(Phase::solid)) r.add("effects.walls", "the scene has no solid body to act as a wall");
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    std::vector<Vec> g;
    for (std::size_t m = 0; m < sc.materials.size(); ++m) g.push_back(body_acceleration(sc, static_cast<int>(m)));
    std::vector<ExpansionLaw> buoyancy;
    if (const OptionValues* b = sc.options("buoyancy")) {
      const std::vector<int>& chosen = b->at("materials").materials;
      for (std::size_t m = 0; m < sc.materials.size(); ++m) {
        buoyancy.push_back(picks(chosen, static_cast<int>(m)) ? sc.materials[m].expansion : ExpansionLaw{});
      }
    }
    const OptionValues* gravity = sc.options("gravity");
    return std::make_unique<Walls>(sc.materials, g, o->flag("no_tension"), buoyancy,
                                   gravity ? gravity->at("acceleration").vec : Vec(Vec::Zero()));
  };
  return s;
}

}  // namespace rheo
