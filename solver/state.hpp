#pragma once
// What an effect may see and change during a step: the particles, their neighbours, the
// kernel and the clock. Effects get this, never the Simulation itself; the material laws an
// effect evaluates are its own (given when it is created).
#include <cstdint>
#include <vector>

#include "solver/comm.hpp"
#include "solver/decomposition.hpp"
#include "solver/kernel_gradient.hpp"
#include "solver/kernels.hpp"
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace rheo {

struct State {
  Particles p;
  Domain domain;
  Kernel kernel;
  int rk_order = -1;  // -1: plain kernel; 0, 1, 2: reproducing-kernel correction
  // Each material's rest density: the volume m/rho0 where no density is allocated, and the
  // health check's density ratio.
  std::vector<double> rest_density;
  NeighborList neighbors;
  Halo halo;  // periodic images and other ranks' particles; refresh after changing fields that neighbours read
  Decomposition decomposition;  // which brick of the domain this rank owns
  // The ranks of the run. Sums and extrema over all particles (dt bounds, thermo columns) go
  // through it, by every rank at the same point of the step.
  const Comm* comm = &Comm::world();

  double time = 0.0;
  double dt = 0.0;
  std::int64_t step = 0;
  // false: uniform_fluid() answers no, so the pair passes take their general loops everywhere
  // (numerics.bulk_fast_path, to check that the bulk copies give the same results).
  bool bulk_fast_path = true;

  int dim() const { return p.dim; }
  double rho0(std::size_t j) const { return rest_density[static_cast<std::size_t>(p.material[j])]; }
  double volume(std::size_t j) const { return p.m[j] / (p.rho.empty() ? rho0(j) : p.rho[j]); }
  // Every particle's volume m/rho (owned and halo), for pair loops that read it per pair.
  void volumes(std::vector<double>& out) const {
    out.resize(p.size());
    const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t j = 0; j < n; ++j) out[static_cast<std::size_t>(j)] = volume(static_cast<std::size_t>(j));
  }
  bool is_fluid(std::size_t j) const { return p.phase[j] == Phase::fluid; }
  // Whether fluid particle i's neighbours are all fluid of i's own material: the bulk of a
  // fluid, where the pair loops take their fast path (no per-pair tests of phase and
  // material, no wall terms; the same arithmetic, so the same bits).
  bool uniform_fluid(std::size_t i) const {
    if (!bulk_fast_path) return false;
    if (marks_current()) return (marks_[i] & kUniformFluid) != 0;
    return (scan(i) & kUniformFluid) != 0;
  }
  // Whether every neighbour of i is in i's phase (away from any interface).
  bool same_phase_neighbourhood(std::size_t i) const {
    if (marks_current()) return (marks_[i] & kSamePhase) != 0;
    return (scan(i) & kSamePhase) != 0;
  }
  // Whether no neighbour of i is fluid (a wall particle away from the fluid).
  bool no_fluid_neighbour(std::size_t i) const {
    if (marks_current()) return (marks_[i] & kNoFluid) != 0;
    return (scan(i) & kNoFluid) != 0;
  }
  // The answers for every owned particle, from one scan of the lists: the simulation marks them
  // after every neighbour update, and they hold until the lists change (the list's version) or
  // a phase does (forget_neighbourhoods, called by the phase change). Until then each question
  // scans i's list: the same answer, slower. After a refilter of the lists the marks were made
  // for, only the particles whose pairs changed are scanned again (most keep theirs from one
  // step to the next).
  void mark_neighbourhoods() {
    const bool incremental =
        marks_.size() == p.n_local && marks_version_ != 0 && marks_version_ == neighbors.refiltered_from();
    marks_.resize(p.n_local);
    const auto n = static_cast<std::ptrdiff_t>(p.n_local);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (!incremental || neighbors.pairs_changed(i)) marks_[i] = scan(i);
    }
    marks_version_ = neighbors.version();
  }
  void forget_neighbourhoods() { marks_.clear(); }

  // Kernel gradient for pair (i, j) seen from i, corrected when an RK kernel is in use.
  KernelGradient gradient() const {
    return KernelGradient(kernel, rk_order, p.rk.empty() ? nullptr : &p.rk,
                          p.rk_fallback.empty() ? nullptr : &p.rk_fallback, &neighbors);
  }

 private:
  static constexpr std::uint8_t kUniformFluid = 1, kSamePhase = 2, kNoFluid = 4;
  std::uint8_t scan(std::size_t i) const {
    const int m = p.material[i];
    const Phase ph = p.phase[i];
    bool uniform = ph == Phase::fluid, same = true, no_fluid = true;
    const std::uint32_t* js = neighbors.js(i);
    for (std::size_t q = neighbors.begin(i); q < neighbors.end(i); ++q) {
      const std::uint32_t j = js[q];
      const bool fluid_j = p.phase[j] == Phase::fluid;
      same &= p.phase[j] == ph;
      uniform &= fluid_j & (p.material[j] == m);
      no_fluid &= !fluid_j;
    }
    return static_cast<std::uint8_t>((uniform ? kUniformFluid : 0) | (same ? kSamePhase : 0) |
                                     (no_fluid ? kNoFluid : 0));
  }
  bool marks_current() const { return marks_.size() == p.n_local && marks_version_ == neighbors.version(); }
  std::vector<std::uint8_t> marks_;
  std::uint64_t marks_version_ = 0;
};

}  // namespace rheo
