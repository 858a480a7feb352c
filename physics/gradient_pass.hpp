#pragma once
// The gradient pass (grad v, grad rho; Gradients in physics/effects.hpp), with a hook for an
// effect that needs its own sum over the same neighbours in the same traversal: Shifting sums
// its shift velocity here. For each owned particle i, `hook.start(i)` makes an accumulator on
// the thread's stack, `hook.add(acc, j, slot, xij, r2, V_j)` (slot: the pair's neighbour-list
// slot, for KernelGradient::factor and value; r2 = |x_ij|^2) sees every neighbour of a fluid i
// (solid ones too), and `hook.finish(i, acc)` runs once per owned particle after the sums.
#include <Eigen/LU>
#include <cmath>
#include <cstdint>

#include "physics/effects.hpp"
#include "physics/formulas.hpp"
#include "solver/dim.hpp"
#include "solver/loops.hpp"

namespace rheo {

struct NoPairHook {
  struct Acc {};
  Acc start(std::size_t) const { return {}; }
  template <class V>
  void add(Acc&, std::uint32_t, std::size_t, const V&, double, double) const {}
  void finish(std::size_t, const Acc&) const {}
};

// grad rho of fluid particle i in difference form, sum_j V_j (rho_j - rho_i) grad W_ij, summed
// pair by pair; with `renormalise`, corrected by the inverse of A_i = -sum_j V_j grad W_ij x_ij^T
// (Randles & Libersky 1996). The one formula of the gradient pass and of the force pass that
// carries it (FluidForceSettings::density_gradient).
template <int D>
class DensityGradientSum {
 public:
  using V = VecD<D>;
  DensityGradientSum(const State& st, std::size_t i, bool renormalise)
      : renorm_(renormalise), rho_i_(st.p.rho.empty() ? 0.0 : st.p.rho[i]), rho0_i_(st.rho0(i)) {}

  // The density gradient is that of particle i's own material: a fluid neighbour of another
  // material is left out, and a wall neighbour's density is taken in i's units,
  // rho0_i rho_j / rho0_j (walls get their density from their own material's law). A single
  // fluid whose walls share its rest density gets the plain difference.
  RHEO_INLINE void add(const State& st, std::size_t i, std::uint32_t j, bool fluid_j, const V& xij,
                       const V& g, double Vj) {
    const Particles& p = st.p;
    if (fluid_j && p.material[j] != p.material[i]) return;
    const double rho0_j = st.rho0(j);
    const double rho_j = fluid_j || rho0_i_ == rho0_j ? p.rho[j] : rho0_i_ * p.rho[j] / rho0_j;
    gr_ += Vj * (rho_j - rho_i_) * g;
    if (renorm_) A_ -= Vj * g * xij.transpose();
  }
  // The same for a neighbour known to be fluid of i's material (State::uniform_fluid).
  RHEO_INLINE void add_same_material(const V& xij, const V& g, double Vj, double rho_j) {
    gr_ += Vj * (rho_j - rho_i_) * g;
    if (renorm_) A_ -= Vj * g * xij.transpose();
  }
  // Sums taken outside (the stored-factor bulk loop of the gradient pass keeps them in scalar
  // registers): adds them as if pair by pair from zero (0 + s is s exactly).
  void add_sums(const V& gr, const MatD<D>& A) {
    gr_ += gr;
    if (renorm_) A_ += A;
  }
  bool renormalised() const { return renorm_; }
  double rho_i() const { return rho_i_; }
  // Inverts A; leaves the gradient uncorrected where A is singular (isolated particles).
  V value() const {
    if (renorm_ && std::abs(A_.determinant()) > 1e-3) return A_.inverse() * gr_;
    return gr_;
  }

 private:
  bool renorm_;
  double rho_i_, rho0_i_;
  V gr_ = V::Zero();
  MatD<D> A_ = MatD<D>::Zero();
};

// DensityGradientSum::add_same_material's sums in named scalars, for the bulk loops of the
// gradient and force passes (as Eigen accumulators they stayed in memory, a store and a load per
// pair and term): the same products in the same order, so the same bits.
template <int D>
struct DensityGradientScalars {
  double r[D] = {}, A[D][D] = {};
  // Pair with V_j, rho_j - rho_i, grad W (g[a]) and x_ij; A only when renormalising.
  template <class G>
  RHEO_INLINE void add(double Vj, double drho, const G& g, const VecD<D>& xij, bool renormalise) {
    const double s = Vj * drho;
    for (int a = 0; a < D; ++a) r[a] += s * g[a];
    if (renormalise) {
      for (int a = 0; a < D; ++a) {
        const double vg = Vj * g[a];
        for (int b = 0; b < D; ++b) A[a][b] -= vg * xij[b];
      }
    }
  }
  void add_to(DensityGradientSum<D>& sum) const {
    VecD<D> rv;
    MatD<D> Am;
    for (int a = 0; a < D; ++a) {
      rv[a] = r[a];
      for (int b = 0; b < D; ++b) Am(a, b) = A[a][b];
    }
    sum.add_sums(rv, Am);
  }
};

// long: the gradient pass, its stored-factor bulk copy and its bulk copy share the per-particle
// set-up and the hook; the copies are kept equal by tests/unit/test_fast_paths.cpp.
template <int D, class Hook>
void Gradients::compute(State& st, Hook& hook) const {
  using V = VecD<D>;
  using M = MatD<D>;
  Particles& p = st.p;
  const auto grad = st.gradient();
  const bool walls = !p.chi.empty();
  const bool do_v = velocity_ && !p.grad_v.empty();
  const bool do_rho = density_ && !p.grad_rho.empty() && !p.rho.empty();
  const double h = st.kernel.support();
  const bool renorm = do_rho && renormalise_ && st.rk_order < 1;
  std::vector<double>& vol = volume_;
  st.volumes(vol);
  for_each_owned(p, [&](std::size_t i) {
    M gv = M::Zero();
    V gr = V::Zero();
    auto acc = hook.start(i);
    if (p.phase[i] == Phase::fluid) {
      const V xi = head<D>(p.x[i]), vi = head<D>(p.v[i]);
      DensityGradientSum<D> grho(st, i, renorm);
      const bool stored = grad.plain(i) && st.neighbors.has_pair_values();
      if (stored && st.uniform_fluid(i)) {
        // The bulk with the list's kernel factors, grad W = f x_ij: the sums in named scalars
        // (as Eigen accumulators they stayed in memory, a store and a load per pair and term),
        // the same products in the same order as the loop below, so the same bits.
        const Vec* __restrict X = p.x.data();
        const Vec* __restrict Vel = p.v.data();
        const double* __restrict Rho = do_rho ? p.rho.data() : nullptr;
        const double* __restrict Vol = vol.data();
        const float* __restrict Fac = st.neighbors.kernel_factors();
        const std::uint32_t* __restrict Jq = st.neighbors.js(i);
        const bool ren = do_rho && grho.renormalised();
        const double rho_i = grho.rho_i();
        double sv[D][D] = {};
        DensityGradientScalars<D> sr;
        for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
          const std::uint32_t j = Jq[q];
          const V xij = xi - head<D>(X[j]);
          const double Vj = Vol[j];
          hook.add(acc, j, q, xij, xij.squaredNorm(), Vj);
          const double f = Fac[q];
          double g[D];
          for (int a = 0; a < D; ++a) g[a] = f * xij[a];
          if (do_v) {
            for (int a = 0; a < D; ++a) {
              const double d = Vj * (Vel[j][a] - vi[a]);
              for (int b = 0; b < D; ++b) sv[a][b] += d * g[b];
            }
          }
          if (do_rho) sr.add(Vj, Rho[j] - rho_i, g, xij, ren);
        }
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) gv(a, b) = sv[a][b];
        if (do_rho) sr.add_to(grho);
      } else if (st.uniform_fluid(i)) {
        // The bulk (as in the force pass): every neighbour fluid of i's material, so no ghost
        // velocities and no per-pair phase or material tests; the same arithmetic.
        const Vec* __restrict X = p.x.data();
        const Vec* __restrict Vel = p.v.data();
        const double* __restrict Rho = do_rho ? p.rho.data() : nullptr;
        const double* __restrict Vol = vol.data();
        const std::uint32_t* __restrict Jq = st.neighbors.js(i);
        for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
          const std::uint32_t j = Jq[q];
          const V xij = xi - head<D>(X[j]);
          const double r2 = xij.squaredNorm();
          const double Vj = Vol[j];
          hook.add(acc, j, q, xij, r2, Vj);
          const V g = grad.template at_slot<D>(i, q, xij, r2);
          if (do_v) gv += Vj * (head<D>(Vel[j]) - vi) * g.transpose();
          if (do_rho) grho.add_same_material(xij, g, Vj, Rho[j]);
        }
      } else {
        for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
          const std::uint32_t j = st.neighbors.j(i, q);
          const bool fluid_j = p.phase[j] == Phase::fluid;
          const V xij = xi - head<D>(p.x[j]);
          const double r2 = xij.squaredNorm();
          hook.add(acc, j, q, xij, r2, vol[j]);
          // Without walls, solid neighbours carry no meaningful fluid state.
          if (!fluid_j && !walls) continue;
          const V g = grad.template at_slot<D>(i, q, xij, r2);
          const double Vj = vol[j];
          if (do_v) {
            const V vj =
                fluid_j ? head<D>(p.v[j])
                        : formula::ghost_velocity<V>(head<D>(p.v[j]), vi, p.chi[j], p.chi[i], h);
            gv += Vj * (vj - vi) * g.transpose();
          }
          if (do_rho) grho.add(st, i, j, fluid_j, xij, g, Vj);
        }
      }
      if (do_rho) gr = grho.value();
    }
    if (do_v) p.grad_v[i] = widen<D>(gv);
    if (do_rho) p.grad_rho[i] = widen<D>(gr);
    hook.finish(i, acc);
  });
}

}  // namespace rheo
