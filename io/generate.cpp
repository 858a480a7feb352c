#include "io/generate.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "io/expression.hpp"

namespace rheo {

namespace {

std::vector<Vec> lattice_points(const BodySpec& b, int dim) {
  Vec lo, hi;
  b.shape.bounds(dim, lo, hi);
  const LatticeSpec& l = b.lattice;
  const Vec origin = l.origin.value_or(lo);
  const double s = l.spacing;
  std::vector<Vec> pts;
  if (l.type == LatticeSpec::Type::hex) {
    // Rows sqrt(3)/2 s apart, every other row shifted by s/2.
    const double dy = std::sqrt(3.0) / 2.0 * s;
    const auto j0 = static_cast<long>(std::floor((lo[1] - origin[1]) / dy)) - 1;
    const auto j1 = static_cast<long>(std::ceil((hi[1] - origin[1]) / dy)) + 1;
    for (long j = j0; j <= j1; ++j) {
      const double y = origin[1] + (static_cast<double>(j) + l.offset) * dy;
      const double shift = (j % 2 != 0) ? 0.5 * s : 0.0;
      const auto i0 = static_cast<long>(std::floor((lo[0] - origin[0]) / s)) - 1;
      const auto i1 = static_cast<long>(std::ceil((hi[0] - origin[0]) / s)) + 1;
      for (long i = i0; i <= i1; ++i) {
        const Vec x(origin[0] + (static_cast<double>(i) + l.offset) * s + shift, y, 0.0);
        if (b.shape.contains(x, dim)) pts.push_back(x);
      }
    }
    return pts;
  }
  long k0[3] = {0, 0, 0}, k1[3] = {0, 0, 0};
  for (int a = 0; a < dim; ++a) {
    k0[a] = static_cast<long>(std::floor((lo[a] - origin[a]) / s)) - 1;
    k1[a] = static_cast<long>(std::ceil((hi[a] - origin[a]) / s)) + 1;
  }
  for (long k = k0[2]; k <= k1[2]; ++k)
    for (long j = k0[1]; j <= k1[1]; ++j)
      for (long i = k0[0]; i <= k1[0]; ++i) {
        Vec x = Vec::Zero();
        const long idx[3] = {i, j, k};
        for (int a = 0; a < dim; ++a) x[a] = origin[a] + (static_cast<double>(idx[a]) + l.offset) * s;
        // Points on the far face of a periodic box would duplicate the near face.
        if (b.shape.contains(x, dim)) pts.push_back(x);
      }
  return pts;
}

[[noreturn]] void throw_not_finite(const std::string& key, const std::string& text, double value, const Vec& x,
                                   int dim) {
  throw InputError(fmt::format("{}: '{}' is {} at the particle at ({}) (after the lattice jitter): expected a "
                               "finite value at every particle",
                               key, text, std::isnan(value) ? "NaN" : value > 0 ? "inf" : "-inf", fmt::join(x.data(), x.data() + dim, ", ")));
}

}  // namespace

double lattice_sites(const BodySpec& b, int dim) {
  Vec lo, hi;
  b.shape.bounds(dim, lo, hi);
  const LatticeSpec& l = b.lattice;
  const Vec origin = l.origin.value_or(lo);
  // The index ranges of lattice_points, each widened by one site on both sides.
  double sites = 1.0;
  for (int a = 0; a < dim; ++a) {
    const double step = l.type == LatticeSpec::Type::hex && a == 1 ? std::sqrt(3.0) / 2.0 * l.spacing : l.spacing;
    sites *= std::ceil((hi[a] - origin[a]) / step) - std::floor((lo[a] - origin[a]) / step) + 3.0;
  }
  return sites;
}

std::vector<Vec> body_points(const BodySpec& b, const Domain& domain, std::size_t* in_shape) {
  std::vector<Vec> pts = lattice_points(b, domain.dim);
  if (in_shape) *in_shape = pts.size();
  // Drop points that a periodic axis would put on top of their own image.
  std::vector<Vec> kept;
  kept.reserve(pts.size());
  for (const auto& x : pts) {
    bool ok = true;
    for (int a = 0; a < domain.dim; ++a)
      if (domain.periodic(a) && x[a] >= domain.hi[a] - 1e-9 * b.lattice.spacing) ok = false;
    if (ok) kept.push_back(x);
  }
  return kept;
}

namespace {

// The initial velocity of the particle at x.
Vec initial_velocity(const VelocitySpec& velocity, const std::vector<Expression>& expr, const Vec& x, const Scene& sc) {
  Vec v = Vec::Zero();
  switch (velocity.kind) {
    case VelocitySpec::Kind::constant: v = velocity.value; break;
    case VelocitySpec::Kind::taylor_green: {
      // u = -U sin(ky) cos(kx), v = U sin(kx) cos(ky), k = 2 pi / L (MODEL.md section 12).
      const Vec L = sc.domain.length();
      const double kx = 2.0 * M_PI / L[0], ky = 2.0 * M_PI / L[1];
      const double X = x[0] - sc.domain.lo[0], Y = x[1] - sc.domain.lo[1];
      v[0] = -velocity.amplitude * std::sin(ky * Y) * std::cos(kx * X);
      v[1] = velocity.amplitude * std::sin(kx * X) * std::cos(ky * Y);
      break;
    }
    case VelocitySpec::Kind::expression:
      for (int a = 0; a < sc.dim; ++a) v[a] = expr[static_cast<std::size_t>(a)](x[0], x[1], x[2]);
      break;
  }
  return v;
}

}  // namespace

Generated generate_particles(const Scene& sc) {
  Generated g;
  Particles& p = g.particles;
  p.dim = sc.dim;

  const SceneFacts facts = scene_facts(sc);
  for (const auto& b : sc.bodies) {
    const Material& mat = sc.materials[static_cast<std::size_t>(b.material)];
    const std::vector<Vec> pts = body_points(b, sc.domain);
    std::mt19937_64 rng(b.lattice.seed);
    std::uniform_real_distribution<double> jitter(-b.lattice.jitter, b.lattice.jitter);
    const double mass = b.mass > 0.0 ? b.mass : mat.rho0 * b.lattice.cell_volume(sc.dim);

    std::optional<Expression> temperature_field;
    if (!b.temperature_expression.empty()) temperature_field = Expression::parse(b.temperature_expression);
    std::optional<Expression> pressure_field;
    if (!b.pressure_expression.empty()) pressure_field = Expression::parse(b.pressure_expression);
    std::vector<Expression> expr;
    for (const auto& e : b.velocity.expression) expr.push_back(Expression::parse(e));
    // Depth below the body's top, measured against the gravity of this body's material.
    const Vec g_body = body_acceleration(facts, b.material);
    const double g_norm = g_body.norm();
    const Vec up = g_norm > 0.0 ? Vec(-g_body / g_norm) : Vec::UnitY();
    double top = -1e300;
    for (const auto& x : pts) top = std::max(top, x.dot(up));
    top += 0.5 * b.lattice.spacing;

    for (Vec x : pts) {
      if (b.lattice.jitter > 0.0)
        for (int a = 0; a < sc.dim; ++a) x[a] += jitter(rng);
      const Vec v = initial_velocity(b.velocity, expr, x, sc);
      double rho = mat.rho0;
      double m = mass;
      if (b.hydrostatic) {
        // P = rho0 |g| depth, then the material's inverse law. The
        // mass follows the density (m = rho x cell volume) so that m / rho is still the lattice
        // volume: otherwise the SPH pressure gradient is weaker by rho/rho0 and the column
        // settles with a bottom pressure too high by about that factor.
        const double depth = top - x.dot(up);
        rho = mat.eos.density(mat.eos.background + mat.rho0 * g_norm * depth);
        if (b.mass <= 0.0) m = rho * b.lattice.cell_volume(sc.dim);
      } else if (pressure_field || b.pressure != 0.0) {
        // A given pressure field (an exact solution's, so that it starts without the acoustic
        // waves of a uniform density): the same inverse law and mass rule.
        const double P = pressure_field ? (*pressure_field)(x[0], x[1], x[2]) : b.pressure;
        rho = mat.eos.density(mat.eos.background + P);
        if (b.mass <= 0.0) m = rho * b.lattice.cell_volume(sc.dim);
      }
      const double temp = temperature_field ? (*temperature_field)(x[0], x[1], x[2]) : b.temperature;
      // The reader checked the lattice points; jitter moves them, so the values are checked again.
      const std::size_t body = static_cast<std::size_t>(&b - sc.bodies.data());
      for (int a = 0; a < sc.dim && b.velocity.kind == VelocitySpec::Kind::expression; ++a)
        if (!std::isfinite(v[a]))
          throw_not_finite(fmt::format("bodies[{}].velocity.expression[{}]", body, a),
                           b.velocity.expression[static_cast<std::size_t>(a)], v[a], x, sc.dim);
      if (!(rho > 0.0 && std::isfinite(rho)))
        throw InputError(fmt::format("bodies[{}].pressure: gives density {} at the particle at ({}) (after the lattice "
                                     "jitter): expected a pressure that leaves the density positive",
                                     body, rho, fmt::join(x.data(), x.data() + sc.dim, ", ")));
      if (temperature_field && !std::isfinite(temp))
        throw_not_finite(fmt::format("bodies[{}].temperature.expression", body), b.temperature_expression, temp, x,
                         sc.dim);
      p.add(x, v, m, b.material, b.phase, b.motion);
      g.density.push_back(rho);
      g.energy.push_back(mat.thermal.energy(temp, b.phase == Phase::fluid));
      g.hold_temperature.push_back(b.hold_temperature ? 1 : 0);
      g.body.push_back(static_cast<int>(&b - sc.bodies.data()));
    }
  }
  return g;
}

}  // namespace rheo
