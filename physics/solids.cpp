#include "physics/solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/loops.hpp"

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

void Bonds::rebuild_index(const State& st) {
  const Particles& p = st.p;
  std::int64_t max_id = -1;
  for (std::size_t i = 0; i < p.n_local; ++i) max_id = std::max(max_id, p.id[i]);
  index_of_id_.assign(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t i = 0; i < p.n_local; ++i) index_of_id_[static_cast<std::size_t>(p.id[i])] = static_cast<std::int64_t>(i);
}

Vec Bonds::separation(const State& st, std::size_t i, std::size_t j) const {
  Vec d = st.p.x[i] - st.p.x[j];
  for (int a = 0; a < st.domain.dim; ++a)
    if (st.domain.periodic(a)) {
      const double L = st.domain.hi[a] - st.domain.lo[a];
      d[a] -= L * std::round(d[a] / L);
    }
  return d;
}

void Bonds::add_bond(Particles& p, std::size_t i, std::size_t j, double r0) const {
  for (const std::size_t a : {i, j}) {
    const std::size_t b = a == i ? j : i;
    BondList& l = p.bonds[a];
    if (l.find(p.id[b]) >= 0) continue;
    if (l.count == BondList::kCapacity) {
      std::ostringstream os;
      os << "particle id " << p.id[a] << " would need more than " << BondList::kCapacity
         << " bonds: reduce materials." << s_.material_names[static_cast<std::size_t>(p.material[a])]
         << ".bond.radius (bonds reach every solid neighbour within it)";
      throw InputError(os.str());
    }
    l.partner[static_cast<std::size_t>(l.count)] = p.id[b];
    l.rest[static_cast<std::size_t>(l.count)] = r0;
    ++l.count;
  }
}

void Bonds::bond_initial_bodies(State& st) {
  Particles& p = st.p;
  rebuild_index(st);
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::solid) continue;
    const int body_i = s_.initial_body[static_cast<std::size_t>(p.id[i])];
    const double rb = s_.bond_radius[static_cast<std::size_t>(p.material[i])];
    if (rb <= 0.0) continue;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const auto j = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(p.id[st.neighbors.j(i, q)])]);
      if (j <= i || p.phase[j] != Phase::solid) continue;
      if (s_.initial_body[static_cast<std::size_t>(p.id[j])] != body_i) continue;
      const double r = separation(st, i, j).norm();
      if (r <= std::min(rb, s_.bond_radius[static_cast<std::size_t>(p.material[j])])) add_bond(p, i, j, r);
    }
  }
  remember_phases(p);
}

void Bonds::remember_phases(const Particles& p) {
  last_phase_.assign(index_of_id_.size(), Phase::fluid);
  for (std::size_t i = 0; i < p.n_local; ++i) last_phase_[static_cast<std::size_t>(p.id[i])] = p.phase[i];
}

void Bonds::save_state(Diagnostics& d) const {
  d.emplace_back("broken", static_cast<double>(broken_));
}

void Bonds::load_state(const Diagnostics& d) {
  for (const auto& [key, value] : d)
    if (key == "broken") broken_ = static_cast<std::size_t>(value);
}

void Bonds::resume(State& st) {
  // At a step boundary every phase change has been seen by post_drift: the last phases are
  // the current ones.
  rebuild_index(st);
  remember_phases(st.p);
}

void Bonds::post_drift(State& st) {
  if (!s_.thermal_bonding) return;
  Particles& p = st.p;
  rebuild_index(st);
  // Serial: a new or deleted bond touches two particles' lists. Events are rare.
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const auto id = static_cast<std::size_t>(p.id[i]);
    const Phase before = last_phase_[id];
    last_phase_[id] = p.phase[i];
    if (before == p.phase[i]) continue;
    if (p.phase[i] == Phase::fluid) {  // melted: delete every bond, on both ends
      BondList& l = p.bonds[i];
      for (int k = 0; k < l.count; ++k) {
        const auto j = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(l.partner[static_cast<std::size_t>(k)])]);
        BondList& o = p.bonds[j];
        const int pos = o.find(p.id[i]);
        if (pos >= 0) {
          o.partner[static_cast<std::size_t>(pos)] = o.partner[static_cast<std::size_t>(o.count - 1)];
          o.rest[static_cast<std::size_t>(pos)] = o.rest[static_cast<std::size_t>(o.count - 1)];
          --o.count;
        }
      }
      l.count = 0;
    } else {  // froze: bond, stress-free, to every solid neighbour within both bond radii
      const double rb = s_.bond_radius[static_cast<std::size_t>(p.material[i])];
      for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
        const auto j = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(p.id[st.neighbors.j(i, q)])]);
        if (p.phase[j] != Phase::solid) continue;
        const double r = separation(st, i, j).norm();
        if (r <= std::min(rb, s_.bond_radius[static_cast<std::size_t>(p.material[j])])) add_bond(p, i, j, r);
      }
    }
  }
}

void Bonds::force(State& st) {
  Particles& p = st.p;
  rebuild_index(st);
  std::size_t broken = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(p.n_local); ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    BondList& l = p.bonds[i];
    Vec F = Vec::Zero();
    for (int k = 0; k < l.count;) {
      const auto kk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(index_of_id_[static_cast<std::size_t>(l.partner[kk])]);
      const Vec d = separation(st, i, j);
      const double r = d.norm();
      const BondLaw law = pair_law(s_, p.material[i], p.material[j]);
      if (law.breaks(r, l.rest[kk])) {  // for good: both ends see the same strain
        l.partner[kk] = l.partner[static_cast<std::size_t>(l.count - 1)];
        l.rest[kk] = l.rest[static_cast<std::size_t>(l.count - 1)];
        --l.count;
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
  if (std::isfinite(bound)) b.push_back({"bonds", bound});
}

void Bonds::diagnostics(const State& st, Diagnostics& d) const {
  const Particles& p = st.p;
  std::vector<std::int64_t> index(index_of_id_.size(), -1);
  for (std::size_t i = 0; i < p.n_local; ++i) index[static_cast<std::size_t>(p.id[i])] = static_cast<std::int64_t>(i);
  double energy = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const BondList& l = p.bonds[i];
    for (int k = 0; k < l.count; ++k) {
      const std::int64_t pid = l.partner[static_cast<std::size_t>(k)];
      if (pid < p.id[i]) continue;  // each bond once
      const auto j = static_cast<std::size_t>(index[static_cast<std::size_t>(pid)]);
      const double r = separation(st, i, j).norm();
      energy += pair_law(s_, p.material[i], p.material[j]).energy(r, l.rest[static_cast<std::size_t>(k)]);
      ++count;
    }
  }
  d.emplace_back("bonds", static_cast<double>(count));
  d.emplace_back("spring_energy", energy);
  d.emplace_back("bonds_broken", static_cast<double>(broken_ / 2));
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
  if (k_max > 0.0 && std::isfinite(m_min)) b.push_back({"contact", c_spring * std::sqrt(m_min / k_max)});
}

void SolidContact::diagnostics(const State& st, Diagnostics& d) const {
  const Particles& p = st.p;
  const bool bonded = !p.bonds.empty();
  double energy = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::solid) continue;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (p.phase[j] != Phase::solid || p.id[j] < p.id[i]) continue;
      if (bonded && p.bonds[i].find(p.id[j]) >= 0) continue;
      energy += t_.at(p.material[i], p.material[j]).energy((p.x[i] - p.x[j]).norm());
    }
  }
  d.emplace_back("contact_energy", energy);
}

}  // namespace rheo
