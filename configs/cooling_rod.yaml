# A hot rod cooling through its surface (reduced units, 2D: its cross-section). A disc of radius
# 10 (316 particles of spacing 1, so V = 316 and the disc of that area has R = 10.03 and
# perimeter A = 63.02) at T0 = 1 in surroundings at T_inf = 0, convection coefficient h = 0.02,
# conductivity 10: the Biot number h (V / A) / kappa = 0.02 x 5.01 / 10 = 0.01, so the rod cools
# as one lump:
#   T(t) = T_inf + (T0 - T_inf) exp(-t / tau),   tau = rho c_v V / (h A) = 250.7.
# Radiation instead (--set effects.surface_heat.h=0 --set effects.surface_heat.emissivity=0.02):
#   dT/dt = -a T^4, a = emissivity sigma A / (rho c_v V) = 0.00399:  T = T0 (1 + 3 a T0^3 t)^(-1/3).
# The area the effect sees (thermo column heated_area) is 62.09, 1.5 % short of the perimeter:
# the smoothed colour rounds the surface off by about half a spacing (configs/README.md).
title: Rod cooling by convection (reduced units)
dimension: 2
domain:
  lo: [-15, -15]
  hi: [15, 15]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  metal: {density: 1.0, specific_heat: 1.0, conductivity: 10.0}
bodies:
  - name: rod
    material: metal
    phase: solid
    motion: fixed
    shape: {type: disc, center: [0, 0], radius: 10}
    lattice: {type: square, spacing: 1.0}
    temperature: 1.0
effects:
  heat_conduction: {c_heat: 0.2}
  surface_heat: {h: 0.02, T_inf: 0.0, sigma: 1.0}
time:
  dt: 0.02
  steps: 25000    # t = 500, two decay times
output:
  every_steps: 1250
