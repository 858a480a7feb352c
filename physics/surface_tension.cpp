// Surface tension on free surfaces (physics/surface_tension.hpp says the method).
#include "physics/surface_tension.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "physics/material.hpp"
#include "physics/registry.hpp"
#include "solver/comm.hpp"
#include "solver/dim.hpp"
#include "solver/kernel_gradient.hpp"
#include "solver/loops.hpp"

namespace rheo {

namespace {

// A principal curvature k of the centres' surface, moved out by `offset` along the normal: the
// parallel surface's k / (1 + k offset). (1 + k offset <= 0 would be a surface folded within half
// a spacing, a radius below it; the fit's k is kept there.)
double parallel(double k, double offset) {
  const double d = 1.0 + k * offset;
  return d > 0.5 ? k / d : k;
}

bool surface_fluid(const Particles& p, std::size_t j) {
  return p.surface[j] == SurfaceClass::surface && p.phase[j] == Phase::fluid;
}

// A tangent frame of the unit normal n: D - 1 orthonormal columns orthogonal to it.
template <int D>
Eigen::Matrix<double, D, D - 1> tangent_frame(const VecD<D>& n) {
  Eigen::Matrix<double, D, D - 1> T;
  if constexpr (D == 2) {
    T << -n[1], n[0];
  } else {
    const VecD<D> e = std::abs(n[0]) < 0.9 ? VecD<D>(1.0, 0.0, 0.0) : VecD<D>(0.0, 1.0, 0.0);
    const VecD<D> t1 = n.cross(e).normalized();
    T.col(0) = t1;
    T.col(1) = n.cross(t1);
  }
  return T;
}

}  // namespace

double graph_curvature_2d(double b, double c, double offset) {
  // The curvature of h(s) = a + b s + c s^2 / 2 at s = 0, -h'' / (1 + h'^2)^(3/2).
  const double k = -c / std::pow(1.0 + b * b, 1.5);
  return parallel(k, offset);
}

double graph_curvature_3d(double b1, double b2, double c11, double c12, double c22, double offset) {
  // Twice the mean curvature of a graph h(s1, s2) at 0 (e.g. do Carmo 1976, section 3-3):
  // -[(1 + h2^2) h11 - 2 h1 h2 h12 + (1 + h1^2) h22] / (1 + h1^2 + h2^2)^(3/2). Its principal
  // curvatures are those of -C (to first order in the slope), scaled to that sum, and each is
  // moved out to the parallel surface.
  const double sum = -((1.0 + b2 * b2) * c11 - 2.0 * b1 * b2 * c12 + (1.0 + b1 * b1) * c22) /
                     std::pow(1.0 + b1 * b1 + b2 * b2, 1.5);
  const double mean = -0.5 * (c11 + c22), half_gap = std::sqrt(0.25 * (c11 - c22) * (c11 - c22) + c12 * c12);
  double k1 = mean + half_gap, k2 = mean - half_gap;
  if (k1 + k2 != 0.0) {
    const double scale = sum / (k1 + k2);
    k1 *= scale;
    k2 *= scale;
  }
  return parallel(k1, offset) + parallel(k2, offset);
}

double capillary_dt(double c_st, double rho, double dx, double sigma) {
  return c_st * std::sqrt(rho * dx * dx * dx / (2.0 * M_PI * sigma));
}

void SurfaceTension::allocate(Particles& p) const {
  p.allocate(Field::curvature);
  if (s_.dsigma_dT != 0.0) p.allocate(Field::thermal);
}

bool SurfaceTension::acted_on(const Particles& p, std::size_t i) const {
  if (p.phase[i] != Phase::fluid || p.motion[i] != Motion::free) return false;
  if (p.surface[i] != SurfaceClass::surface && p.surface[i] != SurfaceClass::layer) return false;
  return picks(s_.materials, p.material[i]);
}

// Marks each owned fluid surface particle with a normal 0 in `curvature`, or +inf where it is
// buried: another surface particle lies more than a quarter spacing above it within 1.5 spacings
// along the surface, so it is not on the outer sheet (`surface` classes a particle just under the
// outer row as surface when its divr dips under the threshold). NaN elsewhere.
template <int D>
void SurfaceTension::mark_buried(State& st) {
  using V = VecD<D>;
  Particles& p = st.p;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto fits = [&](std::size_t i) { return surface_fluid(p, i) && head<D>(p.normal[i]).squaredNorm() > 0.0; };
  for_each_owned(p, [&](std::size_t i) {
    p.curvature[i] = nan;
    if (!fits(i)) return;
    const V n = head<D>(p.normal[i]), xi = head<D>(p.x[i]);
    const auto T = tangent_frame<D>(n);
    const double dx = std::pow(st.volume(i), 1.0 / D);
    p.curvature[i] = 0.0;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (!surface_fluid(p, j) || head<D>(p.normal[j]).dot(n) <= 0.0) continue;
      const V d = head<D>(p.x[j]) - xi;
      if (n.dot(d) > 0.25 * dx && (T.transpose() * d).norm() < 1.5 * dx) {
        p.curvature[i] = inf;
        return;
      }
    }
  });
}

// The curvature at every owned fluid surface particle that is not buried (mark_buried) from a
// weighted least-squares fit (weights W_ij) of the heights of its surface neighbours that are not
// buried above its tangent plane; NaN where there is none (a degenerate fit, a buried particle).
// Points that miss the first fit by more than a quarter spacing are left out of a second.
template <int D>
void SurfaceTension::fit_curvatures(State& st) {
  using V = VecD<D>;
  using S = Eigen::Matrix<double, D - 1, 1>;
  constexpr int K = D == 2 ? 3 : 6;  // 1, s, s^2/2 | 1, s1, s2, s1^2/2, s1 s2, s2^2/2
  using Basis = Eigen::Matrix<double, K, 1>;
  struct Point {
    S s;  // tangential offset / H
    double h, w;  // height / H, weight
  };
  Particles& p = st.p;
  const auto kv = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  const double H = st.kernel.support(), nan = std::numeric_limits<double>::quiet_NaN();
  auto basis = [](const S& s) {
    Basis f;
    if constexpr (D == 2) {
      f << 1.0, s[0], 0.5 * s[0] * s[0];
    } else {
      f << 1.0, s[0], s[1], 0.5 * s[0] * s[0], s[0] * s[1], 0.5 * s[1] * s[1];
    }
    return f;
  };
  // The fit's coefficients over the points within `tolerance` of `previous` (all if null).
  auto fit = [&](const std::vector<Point>& pts, const Basis* previous, double tolerance, Basis* c) {
    Eigen::Matrix<double, K, K> M = Eigen::Matrix<double, K, K>::Zero();
    Basis rhs = Basis::Zero();
    int used = 0;
    for (const Point& q : pts) {
      const Basis f = basis(q.s);
      if (previous && std::abs(previous->dot(f) - q.h) > tolerance) continue;
      M += q.w * f * f.transpose();
      rhs += q.w * q.h * f;
      ++used;
    }
    if (used < K) return false;
    const Eigen::LDLT<Eigen::Matrix<double, K, K>> ldlt(M);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-9)) return false;
    *c = ldlt.solve(rhs);
    return true;
  };
  fitted_.assign(p.n_local, nan);
  static thread_local std::vector<Point> pts;
  for_each_owned(p, [&](std::size_t i) {
    if (!std::isfinite(p.curvature[i])) return;
    const V n = head<D>(p.normal[i]), xi = head<D>(p.x[i]);
    const auto T = tangent_frame<D>(n);
    const double dx = std::pow(st.volume(i), 1.0 / D), quarter = 0.25 * dx / H;
    // Lengths in units of the support radius, for the conditioning test.
    pts.assign(1, Point{S::Zero(), 0.0, st.kernel.W0()});
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      if (!surface_fluid(p, j) || !std::isfinite(p.curvature[j]) || head<D>(p.normal[j]).dot(n) <= 0.0) continue;
      const V d = head<D>(p.x[j]) - xi;
      pts.push_back(Point{S(T.transpose() * d / H), n.dot(d) / H, kv.value(q, d.squaredNorm())});
    }
    Basis first, c;
    if (!fit(pts, nullptr, 0.0, &first) || !fit(pts, &first, quarter, &c)) return;
    const double offset = 0.5 * dx;
    const double k = D == 2 ? graph_curvature_2d(c[1], c[2] / H, offset)
                            : graph_curvature_3d(c[1], c[2], c[3] / H, c[4] / H, c[5] / H, offset);
    // No radius below half the support can be resolved: a sharper fit is noise (a particle out
    // of line), and is clipped so that it cannot kick its neighbours.
    const double sharpest = 2.0 * (D - 1) / H;
    fitted_[i] = std::clamp(k, -sharpest, sharpest);
  });
  std::copy(fitted_.begin(), fitted_.end(), p.curvature.begin());
}

void SurfaceTension::pre_force(State& st) {
  dispatch_dim(st.dim(), [&](auto d) {
    mark_buried<decltype(d)::value>(st);
    st.halo.refresh(st.p);  // the fits read the neighbours' marks
    fit_curvatures<decltype(d)::value>(st);
  });
}

double SurfaceTension::sigma_at(const Particles& p, std::size_t i) const {
  if (s_.dsigma_dT == 0.0) return s_.sigma;
  return std::max(0.0, s_.sigma + s_.dsigma_dT * (p.T[i] - s_.T_ref));
}

// On the particles acted on: F_i = 2 sigma_i kappa_i V_i g_i (normal), kappa_i the kernel-weighted
// mean of the fitted curvatures of the surface particles around i that face its way (i
// included), none where no such particle has a fit; with dsigma_dT, plus the Marangoni force
// A_i (I - n_i n_i) grad sigma_i, grad sigma = dsigma_dT grad T, grad T the renormalised
// difference gradient over the fluid neighbours of the chosen materials (first-order exact at
// the surface, where the kernel is cut: B_i^-1 sum_j V_j (T_j - T_i) grad W_ij,
// B_i = sum_j V_j grad W_ij (x_j - x_i)^T).
template <int D>
void SurfaceTension::apply_forces(State& st) {
  using V = VecD<D>;
  using M = Eigen::Matrix<double, D, D>;
  Particles& p = st.p;
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  const double w0 = st.kernel.W0();
  const bool marangoni = s_.dsigma_dT != 0.0;
  // With the corrected pressure gradient, the normal force takes the same corrected sum, so that
  // a uniform P = sigma kappa still balances it.
  const bool corrected = !p.L.empty();
  area_.assign(p.n_local, 0.0);
  kappa_.assign(p.n_local, 0.0);
  force_.assign(p.n_local, Vec::Zero());
  tangential_.assign(marangoni ? p.n_local : 0, Vec::Zero());
  for_each_owned(p, [&](std::size_t i) {
    if (!acted_on(p, i)) return;
    const V xi = head<D>(p.x[i]), n = head<D>(p.normal[i]);
    V g = V::Zero(), gc = V::Zero(), dT = V::Zero();
    M B = M::Zero();
    const bool own = surface_fluid(p, i) && std::isfinite(p.curvature[i]);
    double wk = own ? w0 * p.curvature[i] : 0.0, w = own ? w0 : 0.0;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const V xij = xi - head<D>(p.x[j]);
      const double r2 = xij.squaredNorm();
      const V gij = st.volume(j) * grad.factor(q, r2) * xij;
      g += gij;
      if (corrected) gc += pressure_correction<D>(p, i, j) * gij;
      if (marangoni && p.phase[j] == Phase::fluid && picks(s_.materials, p.material[j])) {
        dT += (p.T[j] - p.T[i]) * gij;
        B -= gij * xij.transpose();
      }
      if (!surface_fluid(p, j) || !std::isfinite(p.curvature[j]) || head<D>(p.normal[j]).dot(n) <= 0.0) continue;
      const double wj = grad.value(q, r2);
      wk += wj * p.curvature[j];
      w += wj;
    }
    if (w <= 0.0) return;
    const double Vi = st.volume(i), kappa = wk / w;
    force_[i] = widen<D>(V(2.0 * sigma_at(p, i) * kappa * Vi * (corrected ? gc : g)));
    area_[i] = 2.0 * Vi * g.norm();
    kappa_[i] = kappa;
    if (marangoni && std::abs(B.determinant()) > 1e-6) {
      const V grad_sigma = s_.dsigma_dT * B.inverse() * dT;
      tangential_[i] = widen<D>(V(area_[i] * (grad_sigma - n * n.dot(grad_sigma))));
    }
  });
  // The net normal force, taken back from each particle in proportion to its area (the
  // Marangoni force is not: a surface-tension gradient does push a liquid along).
  std::array<ExactSum, D> net;
  ExactSum area;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (area_[i] <= 0.0) continue;
    for (int a = 0; a < D; ++a) net[static_cast<std::size_t>(a)] += force_[i][a];
    area += area_[i];
  }
  const double A = st.comm->sum(area);
  V per_area = V::Zero();
  if (A > 0.0)
    for (int a = 0; a < D; ++a) per_area[a] = st.comm->sum(net[static_cast<std::size_t>(a)]) / A;
  for_each_owned(p, [&](std::size_t i) {
    if (area_[i] <= 0.0) return;
    for (int a = 0; a < D; ++a) p.a[i][a] += (force_[i][a] - area_[i] * per_area[a]) / p.m[i];
    if (marangoni)
      for (int a = 0; a < D; ++a) p.a[i][a] += tangential_[i][a] / p.m[i];
  });
  // The frames show the curvature the force used (0 where none acted).
  std::copy(kappa_.begin(), kappa_.end(), p.curvature.begin());
}

void SurfaceTension::force(State& st) {
  dispatch_dim(st.dim(), [&](auto d) { apply_forces<decltype(d)::value>(st); });
}

void SurfaceTension::dt_bounds(const State& st, std::vector<DtBound>& b) const {
  const Particles& p = st.p;
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < std::min(p.n_local, area_.size()); ++i) {
    if (area_[i] <= 0.0) continue;
    const double V = st.volume(i);
    const double sigma = sigma_at(p, i);
    if (sigma > 0.0) bound = std::min(bound, capillary_dt(s_.c_st, p.m[i] / V, std::pow(V, 1.0 / p.dim), sigma));
  }
  b.push_back({"surface_tension", st.comm->min(bound)});
}

void SurfaceTension::diagnostics(const State& st, std::vector<double>& d) const {
  ExactSum area, weighted, energy;
  for (std::size_t i = 0; i < std::min(st.p.n_local, area_.size()); ++i) {
    area += area_[i];
    weighted += area_[i] * kappa_[i];
    energy += area_[i] * sigma_at(st.p, i);
  }
  const double A = st.comm->sum(area), Ak = st.comm->sum(weighted);
  d.push_back(st.comm->sum(energy));
  d.push_back(A > 0.0 ? Ak / A : 0.0);
}

// ---- declaration -------------------------------------------------------------------------
EffectSpec surface_tension_spec() {
  EffectSpec s;
  s.name = "surface_tension";
  s.summary = "Surface tension on the free surface of chosen fluids: the continuum surface force `2 sigma kappa_i "
              "V_i sum_j V_j grad W_ij` on surface and layer particles, with the curvature of a local fit of the "
              "surface particles; see [surface tension](#surface-tension).";
  s.options = {required_number("sigma", "energy/length^(dim-1)",
                               "Surface tension coefficient, energy per area: force/length in 3D, force in 2D.")
                   .above(0),
               number_option("dsigma_dT", "energy/length^(dim-1)/temperature", "0",
                             "Change of the coefficient with temperature: `sigma(T) = sigma + dsigma_dT (T - T_ref)` "
                             "(at least 0), with the Marangoni force along the surface. Needs temperatures (a "
                             "thermal effect)."),
               number_option("T_ref", "temperature", "0", "Temperature at which the coefficient is `sigma`."),
               materials_option("materials", "Materials whose free surface is under tension."),
               number_option("c_st", "dimensionless", "0.25",
                             "Time-step bound `c_st sqrt(rho dx^3 / (2 pi sigma))` (capillary waves), `dx = V^(1/d)`.")
                   .above(0)
                   .at_most(1)};
  s.stages = kPreForce | kForce;
  s.allocates = {Field::curvature};
  s.reads_from_neighbours = {Field::surface, Field::curvature, Field::thermal};
  s.pair_sums = true;
  s.dt_bounds = {"surface_tension"};
  s.columns = {{"surface_energy", "mass length^2/time^2",
                "sigma times the free-surface area the effect sees (sum of A_i over the particles it acts on)"},
               {"mean_curvature", "1/length", "area-weighted mean curvature kappa of the particles it acts on"}};
  s.rules = {{"`surface_tension` without `surface`", "`effects.surface_tension`",
              "needs effect 'surface' to find the free surface (its particles and normals)"},
             {"`surface_tension` without `pressure`", "`effects.surface_tension`",
              "needs effect 'pressure': the fluid's pressure is what balances the tension"},
             {"`surface_tension`, and no free body of its materials that is fluid or can melt", "`effects.surface_tension`",
              "no free body of its materials that is fluid or can melt: there is no free surface to act on"},
             {"`surface_tension` with an `rk` kernel", "`effects.surface_tension`",
              "needs a plain kernel (kernel.type quintic or wendland_c4): its force is balanced by the plain-kernel "
              "pressure gradient across the surface band, and with reproducing kernels the drop does not hold still"},
             {"`surface_tension` with `dsigma_dT`, and no thermal effect", "`effects.surface_tension.dsigma_dT`",
              "needs temperatures: add a thermal effect (heat_conduction, heating, surface_heat or phase_change)"}};
  s.check = [](const SceneFacts& sc, const OptionValues& o, RuleReport& r) {
    if (!sc.has("surface"))
      r.add("effects.surface_tension", "needs effect 'surface' to find the free surface (its particles and normals)");
    if (!sc.has("pressure"))
      r.add("effects.surface_tension", "needs effect 'pressure': the fluid's pressure is what balances the tension");
    const bool any = sc.any_can_be_fluid(o.at("materials").materials);
    if (!any) r.add("effects.surface_tension", "no free body of its materials that is fluid or can melt: there is no free surface to act on");
    // Measured on configs/laplace_drop.yaml: KE 0.039 at t = 580 with rk1 (6e-8 with the quintic
    // kernel), and with rk0 a particle leaves the domain at t = 515.
    if (sc.rk_order >= 0)
      r.add("effects.surface_tension",
            "needs a plain kernel (kernel.type quintic or wendland_c4): its force is balanced by the plain-kernel "
            "pressure gradient across the surface band, and with reproducing kernels the drop does not hold still");
    if (o.number("dsigma_dT") != 0.0 && !sc.has("heat_conduction") && !sc.has("heating") && !sc.has("surface_heat") &&
        !sc.has("phase_change"))
      r.add("effects.surface_tension.dsigma_dT",
            "needs temperatures: add a thermal effect (heat_conduction, heating, surface_heat or phase_change)");
  };
  s.create = [](const SceneFacts&, const OptionValues* o, const std::vector<int>&) {
    SurfaceTensionSettings set;
    set.sigma = o->number("sigma");
    set.c_st = o->number("c_st");
    set.dsigma_dT = o->number("dsigma_dT");
    set.T_ref = o->number("T_ref");
    set.materials = o->at("materials").materials;
    return std::make_unique<SurfaceTension>(set);
  };
  return s;
}

}  // namespace rheo
