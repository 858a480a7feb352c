// Fluid validation against VALIDATION.md: exact solutions and the Koshizuka & Oka experiment.
// Each test states its metric and tolerance; the figures are printed for the record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

double l2_relative(const std::vector<double>& u, const std::vector<double>& exact) {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    num += (u[k] - exact[k]) * (u[k] - exact[k]);
    den += exact[k] * exact[k];
  }
  return std::sqrt(num / den);
}

// Hydrostatic tank, 100 acoustic periods H/c. Bottom pressure against the weight of the column
// per unit width (exact for the weakly compressible column; rho0 g H differs from it by the
// compressibility g H / c^2 / 2 = 1 %), kinetic energy down to its noise floor, surface flat.
TEST(Validation, HydrostaticTank) {
  const Scene sc = load_scene(test::config("hydrostatic.yaml"));
  double ke_max = 0.0;
  auto sim = test::run(sc, [&](Simulation& s) { ke_max = std::max(ke_max, test::column(s.diagnostics(), "kinetic_energy")); });
  const Particles& p = sim->state().p;
  const double g = 1e-3, width = 20.0, dx = 1.0;
  double weight = 0.0, P_bottom = 0.0, top_max = -1e9, top_min = 1e9;
  int bottom = 0;
  std::vector<double> ys;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    ys.push_back(p.x[i][1]);
    if (p.x[i][1] < 1.0) {
      P_bottom += p.P[i];
      ++bottom;
      weight += 0.5 * p.m[i] * g;  // half of the bottom row's own weight rests above its centre
    } else {
      weight += p.m[i] * g;
    }
  }
  P_bottom /= bottom;
  const double P_exact = weight / width;
  std::sort(ys.begin(), ys.end());
  for (std::size_t k = ys.size() - 20; k < ys.size(); ++k) {
    top_max = std::max(top_max, ys[k]);
    top_min = std::min(top_min, ys[k]);
  }
  const double ke_end = test::column(sim->diagnostics(), "kinetic_energy");
  std::printf("hydrostatic: P_bottom %.6g, weight/width %.6g, error %.3f %%; rho0 g H error %.3f %%; "
              "surface spread %.3f dx, mean top row %.3f; KE end/max %.3g\n",
              P_bottom, P_exact, 100 * (P_bottom / P_exact - 1), 100 * (P_bottom / (g * 19.5) - 1),
              (top_max - top_min) / dx, top_max, ke_end / ke_max);
  EXPECT_LT(std::abs(P_bottom / P_exact - 1.0), 0.01);
  EXPECT_LT(top_max - top_min, 0.5 * dx);
  EXPECT_LT(std::abs(top_max - 19.5), 0.5 * dx);
  EXPECT_LT(ke_end, 0.2 * ke_max);
  EXPECT_EQ(p.n_local, 658u);
}

// Morris, Fox & Zhu 1997 start-up series, channel 0 <= y <= L.
double poiseuille_u(double y, double t, double F, double nu, double L) {
  double u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * y / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}

double couette_u(double y, double t, double V0, double nu, double L) {
  double u = V0 * y / L;
  for (int n = 1; n < 400; ++n)
    u += 2 * V0 * std::pow(-1.0, n) / (n * M_PI) * std::sin(n * M_PI * y / L) *
         std::exp(-n * n * M_PI * M_PI * nu * t / (L * L));
  return u;
}

// Poiseuille at 25 particles across (the reference scene widened: walls at |y| > 12.5).
TEST(Validation, PoiseuilleProfile25Across) {
  const Scene sc = load_scene(
      test::config("poiseuille.yaml"),
      {"domain.lo=[-10, -15]", "domain.hi=[10, 15]", "bodies.0.shape.lo=[-10, -12.5]",
       "bodies.0.shape.hi=[10, 12.5]", "bodies.0.lattice.origin=[-10, -15]",
       "bodies.1.shape.lo=[-10, -15]", "bodies.1.shape.hi=[10, 15]",
       "bodies.1.shape.exclude.0.lo=[-10, -12.5]", "bodies.1.shape.exclude.0.hi=[10, 12.5]",
       "bodies.1.lattice.origin=[-10, -15]", "time.steps=20000"});
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  const double t = sim->state().time, L = 25.0;
  std::vector<double> u, ue;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    u.push_back(p.v[i][0]);
    ue.push_back(poiseuille_u(p.x[i][1] + 12.5, t, 1e-4, 0.1, L));
  }
  const double err = l2_relative(u, ue);
  std::printf("poiseuille: %zu fluid particles, 25 across, t = %g, L2 error %.3f %%\n", u.size(), t, 100 * err);
  EXPECT_EQ(u.size(), 500u);
  EXPECT_LT(err, 0.02);
}

TEST(Validation, CouetteMovingWall20Across) {
  const Scene sc = load_scene(test::config("couette.yaml"), {"time.steps=3000"});
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  const double t = sim->state().time;
  std::vector<double> u, ue;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    u.push_back(p.v[i][0]);
    ue.push_back(couette_u(p.x[i][1], t, 0.01, 0.5, 20.0));
  }
  const double err = l2_relative(u, ue);
  std::printf("couette: t = %g (start-up not finished: %.3f of steady at mid-channel), L2 error %.3f %%\n",
              t, couette_u(10.0, t, 0.01, 0.5, 20.0) / 0.005, 100 * err);
  EXPECT_LT(err, 0.02);
}

// A viscous film down an incline (configs/film_flow.yaml): the row-mean velocity of every row
// of the film against Nusselt's half parabola u(y) = (g_x / nu) (d y - y^2 / 2) at t = 400, 600
// and 800 (steady after a few d^2 / nu = 200), relative to the surface speed U. With the
// corrected pressure gradient the worst row is within 3 % of U (measured 1.6-1.8 %); with the
// plain sum the sheared lattice turns the hydrostatic gradient into a shear force and the film
// runs away (measured 0.37, 0.66, 0.84 of U too fast at those times). The plain run is asserted
// too, as the measure of what the correction is for: if it ever holds, the scene no longer
// tests it.
double film_worst_row_error(const std::vector<std::string>& sets, std::vector<double>* series) {
  const Scene sc = load_scene(test::config("film_flow.yaml"), sets);
  const double d = 20.0, gx = 2.5e-5, nu = 2.0, U = gx * d * d / (2.0 * nu);
  double worst = 0.0, next = 400.0;
  test::run(sc, [&](Simulation& s) {
    if (s.state().time < next - 1e-9) return;
    next += 200.0;
    const Particles& p = s.state().p;
    std::vector<double> u(20, 0.0), n(20, 0.0);
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.phase[i] != Phase::fluid) continue;
      const int row = std::clamp(static_cast<int>(std::floor(p.x[i][1])), 0, 19);
      u[static_cast<std::size_t>(row)] += p.v[i][0];
      n[static_cast<std::size_t>(row)] += 1.0;
    }
    double w = 0.0;
    for (std::size_t r = 0; r < 20; ++r) {
      if (n[r] == 0.0) continue;
      const double y = static_cast<double>(r) + 0.5;
      w = std::max(w, std::abs(u[r] / n[r] - gx / nu * (d * y - 0.5 * y * y)) / U);
    }
    series->push_back(w);
    worst = std::max(worst, w);
  });
  return worst;
}

TEST(Validation, FilmFlowKeepsNusseltsProfileWithTheCorrectedPressureGradient) {
  std::vector<double> corrected, plain;
  const double e_corrected = film_worst_row_error({}, &corrected);
  const double e_plain = film_worst_row_error({"effects.pressure.corrected_gradient=false"}, &plain);
  ASSERT_EQ(corrected.size(), 3u);
  ASSERT_EQ(plain.size(), 3u);
  std::printf("film flow: worst row |u - u_exact| / U at t = 400, 600, 800: corrected %.4f %.4f %.4f, "
              "plain %.4f %.4f %.4f\n",
              corrected[0], corrected[1], corrected[2], plain[0], plain[1], plain[2]);
  EXPECT_LT(e_corrected, 0.03);
  EXPECT_GT(e_plain, 0.2);
}

// Kinetic energy decay rate of configs/taylor_green.yaml against 4 nu k^2, fitted (least squares
// on ln KE) over the first three e-foldings, before round-off noise and lattice noise dominate.
TEST(Validation, TaylorGreenDecayRate) {
  const Scene sc = load_scene(test::config("taylor_green.yaml"));
  std::vector<double> t, lnke;
  double ke0 = -1.0;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().step % 10) return;
    const double ke = test::column(s.diagnostics(), "kinetic_energy");
    if (ke0 < 0) ke0 = ke;
    if (ke > ke0 * std::exp(-3.0)) {
      t.push_back(s.state().time);
      lnke.push_back(std::log(ke));
    }
  });
  const double n = static_cast<double>(t.size());
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    st += t[k]; sl += lnke[k]; stt += t[k] * t[k]; stl += t[k] * lnke[k];
  }
  const double slope = (n * stl - st * sl) / (n * stt - st * st);
  const double nu = 0.05, k = 2 * M_PI / 40.0;
  const double rate = -slope, exact = 4 * nu * k * k;
  std::printf("taylor-green: decay rate %.6g vs 4 nu k^2 = %.6g, error %.2f %% (fit over t <= %g)\n", rate,
              exact, 100 * (rate / exact - 1), t.back());
  EXPECT_LT(std::abs(rate / exact - 1.0), 0.03);
  EXPECT_EQ(sim->state().p.n_local, 1600u);
}


// The density update decides the largest stable step (ARCHITECTURE.md, "Why the density is
// advanced at the drift"). configs/bench/pysph_taylor_green.yaml at 25 x 25 (Re = 100) to t = 2
// at dt = 0.4 dx / (c0 + U), four times the reference's Courant number: the leapfrog update
// keeps the L1 speed error (PySPH's measure) at 1.85 % (measured; 2.44 % at 0.1 dx / (c0 + U)),
// the split update of MODEL.md section 10 fails at t ~ 0.5 with the same step.
double taylor_green_l1(const Simulation& s) {
  const Particles& p = s.state().p;
  const double f = std::exp(-8.0 * M_PI * M_PI * s.state().time / 100.0);
  double err = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double x = 2.0 * M_PI * p.x[i].x(), y = 2.0 * M_PI * p.x[i].y();
    const double exact = f * std::hypot(std::cos(x) * std::sin(y), std::sin(x) * std::cos(y));
    err += std::abs(p.v[i].head<2>().norm() - exact);
    norm += exact;
  }
  return err / norm;
}

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

Scene taylor_green_large_step(const std::string& update) {
  const double nx = 25;
  return load_scene(test::config("bench/pysph_taylor_green.yaml"),
                    {"bodies.0.lattice.spacing=" + exact(1.0 / nx),
                     "kernel.support_radius=" + exact(3.0 / nx),
                     "effects.continuity.diffusion=" + exact(9.0 / nx),
                     "time.dt=" + exact(0.4 / (11.0 * nx)),
                     "effects.continuity.update=" + update});
}

TEST(Validation, TaylorGreenLeapfrogDensityAtFourTimesTheStep) {
  auto sim = test::run(taylor_green_large_step("leapfrog"));
  const double l1 = taylor_green_l1(*sim);
  std::printf("taylor-green 25 x 25, dt = 0.4 dx/(c0+U), leapfrog density: L1 speed error at t = %g: %.2f %%\n",
              sim->state().time, 100 * l1);
  EXPECT_NEAR(sim->state().time, 2.0, 1e-9);
  EXPECT_LT(l1, 0.025);
  // The split update at the same step: the pressure lags the velocity and the run fails.
  bool failed = false;
  double t_fail = 0.0;
  try {
    auto split = test::run(taylor_green_large_step("split"), [&](Simulation& s) { t_fail = s.state().time; });
    std::printf("split density: L1 speed error at t = 2: %.2f %%\n", 100 * taylor_green_l1(*split));
    failed = taylor_green_l1(*split) > 0.2;
  } catch (const NumericalFailure& e) {
    std::printf("split density: failed after t = %g: %s\n", t_fail, e.what());
    failed = true;
  }
  EXPECT_TRUE(failed);
}

}  // namespace
}  // namespace rheo
