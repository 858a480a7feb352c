# A hot block cooling through its surface (reduced units): 20 x 20 particles of spacing 1 at
# T0 = 1 in surroundings at T_inf = 0, convection coefficient h = 0.02, conductivity 10, so the
# Biot number h (V / A) / kappa = 0.02 x 5 / 10 = 0.01 and the block cools as one lump:
#   T(t) = T_inf + (T0 - T_inf) exp(-t / tau),   tau = rho c_v V / (h A) = 400 / (0.02 x 80) = 250.
# Radiation instead (--set effects.surface_heat.h=0 --set effects.surface_heat.emissivity=0.02):
#   dT/dt = -a T^4, a = emissivity sigma A / (rho c_v V) = 0.004:  T = T0 (1 + 3 a T0^3 t)^(-1/3).
# The area the effect sees (thermo column heated_area) is the perimeter, 80.
title: Block cooling by convection (reduced units)
dimension: 2
domain:
  lo: [-10, -10]
  hi: [30, 30]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  metal: {density: 1.0, specific_heat: 1.0, conductivity: 10.0}
bodies:
  - name: block
    material: metal
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, 0], hi: [20, 20]}
    lattice: {type: square, spacing: 1.0}
    temperature: 1.0
effects:
  heat_conduction: {c_heat: 0.2}
  surface_heat: {h: 0.02, T_inf: 0.0, sigma: 1.0}
time:
  dt: 0.02
  end_time: 500.0
output:
  every_time: 25.0
