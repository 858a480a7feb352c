#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/material.hpp"

namespace rheo {

double EquationOfState::pressure(double rho, double e) const {
  const double c2 = c * c;
  switch (type) {
    case EosType::linear: return c2 * (rho - rho0) + background;
    case EosType::cubic: {
      const double d = rho - rho0;
      return c2 * (d + A3 * d * d * d) + background;
    }
    case EosType::tait_water: return c2 * rho0 / 7.0 * (std::pow(rho / rho0, 7.0) - 1.0) + background;
    case EosType::tait_general:
      return c2 * rho0 / gamma * (std::pow(rho / rho0, gamma) - 1.0) + P_b + background;
    case EosType::ideal_gas: return (gamma - 1.0) * rho * e + background;
  }
  return 0.0;
}

double EquationOfState::density(double P, double e) const {
  const double c2 = c * c;
  const double p = P - background;
  switch (type) {
    case EosType::linear: return rho0 + p / c2;
    case EosType::cubic: {
      // Newton on f(d) = d + A3 d^3 - p/c^2; f is monotone for A3 >= 0, so this converges from d = p/c^2.
      const double target = p / c2;
      double d = target;
      for (int it = 0; it < 60; ++it) {
        const double f = d + A3 * d * d * d - target;
        const double df = 1.0 + 3.0 * A3 * d * d;
        const double step = f / df;
        d -= step;
        if (std::abs(step) <= 1e-15 * (1.0 + std::abs(d))) break;
      }
      return rho0 + d;
    }
    case EosType::tait_water: return rho0 * std::pow(1.0 + 7.0 * p / (c2 * rho0), 1.0 / 7.0);
    case EosType::tait_general:
      return rho0 * std::pow(1.0 + gamma * (p - P_b) / (c2 * rho0), 1.0 / gamma);
    case EosType::ideal_gas: return e > 0.0 ? p / ((gamma - 1.0) * e) : rho0;
  }
  return rho0;
}

namespace {
double arrhenius(const ViscosityLaw& v, double T) {
  const double above_zero = T - v.T_zero;
  if (above_zero <= 0.0) return v.eta_max;
  return std::min(v.eta_max, v.eta * std::exp(v.activation * (1.0 / above_zero - 1.0 / (v.T_ref - v.T_zero))));
}

double tabulated(const ViscosityLaw& v, double T) {
  const std::vector<double>& Ts = v.table_T;
  if (T <= Ts.front()) return v.table_eta.front();
  if (T >= Ts.back()) return v.table_eta.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(Ts.begin(), Ts.end(), T) - Ts.begin());
  const double s = (T - Ts[k - 1]) / (Ts[k] - Ts[k - 1]);
  return std::exp((1.0 - s) * std::log(v.table_eta[k - 1]) + s * std::log(v.table_eta[k]));
}

double shear_law(const ViscosityLaw& v, double shear_rate) {
  // Regularised power law, continuous at shear_rate0: tau0 = eta0*gd0 - K*gd0^n.
  if (shear_rate <= v.shear_rate0) return v.eta0;
  const double tau0 = v.eta0 * v.shear_rate0 - v.K * std::pow(v.shear_rate0, v.n);
  return v.K * std::pow(shear_rate, v.n - 1.0) + tau0 / shear_rate;
}
}  // namespace

double ViscosityLaw::viscosity(double shear_rate, double T, double liquid_fraction) const {
  double mu = eta;
  switch (type) {
    case ViscosityType::constant: break;
    case ViscosityType::power_law: mu = shear_law(*this, shear_rate); break;
    case ViscosityType::arrhenius: mu = arrhenius(*this, T); break;
    case ViscosityType::table: mu = tabulated(*this, T); break;
  }
  if (mushy_ratio != 1.0) mu *= std::pow(mushy_ratio, 1.0 - liquid_fraction);
  return mu;
}

double ViscosityLaw::max_viscosity() const {
  if (type == ViscosityType::arrhenius) return eta_max * mushy_ratio;
  if (type == ViscosityType::table) return *std::max_element(table_eta.begin(), table_eta.end()) * mushy_ratio;
  if (type == ViscosityType::constant) return eta * mushy_ratio;
  // For n < 1 the law decreases above shear_rate0; for n > 1 it grows without bound, and the
  // bound is taken from the current particle viscosities instead.
  return eta0 * mushy_ratio;
}

}  // namespace rheo
