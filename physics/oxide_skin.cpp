#include "physics/oxide_skin.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "physics/material.hpp"
#include "physics/registry.hpp"
#include "solver/loops.hpp"

namespace rheo {

bool OxideSkin::holder(const Particles& p, std::size_t i) const {
  if (p.motion[i] != Motion::free) return false;
  if (p.phase[i] == Phase::solid) return s_.anchor;
  return picks(s_.materials, p.material[i]);
}

bool OxideSkin::eligible(const Particles& p, std::size_t i) const {
  if (p.phase[i] == Phase::solid) return s_.anchor;
  return holder(p, i) && p.surface[i] != SurfaceClass::splash && p.skin[i].depth <= s_.depth;
}

void OxideSkin::update_depths(State& st) const {
  // The distance to the nearest surface particle among the neighbours (0 for a surface one);
  // +inf beyond the support. The halo then carries each particle's depth to its neighbours.
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) {
    double depth = std::numeric_limits<double>::infinity();
    if (p.phase[i] == Phase::fluid && p.surface[i] == SurfaceClass::surface) {
      depth = 0.0;
    } else if (holder(p, i) && p.phase[i] == Phase::fluid) {
      for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
        const std::uint32_t j = st.neighbors.j(i, q);
        if (p.phase[j] == Phase::fluid && p.surface[j] == SurfaceClass::surface)
          depth = std::min(depth, (p.x[i] - p.x[j]).norm());
      }
    }
    p.skin[i].depth = depth;
  });
  st.halo.refresh(p, *st.comm);
}

void OxideSkin::update_lists(State& st) {
  Particles& p = st.p;
  index_.rebuild(p);
  const double dt = st.dt;
  std::int64_t full = -1;  // a particle whose list overflowed
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(p.n_local); ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!holder(p, i)) continue;
    SkinList& l = p.skin[i];
    const bool ok_i = eligible(p, i);
    // Forming bonds: aged while the pair stays eligible, formed at formation_time, else removed.
    for (int k = l.count; k-- > 0;) {
      const auto kk = static_cast<std::size_t>(k);
      if (l.rest[kk] > 0.0) continue;  // formed: only the strain ends it (force)
      const std::int64_t j = index_.nearest(p, i, l.partner[kk], s_.cutoff);
      if (!ok_i || j < 0 || !eligible(p, static_cast<std::size_t>(j))) {
        l.erase(k);
        continue;
      }
      l.age[kk] += dt;
      if (l.age[kk] >= s_.formation_time) l.rest[kk] = (p.x[i] - p.x[static_cast<std::size_t>(j)]).norm();
    }
    if (!ok_i) continue;
    // New pairs. The list is kept in ascending partner id, so the force sums run in an order
    // that depends on which bonds exist, not on when they were made.
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (!eligible(p, j) || (p.phase[i] == Phase::solid && p.phase[j] == Phase::solid)) continue;
      const double r = (p.x[i] - p.x[j]).norm();
      if (r > s_.cutoff || l.find(p.id[j]) >= 0) continue;
      if (l.count == SkinList::kCapacity) {
#pragma omp critical(oxide_skin_full)
        full = p.id[i];
        break;
      }
      int k = l.count++;
      for (; k > 0 && l.partner[static_cast<std::size_t>(k - 1)] > p.id[j]; --k) {
        const auto a = static_cast<std::size_t>(k), b = static_cast<std::size_t>(k - 1);
        l.partner[a] = l.partner[b];
        l.rest[a] = l.rest[b];
        l.age[a] = l.age[b];
      }
      const auto kk = static_cast<std::size_t>(k);
      l.partner[kk] = p.id[j];
      l.age[kk] = 0.0;
      l.rest[kk] = s_.formation_time <= 0.0 ? r : 0.0;
    }
  }
  if (full >= 0) {
    std::ostringstream os;
    os << "particle id " << full << " would need more than " << SkinList::kCapacity
       << " skin bonds: reduce effects.oxide_skin.cutoff or effects.oxide_skin.depth";
    throw ParticleInputError(os.str());
  }
}

void OxideSkin::pre_force(State& st) {
  update_depths(st);
  update_lists(st);
}

void OxideSkin::force(State& st) {
  Particles& p = st.p;
  const double reach = st.kernel.support();
  std::size_t broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(p.n_local); ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!holder(p, i)) continue;
    SkinList& l = p.skin[i];
    Vec F = Vec::Zero();
    for (int k = l.count; k-- > 0;) {
      const auto kk = static_cast<std::size_t>(k);
      if (l.rest[kk] <= 0.0) continue;
      const std::int64_t jj = index_.nearest(p, i, l.partner[kk], reach);
      const auto j = static_cast<std::size_t>(jj);
      const Vec d = jj >= 0 ? Vec(p.x[i] - p.x[j]) : Vec::Zero();
      const double r = d.norm();
      // For good: both ends see the same strain (and a partner beyond the support on both).
      if (jj < 0 || s_.law.breaks(r, l.rest[kk])) {
        if (jj < 0 ? p.id[i] < l.partner[kk] : counts(p, i, j)) ++broken;
        l.erase(k);
        continue;
      }
      const Vec e = d / r;
      F += s_.law.force(r, l.rest[kk], e.dot(p.v[i] - p.v[j])) * e;
    }
    p.a[i] += F / p.m[i];
  }
  broken_ += broken;
}

void OxideSkin::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  double m = std::numeric_limits<double>::infinity();
  const Particles& p = st.p;
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (holder(p, i) && p.skin[i].formed()) m = std::min(m, p.m[i]);
  m = st.comm->min(m);
  b.push_back({"skin", std::isfinite(m) && s_.law.k > 0.0 ? s_.c_spring * std::sqrt(m / s_.law.k)
                                                          : std::numeric_limits<double>::infinity()});
}

void OxideSkin::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  ExactSum energy;
  std::int64_t formed = 0, forming = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (!holder(p, i)) continue;
    const SkinList& l = p.skin[i];
    for (int k = 0; k < l.count; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const std::int64_t j = index_.nearest(p, i, l.partner[kk], st.kernel.support());
      if (j < 0 || !counts(p, i, static_cast<std::size_t>(j))) continue;
      if (l.rest[kk] <= 0.0) {
        ++forming;
        continue;
      }
      ++formed;
      energy += s_.law.energy((p.x[i] - p.x[static_cast<std::size_t>(j)]).norm(), l.rest[kk]);
    }
  }
  const Comm& comm = *st.comm;
  d.push_back(static_cast<double>(comm.sum(formed)));
  d.push_back(static_cast<double>(comm.sum(forming)));
  d.push_back(static_cast<double>(comm.sum(static_cast<std::int64_t>(broken_))));
  d.push_back(comm.sum(energy));
}

void OxideSkin::save_state(Diagnostics& d) const { d.emplace_back("broken", static_cast<double>(broken_)); }

void OxideSkin::load_state(const Diagnostics& d) {
  for (const auto& [key, value] : d)
    if (key == "broken") broken_ = static_cast<std::size_t>(value);
}

// ---- declaration -------------------------------------------------------------------------
EffectSpec oxide_skin_spec() {
  EffectSpec s;
  s.name = "oxide_skin";
  s.summary = "Oxide skins (the reference's rheo/oxidation with rheo/shell bonds): fluid particles near the free "
              "surface bond to each other (and to solids) after a formation time, into a skin of springs that "
              "tears beyond a critical strain; see [oxide skins](#oxide-skins).";
  OptionSpec cutoff = required_number("cutoff", "length", "Largest distance at which two particles start a bond.")
                          .above(0);
  cutoff.range_doc = "`> 0` and `<= kernel.support_radius`";
  OptionSpec depth = required_number("depth", "length",
                                     "A fluid particle bonds while within this distance of the free surface (of a "
                                     "particle `surface` classes as surface; 0 keeps the outer row only).")
                         .at_least(0);
  depth.range_doc = "`>= 0` and `< kernel.support_radius`";
  s.options = {materials_option("materials", "Fluids whose surface oxidises."),
               cutoff,
               depth,
               number_option("formation_time", "time", "0",
                             "How long a pair must stay eligible before its bond forms (and starts to act).")
                   .at_least(0),
               required_number("stiffness", "force/length", "Spring constant `k` of a formed bond.").above(0),
               required_number("critical_strain", "dimensionless",
                               "A formed bond breaks for good beyond this strain `|r - r0| / r0`.")
                   .above(0),
               number_option("damping", "mass/time", "0", "`gamma`, along the bond.").at_least(0),
               boolean_option("smooth", true, "Smooth the force to 0 at the critical strain (`w = 1 - (eps/eps_c)^8`)."),
               boolean_option("anchor", true, "Also bond to solid particles within `cutoff` (walls, frozen melt): "
                                              "the skin holds on to them.")};
  s.stages = kPreForce | kForce;
  s.allocates = {Field::skin};
  s.reads_from_neighbours = {Field::surface, Field::skin};
  s.pair_sums = true;
  s.dt_bounds = {"skin"};
  s.columns = {{"skin_bonds", "", "formed skin bonds (each counted once)"},
               {"skin_forming", "", "skin bonds still forming"},
               {"skin_broken", "", "skin bonds broken so far"},
               {"skin_energy", "mass length^2/time^2", "elastic energy of the skin bonds", true}};
  s.rules = {{"`oxide_skin` without `surface`", "`effects.oxide_skin`",
              "needs effect 'surface' to find the free surface"},
             {"`oxide_skin`, and no free body of its materials that is fluid or can melt", "`effects.oxide_skin`",
              "no free body of its materials that is fluid or can melt: there is no surface to oxidise"},
             {"`oxide_skin` with `cutoff` above `kernel.support_radius`", "`effects.oxide_skin.cutoff`",
              "expected <= kernel.support_radius (bonds start between neighbours)"},
             {"`oxide_skin` with `depth` at or above `kernel.support_radius`", "`effects.oxide_skin.depth`",
              "expected < kernel.support_radius (the depth is measured among neighbours)"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    if (!sc.has("surface")) r.add("effects.oxide_skin", "needs effect 'surface' to find the free surface");
    const bool any = sc.any_can_be_fluid(o.at("materials").materials);
    if (!any) r.add("effects.oxide_skin", "no free body of its materials that is fluid or can melt: there is no surface to oxidise");
    if (sc.support_radius > 0.0 && o.number("cutoff") > sc.support_radius)
      r.add("effects.oxide_skin.cutoff", "expected <= kernel.support_radius (bonds start between neighbours)");
    if (sc.support_radius > 0.0 && o.number("depth") >= sc.support_radius)
      r.add("effects.oxide_skin.depth", "expected < kernel.support_radius (the depth is measured among neighbours)");
  };
  s.create = [](const SceneFacts&, const OptionValues* o, const std::vector<int>&) {
    OxideSkinSettings set;
    set.materials = o->at("materials").materials;
    set.anchor = o->flag("anchor");
    set.cutoff = o->number("cutoff");
    set.depth = o->number("depth");
    set.formation_time = o->number("formation_time");
    set.law.k = o->number("stiffness");
    set.law.critical_strain = o->number("critical_strain");
    set.law.gamma = o->number("damping");
    set.law.smooth = o->flag("smooth");
    return std::make_unique<OxideSkin>(set);
  };
  return s;
}

}  // namespace rheo
