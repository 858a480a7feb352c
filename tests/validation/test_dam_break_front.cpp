// Dam-break surge front of configs/dam_break_water.yaml (Koshizuka & Oka 1996 geometry,
// VALIDATION.md) against the numerical solutions of the same ideal problem: Koshizuka & Oka's MPS
// computation and an SPH solution after Violeau (2012), tests/validation/data/dam_break_front.csv
// (they agree within 1-2 % up to T = 2.9). The experiment in the same file lags every numerical
// solution by 10-19 % (gate removal, bed friction, 3D effects): it is printed, not asserted.
// L/40 (the scene) and L/20 in the default suite; L/20, L/40 and L/80 with their convergence in the
// long form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_util.hpp"

namespace rheo {
namespace {

// The series of the reference file by source: (T, Z) in increasing T.
std::map<std::string, std::vector<std::pair<double, double>>> reference_fronts() {
  std::ifstream in(std::string(RHEO_SOURCE_DIR) + "/tests/validation/data/dam_break_front.csv");
  EXPECT_TRUE(in.good());
  std::map<std::string, std::vector<std::pair<double, double>>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("source", 0) == 0) continue;
    std::stringstream ss(line);
    std::string source, T, Z;
    std::getline(ss, source, ',');
    std::getline(ss, T, ',');
    std::getline(ss, Z, ',');
    out[source].emplace_back(std::stod(T), std::stod(Z));
  }
  return out;
}

double interpolate(const std::vector<std::pair<double, double>>& s, double T) {
  if (T <= s.front().first) return s.front().second;
  for (std::size_t k = 0; k + 1 < s.size(); ++k)
    if (T <= s[k + 1].first)
      return s[k].second + (s[k + 1].second - s[k].second) * (T - s[k].first) / (s[k + 1].first - s[k].first);
  return s.back().second;
}

struct FrontFigures {
  double worst = 0.0, worst_T = 0.0;     // largest |Z / Z_ref - 1| and its T, T in [0.5, 2.7]
  double experiment_lag_max = 0.0;       // largest Z / Z_experiment - 1 over the same samples
  int samples = 0;
  std::vector<double> Z, ref;            // the front and the references' mean at each sample
};

// The scene at n particles across the column width L (spacing L / n; the tank's walls three
// spacings thick), its front sampled every 0.05 in T from 0.5 to 2.7: the leading fluid particle
// with another within 3 spacings behind it (isolated droplets skipped), plus half a spacing.
FrontFigures dam_break_front(int n) {
  const double L = 0.146, g = 9.81, s = L / n, w = 3.0 * s;
  auto num = [](double v) {
    std::ostringstream o;
    o.precision(10);
    o << v;
    return o.str();
  };
  std::vector<std::string> sets;
  if (n != 40) {
    sets = {"kernel.support_radius=" + num(3.0 * s), "bodies.0.lattice.spacing=" + num(s),
            "bodies.1.shape={type: box, lo: [" + num(-w) + ", " + num(-w) + "], hi: [" + num(4 * L + w) +
                ", 0.40], exclude: [{type: box, lo: [0, 0], hi: [" + num(4 * L) + ", 0.5]}]}",
            "bodies.1.lattice={type: square, spacing: " + num(s) + ", origin: [" + num(-w) + ", " + num(-w) + "]}",
            "domain.lo=[" + num(-w - 0.05 * s) + ", " + num(-w - 0.05 * s) + "]",
            "domain.hi=[" + num(4 * L + w + 0.05 * s) + ", 0.7]"};
  }
  sets.push_back("time.end_time=0.236");
  const Scene sc = load_scene(test::config("dam_break_water.yaml"), sets);
  const auto refs = reference_fronts();
  const auto &mps = refs.at("ko_mps"), &sph = refs.at("violeau"), &experiment = refs.at("ko_exp");
  FrontFigures f;
  double next_T = 0.5;
  test::run(sc, [&](Simulation& sim) {
    const double T = sim.state().time * std::sqrt(2 * g / L);
    if (T < next_T || next_T > 2.7 + 1e-9) return;
    next_T += 0.05;
    const Particles& p = sim.state().p;
    std::vector<double> xs;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.phase[i] == Phase::fluid) xs.push_back(p.x[i][0]);
    std::sort(xs.rbegin(), xs.rend());
    double front = xs.back();
    for (std::size_t k = 0; k + 1 < xs.size(); ++k)
      if (xs[k] - xs[k + 1] < 3 * s) {
        front = xs[k];
        break;
      }
    const double Z = (front + 0.5 * s) / L, ref = 0.5 * (interpolate(mps, T) + interpolate(sph, T));
    const double err = Z / ref - 1.0, lag = Z / interpolate(experiment, T) - 1.0;
    std::printf("dam break L/%d: T = %.3f  Z = %.4f  numerical mean %.4f  error %+.2f %%  (experiment %+.1f %%)\n", n,
                T, Z, ref, 100 * err, 100 * lag);
    if (std::abs(err) > f.worst) f.worst = std::abs(err), f.worst_T = T;
    f.experiment_lag_max = std::max(f.experiment_lag_max, lag);
    f.Z.push_back(Z);
    f.ref.push_back(ref);
    ++f.samples;
  });
  std::printf("dam break L/%d: worst front error %.2f %% at T = %.2f (%d samples); ahead of the experiment by up to "
              "%.1f %%\n",
              n, 100 * f.worst, f.worst_T, f.samples, 100 * f.experiment_lag_max);
  return f;
}

#if !RHEO_VALIDATION_LONG
// Measured: worst 1.55 % (T = 2.2) at L/40, 2.79 % (T = 1.2) at L/20.
TEST(Validation, DamBreakFrontFollowsTheNumericalReferences) {
  for (int n : {40, 20}) {
    const FrontFigures f = dam_break_front(n);
    EXPECT_EQ(f.samples, 45) << n;
    EXPECT_LT(f.worst, 0.03) << "L/" << n;
  }
}
#else
// The largest |Z_a / Z_b - 1| over the samples the two runs share (the same T grid), in the
// references' units: how far one resolution's front lies from the other's.
double largest_difference(const FrontFigures& a, const FrontFigures& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.Z.size(), b.Z.size()); ++k) d = std::max(d, std::abs(a.Z[k] - b.Z[k]) / a.ref[k]);
  return d;
}

// The ladder L/20, L/40, L/80: each within 3 % of the references, and converging: the L/80 front
// lies closer to the L/40 one than that to the L/20 one (the fronts' largest differences over
// T in [0.5, 2.7]). Measured: worst 2.79 / 1.55 / 2.53 % (L/80 at T = 0.6, where it leads);
// largest front differences L/20-L/40 2.97 %, L/40-L/80 1.82 % (order 0.71); 73 s on 2 threads.
TEST(Validation, DamBreakFrontFollowsTheNumericalReferencesAtL80) {
  const FrontFigures f20 = dam_break_front(20), f40 = dam_break_front(40), f80 = dam_break_front(80);
  for (const FrontFigures* f : {&f20, &f40, &f80}) {
    EXPECT_EQ(f->samples, 45);
    EXPECT_LT(f->worst, 0.03);
  }
  const double d1 = largest_difference(f40, f20), d2 = largest_difference(f80, f40);
  std::printf("dam break ladder: largest front difference L/20-L/40 %.2f %%, L/40-L/80 %.2f %% (ratio %.2f, order %.2f)\n",
              100 * d1, 100 * d2, d1 / d2, std::log(d1 / d2) / std::log(2.0));
  EXPECT_LT(d2, d1);
}
#endif

}  // namespace
}  // namespace rheo
