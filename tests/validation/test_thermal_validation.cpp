// Thermal validation against VALIDATION.md: conduction step, decaying mode, one-phase Stefan.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/scenes.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

// configs/conduction_step.yaml at t = 16: L-infinity error against the erf solution, over the
// half of the strip around the middle jump (the periodic second jump is 50 away).
TEST(ThermalValidation, ConductionStepAgainstErf) {
  const Scene sc = load_scene(test::config("conduction_step.yaml"));
  auto sim = test::run(sc);
  const Particles& p = sim->state().p;
  const double t = sim->state().time, alpha = 1.0;
  double worst = 0.0;
  int checked = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double x = p.x[i][0];
    if (std::abs(x - 50.0) > 25.0) continue;
    const double exact = 0.5 + 0.5 * std::erf((x - 50.0) / std::sqrt(4 * alpha * t));
    worst = std::max(worst, std::abs(p.T[i] - exact));
    ++checked;
  }
  std::printf("conduction step: t = %g, L-inf error %.4f of Delta T over %d particles\n", t, worst, checked);
  EXPECT_EQ(t, 16.0);
  EXPECT_GT(checked, 300);
  EXPECT_LT(worst, 0.02);
}

// A periodic cos(2 pi x / L) mode at 50 particles per wavelength decays at alpha k^2.
TEST(ThermalValidation, DecayingModeRate) {
  const Scene sc = load_scene(test::config("conduction_step.yaml"),
                              {"domain.hi=[50, 8]", "bodies.0.shape.hi=[50, 8]",
                               "bodies.0.temperature={expression: 'cos(2*pi*x/50)'}",
                               "bodies.1.shape.lo=[50, 0]", "bodies.1.shape.hi=[50.5, 8]",
                               "time.end_time=60"});
  const double k = 2 * M_PI / 50.0, alpha = 1.0;
  auto amplitude = [&](const Particles& p) {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const double c = std::cos(k * p.x[i][0]);
      num += p.T[i] * c;
      den += c * c;
    }
    return num / den;
  };
  auto sim = make_simulation(sc);
  sim->setup();
  ASSERT_EQ(sim->state().p.n_local, 400u);
  const double a0 = amplitude(sim->state().p);
  while (!sim->finished()) sim->step();
  const double a1 = amplitude(sim->state().p), t = sim->state().time;
  const double rate = -std::log(a1 / a0) / t, exact = alpha * k * k;
  std::printf("decaying mode: rate %.6g vs alpha k^2 = %.6g, error %.3f %%\n", rate, exact, 100 * (rate / exact - 1));
  EXPECT_LT(std::abs(rate / exact - 1.0), 0.01);
}

// One-phase Stefan melting, configs/stefan.yaml. Front s = dx/2 + sum(phi V) / height (the
// integrated liquid fraction, measured from the wall plane x = 0), compared with 2 lambda
// sqrt(alpha t) at every output time once the front has moved 10 dx.
void stefan(double St, double lambda, double end_time) {
  const Scene sc = load_scene(test::config("stefan.yaml"),
                              {"materials.slab.latent_heat=" + std::to_string(1.0 / St),
                               "time.end_time=" + std::to_string(end_time)});
  double worst = 0.0, s_last = 0.0;
  int samples = 0;
  auto sim = test::run(sc, [&](Simulation& s) {
    if (s.state().step % 200) return;
    double liquid = 0.0;
    const Particles& p = s.state().p;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.motion[i] == Motion::free)
        liquid += s.state().volume(i) * sc.materials[0].thermal.liquid_fraction(p.e[i]);
    const double front = 0.5 + liquid / 8.0;
    const double exact = 2 * lambda * std::sqrt(s.state().time);
    if (exact < 10.0) return;
    worst = std::max(worst, std::abs(front - exact));
    s_last = front;
    ++samples;
  });
  std::printf("stefan St = %g: %d samples with s >= 10 dx, worst |s - s_exact| = %.3f dx, final s = %.2f dx\n",
              St, samples, worst, s_last);
  EXPECT_GT(samples, 5);
  EXPECT_LT(worst, 0.5);
}

// Hot liquid against cold solid in an insulated periodic box, at rest: particles melt and freeze,
// and the thermal energy sum m e stays constant.


TEST(ThermalValidation, InsulatedBoxConservesEnergyWhileMeltingAndFreezing) {
  const Scene sc = load_scene_text(test::kInsulatedBox, "box.yaml");
  auto sim = make_simulation(sc);
  sim->setup();
  auto energy = [&]() {
    const Particles& p = sim->state().p;
    double s = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) s += p.m[i] * p.e[i];
    return s;
  };
  const double e0 = energy();
  double worst = 0.0;
  while (!sim->finished()) {
    sim->step();
    worst = std::max(worst, std::abs(energy() / e0 - 1.0));
  }
  double froze = 0, melted = 0;
  for (const auto& [name, value] : sim->diagnostics()) {
    if (name == "froze_total") froze = value;
    if (name == "melted_total") melted = value;
  }
  std::printf("insulated box: worst relative energy change %.3g, %g melted, %g froze\n", worst, melted, froze);
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(melted, 10);
  EXPECT_GT(froze, 10);
}

TEST(ThermalValidation, StefanFrontSt01) { stefan(0.1, 0.22002, 1050.0); }
TEST(ThermalValidation, StefanFrontSt1) { stefan(1.0, 0.62006, 130.0); }

}  // namespace
}  // namespace rheo
