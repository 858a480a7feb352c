#include "solver/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "solver/neighbors.hpp"

namespace rheo {

namespace {
std::int64_t weight(const Particles& p, std::size_t i, const std::vector<std::int64_t>& cost) {
  if (!cost.empty()) return cost[i];
  return p.motion[i] == Motion::fixed ? Decomposition::kWeightFixed : Decomposition::kWeightFree;
}
}  // namespace

std::vector<std::int64_t> pair_costs(const Particles& p, const NeighborList& nl) {
  std::vector<std::int64_t> cost(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) {
    std::int64_t c = 0;
    if (p.motion[i] != Motion::fixed) {
      c = static_cast<std::int64_t>(nl.count(i));
    } else {
      const std::uint32_t* js = nl.js(i);
      for (std::size_t q = nl.begin(i); q < nl.end(i); ++q) c += p.motion[js[q]] != Motion::fixed;
    }
    cost[i] = Decomposition::kCostPerParticle + c;
  }
  return cost;
}

Vec Decomposition::lo(const Domain& d) const {
  Vec v = d.lo;
  for (std::size_t a = 0; a < 3; ++a)
    if (coord_[a] > 0) v[static_cast<int>(a)] = cuts_[a][static_cast<std::size_t>(coord_[a] - 1)];
  return v;
}

Vec Decomposition::hi(const Domain& d) const {
  Vec v = d.hi;
  for (std::size_t a = 0; a < 3; ++a)
    if (coord_[a] < grid_[a] - 1) v[static_cast<int>(a)] = cuts_[a][static_cast<std::size_t>(coord_[a])];
  return v;
}

int Decomposition::owner(const Vec& x) const {
  int rank = 0;
  for (int a = 2; a >= 0; --a) {
    const auto ua = static_cast<std::size_t>(a);
    const auto& c = cuts_[ua];
    // Brick k holds [cut k-1, cut k): the number of cuts at or below x.
    const auto k = static_cast<int>(std::upper_bound(c.begin(), c.end(), x[a]) - c.begin());
    rank = rank * grid_[ua] + k;
  }
  return rank;
}

bool Decomposition::at_face(int axis, int dir) const {
  return dir < 0 ? coord(axis) == 0 : coord(axis) == grid(axis) - 1;
}

int Decomposition::neighbour(int axis, int dir, const Domain& d) const {
  std::array<int, 3> c = coord_;
  const auto ua = static_cast<std::size_t>(axis);
  c[ua] += dir;
  if (c[ua] < 0 || c[ua] >= grid_[ua]) {
    if (!d.periodic(axis)) return -1;
    c[ua] = (c[ua] + grid_[ua]) % grid_[ua];
  }
  return (c[2] * grid_[1] + c[1]) * grid_[0] + c[0];
}

void Decomposition::choose_grid(const Domain& d, double min_width, int ranks) {
  // The grid whose cut planes have the least area (the halo volume), among those whose bricks
  // can all be min_width wide.
  double best = std::numeric_limits<double>::infinity();
  std::array<int, 3> pick{0, 0, 0};
  const Vec L = d.length();
  for (int px = 1; px <= ranks; ++px)
    for (int py = 1; px * py <= ranks; ++py) {
      if (ranks % (px * py) != 0) continue;
      const int pz = ranks / (px * py);
      if (d.dim == 2 && pz != 1) continue;
      const std::array<int, 3> g{px, py, pz};
      bool fits = true;
      double area = 0.0;
      for (int a = 0; a < d.dim; ++a) {
        const auto ua = static_cast<std::size_t>(a);
        if (g[ua] > 1 && L[a] < g[ua] * min_width) fits = false;
        double face = 1.0;
        for (int b = 0; b < d.dim; ++b)
          if (b != a) face *= L[b];
        area += (g[ua] - 1) * face;
      }
      if (fits && area < best) {
        best = area;
        pick = g;
      }
    }
  if (pick[0] == 0) {
    std::ostringstream os;
    os << "the domain cannot be split into " << ranks << " bricks at least " << min_width
       << " wide (the support radius plus the neighbour skin, the halo's reach): run on fewer ranks";
    throw InputError(os.str());
  }
  grid_ = pick;
  chosen_ = true;
}

void Decomposition::balance(const Particles& p, const Domain& d, double min_width, const Comm& comm,
                            const std::vector<std::int64_t>& cost) {
  if (!chosen_) choose_grid(d, min_width, comm.size());
  int r = comm.rank();
  for (std::size_t a = 0; a < 3; ++a) {
    coord_[a] = r % grid_[a];
    r /= grid_[a];
  }
  // Along each split axis, the cuts at the quantiles of the weighted counts (a histogram of
  // 4096 bins summed over ranks: integers, so every rank places the same cuts).
  constexpr int kBins = 4096;
  for (int a = 0; a < d.dim; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    cuts_[ua].clear();
    if (grid_[ua] == 1) continue;
    const double lo = d.lo[a], width = (d.hi[a] - d.lo[a]) / kBins;
    std::vector<std::int64_t> hist(kBins, 0);
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const double f = std::floor((p.x[i][a] - lo) / width);
      const int b = std::isfinite(f) ? static_cast<int>(std::clamp(f, 0.0, kBins - 1.0)) : 0;
      hist[static_cast<std::size_t>(b)] += weight(p, i, cost);
    }
    comm.sum(hist);
    std::int64_t total = 0;
    for (auto h : hist) total += h;
    const int n = grid_[ua];
    std::vector<double> c(static_cast<std::size_t>(n - 1));
    std::int64_t cum = 0;
    int bin = 0;
    for (int k = 1; k < n; ++k) {
      const std::int64_t target = total * k / n;
      while (bin < kBins && cum + hist[static_cast<std::size_t>(bin)] <= target) cum += hist[static_cast<std::size_t>(bin++)];
      c[static_cast<std::size_t>(k - 1)] = lo + width * bin;
    }
    // Every brick at least min_width wide: pushed up from the low face, then down from the high.
    for (int k = 0; k < n - 1; ++k) {
      const double floor_k = (k == 0 ? d.lo[a] : c[static_cast<std::size_t>(k - 1)]) + min_width;
      c[static_cast<std::size_t>(k)] = std::max(c[static_cast<std::size_t>(k)], floor_k);
    }
    for (int k = n - 2; k >= 0; --k) {
      const double ceil_k = (k == n - 2 ? d.hi[a] : c[static_cast<std::size_t>(k + 1)]) - min_width;
      c[static_cast<std::size_t>(k)] = std::min(c[static_cast<std::size_t>(k)], ceil_k);
    }
    cuts_[ua] = c;
  }
}

double Decomposition::imbalance(const Particles& p, const Comm& comm, const std::vector<std::int64_t>& cost) const {
  std::int64_t w = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) w += weight(p, i, cost);
  const double most = comm.max(static_cast<double>(w));
  const double mean = static_cast<double>(comm.sum(w)) / comm.size();
  return mean > 0.0 ? most / mean : 1.0;
}

void migrate(Particles& p, const Decomposition& dec, const Comm& comm, std::vector<Vec>* carry) {
  if (comm.size() == 1) return;
  const auto P = static_cast<std::size_t>(comm.size());
  std::vector<std::vector<std::size_t>> leaving(P);
  std::vector<std::size_t> stay;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const auto r = static_cast<std::size_t>(dec.owner(p.x[i]));
    if (r == static_cast<std::size_t>(comm.rank())) stay.push_back(i);
    else leaving[r].push_back(i);
  }
  std::vector<std::vector<char>> send(P);
  for (std::size_t r = 0; r < P; ++r) {
    const std::uint64_t n = leaving[r].size();
    send[r].resize(sizeof n);
    std::memcpy(send[r].data(), &n, sizeof n);
    if (n > 0) p.pack(leaving[r], send[r], true, kAllFields, Vec::Zero());
    if (carry)
      for (const std::size_t i : leaving[r]) {
        const std::size_t at = send[r].size();
        send[r].resize(at + sizeof(Vec));
        std::memcpy(send[r].data() + at, static_cast<const void*>(&(*carry)[i]), sizeof(Vec));
      }
  }
  std::vector<char> recv;
  comm.all_to_all(send, recv);
  p.take_owned(stay);
  if (carry) {
    for (std::size_t k = 0; k < stay.size(); ++k) (*carry)[k] = (*carry)[stay[k]];
    carry->resize(stay.size());
  }
  std::size_t at = 0;
  while (at < recv.size()) {
    std::uint64_t n = 0;
    std::memcpy(&n, recv.data() + at, sizeof n);
    at += sizeof n;
    if (n == 0) continue;
    at += p.unpack(recv.data() + at, n, p.size(), true, kAllFields);
    p.n_local = p.size();
    if (carry)
      for (std::uint64_t k = 0; k < n; ++k, at += sizeof(Vec)) {
        Vec v;
        std::memcpy(static_cast<void*>(&v), recv.data() + at, sizeof(Vec));
        carry->push_back(v);
      }
  }
}

namespace {

// The owned particles sorted by id; carry (one entry per owned particle) follows them.
Particles sorted_by_id(Particles out, std::vector<Vec>* carry) {
  std::vector<std::size_t> order(out.n_local);
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return out.id[a] < out.id[b]; });
  out.reorder(order);
  if (carry) {
    const std::vector<Vec> was = std::move(*carry);
    carry->resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) (*carry)[k] = was[order[k]];
  }
  return out;
}

}  // namespace

Particles gather_by_id(const Particles& p, const Comm& comm, std::vector<Vec>* carry) {
  // One rank: a copy, without the byte round trip (it held a frame of a small run up for longer
  // than the VTK writer).
  if (comm.size() == 1 && p.n_local > 0) {
    Particles out;
    out.assign_owned(p);
    return sorted_by_id(std::move(out), carry);
  }
  std::vector<std::size_t> owned(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) owned[i] = i;
  std::vector<char> bytes(sizeof(std::uint64_t));
  const std::uint64_t n = p.n_local;
  std::memcpy(bytes.data(), &n, sizeof n);
  p.pack(owned, bytes, true, kAllFields, Vec::Zero());
  if (carry) {
    const std::size_t at = bytes.size();
    bytes.resize(at + n * sizeof(Vec));
    std::memcpy(bytes.data() + at, static_cast<const void*>(carry->data()), n * sizeof(Vec));
  }
  const std::vector<char> all = comm.gather(bytes);
  // An empty store with the same fields allocated (p's, with no particles).
  Particles out;
  out.dim = p.dim;
  const_cast<Particles&>(p).for_each_optional_field([&](Field f, auto& v) {
    if (v.capacity() > 0) out.allocate(f);
  });
  std::vector<Vec> extra;
  std::size_t at = 0;
  while (at < all.size()) {
    std::uint64_t count = 0;
    std::memcpy(&count, all.data() + at, sizeof count);
    at += sizeof count;
    at += out.unpack(all.data() + at, count, out.size(), true, kAllFields);
    out.n_local = out.size();
    if (carry)
      for (std::uint64_t k = 0; k < count; ++k, at += sizeof(Vec)) {
        Vec v;
        std::memcpy(static_cast<void*>(&v), all.data() + at, sizeof(Vec));
        extra.push_back(v);
      }
  }
  if (carry) *carry = std::move(extra);
  return sorted_by_id(std::move(out), carry);
}

}  // namespace rheo
