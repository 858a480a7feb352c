// Density, equation of state, gradients, viscosity and the fluid pair forces
// (MODEL.md sections 3-6).
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "physics/effects.hpp"
#include "physics/formulas.hpp"
#include "physics/gradient_pass.hpp"
#include "solver/dim.hpp"
#include "solver/loops.hpp"

namespace rheo {

namespace {
// drho/dt = -rho div v + D of particle i, summed pair by pair (MODEL.md section 3); the one
// formula of the fused force pass (update: split) and of the drift pass (update: leapfrog).
template <int D>
class ContinuityRate {
 public:
  using V = VecD<D>;
  // `diffusion` is the scene's xi; < 0: the delta-SPH default 0.1 h c / 3 of i's material.
  ContinuityRate(const State& st, const std::vector<Material>& materials, const KernelGradient& grad,
                 std::size_t i, double diffusion, bool antuono)
      : grad_(grad),
        xi_(diffusion >= 0.0 ? diffusion
                             : 0.1 * st.kernel.support() * materials[static_cast<std::size_t>(st.p.material[i])].c / 3.0),
        antuono_(antuono),
        plain_(grad.plain(i)),
        grho_i_(antuono ? head<D>(st.p.grad_rho[i]) : V::Zero()) {}

  // Pair (i, j) in list slot `slot`, r2 = |x_ij|^2, g = grad W_ij.
  RHEO_INLINE void add(const State& st, std::size_t i, std::uint32_t j, std::size_t slot, const V& xij,
                       double r2, const V& g, double Vj, const V& v_i, const V& v_j) {
    const Particles& p = st.p;
    div_v_ += Vj * (v_j - v_i).dot(g);
    // Diffusion only between particles of one material: across an interface between two
    // fluids the density jumps by the ratio of their rest densities, and diffusing that
    // jump (a density ratio of 100 in configs/stability/density_ratio_100.yaml) drives
    // the light particles' density up by tens of rho0 within a step or two (Fourtakas,
    // Stansby, Rogers & Lind 2020 restrict it to each phase the same way).
    if (xi_ <= 0.0 || p.phase[j] != Phase::fluid || p.material[j] != p.material[i]) return;
    // x_ij . grad W / r^2: the plain kernel's factor itself (no division).
    const double f = plain_ ? grad_.factor(slot, r2) : xij.dot(g) / r2;
    double d;
    if (antuono_) {
      // Antuono et al. 2021 form with the linear part of rho removed.
      const double psi = (p.rho[j] - p.rho[i]) + 0.5 * (grho_i_ + head<D>(p.grad_rho[j])).dot(xij);
      d = -2.0 * xi_ * psi * f * Vj;
    } else {
      // Diffuse the fluctuation about rest density (MODEL.md section 3).
      const double fluct = (p.rho[j] - st.rho0(j)) - (p.rho[i] - st.rho0(i));
      d = -2.0 * xi_ * Vj * fluct * grad_.factor(slot, r2);
    }
    diffusion_ += d;
  }
  // The same for a neighbour known to be fluid of i's material (State::uniform_fluid), from
  // its values: x_ij . grad W / r^2 as xg_r2, the plain kernel's dW/dr / r as f_plain (the
  // fluctuation form's, whatever the kernel correction), rho_j, grad rho_j, and the material's
  // rest density rho0 (both particles'). The arithmetic of add(), so the same bits.
  RHEO_INLINE void add_same_material(const V& xij, double xg_r2, double f_plain, const V& g, double Vj,
                                     const V& v_i, const V& v_j, double rho_i, double rho_j, const V& grho_j,
                                     double rho0) {
    div_v_ += Vj * (v_j - v_i).dot(g);
    if (xi_ <= 0.0) return;
    double d;
    if (antuono_) {
      const double psi = (rho_j - rho_i) + 0.5 * (grho_i_ + grho_j).dot(xij);
      d = -2.0 * xi_ * psi * xg_r2 * Vj;
    } else {
      const double fluct = (rho_j - rho0) - (rho_i - rho0);
      d = -2.0 * xi_ * Vj * fluct * f_plain;
    }
    diffusion_ += d;
  }
  // Every pair of a bulk particle i (State::uniform_fluid) with the list's kernel factors f
  // (grad W = f x_ij; x_ij . grad W / r^2 = f): add_same_material's arithmetic over slots
  // q0 .. q1 - 1, with the sums and the loop's tests out of memory (the diffusion form a
  // template argument).
  template <bool Antuono>
  RHEO_INLINE void add_bulk(const std::uint32_t* __restrict Jq, const float* __restrict Fac, std::size_t q0,
                            std::size_t q1, const Vec* __restrict X, const Vec* __restrict Vel,
                            const double* __restrict Rho, const Vec* __restrict Grho, const double* __restrict Vol,
                            const V& xi, const V& v_i, double rho_i, double rho0) {
    double div = div_v_, dif = diffusion_;
    const bool diffuse = xi_ > 0.0;
    for (std::size_t q = q0; q < q1; ++q) {
      const std::uint32_t j = Jq[q];
      const V xij = xi - head<D>(X[j]);
      const double f = Fac[q];
      const V g = f * xij;
      const double Vj = Vol[j];
      div += Vj * (head<D>(Vel[j]) - v_i).dot(g);
      if (!diffuse) continue;
      double d;
      if constexpr (Antuono) {
        const double psi = (Rho[j] - rho_i) + 0.5 * (grho_i_ + head<D>(Grho[j])).dot(xij);
        d = -2.0 * xi_ * psi * f * Vj;
      } else {
        const double fluct = (Rho[j] - rho0) - (rho_i - rho0);
        d = -2.0 * xi_ * Vj * fluct * f;
      }
      dif += d;
    }
    div_v_ = div;
    diffusion_ = dif;
  }
  bool antuono() const { return antuono_; }
  double rate(double rho_i) const { return -rho_i * div_v_ + diffusion_; }

 private:
  const KernelGradient& grad_;
  double xi_;
  bool antuono_, plain_;
  V grho_i_;
  double div_v_ = 0.0, diffusion_ = 0.0;
};
}  // namespace

// ---- density summation -----------------------------------------------------------------
void DensitySummation::pre_force(State& st) {
  Particles& p = st.p;
  const Kernel& k = st.kernel;
  for_each_owned(p, [&](std::size_t i) {
    if (p.phase[i] != Phase::fluid) return;
    double rho = p.m[i] * k.W0();
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const double mj = s_.same_mass ? p.m[i] : p.m[j];
      rho += mj * k.W((p.x[i] - p.x[j]).norm());
    }
    p.rho[i] = rho;
    p.drho[i] = 0.0;
  });
}

// ---- reproducing kernel ----------------------------------------------------------------
void RKCorrection::pre_force(State& st) {
  std::vector<double> volume(st.p.size());
  for (std::size_t j = 0; j < volume.size(); ++j) volume[j] = st.volume(j);
  fallbacks_ = compute_rk_coefficients(st.p, volume, st.neighbors, st.kernel, s_);
}

void RKCorrection::diagnostics(const State& st, std::vector<double>& d) const {
  d.push_back(static_cast<double>(st.comm->sum(static_cast<std::int64_t>(fallbacks_))));
}

// ---- equation of state -------------------------------------------------------------------
void Pressure::pre_force(State& st) {
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) {
    if (p.phase[i] != Phase::fluid) return;
    const Material& mat = materials_[static_cast<std::size_t>(p.material[i])];
    p.P[i] = mat.eos.pressure(p.rho.empty() ? mat.rho0 : p.rho[i], p.e.empty() ? 0.0 : p.e[i]);
  });
  if (corrected_) dispatch_dim(st.dim(), [&](auto d) { correct<decltype(d)::value>(st); });
}

template <int D>
void Pressure::correct(State& st) {
  using V = VecD<D>;
  using M = MatD<D>;
  Particles& p = st.p;
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  st.volumes(volume_);
  for_each_owned(p, [&](std::size_t i) {
    p.L[i] = Mat::Identity();
    if (p.phase[i] != Phase::fluid) return;
    const V xi = head<D>(p.x[i]);
    M A = M::Zero();
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const V xij = xi - head<D>(p.x[j]);
      A -= volume_[j] * grad.factor(q, xij.squaredNorm()) * xij * xij.transpose();
    }
    // A is -sum V_j f_ij x_ij x_ij^T, symmetric; its determinant is 1 for a full support.
    if (A.determinant() > 0.6) p.L[i].template topLeftCorner<D, D>() = A.inverse();
  });
}

void Pressure::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  const Particles& p = st.p;
  double c_max = 0.0, v_max = 0.0;
  const auto n = static_cast<std::ptrdiff_t>(p.n_local);
#pragma omp parallel for schedule(static) reduction(max : c_max, v_max)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    c_max = std::max(c_max, materials_[static_cast<std::size_t>(p.material[i])].c);
    v_max = std::max(v_max, p.v[i].norm());
  }
  c_max = st.comm->max(c_max);
  v_max = st.comm->max(v_max);
  b.push_back({"cfl", c_max + v_max > 0.0 ? cfl_ * st.kernel.smoothing_length() / (c_max + v_max)
                                          : std::numeric_limits<double>::infinity()});
}

void Pressure::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  double err = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid || p.rho.empty()) continue;
    const double rho0 = st.rho0(i);
    err = std::max(err, std::abs(p.rho[i] / rho0 - 1.0));
  }
  d.push_back(st.comm->max(err));
}

// ---- gradients ---------------------------------------------------------------------------
void Gradients::allocate(Particles& p) const {
  if (velocity_) p.allocate(Field::velocity_grad);
  if (density_) p.allocate(Field::density_grad);
}

void Gradients::compute(State& st) const {
  dispatch_dim(st.dim(), [&](auto d) { compute<decltype(d)::value>(st); });
}

template <int D>
void Gradients::compute(State& st) const {
  NoPairHook hook;
  compute<D>(st, hook);
}

// ---- viscosity law -----------------------------------------------------------------------
void Viscosity::pre_force(State& st) {
  Particles& p = st.p;
  const bool have_grad = !p.grad_v.empty();
  for_each_owned(p, [&](std::size_t i) {
    const auto m = static_cast<std::size_t>(p.material[i]);
    const ViscosityLaw& law = laws_[m];
    // Each law reads only what it depends on: a constant law ignores the shear rate (grad v is
    // there for the artificial viscosity); the scene reader has checked that T and e exist for
    // the laws that read them.
    const double gd = have_grad && law.type == ViscosityType::power_law ? formula::shear_rate(p.grad_v[i]) : 0.0;
    const double T = law.depends_on_temperature() ? p.T[i] : 0.0;
    const double phi = law.depends_on_liquid_fraction() ? thermal_[m].liquid_fraction(p.e[i]) : 1.0;
    p.eta[i] = law.viscosity(gd, T, phi);
  });
}

void Viscosity::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  const Particles& p = st.p;
  double bound = std::numeric_limits<double>::infinity();
  const double hh = st.kernel.smoothing_length();
  const auto n = static_cast<std::ptrdiff_t>(p.n_local);
#pragma omp parallel for schedule(static) reduction(min : bound)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (p.phase[i] != Phase::fluid || p.eta[i] <= 0.0) continue;
    const double rho = p.rho.empty() ? st.rho0(i) : p.rho[i];
    bound = std::min(bound, c_visc_ * hh * hh * rho / p.eta[i]);
  }
  b.push_back({"viscous", st.comm->min(bound)});
}

// ---- momentum and continuity -------------------------------------------------------------
void FluidForces::force(State& st) {
  dispatch_dim(st.dim(), [&](auto d) { force<decltype(d)::value>(st); });
}

// long: one traversal sums every fluid pair term (pressure, viscosity, artificial viscosity, split
// continuity, grad rho), with its bulk copy; split into functions it would traverse again.
template <int D>
void FluidForces::force(State& st) {
  using V = VecD<D>;
  Particles& p = st.p;
  const auto grad = st.gradient();
  const double h = st.kernel.support();
  const double hh = h / 3.0;
  const bool walls = s_.walls && !p.chi.empty();
  const bool viscous = s_.viscous && !p.eta.empty();
  const bool pressure = s_.pressure && !p.P.empty();
  const bool av = s_.artificial_viscosity && !p.rho.empty() && (!s_.av_reconstruct || !p.grad_v.empty());
  const bool continuity = s_.continuity && !p.drho.empty();
  const bool antuono = (s_.antuono || st.rk_order >= 1) && !p.grad_rho.empty();
  const auto& mats = materials_;
  const bool grad_rho = s_.density_gradient && !p.grad_rho.empty() && !p.rho.empty();
  const bool renorm = grad_rho && st.rk_order < 1;
  const bool grad_walls = !p.chi.empty();  // without walls, solid neighbours carry no fluid state
  const bool corrected = pressure && !p.L.empty();  // Pressure's kernel-gradient correction
  std::vector<double>& vol = volume_;
  st.volumes(vol);

  for_each_owned(p, [&](std::size_t i) {
    const bool fluid_i = p.phase[i] == Phase::fluid;
    const bool free_i = p.motion[i] == Motion::free;
    const bool grad_i = grad_rho && fluid_i;
    if (continuity) p.drho[i] = 0.0;
    if (grad_rho) p.grad_rho[i].setZero();
    if (!free_i && !grad_i) return;
    const Material& mi = mats[static_cast<std::size_t>(p.material[i])];
    const double Vi = vol[i];
    const double rho_i = p.rho.empty() ? mi.rho0 : p.rho[i];
    const V xi = head<D>(p.x[i]), v_i = head<D>(p.v[i]);
    const bool plain_i = grad.plain(i);
    const MatD<D> gv_i = av && s_.av_reconstruct ? corner<D>(p.grad_v[i]) : MatD<D>::Zero();
    double F[D] = {};  // the force, in named scalars (an Eigen vector here stayed in memory: a store and load per pair)
    if (free_i && !continuity && st.uniform_fluid(i)) {
      // Compiled twice, with and without the density gradient, so the plain bulk carries no
      // test per pair for it.
      auto bulk = [&](auto with_grad) RHEO_INLINE_LAMBDA {
        constexpr bool G = decltype(with_grad)::value;
        // The bulk: every neighbour fluid of i's material. What the general loop below tests pair
        // by pair is decided (fluid_j; mj = mi, so 0.5 (c_i + c_j) = c_i exactly), and the arrays
        // are raw pointers in registers: the same arithmetic in the same order, so the same bits.
        // grad rho (grad_i) is DensityGradientSum::add_same_material's sums, kept in scalars.
        DensityGradientSum<D> grho(st, i, renorm);
        const double* __restrict RhoG = G ? p.rho.data() : nullptr;
        const double rho_g_i = grho.rho_i();
        [[maybe_unused]] const bool ren = G && grho.renormalised();
        DensityGradientScalars<D> sr;
        const double c_i = mi.c, zeta = s_.av_coefficient;
        const double eta_i = viscous ? p.eta[i] : 0.0, rho_av_i = av ? p.rho[i] : 0.0;
        const double P_i = pressure ? p.P[i] : 0.0;
        const bool recon = av && s_.av_reconstruct;
        const Vec* __restrict X = p.x.data();
        const Vec* __restrict Vel = p.v.data();
        const double* __restrict Pj = pressure ? p.P.data() : nullptr;
        const double* __restrict Rho = av ? p.rho.data() : nullptr;
        const double* __restrict Eta = viscous ? p.eta.data() : nullptr;
        const Mat* __restrict Gv = recon ? p.grad_v.data() : nullptr;
        // The bulk's neighbours are all fluid: pressure_correction's mean of the two L.
        const MatD<D> L_i = corrected ? MatD<D>(corner<D>(p.L[i])) : MatD<D>::Zero();
        const double* __restrict Vol = vol.data();
        const std::uint32_t* __restrict Jq = st.neighbors.js(i);
        const bool stored = plain_i && st.neighbors.has_pair_values();
        const float* __restrict Fac = stored ? st.neighbors.kernel_factors() : nullptr;
        const std::size_t q0 = st.neighbors.begin(i), q1 = st.neighbors.end(i);
        auto pair = [&](std::size_t q, const V& xij, double r2, const V& g, double xg_r2) RHEO_INLINE_LAMBDA {
          const std::uint32_t j = Jq[q];
          const double Vj = Vol[j];
          const V v_j = head<D>(Vel[j]);
          if constexpr (G) sr.add(Vj, RhoG[j] - rho_g_i, g, xij, ren);
          if (pressure) {
            double Psum = P_i + Pj[j];
            if (av) {
              V u = v_i - v_j;
              if (recon) u -= 0.5 * (gv_i + corner<D>(Gv[j])) * xij;
              Psum += formula::artificial_viscosity_q<V>(u, xij, r2, hh, c_i, zeta) * (rho_av_i + Rho[j]);
            }
            const double cp = Vi * Vj * Psum;
            if (corrected) {
              const V gc = 0.5 * (L_i + corner<D>(p.L[j])) * g;
              for (int a = 0; a < D; ++a) F[a] -= cp * gc[a];
            } else {
              for (int a = 0; a < D; ++a) F[a] -= cp * g[a];
            }
          }
          if (viscous) {
            const double eta = 0.5 * (eta_i + Eta[j]);
            const double cv = formula::morris_factor(eta, Vi, Vj, xg_r2);
            for (int a = 0; a < D; ++a) F[a] += cv * (v_i[a] - v_j[a]);
          }
        };
        if (stored) {
          for (std::size_t q = q0; q < q1; ++q) {
            const V xij = xi - head<D>(X[Jq[q]]);
            const double r2 = xij.squaredNorm();
            const double f = Fac[q];
            pair(q, xij, r2, f * xij, f);
          }
        } else {
          for (std::size_t q = q0; q < q1; ++q) {
            const V xij = xi - head<D>(X[Jq[q]]);
            const double r2 = xij.squaredNorm();
            const V g = grad.template at_slot<D>(i, q, xij, r2);
            pair(q, xij, r2, g, plain_i ? grad.factor(q, r2) : xij.dot(g) / r2);
          }
        }
        if constexpr (G) {
          sr.add_to(grho);
          p.grad_rho[i] = widen<D>(grho.value());
        }
        for (int a = 0; a < D; ++a) p.a[i][a] += F[a] / p.m[i];
      };
      if (grad_i) bulk(std::true_type{});
      else bulk(std::false_type{});
      return;
    }
    ContinuityRate<D> rate(st, materials_, grad, i, s_.diffusion, continuity && antuono);
    DensityGradientSum<D> grho(st, i, renorm);
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const bool fluid_j = p.phase[j] == Phase::fluid;
      if (!fluid_i && !fluid_j) continue;  // solid pairs: bonds and contact, not SPH
      const V xij = xi - head<D>(p.x[j]);
      const double r2 = xij.squaredNorm();
      const V g = grad.template at_slot<D>(i, q, xij, r2);
      const double Vj = vol[j];
      if (grad_i && (fluid_j || grad_walls)) grho.add(st, i, j, fluid_j, xij, g, Vj);
      if (!free_i) continue;
      const V v_j = head<D>(p.v[j]);
      if (pressure) {
        double Psum = p.P[i] + p.P[j];
        if (av && ((fluid_i && fluid_j) || s_.av_walls)) {
          // Reconstructed to the midpoint (fluid pairs, RHEO), or the raw difference (Monaghan).
          V u = v_i - v_j;
          if (s_.av_reconstruct && fluid_i && fluid_j) u -= 0.5 * (gv_i + corner<D>(p.grad_v[j])) * xij;
          const Material& mj = mats[static_cast<std::size_t>(p.material[j])];
          Psum += formula::artificial_viscosity_q<V>(u, xij, r2, hh, 0.5 * (mi.c + mj.c), s_.av_coefficient) *
                  (p.rho[i] + p.rho[j]);
        }
        const double cp = Vi * Vj * Psum;
        if (corrected) {
          const V gc = pressure_correction<D>(p, i, j) * g;
          for (int a = 0; a < D; ++a) F[a] -= cp * gc[a];
        } else {
          for (int a = 0; a < D; ++a) F[a] -= cp * g[a];
        }
      }
      if (viscous) {
        V vi = v_i, vj = v_j;
        double eta;
        if (fluid_i && fluid_j) {
          eta = 0.5 * (p.eta[i] + p.eta[j]);
        } else if (fluid_i) {
          eta = p.eta[i];
          if (walls) vj = formula::ghost_velocity<V>(v_j, v_i, p.chi[j], p.chi[i], h);
        } else {
          eta = p.eta[j];
          if (walls) vi = formula::ghost_velocity<V>(v_i, v_j, p.chi[i], p.chi[j], h);
        }
        const double xg_r2 = plain_i ? grad.factor(q, r2) : xij.dot(g) / r2;
        const double cv = formula::morris_factor(eta, Vi, Vj, xg_r2);
        for (int a = 0; a < D; ++a) F[a] += cv * (vi[a] - vj[a]);
      }
      if (continuity && fluid_i) rate.add(st, i, j, q, xij, r2, g, Vj, v_i, v_j);
    }
    if (grad_i) p.grad_rho[i] = widen<D>(grho.value());
    if (!free_i) return;
    for (int a = 0; a < D; ++a) p.a[i][a] += F[a] / p.m[i];
    if (continuity && fluid_i) p.drho[i] = rate.rate(rho_i);
  });
}

// ---- continuity at the drift ---------------------------------------------------------------
void Continuity::pre_drift(State& st) {
  dispatch_dim(st.dim(), [&](auto d) { advance<decltype(d)::value>(st); });
}

template <int D>
void Continuity::advance(State& st) {
  using V = VecD<D>;
  Particles& p = st.p;
  const auto grad = st.gradient();
  const double dt = st.dt;
  const bool antuono = (s_.antuono || st.rk_order >= 1) && !p.grad_rho.empty();
  std::vector<double>& vol = volume_;
  st.volumes(vol);
  // Two passes: every rate from the densities at x^n, then every density advanced.
  for_each_owned(p, [&](std::size_t i) {
    p.drho[i] = 0.0;
    if (p.motion[i] != Motion::free || p.phase[i] != Phase::fluid) return;
    ContinuityRate<D> rate(st, materials_, grad, i, s_.diffusion, antuono);
    const V xi = head<D>(p.x[i]), v_i = head<D>(p.v[i]);
    if (st.uniform_fluid(i)) {
      // The bulk (as in the force pass): no per-pair phase or material tests, raw arrays.
      const Vec* __restrict X = p.x.data();
      const Vec* __restrict Vel = p.v.data();
      const double* __restrict Rho = p.rho.data();
      const Vec* __restrict Grho = rate.antuono() ? p.grad_rho.data() : nullptr;
      const double* __restrict Vol = vol.data();
      const std::uint32_t* __restrict Jq = st.neighbors.js(i);
      const double rho_i = p.rho[i], rho0 = st.rho0(i);
      const bool stored = grad.plain(i) && st.neighbors.has_pair_values();
      const float* __restrict Fac = stored ? st.neighbors.kernel_factors() : nullptr;
      if (stored) {
        const std::size_t q0 = st.neighbors.begin(i), q1 = st.neighbors.end(i);
        if (Grho) rate.template add_bulk<true>(Jq, Fac, q0, q1, X, Vel, Rho, Grho, Vol, xi, v_i, rho_i, rho0);
        else rate.template add_bulk<false>(Jq, Fac, q0, q1, X, Vel, Rho, Grho, Vol, xi, v_i, rho_i, rho0);
        p.drho[i] = rate.rate(p.rho[i]);
        return;
      }
      // Without stored factors (a list built without them, or a corrected kernel).
      for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
        const std::uint32_t j = Jq[q];
        const V xij = xi - head<D>(X[j]);
        const double r2 = xij.squaredNorm();
        const V grho_j = Grho ? V(head<D>(Grho[j])) : V::Zero();
        const V g = grad.template at_slot<D>(i, q, xij, r2);
        const double f_plain = grad.factor(q, r2);
        const double xg_r2 = grad.plain(i) ? f_plain : xij.dot(g) / r2;
        rate.add_same_material(xij, xg_r2, f_plain, g, Vol[j], v_i, head<D>(Vel[j]), rho_i, Rho[j], grho_j, rho0);
      }
      p.drho[i] = rate.rate(p.rho[i]);
      return;
    }
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const V xij = xi - head<D>(p.x[j]);
      const double r2 = xij.squaredNorm();
      rate.add(st, i, j, q, xij, r2, grad.template at_slot<D>(i, q, xij, r2), vol[j], v_i, head<D>(p.v[j]));
    }
    p.drho[i] = rate.rate(p.rho[i]);
  });
  for_each_owned(p, [&](std::size_t i) { p.rho[i] += dt * p.drho[i]; });
}

}  // namespace rheo
