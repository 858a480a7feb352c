#pragma once
// Domain, periodic images (halo) and cell-list neighbour search.
//
// Periodic boundaries are handled with halo copies: every owned particle within one cutoff of
// a periodic face gets an image on the other side, stored after the owned particles. Pair loops
// then never think about periodicity, and the same mechanism will carry particles owned by
// another rank once the domain is decomposed.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "solver/comm.hpp"
#include "solver/decomposition.hpp"
#include "solver/particles.hpp"

namespace rheo {

enum class Boundary { periodic, wall, open };

struct Domain {
  int dim = 2;
  Vec lo = Vec::Zero(), hi = Vec::Ones();
  std::array<Boundary, 3> boundary{Boundary::open, Boundary::open, Boundary::open};

  bool periodic(int axis) const { return boundary[axis] == Boundary::periodic; }
  Vec length() const { return hi - lo; }
  // Puts an owned position back into [lo, hi) along periodic axes.
  void wrap(Vec& x) const;
};

// The copies of other particles that owned particles read as neighbours, stored after the
// owned ones: periodic images, and the particles of the bricks beside this rank's. Built axis
// by axis (the copies made along earlier axes are sent on along later ones, so edges and
// corners get theirs): along each axis that is periodic or split, every particle within the
// cutoff of the brick's low face goes to the rank below (itself, when the axis is not split),
// shifted by +L across the periodic seam, and likewise for the high face. Each copy carries the
// sum of its shifts, and the list orders pairs by (id, shift) (order_keys), so that the sums
// over a particle's neighbours do not depend on which rank, or which index, holds them.
class Halo {
 public:
  // Wraps owned particles into the box and rebuilds the halo copies for the given cutoff.
  // Collective when the domain is split.
  void build(Particles& p, const Domain& domain, double cutoff, const Decomposition& dec = Decomposition{},
             const Comm& comm = Comm::world());
  // Copies the current values of the core fields and of the halo fields (set_fields) from the
  // sources into their copies. Collective when the domain is split.
  void refresh(Particles& p, const Comm& comm = Comm::world()) const;
  // The optional fields that neighbours are read for (field_bit mask; default every field):
  // the union of what the scene's effects declare they read from neighbours.
  void set_fields(std::uint32_t fields) { fields_ = fields; }
  std::uint32_t fields() const { return fields_; }
  std::size_t size() const { return shift_.size(); }
  // The sum of the periodic shifts of halo entry g (particle n_local + g).
  const Vec& shift(std::size_t g) const { return shift_[g]; }
  // A key per particle (owned and halo) that orders pairs the same way on any partition:
  // id and which periodic image (27 per id).
  std::vector<std::uint64_t> order_keys(const Particles& p) const;

 private:
  struct Send {
    int to = -1, from = -1;        // ranks (this one for a periodic axis that is not split)
    std::vector<std::size_t> idx;  // what goes (owned particles and earlier copies)
    Vec shift = Vec::Zero();       // added to their positions
    std::size_t recv_at = 0, recv_count = 0;  // where what comes back is stored
  };
  std::vector<Send> sends_;
  std::vector<Vec> shift_;
  std::uint32_t fields_ = kAllFields;
};

// Neighbour lists of owned particles. The candidates of i (the particles within support + skin
// at the last build) are one slice of a candidate array, and a refilter partitions that slice in
// place: the pairs now within the support first, the rest after them, each part in ascending j.
// The pairs of i are slots begin(i) .. end(i) - 1, packed (one slot per pair, not per
// candidate), and slot q's neighbour is js(i)[q]: the pair list is not a second copy of the j
// indices (4 bytes a pair). The order is ascending key (set_order: particle id and periodic
// image), a function of the particles alone, so the sums built from it depend neither on the
// thread count, nor on the rank count, nor on how particles are stored, nor on the history of
// refilters (a restart rebuilds the same lists).
class NeighborList {
 public:
  // Builds the candidate list within `cutoff` (support + skin) and the list within `support`.
  void build(const Particles& p, double cutoff, double support);
  // Refilters the candidates to the pairs now closer than `support` (positions have moved).
  void compact(const Particles& p, double support);
  // The same two, storing f's kernel values for the pairs kept (below), from the distances the
  // refilter computes anyway.
  template <class F>
  void build(const Particles& p, double cutoff, double support, F&& f) {
    build_candidates(p, cutoff);
    compact(p, support, std::forward<F>(f));
  }
  template <class F>
  void compact(const Particles& p, double support, F&& f);
  // Single-radius build (no skin), for tests and tools.
  void build(const Particles& p, double cutoff) { build(p, cutoff, cutoff); }
  // The order of each particle's pairs: ascending key[j] (one key per particle, owned and
  // halo; Halo::order_keys), set before a build and valid until the next. Without keys (tests
  // and tools): ascending j.
  void set_order(std::vector<std::uint64_t> key) { key_ = std::move(key); }

  std::size_t begin(std::size_t i) const { return offset_[i]; }
  std::size_t end(std::size_t i) const { return offset_[i + 1]; }
  std::size_t count(std::size_t i) const { return offset_[i + 1] - offset_[i]; }
  // The neighbours of i, indexed by slot: js(i)[q] for q in begin(i) .. end(i) - 1 (the pointer
  // is i's candidate slice shifted back by begin(i); it stays inside the array, as a pair slot
  // never runs ahead of its candidate slot). For the hot loops: one pointer per particle.
  const std::uint32_t* js(std::size_t i) const { return cand_j_.data() + (cand_offset_[i] - offset_[i]); }
  // Neighbour j of i's slot q (q in begin(i) .. end(i) - 1).
  std::uint32_t j(std::size_t i, std::size_t q) const { return cand_j_[cand_offset_[i] + (q - offset_[i])]; }

  std::size_t pairs() const { return offset_.empty() ? 0 : offset_.back(); }
  // Particles with a row (the owned ones at the last build or refilter).
  std::size_t rows() const { return offset_.empty() ? 0 : offset_.size() - 1; }
  // Changes whenever the pairs may have (every build and refilter), for caches of list facts;
  // unique across lists (a process-wide counter), so a cache never mistakes one list for another.
  std::uint64_t version() const { return version_; }
  // After a refilter of the same candidates: the version it refiltered (the pairs of particle i
  // differ from that version's only where pairs_changed(i)); 0 after a build.
  std::uint64_t refiltered_from() const { return refiltered_from_; }
  bool pairs_changed(std::size_t i) const { return moved_[i] != 0; }
  // Whether i and all its candidates are fixed particles (its pairs are not refiltered).
  bool static_row(std::size_t i) const { return i < static_.size() && static_[i] != 0; }
  std::size_t bytes() const {
    return (offset_.capacity() + cand_offset_.capacity() + next_offset_.capacity()) * sizeof(std::size_t) + moved_.capacity() + static_.capacity() +
           (cand_j_.capacity() + factor_.capacity()) * 4 + value_.capacity() * 8;
  }

  // Kernel values of each listed pair, stored in the pair's slot when the lists are built or
  // refiltered with f, and read by every pair pass at these positions (the pre-force and force passes,
  // and the next step's passes at the drift) instead of a square root and a kernel per pair per
  // pass: the gradient factor dW/dr / r always, the kernel W itself when keep_kernel_values(true)
  // (scenes whose passes read W: reproducing kernels, shifting). f(r2, factor, value, n) fills
  // factor[k] and, unless value is null, value[k] from r2[k] = |x_ij|^2 for one particle's n
  // pairs (Kernel::pair_values). The factor in single precision (4 bytes a slot, relative error
  // 6e-8, the same for (i, j) and (j, i), so pair forces stay antisymmetric), W in double: RK1
  // moments and gradients are built from W, and W in single precision costs accuracy
  // (docs/design-measurements.md).
  // build and compact without f discard them; a pass that finds none computes the kernel
  // itself (KernelGradient).
  void keep_kernel_values(bool on) { keep_values_ = on; }
  bool keeps_kernel_values() const { return keep_values_; }
  // Rows whose values no pass reads (Effect::reads_fixed_solid_rows): rows[i] = 1 for owned
  // particle i in the current order, set again after every reorder; a refilter fills their
  // slots with NaN instead of kernel values (so a pass that reads them anyway fails the health
  // check instead of using stale numbers). Empty, or not of the owned count: every row.
  void skip_values_of(std::vector<std::uint8_t> rows) { skip_rows_ = std::move(rows); }
  bool has_pair_values() const { return values_ready_; }
  bool has_kernel_values() const { return values_ready_ && keep_values_; }
  float kernel_factor(std::size_t k) const { return factor_[k]; }
  // The factors themselves, for the hot loops (a raw pointer, so the compiler keeps it in a
  // register; has_pair_values()).
  const float* kernel_factors() const { return factor_.data(); }
  double kernel_value(std::size_t k) const { return value_[k]; }

  // Permutation that sorts owned particles by cell (stable), for cache locality.
  static std::vector<std::size_t> cell_order(const Particles& p, double cell_size);

 private:
  std::vector<std::size_t> offset_, cand_offset_;
  std::vector<std::uint32_t> cand_j_;
  std::vector<std::size_t> next_offset_;  // the refilter's new offsets (it reads the old ones)
  std::vector<std::uint8_t> moved_;       // the refilter's scratch: i's pairs changed
  // i and all its candidates are fixed particles (Motion::fixed, which never move): its pairs
  // are those of the build's first refilter until the next build (a tank wall away from the
  // fluid; the count pass skips it).
  std::vector<std::uint8_t> static_;
  // Resizes to `size`, for contents that are written anew after it (the old ones are dropped),
  // growing the capacity by 5 % beyond it when it must grow (the pair count moves a little every
  // step; the default doubling would hold up to twice the memory). The old buffer is freed
  // before the new one is taken: a reserve would copy into the new one with both alive, which
  // sets the memory peak of a 3D run.
  template <class T>
  static void fit(std::vector<T>& v, std::size_t size) {
    if (size > v.capacity()) {
      std::vector<T>().swap(v);
      v.reserve(size + size / 20);
    }
    v.resize(size);
  }
  void build_candidates(const Particles& p, double cutoff);
  template <int D, class Grid>
  void fill_candidates(const Particles& p, const Grid& g, const std::vector<std::size_t>& start,
                       const std::vector<std::uint32_t>& sorted, double rc2, int reach_z);
  template <int D, class F>
  void compact_dim(const Particles& p, double support, F& f);
  std::vector<float> factor_;
  std::vector<double> value_;
  std::vector<std::uint8_t> skip_rows_;
  std::vector<std::uint64_t> key_;
  bool keep_values_ = false, values_ready_ = false;
  std::uint64_t version_ = 0, refiltered_from_ = 0;
  bool fresh_ = false;  // candidates built, not refiltered yet
  static std::uint64_t next_version();
};

struct NoPairValues {
  void operator()(const double*, float*, double*, std::size_t) const {}
};

template <class F>
void NeighborList::compact(const Particles& p, double support, F&& f) {
  // Distances in the scene's dimension (no zero z component in 2D).
  if (p.dim == 2) compact_dim<2>(p, support, f);
  else compact_dim<3>(p, support, f);
}

// long: the count, prefix and partition passes of the refilter share one particle's slice and
// its kernel values; apart they would read the candidates twice more.
template <int D, class F>
void NeighborList::compact_dim(const Particles& p, double support, F& f) {
  constexpr bool values = !std::is_same_v<std::decay_t<F>, NoPairValues>;
  const std::size_t n = cand_offset_.empty() ? 0 : cand_offset_.size() - 1;
  const double r2_max = support * support;
  const auto nn = static_cast<std::ptrdiff_t>(n);
  auto dist2 = [&p](const Eigen::Matrix<double, D, 1>& xi, std::uint32_t j) {
    return (xi - p.x[j].template head<D>()).squaredNorm();
  };
  next_offset_.assign(n + 1, 0);
  moved_.assign(n, 0);
  const bool use_static = !fresh_ && static_.size() == n;
  // Counts, and whether any candidate crossed the support since the last refilter (between
  // builds, most particles' pairs stay the same from one step to the next).
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const Eigen::Matrix<double, D, 1> xi = p.x[i].template head<D>();
    const std::uint32_t* cand = cand_j_.data() + cand_offset_[i];
    const std::size_t m = cand_offset_[i + 1] - cand_offset_[i], first = offset_[i + 1] - offset_[i];
    if (use_static && static_[i]) {  // fixed among fixed: the pairs of the build, at the same distances
      next_offset_[i + 1] = first;
      continue;
    }
    std::size_t c = 0;
    bool moved = false;
    for (std::size_t k = 0; k < first; ++k) {  // the pairs of the last refilter
      const bool inside = dist2(xi, cand[k]) < r2_max;
      c += inside;
      moved |= !inside;
    }
    for (std::size_t k = first; k < m; ++k) {  // the other candidates
      const bool inside = dist2(xi, cand[k]) < r2_max;
      c += inside;
      moved |= inside;
    }
    next_offset_[i + 1] = c;
    moved_[i] = moved;
  }
  for (std::size_t i = 0; i < n; ++i) next_offset_[i + 1] += next_offset_[i];
  if constexpr (values) {
    fit(factor_, next_offset_[n]);
    if (keep_values_) fit(value_, next_offset_[n]);
    else std::vector<double>().swap(value_);
  }
  const bool skipping = values && skip_rows_.size() == n;
  const bool keyed = key_.size() == p.size();
  const std::uint64_t* key = key_.data();
  auto by_key = [key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; };
#pragma omp parallel
  {
    std::vector<std::uint32_t> all, out;
    std::vector<double> r2;
#pragma omp for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const Eigen::Matrix<double, D, 1> xi = p.x[i].template head<D>();
      std::uint32_t* cand = cand_j_.data() + cand_offset_[i];
      const std::size_t m = cand_offset_[i + 1] - cand_offset_[i];
      std::size_t kept = offset_[i + 1] - offset_[i];
      if (moved_[i]) {
        // The slice is two ascending runs (the last refilter's pairs, then the rest): merged,
        // it is the ascending candidate list of the build, partitioned anew into the slice.
        all.resize(m);
        if (keyed) std::merge(cand, cand + kept, cand + kept, cand + m, all.begin(), by_key);
        else std::merge(cand, cand + kept, cand + kept, cand + m, all.begin());
        out.resize(m);
        r2.resize(m);
        kept = 0;
        // Every candidate is written to both parts; only its own part's slot advances.
        for (std::size_t k = 0; k < m; ++k) {
          const std::uint32_t j = all[k];
          const double d2 = dist2(xi, j);
          cand[kept] = j;
          r2[kept] = d2;
          out[k - kept] = j;
          kept += d2 < r2_max;
        }
        std::copy(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(m - kept), cand + kept);
      }
      if constexpr (values) {
        float* fac = factor_.data() + next_offset_[i];
        double* val = keep_values_ ? value_.data() + next_offset_[i] : nullptr;
        if (skipping && skip_rows_[i]) {
          std::fill(fac, fac + kept, std::numeric_limits<float>::quiet_NaN());
          if (val) std::fill(val, val + kept, std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        if (!moved_[i]) {
          r2.resize(kept);
          for (std::size_t k = 0; k < kept; ++k) r2[k] = dist2(xi, cand[k]);
        }
        f(r2.data(), fac, val, kept);
      }
    }
  }
  offset_.swap(next_offset_);
  values_ready_ = values;
  if (fresh_) {
    static_.assign(n, 0);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      bool fixed = p.motion[i] == Motion::fixed;
      for (std::size_t k = cand_offset_[i]; fixed && k < cand_offset_[i + 1]; ++k)
        fixed = p.motion[cand_j_[k]] == Motion::fixed;
      static_[i] = fixed;
    }
  }
  refiltered_from_ = fresh_ ? 0 : version_;
  fresh_ = false;
  version_ = next_version();
}

}  // namespace rheo
