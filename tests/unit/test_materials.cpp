// Equations of state and viscosity laws (MODEL.md sections 4 and 5).
#include <gtest/gtest.h>

#include "physics/formulas.hpp"
#include "physics/material.hpp"

namespace rheo {
namespace {

EquationOfState eos(EosType t) {
  EquationOfState e;
  e.type = t;
  e.rho0 = 1000.0;
  e.c = 20.0;
  e.A3 = 3e-6;
  e.gamma = 5.0;
  e.P_b = 100.0;
  e.background = 50.0;
  return e;
}

TEST(EquationOfState, EveryLawRoundTripsThroughItsInverse) {
  for (EosType t : {EosType::linear, EosType::cubic, EosType::tait_water, EosType::tait_general,
                    EosType::ideal_gas}) {
    const EquationOfState e = eos(t);
    for (double rho : {800.0, 950.0, 1000.0, 1003.0, 1100.0}) {
      const double energy = 2.5e5;
      const double P = e.pressure(rho, energy);
      EXPECT_NEAR(e.density(P, energy), rho, 1e-9 * rho) << int(t) << " rho " << rho;
    }
  }
}

TEST(EquationOfState, FormulasAtKnownPoints) {
  const EquationOfState lin = eos(EosType::linear);
  EXPECT_DOUBLE_EQ(lin.pressure(1010.0), 400.0 * 10.0 + 50.0);
  const EquationOfState cub = eos(EosType::cubic);
  EXPECT_NEAR(cub.pressure(1010.0), 400.0 * (10.0 + 3e-6 * 1000.0) + 50.0, 1e-9);
  const EquationOfState tw = eos(EosType::tait_water);
  EXPECT_NEAR(tw.pressure(1010.0), 400.0 * 1000.0 / 7.0 * (std::pow(1.01, 7.0) - 1.0) + 50.0, 1e-9);
  const EquationOfState tg = eos(EosType::tait_general);
  EXPECT_NEAR(tg.pressure(1000.0), 100.0 + 50.0, 1e-12);
  const EquationOfState ig = eos(EosType::ideal_gas);
  EXPECT_NEAR(ig.pressure(2.0, 3.0), 4.0 * 2.0 * 3.0 + 50.0, 1e-12);
  // Background pressure is a constant shift and nothing else.
  EquationOfState no_bg = lin;
  no_bg.background = 0.0;
  EXPECT_DOUBLE_EQ(lin.pressure(1234.0) - no_bg.pressure(1234.0), 50.0);
}

TEST(ViscosityLaw, PowerLawIsContinuousAtTheCriticalRate) {
  ViscosityLaw v;
  v.type = ViscosityType::power_law;
  v.eta0 = 2.0;
  v.shear_rate0 = 0.5;
  v.K = 1.0;
  v.n = 0.5;
  EXPECT_DOUBLE_EQ(v.viscosity(0.1), 2.0);
  EXPECT_NEAR(v.viscosity(0.5 * (1 + 1e-12)), 2.0, 1e-9);
  // Above: K gd^(n-1) + tau0/gd with tau0 = eta0 gd0 - K gd0^n.
  const double tau0 = 2.0 * 0.5 - std::sqrt(0.5);
  EXPECT_NEAR(v.viscosity(4.0), std::pow(4.0, -0.5) + tau0 / 4.0, 1e-12);
  ViscosityLaw c;
  c.eta = 0.3;
  EXPECT_DOUBLE_EQ(c.viscosity(123.0), 0.3);
}

// Arrhenius: eta at T_ref, exp(activation (1/T' - 1/T_ref')) on the absolute scale, capped;
// the table interpolates log(eta) and holds its ends; the mushy factor goes from 1 at liquid
// fraction 1 to mushy_ratio at 0, exponentially, on top of any law.
TEST(ViscosityLaw, TemperatureLawsAndTheMushyZone) {
  ViscosityLaw a;
  a.type = ViscosityType::arrhenius;
  a.eta = 2.0;
  a.T_ref = 20.0;
  a.T_zero = -273.15;
  a.activation = 1500.0;
  a.eta_max = 50.0;
  EXPECT_DOUBLE_EQ(a.viscosity(0.0, 20.0), 2.0);
  EXPECT_NEAR(a.viscosity(0.0, 40.0), 2.0 * std::exp(1500.0 * (1.0 / 313.15 - 1.0 / 293.15)), 1e-12);
  EXPECT_LT(a.viscosity(0.0, 40.0), 2.0);
  EXPECT_DOUBLE_EQ(a.viscosity(0.0, -200.0), 50.0);  // capped
  EXPECT_DOUBLE_EQ(a.viscosity(0.0, -300.0), 50.0);  // below absolute zero: the cap
  ViscosityLaw t;
  t.type = ViscosityType::table;
  t.table_T = {0.0, 10.0, 20.0};
  t.table_eta = {1.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(t.viscosity(0.0, -5.0), 1.0);
  EXPECT_NEAR(t.viscosity(0.0, 5.0), 2.0, 1e-12);  // geometric mean of 1 and 4
  EXPECT_DOUBLE_EQ(t.viscosity(0.0, 10.0), 4.0);
  EXPECT_NEAR(t.viscosity(0.0, 17.5), std::exp(0.25 * std::log(4.0) + 0.75 * std::log(2.0)), 1e-12);
  EXPECT_DOUBLE_EQ(t.viscosity(0.0, 99.0), 2.0);
  ViscosityLaw m;
  m.eta = 0.5;
  m.mushy_ratio = 100.0;
  EXPECT_DOUBLE_EQ(m.viscosity(0.0, 0.0, 1.0), 0.5);
  EXPECT_NEAR(m.viscosity(0.0, 0.0, 0.5), 5.0, 1e-12);
  EXPECT_NEAR(m.viscosity(0.0, 0.0, 0.0), 50.0, 1e-12);
  t.mushy_ratio = 100.0;
  EXPECT_NEAR(t.viscosity(0.0, 5.0, 0.0), 200.0, 1e-9);
  for (double phi = 0.0; phi < 1.0; phi += 0.05) EXPECT_GT(m.viscosity(0.0, 0.0, phi), m.viscosity(0.0, 0.0, phi + 0.05));
}

TEST(Formulas, ShearRateOfSimpleShear) {
  Mat g = Mat::Zero();
  g(0, 1) = 2.0;  // u = 2 y
  EXPECT_NEAR(formula::shear_rate(g), 2.0, 1e-14);
}

TEST(Formulas, GhostVelocityMirrorsAboutTheMovingWall) {
  const double h = 3.0;
  // Wall particle as deep in the wall as the fluid particle is in the fluid: mirror velocity.
  const Vec vs(1.0, 0.0, 0.0), vf(0.2, 0.1, 0.0);
  const Vec g = formula::ghost_velocity(vs, vf, 0.8, 0.8, h);
  EXPECT_LT((g - (2.0 * vs - vf)).norm(), 1e-14);
  // A moving wall with fluid moving at its speed sees no relative velocity.
  EXPECT_LT((formula::ghost_velocity(vs, vs, 0.9, 0.7, h) - vs).norm(), 1e-15);
}

TEST(Formulas, ArtificialViscosityActsOnlyOnApproach) {
  const Vec x(1.0, 0.0, 0.0);
  EXPECT_EQ(formula::artificial_viscosity_q(Vec(0.1, 0, 0), x, 1.0, 1.0, 1.0, 1.0), 0.0);
  EXPECT_GT(formula::artificial_viscosity_q(Vec(-0.1, 0, 0), x, 1.0, 1.0, 1.0, 1.0), 0.0);
}

}  // namespace
}  // namespace rheo
