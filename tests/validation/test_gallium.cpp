// Melting of gallium heated from the side (Gau & Viskanta 1986; configs/gallium_melting.yaml):
// the melted fraction against the 2D simulation of Blais & Ilinca (2018) and the shape of the
// front, from tests/validation/data/gallium_melting.csv (a copy of the project's reference file,
// with its sources). Conduction alone melts 0.37 of the cavity by
// tau = 0.07 (the one-phase Stefan front 2 lambda sqrt(Fo), lambda = 0.139 at Ste = 0.039,
// Fo = 1.79), against 0.49 with the convection: the buoyant melt carries the heat to the top,
// where the front runs ahead (in the experiment 0.73 W at the top and 0.27 W at the bottom at
// tau = 0.064).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

constexpr double kH = 5.0 / 7.0;                          // cavity height / width
constexpr double kSte = 381.5 * 8.22 / 80160.0;           // tau = Ste t (t = Fo)

struct Series {
  std::vector<double> tau, value;
};

// One series of the reference file (series,tau,value rows after the # comments).
Series reference(const std::string& name) {
  std::ifstream in(std::string(RHEO_SOURCE_DIR) + "/tests/validation/data/gallium_melting.csv");
  Series s;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind(name + ",", 0) != 0) continue;
    std::stringstream row(line.substr(name.size() + 1));
    double tau = 0.0, value = 0.0;
    char comma = 0;
    row >> tau >> comma >> value;
    s.tau.push_back(tau);
    s.value.push_back(value);
  }
  return s;
}

struct GalliumRun {
  Series melted;                                  // at the reference's tau
  std::vector<double> top, centre, bottom, tau;   // front positions (x / W) at each sample
};

// Melted fraction sum(m phi) / sum(m) over the gallium, and the front at a row: the molten length
// of the lattice rows within dx/2 of height y (averaged), W less the unmolten part
// sum((1 - phi) dx) of the row's solid particles, which are anchored on their lattice sites (the
// melt's particles leave their rows).
double melted_fraction(const Particles& p, const ThermalLaw& th) {
  double liquid = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.material[i] != 0) continue;
    liquid += p.m[i] * th.liquid_fraction(p.e[i]);
    mass += p.m[i];
  }
  return liquid / mass;
}

double front(const Particles& p, const ThermalLaw& th, double y, double dx) {
  double length = 0.0;
  int rows_hit = 0;
  for (int row = 0; row < 2; ++row) {  // the row at y, or the two straddling it
    const double yr = (std::floor(y / dx - 0.5) + row + 0.5) * dx;
    if (std::abs(yr - y) > 0.5 * dx + 1e-9) continue;
    ++rows_hit;
    length += 1.0;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.material[i] == 0 && p.phase[i] == Phase::solid && std::abs(p.x[i][1] - yr) < 0.5 * dx)
        length -= (1.0 - th.liquid_fraction(p.e[i])) * dx;
  }
  return length / rows_hit;
}

GalliumRun gallium(int n, double tau_end) {
  const double dx = 1.0 / n, w = 3.0 * dx;
  auto num = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", v);
    return std::string(b);
  };
  auto box = [&](double x0, double y0, double x1, double y1) {
    return "{type: box, lo: [" + num(x0) + ", " + num(y0) + "], hi: [" + num(x1) + ", " + num(y1) + "]}";
  };
  std::vector<std::string> sets = {"domain.lo=[" + num(-w - 0.5 * dx) + ", " + num(-w - 0.5 * dx) + "]",
                                   "domain.hi=[" + num(1 + w + 0.5 * dx) + ", " + num(kH + w + 0.5 * dx) + "]",
                                   "kernel.support_radius=" + num(3 * dx),
                                   "bodies.1.shape=" + box(-w, -w, 0, kH + w),
                                   "bodies.2.shape=" + box(1, -w, 1 + w, kH + w),
                                   "bodies.3.shape=" + box(0, -w, 1, 0), "bodies.4.shape=" + box(0, kH, 1, kH + w),
                                   "time.end_time=" + num(tau_end / kSte)};
  for (int b = 0; b < 5; ++b) sets.push_back("bodies." + std::to_string(b) + ".lattice.spacing=" + num(dx));
  const Scene sc = load_scene(test::config("gallium_melting.yaml"), sets);
  const ThermalLaw& th = sc.materials[0].thermal;
  const Series ref = reference("melt_fraction_blais_ilinca_2018");
  GalliumRun r;
  std::size_t next_ref = 0;
  double next_front = 0.0;
  test::run(sc, [&](Simulation& s) {
    const double tau = s.state().time * kSte;
    const Particles& p = s.state().p;
    while (next_ref < ref.tau.size() && ref.tau[next_ref] <= tau) {
      if (ref.tau[next_ref] <= tau_end) {
        r.melted.tau.push_back(ref.tau[next_ref]);
        r.melted.value.push_back(melted_fraction(p, th));
      }
      ++next_ref;
    }
    if (tau >= next_front) {
      next_front += 0.0025;
      r.tau.push_back(tau);
      r.top.push_back(front(p, th, kH - 0.5 * dx, dx));
      r.centre.push_back(front(p, th, 0.5 * kH, dx));
      r.bottom.push_back(front(p, th, 0.5 * dx, dx));
    }
  });
  return r;
}

// The melted fraction within 10 % of Blais & Ilinca's for 0.005 <= tau <= 0.07 (the earlier
// points melt the first one or two particle columns: below the resolution), and the front at
// the top well ahead of the bottom's over 0.04 <= tau <= 0.07.
void check(const GalliumRun& r, int n) {
  const Series ref = reference("melt_fraction_blais_ilinca_2018");
  ASSERT_GE(ref.tau.size(), 15u);
  double worst = 0.0;
  int compared = 0;
  for (std::size_t k = 0; k < r.melted.tau.size(); ++k) {
    const double tau = r.melted.tau[k];
    if (tau < 0.005 || tau > 0.07) continue;
    const double want = ref.value[static_cast<std::size_t>(
        std::find(ref.tau.begin(), ref.tau.end(), tau) - ref.tau.begin())];
    const double err = r.melted.value[k] / want - 1.0;
    std::printf("gallium %d across: tau %.4f melted %.4f, Blais & Ilinca %.4f (%+.1f %%)\n", n, tau, r.melted.value[k],
                want, 100 * err);
    worst = std::max(worst, std::abs(err));
    EXPECT_LT(std::abs(err), 0.10) << "tau " << tau;
    ++compared;
  }
  EXPECT_GE(compared, 12);
  double top = 0.0, centre = 0.0, bottom = 0.0;
  int late = 0;
  for (std::size_t k = 0; k < r.tau.size(); ++k) {
    if (r.tau[k] < 0.04 || r.tau[k] > 0.07) continue;
    top += r.top[k];
    centre += r.centre[k];
    bottom += r.bottom[k];
    ++late;
  }
  ASSERT_GT(late, 5);
  top /= late, centre /= late, bottom /= late;
  std::printf("gallium %d across: worst melted-fraction error %.1f %%; fronts over tau 0.04-0.07: top %.3f, centre "
              "%.3f, bottom %.3f (experiment, same span: 0.61, 0.45, 0.25)\n",
              n, 100 * worst, top, centre, bottom);
  EXPECT_GT(top, bottom + 0.2);
  EXPECT_GT(top, centre);
  EXPECT_GT(centre, bottom);
}

#if RHEO_VALIDATION_LONG
// Long form (label validation_long): configs/gallium_melting.yaml as written, 42 across.
TEST(GalliumValidation, MeltedFractionAndFrontAt42Across) { check(gallium(42, 0.07), 42); }
#else
TEST(GalliumValidation, MeltedFractionAndFrontAt28Across) { check(gallium(28, 0.07), 28); }
#endif

}  // namespace
}  // namespace rheo
