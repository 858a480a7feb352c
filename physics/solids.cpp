#include "physics/solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/loops.hpp"
#include "physics/registry.hpp"

namespace rheo {

double ContactTable::max_cutoff() const {
  double r = 0.0;
  for (const auto& l : laws) r = std::max(r, l.r_c);
  return r;
}

void ContactTable::mix(bool arithmetic_cutoff) {
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const auto ab = static_cast<std::size_t>(a * n + b);
      if (set[ab]) continue;
      const ContactLaw& A = laws[static_cast<std::size_t>(a * n + a)];
      const ContactLaw& B = laws[static_cast<std::size_t>(b * n + b)];
      if (!set[static_cast<std::size_t>(a * n + a)] || !set[static_cast<std::size_t>(b * n + b)]) continue;
      laws[ab].k = std::sqrt(A.k * B.k);
      laws[ab].gamma = std::sqrt(A.gamma * B.gamma);
      laws[ab].r_c = arithmetic_cutoff ? 0.5 * (A.r_c + B.r_c) : std::sqrt(A.r_c * B.r_c);
    }
}

namespace {
// Bond law of a pair: the shared material's, or the mean of both (symmetric in i and j).
BondLaw pair_law(const BondSettings& s, int a, int b) {
  if (a == b) return s.laws[static_cast<std::size_t>(a)];
  BondLaw l = s.laws[static_cast<std::size_t>(a)];
  const BondLaw& o = s.laws[static_cast<std::size_t>(b)];
  l.k = 0.5 * (l.k + o.k);
  l.gamma = 0.5 * (l.gamma + o.gamma);
  l.critical_strain = std::min(l.critical_strain, o.critical_strain);
  l.smooth = l.smooth && o.smooth;
  l.normalised = l.normalised && o.normalised;
  return l;
}
}  // namespace

void PartnerIndex::rebuild(const Particles& p) {
  // Every copy of each id, chained from first_[id] through next_[k].
  std::int64_t max_id = -1;
  for (std::size_t k = 0; k < p.size(); ++k) max_id = std::max(max_id, p.id[k]);
  first_.assign(static_cast<std::size_t>(max_id + 1), -1);
  next_.assign(p.size(), -1);
  for (std::size_t k = p.size(); k-- > 0;) {
    const auto id = static_cast<std::size_t>(p.id[k]);
    next_[k] = first_[id];
    first_[id] = static_cast<std::int64_t>(k);
  }
}

std::int64_t PartnerIndex::nearest(const Particles& p, std::size_t i, std::int64_t id, double reach) const {
  if (id < 0 || static_cast<std::size_t>(id) >= first_.size()) return -1;
  std::int64_t best = -1;
  double best2 = reach * reach;
  for (std::int64_t k = first_[static_cast<std::size_t>(id)]; k >= 0; k = next_[static_cast<std::size_t>(k)]) {
    const double d2 = (p.x[i] - p.x[static_cast<std::size_t>(k)]).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = k;
    }
  }
  return best;
}

std::int64_t Bonds::partner(const State& st, std::size_t i, std::int64_t id) const {
  // Within the support radius every rank holds a copy (the halo's reach), so a bond stretched
  // beyond it breaks the same way on any number of ranks.
  return index_.nearest(st.p, i, id, st.kernel.support());
}

void Bonds::add_bond(Particles& p, std::size_t i, std::size_t j, double r0) const {
  // Only i's own list: j's owner adds the other end (the same rule seen from j). The list is
  // kept in ascending partner id, so its order (and the order of the force sum) depends on
  // which bonds exist, not on the order in which they were made.
  BondList& l = p.bonds[i];
  const std::int64_t id = p.id[j];
  if (l.find(id) >= 0) return;
  if (l.count == BondList::kCapacity) {
    std::ostringstream os;
    os << "particle id " << p.id[i] << " would need more than " << BondList::kCapacity
       << " bonds: reduce materials." << s_.material_names[static_cast<std::size_t>(p.material[i])]
       << ".bond.radius (bonds reach every solid neighbour within it)";
    throw ParticleInputError(os.str());
  }
  int k = l.count;
  for (; k > 0 && l.partner[static_cast<std::size_t>(k - 1)] > id; --k) {
    l.partner[static_cast<std::size_t>(k)] = l.partner[static_cast<std::size_t>(k - 1)];
    l.rest[static_cast<std::size_t>(k)] = l.rest[static_cast<std::size_t>(k - 1)];
  }
  l.partner[static_cast<std::size_t>(k)] = id;
  l.rest[static_cast<std::size_t>(k)] = r0;
  ++l.count;
}

void Bonds::bond_to_neighbours(State& st, std::size_t i, Partners which) const {
  Particles& p = st.p;
  const double rb = s_.bond_radius[static_cast<std::size_t>(p.material[i])];
  if (rb <= 0.0) return;
  const int body_i = which == Partners::same_body ? s_.initial_body[static_cast<std::size_t>(p.id[i])] : 0;
  for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
    const std::uint32_t j = st.neighbors.j(i, q);
    if (p.phase[j] != Phase::solid) continue;
    if (which == Partners::frozen_now && p.bond_phase[j] == p.phase[j]) continue;
    if (which == Partners::same_body && s_.initial_body[static_cast<std::size_t>(p.id[j])] != body_i) continue;
    const double r = (p.x[i] - p.x[j]).norm();
    if (r <= std::min(rb, s_.bond_radius[static_cast<std::size_t>(p.material[j])])) add_bond(p, i, j, r);
  }
}

void Bonds::bond_initial_bodies(State& st) {
  // Every solid particle bonds to the solid neighbours of its own body within both bond radii
  // (each end adds its own side; the ends see the same distance).
  Particles& p = st.p;
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (p.phase[i] == Phase::solid) bond_to_neighbours(st, i, Partners::same_body);
  for (std::size_t i = 0; i < p.n_local; ++i) p.bond_phase[i] = p.phase[i];
  st.halo.refresh(p, *st.comm);
}

void Bonds::save_state(Diagnostics& d) const {
  d.emplace_back("broken", static_cast<double>(broken_));
}

void Bonds::load_state(const Diagnostics& d) {
  for (const auto& [key, value] : d)
    if (key == "broken") broken_ = static_cast<std::size_t>(value);
}

void Bonds::resume(State&) {}

void Bonds::post_drift(State& st) {
  if (!s_.thermal_bonding) return;
  Particles& p = st.p;
  // bond_phase holds every particle's phase as of the last bonding (the halo copies too, from
  // the last refresh); the refresh brings the halo the phases phase change has just set.
  st.halo.refresh(p, *st.comm);
  index_.rebuild(st.p);
  // Each owned particle updates its own list: a particle that melted drops its bonds, a solid
  // one drops those to partners that melted, and a particle that froze bonds (stress-free) to
  // every solid neighbour within both radii, as every solid particle does to a neighbour that
  // froze. Serial: a bond list may overflow (an input error), and events are rare.
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const bool changed = p.bond_phase[i] != p.phase[i];
    BondList& l = p.bonds[i];
    if (p.phase[i] == Phase::fluid) {
      if (changed) l.count = 0;
      continue;
    }
    for (int k = l.count; k-- > 0;) {
      const std::int64_t j = partner(st, i, l.partner[static_cast<std::size_t>(k)]);
      if (j >= 0 && p.phase[static_cast<std::size_t>(j)] == Phase::fluid) l.erase(k);
    }
    bond_to_neighbours(st, i, changed ? Partners::every_solid : Partners::frozen_now);
  }
  for (std::size_t i = 0; i < p.n_local; ++i) p.bond_phase[i] = p.phase[i];
}

void Bonds::force(State& st) {
  Particles& p = st.p;
  index_.rebuild(st.p);
  std::size_t broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(p.n_local); ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    BondList& l = p.bonds[i];
    Vec F = Vec::Zero();
    for (int k = 0; k < l.count;) {
      const auto kk = static_cast<std::size_t>(k);
      const std::int64_t jj = partner(st, i, l.partner[kk]);
      const auto j = static_cast<std::size_t>(jj);
      const Vec d = jj >= 0 ? Vec(p.x[i] - p.x[j]) : Vec::Zero();
      const double r = d.norm();
      const BondLaw law = pair_law(s_, p.material[i], jj >= 0 ? p.material[j] : p.material[i]);
      // For good (both ends see the same strain); a partner beyond the support radius too.
      if (jj < 0 || law.breaks(r, l.rest[kk])) {
        l.erase(k);
        ++broken;
        continue;
      }
      const Vec e = d / r;
      F += law.force(r, l.rest[kk], e.dot(p.v[i] - p.v[j])) * e;
      ++k;
    }
    if (p.motion[i] == Motion::free) p.a[i] += F / p.m[i];
  }
  broken_ += broken;  // counted on both ends
}

void Bonds::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  double bound = std::numeric_limits<double>::infinity();
  const Particles& p = st.p;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.bonds[i].count == 0 || p.motion[i] != Motion::free) continue;
    const BondLaw& l = s_.laws[static_cast<std::size_t>(p.material[i])];
    double k = l.k;
    if (l.normalised) k /= std::max(1e-300, p.bonds[i].rest[0]);
    if (k > 0.0) bound = std::min(bound, c_spring * std::sqrt(p.m[i] / k));
  }
  b.push_back({"bonds", st.comm->min(bound)});
}

void Bonds::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  ExactSum energy;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const BondList& l = p.bonds[i];
    for (int k = 0; k < l.count; ++k) {
      const std::int64_t pid = l.partner[static_cast<std::size_t>(k)];
      if (pid < p.id[i]) continue;  // each bond once
      ++count;
      const std::int64_t j = partner(st, i, pid);
      if (j < 0) continue;  // breaks at the next force pass
      const double r = (p.x[i] - p.x[static_cast<std::size_t>(j)]).norm();
      energy += pair_law(s_, p.material[i], p.material[static_cast<std::size_t>(j)]).energy(r, l.rest[static_cast<std::size_t>(k)]);
    }
  }
  const Comm& comm = *st.comm;
  d.push_back(static_cast<double>(comm.sum(static_cast<std::int64_t>(count))));
  d.push_back(comm.sum(energy));
  d.push_back(static_cast<double>(comm.sum(static_cast<std::int64_t>(broken_)) / 2));
}

void SolidContact::force(State& st) {
  Particles& p = st.p;
  const bool bonded = !p.bonds.empty();
  for_each_owned(p, [&](std::size_t i) {
    if (p.phase[i] != Phase::solid || p.motion[i] != Motion::free) return;
    Vec F = Vec::Zero();
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (p.phase[j] != Phase::solid) continue;
      const ContactLaw& law = t_.at(p.material[i], p.material[j]);
      const Vec xij = p.x[i] - p.x[j];
      const double r = xij.norm();
      if (r >= law.r_c) continue;
      if (bonded && p.bonds[i].find(p.id[j]) >= 0) continue;  // bonded pairs: no contact
      const Vec e = xij / r;
      F += law.force(r, e.dot(p.v[i] - p.v[j])) * e;
    }
    p.a[i] += F / p.m[i];
  });
}

void SolidContact::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  double k_max = 0.0;
  for (const auto& l : t_.laws) k_max = std::max(k_max, l.k);
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < st.p.n_local; ++i)
    if (st.p.phase[i] == Phase::solid && st.p.motion[i] == Motion::free) m_min = std::min(m_min, st.p.m[i]);
  m_min = st.comm->min(m_min);
  b.push_back({"contact", k_max > 0.0 && std::isfinite(m_min) ? c_spring * std::sqrt(m_min / k_max)
                                                               : std::numeric_limits<double>::infinity()});
}

void SolidContact::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  const bool bonded = !p.bonds.empty();
  ExactSum energy;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::solid) continue;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (p.phase[j] != Phase::solid || p.id[j] < p.id[i]) continue;
      if (bonded && p.bonds[i].find(p.id[j]) >= 0) continue;
      energy += t_.at(p.material[i], p.material[j]).energy((p.x[i] - p.x[j]).norm());
    }
  }
  d.push_back(st.comm->sum(energy));
}

// ---- declarations ------------------------------------------------------------------------
namespace {
// The contact coefficients of every pair of materials: the listed pairs (both orders), then the
// unset cross pairs mixed from the own pairs.
ContactTable contact_table(const SceneFacts& sc, const OptionValues& o) {
  ContactTable t;
  const int n = static_cast<int>(sc.materials.size());
  t.n = n;
  t.laws.assign(static_cast<std::size_t>(n * n), ContactLaw{});
  t.set.assign(static_cast<std::size_t>(n * n), 0);
  for (const OptionValues& row : o.at("pairs").rows) {
    const std::vector<int>& pair = row.at("materials").materials;
    if (pair.size() != 2) continue;
    ContactLaw law;
    law.k = row.number("k");
    law.r_c = row.number("cutoff");
    law.gamma = row.number("damping");
    for (const auto& ab : {std::make_pair(pair[0], pair[1]), std::make_pair(pair[1], pair[0])}) {
      const auto at = static_cast<std::size_t>(ab.first * n + ab.second);
      t.laws[at] = law;
      t.set[at] = 1;
    }
  }
  t.mix(o.word("mixing") == "arithmetic");
  return t;
}
}  // namespace

EffectSpec bonds_spec() {
  EffectSpec s;
  s.name = "bonds";
  s.summary = "Bond springs between solid particles, with breaking; parameters from each material's `bond` map. "
              "See [solid effects](#solid-effects). No options.";
  s.stages = kPostDrift | kForce;
  s.allocates = {Field::bonds, Field::bond_phase};
  s.reads_from_neighbours = {Field::bond_phase};
  s.pair_sums = true;
  s.dt_bounds = {"bonds"};
  s.columns = {{"bonds", "", "bonds held (each counted once)"},
               {"spring_energy", "mass length^2/time^2", "elastic energy of the bonds", true},
               {"bonds_broken", "", "bonds broken so far"}};
  s.rules = {{"`bonds`, and a material that can be solid (see [solid effects](#solid-effects)) has no `bond` map",
              "`materials.NAME.bond`",
              "effect 'bonds' needs bond parameters (stiffness, radius, ...) for a material that is or becomes solid"},
             {"`bonds` without `phase_change`, and no free body with `phase: solid`", "`effects.bonds`",
              "no free solid body to bond"}};
  s.check = [](const SceneFacts& sc, const OptionValues&, RuleReport& r) {
    const std::vector<bool> solid = sc.can_be_solid();
    bool any = false;
    for (std::size_t k = 0; k < sc.materials.size(); ++k) {
      any = any || solid[k];
      if (solid[k] && sc.materials[k].bond.radius <= 0.0)
        r.add("materials." + sc.materials[k].name + ".bond",
              "effect 'bonds' needs bond parameters (stiffness, radius, ...) for a material that is or becomes solid");
    }
    if (!sc.has("phase_change") && !any) r.add("effects.bonds", "no free solid body to bond");
  };
  s.create = [](const SceneFacts& sc, const OptionValues*, const std::vector<int>& body_of_id) {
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
      const BodyFacts& body = sc.bodies[static_cast<std::size_t>(b.initial_body[k])];
      if (body.motion != Motion::free || body.phase != Phase::solid) b.initial_body[k] = -1 - static_cast<int>(k);
    }
    b.thermal_bonding = sc.has("phase_change");
    return std::make_unique<Bonds>(b);
  };
  return s;
}

EffectSpec rheo_solid_spec() {
  EffectSpec s;
  s.name = "rheo_solid";
  s.summary = "Contact between solid particles that are not bonded (rheo/solid). See [solid effects](#solid-effects).";
  OptionSpec pair_materials = materials_option("materials", "The pair; `[a, a]` for a material with itself.");
  pair_materials.list_size = 2;
  pair_materials.required = true;
  pair_materials.default_doc = "";
  OptionSpec cutoff = required_number("cutoff", "length", "`r_c`: contact acts for `r < r_c`.").above(0);
  cutoff.range_doc = "`> 0` and `<= kernel.support_radius`";
  OptionSpec pairs;
  pairs.key = "pairs";
  pairs.type = OptionType::table;
  pairs.required = true;
  pairs.doc = "One item per pair of materials (below).";
  pairs.row = {pair_materials, required_number("k", "force/length", "Contact stiffness.").at_least(0), cutoff,
               number_option("damping", "mass/time", "0", "`gamma`.").at_least(0)};
  s.options = {choice_option("mixing", {"geometric", "arithmetic"},
                             "Cutoff of an unset cross pair: geometric or arithmetic mean of the two own-pair cutoffs "
                             "(`k` and `damping` are always mixed geometrically)."),
               pairs};
  s.stages = kForce;
  s.allocates = {};
  s.pair_sums = true;
  s.dt_bounds = {"contact"};
  s.columns = {{"contact_energy", "mass length^2/time^2", "potential energy of the contacts", true}};
  s.rules = {{"`rheo_solid`, and a pair of materials that meets has no coefficients, given or mixed",
              "`effects.rheo_solid.pairs`",
              "no coefficients for the pair A-B, which can meet as solids (set it; between two free materials, "
              "setting both of their own pairs also works, by mixing)"},
             {"`rheo_solid`, and a listed pair never meets", "`effects.rheo_solid.pairs`",
              "coefficients for the pair A-B, which never meets as solids"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    const auto& rows = o.at("pairs").rows;
    for (std::size_t q = 0; q < rows.size(); ++q)
      if (sc.support_radius > 0.0 && rows[q].number("cutoff") > sc.support_radius)
        r.add("effects.rheo_solid.pairs[" + std::to_string(q) + "].cutoff",
              "expected <= kernel.support_radius (contacts are found among neighbours)");
    const ContactTable t = contact_table(sc, o);
    const std::vector<bool> solid = sc.can_be_solid(), wall = sc.walls();
    const int n = t.n;
    for (int a = 0; a < n; ++a)
      for (int b = a; b < n; ++b) {
        const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
        const bool meets = (solid[ua] && (solid[ub] || wall[ub])) || (solid[ub] && wall[ua]);
        const bool given = t.at(a, b).r_c > 0.0;
        const std::string pair = sc.materials[ua].name + "-" + sc.materials[ub].name;
        if (meets && !given)
          r.add("effects.rheo_solid.pairs",
                "no coefficients for the pair " + pair +
                    ", which can meet as solids (set it; between two free materials, setting both of their own "
                    "pairs also works, by mixing)");
        if (!meets && t.set[static_cast<std::size_t>(a * n + b)])
          r.add("effects.rheo_solid.pairs", "coefficients for the pair " + pair + ", which never meets as solids");
      }
  };
  s.create = [](const SceneFacts& sc, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<SolidContact>(contact_table(sc, *o));
  };
  return s;
}

}  // namespace rheo
