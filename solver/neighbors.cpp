#include "solver/neighbors.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <numeric>

#include "solver/dim.hpp"

namespace rheo {

void Domain::wrap(Vec& x) const {
  for (int a = 0; a < dim; ++a) {
    if (!periodic(a)) continue;
    const double L = hi[a] - lo[a];
    if (x[a] < lo[a] || x[a] >= hi[a]) {
      x[a] = lo[a] + std::fmod(x[a] - lo[a], L);
      if (x[a] < lo[a]) x[a] += L;
      if (x[a] >= hi[a]) x[a] -= L;  // fmod round-off can land exactly on hi
    }
  }
}

void Halo::build(Particles& p, const Domain& domain, double cutoff, const Decomposition& dec, const Comm& comm) {
  p.drop_halo();
  for (std::size_t i = 0; i < p.n_local; ++i) domain.wrap(p.x[i]);
  sends_.clear();
  shift_.clear();
  const Vec lo = dec.lo(domain), hi = dec.hi(domain);
  for (int a = 0; a < domain.dim; ++a) {
    if (!domain.periodic(a) && !dec.split(a)) continue;
    const std::size_t n = p.size();  // owned and the copies of earlier axes
    for (const int dir : {-1, +1}) {
      Send s;
      s.to = dec.neighbour(a, dir, domain);
      s.from = dec.neighbour(a, -dir, domain);
      if (s.to >= 0) {
        if (dec.at_face(a, dir)) s.shift[a] = dir < 0 ? domain.length()[a] : -domain.length()[a];
        for (std::size_t k = 0; k < n; ++k)
          if (dir < 0 ? p.x[k][a] < lo[a] + cutoff : p.x[k][a] >= hi[a] - cutoff) s.idx.push_back(k);
      }
      // The message: the count, the particles, then the sums of their shifts.
      std::vector<char> out(sizeof(std::uint64_t));
      const std::uint64_t count = s.idx.size();
      std::memcpy(out.data(), &count, sizeof count);
      p.pack(s.idx, out, true, kAllFields, s.shift);
      for (const std::size_t k : s.idx) {
        const Vec total = (k < p.n_local ? Vec(Vec::Zero()) : shift_[k - p.n_local]) + s.shift;
        const std::size_t at = out.size();
        out.resize(at + sizeof(Vec));
        std::memcpy(out.data() + at, static_cast<const void*>(&total), sizeof(Vec));
      }
      std::vector<char> in;
      comm.exchange(out, s.to, in, s.from);
      s.recv_at = p.size();
      if (!in.empty()) {
        std::memcpy(&s.recv_count, in.data(), sizeof(std::uint64_t));
        const std::size_t read = sizeof(std::uint64_t) + p.unpack(in.data() + sizeof(std::uint64_t), s.recv_count, p.size(), true, kAllFields);
        for (std::size_t g = 0; g < s.recv_count; ++g) {
          Vec total;
          std::memcpy(static_cast<void*>(&total), in.data() + read + g * sizeof(Vec), sizeof(Vec));
          shift_.push_back(total);
        }
      }
      sends_.push_back(std::move(s));
    }
  }
}

void Halo::refresh(Particles& p, const Comm& comm) const {
  for (const Send& s : sends_) {
    if (s.to == comm.rank() && s.from == comm.rank()) {
      // A periodic image of this rank's own particles: copied in place, every field in one
      // parallel region (a region per field costs more than the copies in small scenes).
      const auto n = static_cast<std::ptrdiff_t>(s.idx.size());
#pragma omp parallel if (n > 4096)
      p.for_each_selected(false, fields_, [&](auto& f) {
        using Value = typename std::decay_t<decltype(f)>::value_type;
        if constexpr (std::is_same_v<Value, Vec>) {
          if (&f == &p.x) {
#pragma omp for schedule(static) nowait
            for (std::ptrdiff_t g = 0; g < n; ++g) {
              Vec y = f[s.idx[static_cast<std::size_t>(g)]];
              for (int c = 0; c < 3; ++c)
                if (s.shift[c] != 0.0) y[c] += s.shift[c];
              f[s.recv_at + static_cast<std::size_t>(g)] = y;
            }
            return;
          }
        }
#pragma omp for schedule(static) nowait
        for (std::ptrdiff_t g = 0; g < n; ++g) f[s.recv_at + static_cast<std::size_t>(g)] = f[s.idx[static_cast<std::size_t>(g)]];
      });
      continue;
    }
    std::vector<char> out, in;
    p.pack(s.idx, out, false, fields_, s.shift);
    comm.exchange(out, s.to, in, s.from);
    if (s.recv_count > 0) p.unpack(in.data(), s.recv_count, s.recv_at, false, fields_);
  }
}

std::vector<std::uint64_t> Halo::order_keys(const Particles& p) const {
  std::vector<std::uint64_t> key(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    unsigned image = 13;  // no shift: (0 + 1) (1 + 3 + 9)
    if (k >= p.n_local) {
      const Vec& s = shift_[k - p.n_local];
      image = 0;
      for (int a = 2; a >= 0; --a) image = image * 3 + (s[a] > 0.0 ? 2u : s[a] < 0.0 ? 0u : 1u);
    }
    key[k] = static_cast<std::uint64_t>(p.id[k]) * 27u + image;
  }
  return key;
}

namespace {

struct CellGrid {
  Vec lo;
  double inv;
  std::array<std::int64_t, 3> n{1, 1, 1};
  std::int64_t cell(const Vec& x, int dim) const {
    std::int64_t c = 0;
    for (int a = dim - 1; a >= 0; --a) {
      auto k = static_cast<std::int64_t>((x[a] - lo[a]) * inv);
      k = std::clamp<std::int64_t>(k, 0, n[a] - 1);
      c = c * n[a] + k;
    }
    return c;
  }
};

CellGrid make_grid(const Particles& p, double cell_size) {
  CellGrid g;
  Vec lo = Vec::Constant(1e300), hi = Vec::Constant(-1e300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = lo.cwiseMin(p.x[i]);
    hi = hi.cwiseMax(p.x[i]);
  }
  if (p.size() == 0) lo = hi = Vec::Zero();
  g.lo = lo;
  // Particles spread over a box far larger than their count needs (a huge periodic domain whose
  // images lie far away, bodies far apart) would need more cells than memory holds: the cells
  // grow until there are at most 8 per particle (and 4096). Any cell of at least the cutoff gives
  // the same pairs: candidates are tested by distance, and each slice is ordered by j.
  const double most = 8.0 * static_cast<double>(p.size()) + 4096.0;
  auto cells = [&](double size) {
    double c = 1.0;
    for (int a = 0; a < p.dim; ++a) c *= std::floor((hi[a] - lo[a]) / size) + 1.0;
    return c;
  };
  // (A non-finite extent, from a state the health check is about to refuse, is left alone.)
  while (std::isfinite(cells(cell_size)) && cells(cell_size) > most) cell_size *= 2.0;
  g.inv = 1.0 / cell_size;
  for (int a = 0; a < p.dim; ++a)
    g.n[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>((hi[a] - lo[a]) * g.inv) + 1);
  return g;
}

}  // namespace

std::vector<std::size_t> NeighborList::cell_order(const Particles& p, double cell_size) {
  const CellGrid g = make_grid(p, cell_size);
  std::vector<std::int64_t> key(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) key[i] = g.cell(p.x[i], p.dim);
  std::vector<std::size_t> order(p.n_local);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

void NeighborList::build(const Particles& p, double cutoff, double support) {
  build_candidates(p, cutoff);
  compact(p, support);
}

void NeighborList::build_candidates(const Particles& p, double cutoff) {
  const int dim = p.dim;
  // Cells of at least the cutoff's size, a 3 x 3 (x 3) stencil: finer cells test fewer pairs but walk
  // more cells and give the candidates out of order (docs/design-measurements.md).
  const CellGrid g = make_grid(p, cutoff);
  const std::size_t n_all = p.size();
  const std::int64_t n_cells = g.n[0] * g.n[1] * g.n[2];

  // Counting sort of all particles (owned and halo) into cells.
  std::vector<std::int64_t> cell_of(n_all);
  std::vector<std::size_t> start(static_cast<std::size_t>(n_cells) + 1, 0);
  for (std::size_t i = 0; i < n_all; ++i) {
    cell_of[i] = g.cell(p.x[i], dim);
    ++start[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> sorted(n_all);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n_all; ++i)
      sorted[fill[static_cast<std::size_t>(cell_of[i])]++] = static_cast<std::uint32_t>(i);
  }

  const double rc2 = cutoff * cutoff;
  const int reach_z = dim == 3 ? 1 : 0;
  dispatch_dim(dim, [&](auto d) { fill_candidates<decltype(d)::value>(p, g, start, sorted, rc2, reach_z); });
  // One run per particle: the refilter reads the candidates as "pairs, then the rest".
  offset_ = cand_offset_;
  fresh_ = true;
}

template <int D, class Grid>
void NeighborList::fill_candidates(const Particles& p, const Grid& g, const std::vector<std::size_t>& start,
                                   const std::vector<std::uint32_t>& sorted, double rc2, int reach_z) {
  const std::size_t n = p.n_local;
  // emit(j, inside) for every particle j != i of the 3^D cells around i; `inside`: within the
  // cutoff (the distance in D components: in 2D the z differences are exact zeros).
  auto visit = [&](std::size_t i, auto&& emit) {
    const VecD<D> xi = head<D>(p.x[i]);
    std::int64_t ci[3] = {0, 0, 0};
    for (int a = 0; a < D; ++a)
      ci[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>((xi[a] - g.lo[a]) * g.inv), 0,
                                       g.n[a] - 1);
    for (int dz = -reach_z; dz <= reach_z; ++dz) {
      const std::int64_t cz = ci[2] + dz;
      if (cz < 0 || cz >= g.n[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const std::int64_t cy = ci[1] + dy;
        if (cy < 0 || cy >= g.n[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int64_t cx = ci[0] + dx;
          if (cx < 0 || cx >= g.n[0]) continue;
          const auto c = static_cast<std::size_t>((cz * g.n[1] + cy) * g.n[0] + cx);
          for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
            const std::uint32_t j = sorted[k];
            emit(j, (j != i) & ((head<D>(p.x[j]) - xi).squaredNorm() < rc2));
          }
        }
      }
    }
  };

  const bool keyed = key_.size() == p.size();
  const std::uint64_t* key = key_.data();
  auto by_key = [key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; };
  cand_offset_.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    visit(i, [&](std::uint32_t, bool inside) { c += inside; });
    cand_offset_[i + 1] = c;
  }
  std::partial_sum(cand_offset_.begin(), cand_offset_.end(), cand_offset_.begin());
  fit(cand_j_, cand_offset_[n]);
#pragma omp parallel
  {
    std::vector<std::uint32_t> buf;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      // Without a branch on the distance (taken about every other time): every particle is
      // written to the next slot, which advances only for a candidate; one slot to spare.
      buf.resize(cand_offset_[i + 1] - cand_offset_[i] + 1);
      std::size_t c = 0;
      visit(i, [&](std::uint32_t j, bool inside) {
        buf[c] = j;
        c += inside;
      });
      // Ascending key (or j without keys).
      const auto last = buf.begin() + static_cast<std::ptrdiff_t>(c);
      if (keyed) {
        if (!std::is_sorted(buf.begin(), last, by_key)) std::sort(buf.begin(), last, by_key);
      } else if (!std::is_sorted(buf.begin(), last)) {
        std::sort(buf.begin(), last);
      }
      std::copy(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(c),
                cand_j_.begin() + static_cast<std::ptrdiff_t>(cand_offset_[i]));
    }
  }
}

void NeighborList::compact(const Particles& p, double support) { compact(p, support, NoPairValues{}); }

std::uint64_t NeighborList::next_version() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace rheo
