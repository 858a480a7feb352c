// Effect surface_tension: its formulas (graph curvature, the capillary time step), the curvature
// and force it computes on a circle of particles, a flat surface and a lattice disc, that it
// costs nothing where a scene leaves it out, and its rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/surface_tension.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

TEST(SurfaceTension, GraphCurvatureOfAParabolaAndAQuadric) {
  // h = -s^2 / (2 R): curvature 1/R, convex (the surface bends away from its normal).
  EXPECT_NEAR(graph_curvature_2d(0.0, -1.0 / 20.0, 0.0), 0.05, 1e-15);
  EXPECT_NEAR(graph_curvature_2d(0.0, 1.0 / 20.0, 0.0), -0.05, 1e-15);
  // A tilted frame: the circle's curvature is h'' / (1 + h'^2)^(3/2).
  EXPECT_NEAR(graph_curvature_2d(0.5, -0.1, 0.0), 0.1 / std::pow(1.25, 1.5), 1e-15);
  // Moved out by half a spacing: the parallel circle of radius R + 1/2.
  EXPECT_NEAR(graph_curvature_2d(0.0, -1.0 / 19.5, 0.5), 1.0 / 20.0, 1e-15);
  // A sphere: twice the mean curvature, 2/R; a cylinder 1/R; a saddle 0.
  EXPECT_NEAR(graph_curvature_3d(0.0, 0.0, -0.1, 0.0, -0.1, 0.0), 0.2, 1e-15);
  EXPECT_NEAR(graph_curvature_3d(0.0, 0.0, -0.1, 0.0, 0.0, 0.0), 0.1, 1e-15);
  EXPECT_NEAR(graph_curvature_3d(0.0, 0.0, -0.1, 0.0, 0.1, 0.0), 0.0, 1e-15);
  // A rotated frame (principal axes at 45 degrees) gives the same sum.
  EXPECT_NEAR(graph_curvature_3d(0.0, 0.0, -0.1, -0.05, -0.1, 0.0), 0.2, 1e-15);
  EXPECT_NEAR(graph_curvature_3d(0.0, 0.0, -1.0 / 19.5, 0.0, -1.0 / 19.5, 0.5), 2.0 / 20.0, 1e-15);
}

TEST(SurfaceTension, CapillaryTimeStep) {
  // c sqrt(rho dx^3 / (2 pi sigma)) (Brackbill et al. 1992, Morris 2000).
  EXPECT_NEAR(capillary_dt(0.25, 1.0, 1.0, 1.0), 0.25 / std::sqrt(2.0 * M_PI), 1e-15);
  EXPECT_NEAR(capillary_dt(1.0, 1000.0, 1e-3, 0.072), std::sqrt(1000.0 * 1e-9 / (2.0 * M_PI * 0.072)), 1e-15);
  const Scene sc = load_scene(test::config("laplace_drop.yaml"));
  auto sim = make_simulation(sc);
  sim->setup();
  bool found = false;
  for (const DtBound& b : sim->dt_bounds()) {
    if (b.name != "surface_tension") continue;
    found = true;
    EXPECT_NEAR(b.dt, 0.25 / std::sqrt(2.0 * M_PI), 1e-12);  // rho = 1, dx = 1, sigma = 1
  }
  EXPECT_TRUE(found);
}

// The laplace_drop scene (radius 20, sigma 1) with the particles moved onto rings r = 19.5,
// 18.5, ... about the centre, each ring's points one spacing apart: a circle of particles
// with the free surface at R = 20 (half a spacing beyond the outer ring). The particles left over
// are put in a row well outside the drop, one support apart: splash particles, which the
// tension leaves alone. At rest density and rest, so only the tension acts.
std::unique_ptr<Simulation> ring_drop(double R) {
  const std::string half = std::to_string(1.5 * R);
  const Scene sc = load_scene(test::config("laplace_drop.yaml"),
                              {"bodies.0.shape={type: disc, center: [0, 0], radius: " + std::to_string(R) + "}",
                               "domain.lo=[-" + half + ", -" + half + "]", "domain.hi=[" + half + ", " + half + "]"});
  auto sim = make_simulation(sc);
  Particles& p = sim->state().p;
  std::size_t k = 0;
  for (double r = R - 0.5; r > 0.0; r -= 1.0) {
    const int n = static_cast<int>(std::lround(2.0 * M_PI * r));
    for (int q = 0; q < n && k < p.n_local; ++q, ++k) {
      const double phi = 2.0 * M_PI * (q + 0.5 * (std::lround(r) % 2)) / n;
      p.x[k] = Vec(r * std::cos(phi), r * std::sin(phi), 0.0);
    }
  }
  for (std::size_t left = 0; k < p.n_local; ++k, ++left)
    p.x[k] = Vec(-1.4 * R + 3.5 * static_cast<double>(left), -1.4 * R, 0.0);
  sim->setup();
  return sim;
}

TEST(SurfaceTension, CurvatureOfACircleOfParticles) {
  for (double R : {20.0, 40.0}) {
    auto sim = ring_drop(R);
    const Particles& p = sim->state().p;
    double worst = 0.0, sum = 0.0, inward = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.curvature[i] == 0.0) continue;
      worst = std::max(worst, std::abs(p.curvature[i] * R - 1.0));
      sum += p.curvature[i];
      ++n;
      const Vec rhat = p.x[i].normalized();
      inward -= p.m[i] * p.a[i].dot(rhat);
    }
    // The inward force per length of surface is the pressure the tension needs, sigma kappa
    // (sigma = 1).
    const double pressure = inward / (2.0 * M_PI * R);
    std::printf("rings to R = %g: %d particles with kappa, mean kappa R = %.4f, worst |kappa R - 1| = %.4f; "
                "inward tension per length x R = %.4f\n", R, n, sum / n * R, worst, pressure * R);
    EXPECT_GT(n, static_cast<int>(2.0 * M_PI * R));  // the surface and the layer
    EXPECT_NEAR(sum / n * R, 1.0, 0.02);
    EXPECT_LT(worst, 0.05);
    EXPECT_NEAR(pressure * R, 1.0, 0.05);
  }
}

// A slab periodic along x with free faces at y = 0 and 10: no curvature, no force.
TEST(SurfaceTension, FlatSurfaceHasNoCurvatureAndNoForce) {
  const Scene sc = load_scene(test::config("laplace_drop.yaml"),
                              {"domain.lo=[0, -10]", "domain.hi=[20, 20]", "domain.boundary=[periodic, open]",
                               "bodies.0.shape={type: box, lo: [0, 0], hi: [20, 10]}"});
  auto sim = make_simulation(sc);
  sim->setup();
  const Particles& p = sim->state().p;
  double worst_kappa = 0.0, worst_a = 0.0;
  int surface = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    surface += p.surface[i] == SurfaceClass::surface;
    worst_kappa = std::max(worst_kappa, std::abs(p.curvature[i]));
    worst_a = std::max(worst_a, p.a[i].norm());
  }
  std::printf("flat slab: %d surface particles, worst |kappa| %.3g, worst |a| %.3g\n", surface, worst_kappa, worst_a);
  EXPECT_EQ(surface, 40);
  EXPECT_LT(worst_kappa, 1e-12);
  EXPECT_LT(worst_a, 1e-12);
}

// The force on a lattice disc and on the rings adds up to zero (their symmetry): the tension
// pushes no symmetric drop along. (It is not zero by construction: sum_i kappa_i V_i g_i vanishes
// for uniform kappa only; see configs/README.md.)
TEST(SurfaceTension, ForceOnADropSumsToZero) {
  const Scene sc = load_scene(test::config("laplace_drop.yaml"));
  auto lattice = make_simulation(sc);
  lattice->setup();
  const auto rings = ring_drop(20.0);
  for (const Simulation* sim : {lattice.get(), rings.get()}) {
    const Particles& p = sim->state().p;
    Vec total = Vec::Zero();
    double magnitude = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      total += p.m[i] * p.a[i];
      magnitude += p.m[i] * p.a[i].norm();
    }
    std::printf("net force / sum of |F| = %.3g (sum of |F| = %.4g)\n", total.norm() / magnitude, magnitude);
    EXPECT_GT(magnitude, 2.0 * M_PI * 0.9);  // about the Laplace pressure times the perimeter
    EXPECT_LT(total.norm(), 1e-8 * magnitude);
  }
}

// The same slab with sigma = 1 + dsigma_dT (T - 10) and T = x held on every particle: the
// Marangoni force pulls the surface towards high tension with sigma's gradient times the area,
// sum of F_x = dsigma/dx (the length of the two faces), and adds no normal force (the surface is
// flat). Counted away from the periodic seam, where T jumps from 20 to 0.
TEST(SurfaceTension, MarangoniForceOnAFlatSurfaceIsTheTensionGradientTimesTheArea) {
  const double dsigma = -0.01;
  const Scene sc = load_scene(test::config("laplace_drop.yaml"),
                              {"domain.lo=[0, -10]", "domain.hi=[20, 20]", "domain.boundary=[periodic, open]",
                               "bodies.0.shape={type: box, lo: [0, 0], hi: [20, 10]}",
                               "materials.liquid.specific_heat=1", "materials.liquid.conductivity=1",
                               "bodies.0.temperature={expression: \"x\"}", "bodies.0.hold_temperature=true",
                               "effects.heat_conduction={}", "effects.surface_tension.dsigma_dT=" + std::to_string(dsigma),
                               "effects.surface_tension.T_ref=10"});
  auto sim = make_simulation(sc);
  sim->setup();
  const Particles& p = sim->state().p;
  double fx = 0.0, worst_y = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.x[i][0] < 5.0 || p.x[i][0] > 15.0) continue;
    fx += p.m[i] * p.a[i][0];
    worst_y = std::max(worst_y, std::abs(p.m[i] * p.a[i][1]));
  }
  // Two faces, 10 long each between x = 5 and 15.
  std::printf("Marangoni on a flat slab: sum F_x %.6g against %.6g; worst |F_y| %.3g\n", fx, dsigma * 20.0, worst_y);
  EXPECT_NEAR(fx, dsigma * 20.0, 0.02 * std::abs(dsigma) * 20.0);
  EXPECT_LT(worst_y, 1e-12);
}

TEST(SurfaceTension, AllocatesItsFieldOnlyWhenListed) {
  const Scene with = load_scene(test::config("laplace_drop.yaml"));
  const Scene without = load_scene(test::config("laplace_drop.yaml"), {"!effects.surface_tension"});
  auto a = make_simulation(with), b = make_simulation(without);
  EXPECT_TRUE(a->state().p.has(Field::curvature));
  EXPECT_FALSE(b->state().p.has(Field::curvature));
  EXPECT_EQ(b->state().p.curvature.capacity(), 0u);
  b->setup();
  EXPECT_FALSE(test::has_column(b->diagnostics(), "surface_energy"));
}

TEST(SurfaceTension, Rules) {
  auto refused = [](const std::vector<std::string>& sets, const std::string& want) {
    test::expect_refused("laplace_drop.yaml", sets, want);
  };
  refused({"effects.surface_tension.sigma=-1"}, "effects.surface_tension.sigma: expected > 0, got -1");
  refused({"effects.surface_tension.sigma=0"}, "effects.surface_tension.sigma: expected > 0");
  refused({"effects.surface_tension={}"}, "effects.surface_tension.sigma");
  refused({"effects.surface_tension.c_st=2"}, "effects.surface_tension.c_st");
  refused({"effects.surface_tension.materials=[oil]"}, "effects.surface_tension.materials");
  refused({"!effects.surface"}, "effects.surface_tension: needs effect 'surface'");
  refused({"!effects.pressure"}, "effects.surface_tension: needs effect 'pressure'");
  refused({"kernel.type=rk1"}, "effects.surface_tension: needs a plain kernel");
  refused({"kernel.type=rk0"}, "effects.surface_tension: needs a plain kernel");
  refused({"effects.surface_tension.dsigma_dT=-0.01"}, "effects.surface_tension.dsigma_dT: needs temperatures");
  refused({"materials.oil={density: 1.0, sound_speed: 2.0}", "effects.surface_tension.materials=[oil]"},
          "effects.surface_tension: no free body of its materials that is fluid or can melt");
}

}  // namespace
}  // namespace rheo
