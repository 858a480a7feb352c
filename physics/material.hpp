#pragma once
// Material laws: equations of state and viscosity (MODEL.md sections 4 and 5).
// Each law is a small value type with pure functions, testable without the solver.
#include <algorithm>
#include <string>
#include <vector>

namespace rheo {

// Whether a list of material indices (an effect's `materials` option) takes material m: an
// empty list takes every material.
inline bool picks(const std::vector<int>& materials, int m) {
  return materials.empty() || std::find(materials.begin(), materials.end(), m) != materials.end();
}

enum class EosType { linear, cubic, tait_water, tait_general, ideal_gas };

struct EquationOfState {
  EosType type = EosType::linear;
  double rho0 = 1.0;       // rest density
  double c = 1.0;          // sound speed
  double A3 = 0.0;         // cubic coefficient (cubic)
  double gamma = 7.0;      // exponent (tait_general, ideal_gas)
  double P_b = 0.0;        // base pressure (tait_general)
  double background = 0.0; // background pressure added to every state (tensile-instability cure)

  // P(rho). ideal_gas needs the specific energy e (thermal effects); the others ignore it.
  double pressure(double rho, double e = 0.0) const;
  // rho(P), the inverse of pressure(); used to give wall particles a density from their pressure.
  double density(double P, double e = 0.0) const;
};

enum class ViscosityType { constant, power_law, arrhenius, table };

struct ViscosityLaw {
  ViscosityType type = ViscosityType::constant;
  double eta = 0.0;          // constant dynamic viscosity; arrhenius: the viscosity at T_ref
  double eta0 = 0.0;         // power law: plateau viscosity below shear_rate0
  double shear_rate0 = 1.0;  // power law: critical shear rate
  double K = 0.0;            // power law: consistency
  double n = 1.0;            // power law: exponent
  // arrhenius: eta exp(activation (1/(T - T_zero) - 1/(T_ref - T_zero))), at most eta_max (also
  // at or below T_zero, the absolute zero on the scene's temperature scale); activation = E_a / R.
  double T_ref = 0.0, activation = 0.0, T_zero = 0.0, eta_max = 0.0;
  // table: viscosity table_eta[k] at temperature table_T[k] (ascending), interpolated linearly in
  // log(eta), constant beyond the ends.
  std::vector<double> table_T, table_eta;
  // Mushy zone: the viscosity is multiplied by mushy_ratio^(1 - liquid fraction), rising
  // smoothly (exponentially in the solid fraction) from the liquid's at fraction 1 to mushy_ratio
  // times it at 0. 1: no mushy zone.
  double mushy_ratio = 1.0;

  bool depends_on_temperature() const { return type == ViscosityType::arrhenius || type == ViscosityType::table; }
  bool depends_on_liquid_fraction() const { return mushy_ratio != 1.0; }
  // Dynamic viscosity at shear rate gamma_dot = sqrt(2 D:D), temperature T and liquid fraction
  // (each read only by the laws that depend on it).
  double viscosity(double shear_rate, double T = 0.0, double liquid_fraction = 1.0) const;
  // Largest viscosity the law can produce (for the viscous time-step bound).
  double max_viscosity() const;
};

// Thermal properties (MODEL.md section 8). Energy is specific (per unit mass).
struct ThermalLaw {
  double specific_heat = 1.0;       // c_v
  double conductivity = 0.0;        // kappa
  double melt_temperature = 0.0;    // T_m
  double latent_heat = 0.0;         // L

  // T(e) with the latent plateau: e/c_v below c_v T_m, T_m on the plateau, (e - L)/c_v above.
  double temperature(double e) const {
    const double e_solid = specific_heat * melt_temperature;
    if (e <= e_solid) return e / specific_heat;
    if (e < e_solid + latent_heat) return melt_temperature;
    return (e - latent_heat) / specific_heat;
  }
  // Liquid fraction clamp((e - c_v T_m)/L, 0, 1); without latent heat, 1 above T_m.
  double liquid_fraction(double e) const {
    const double e_solid = specific_heat * melt_temperature;
    if (latent_heat <= 0.0) return e > e_solid ? 1.0 : 0.0;
    const double phi = (e - e_solid) / latent_heat;
    return phi < 0.0 ? 0.0 : (phi > 1.0 ? 1.0 : phi);
  }
  // The energy of a particle at temperature T: at T = T_m a solid sits at the bottom of the
  // plateau and a liquid at its top.
  double energy(double temp, bool liquid) const {
    if (temp < melt_temperature || (temp == melt_temperature && !liquid)) return specific_heat * temp;
    return specific_heat * temp + latent_heat;
  }
};

// Thermal expansion, for effect `buoyancy` (Boussinesq): the rest density at temperature T
// relative to `density`, rho(T) / rho0 = 1 - beta (T - T_ref) - beta2 (T - T_ref)^2. beta2 alone
// gives a density maximum at T_ref (water: T_ref = 3.98 C, beta2 = 8.0e-6 / K^2).
struct ExpansionLaw {
  bool given = false;
  double beta = 0.0, beta2 = 0.0, T_ref = 0.0;
  double density_ratio(double T) const {
    const double d = T - T_ref;
    return 1.0 - beta * d - beta2 * d * d;
  }
};

struct BondParameters {
  double stiffness = 0.0, critical_strain = 1.0, damping = 0.0, radius = 0.0;
  bool smooth = true, normalised = false;
};

struct Material {
  std::string name;
  BondParameters bond;
  ExpansionLaw expansion;
  double rho0 = 1.0;
  double c = 1.0;
  EquationOfState eos;
  ViscosityLaw viscosity;
  ThermalLaw thermal;
};

}  // namespace rheo
