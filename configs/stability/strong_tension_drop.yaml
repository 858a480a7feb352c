# Stability case: a drop under strong surface tension with little viscosity (tests/stability,
# CTest label `stability`).
# Hard because: a disc of radius 15 cut from a hex lattice (a jagged surface, far from its
# equilibrium shape) is squeezed by a tension sigma = 1 (Laplace pressure sigma / R = 0.067,
# P / (rho c^2) = 0.4 %), with Ohnesorge number
# mu / sqrt(rho sigma R) = 0.026: the surface energy of the jagged start turns into capillary
# waves and sound that viscosity hardly damps, and any kink in the curvature (a particle that
# dips under the outer row) pushes particles out or lets the drop self-propel.
# Asserted: no NaN, no lost particle, none outside the domain, density ratio in [0.95, 1.05]
# (the first steps squeeze the jagged corners); kinetic energy never above 2 % of the surface
# energy sigma 2 pi R and at the end below 0.2 of its peak; the drop's centre-of-mass speed below
# 5e-3 sqrt(sigma / (rho dx)); the mean pressure
# within R/2 of the centre, averaged over the last quarter of the run, within 5 % of sigma / R.
# The recipe under test for Oh < 0.1: the reconstructed artificial viscosity (coefficient 1),
# which damps the particle-scale noise the fitted curvature feeds into the drop's shape modes
# (without it this drop breaks up near t = 400; tests/stability/README.md) and leaves the n = 2
# oscillation's period within 0.35 % and its decay unchanged (configs/README.md, surface_tension).
# Short form: 3000 steps (t = 190, about 7 periods of the n = 6 capillary mode). Long form
# (RHEO_STABILITY_LONG=1): 30000 steps.
title: Stability - strong surface tension, low viscosity (reduced units)
dimension: 2
domain:
  lo: [-30, -30]
  hi: [30, 30]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  liquid:
    density: 1.0
    sound_speed: 4.0
    eos: linear
    viscosity: 0.1
bodies:
  - name: drop
    material: liquid
    shape: {type: disc, center: [0, 0], radius: 15}
    lattice: {type: hex, number_density: 1.0}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  surface: {}
  surface_tension: {sigma: 1.0}
  artificial_viscosity: {coefficient: 1.0}
time:
  dt: 0.1
  adaptive: true
  steps: 3000
output:
  every_steps: 500
