# An oscillating drop under surface tension (reduced units, 2D): the capillary mode n = 2.
# A disc of radius 30 spacings (hex lattice, 2820 particles of volume 1), zero gravity,
# sigma = 1, rho = 1, nu = 0.2 (Ohnesorge number mu / sqrt(rho sigma R) = 0.037), started with
# the potential flow u = a (x, -y) of the n = 2 mode, a = eps omega with eps = 0.05 (the
# amplitude of the shape, 1.5 spacings): the drop stretches along x, then along y, with
# omega^2 = n (n^2 - 1) sigma / (rho R^3) = 6 sigma / (rho R^3) (Lamb 1932, section 275, in
# 2D), a period of 421.5 time units for R = 30. Units: length in lattice spacings, rho0 = 1,
# sigma = 1 (force in 2D), so the time unit is sqrt(rho0 dx^3 / sigma).
# Measured (tests/validation/test_surface_tension.cpp, the period between the zero crossings of
# the quadrupole moment sum m (x^2 - y^2) / sum m r^2 against the period of the drop's volume
# radius): +2.43 % at radius 20, +1.66 % at 30, +1.17 % at 40 spacings.
title: Oscillating drop, capillary mode n = 2 (reduced units)
dimension: 2
domain:
  lo: [-60, -60]
  hi: [60, 60]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  liquid:
    density: 1.0
    sound_speed: 2.0
    eos: linear
    viscosity: 0.2
bodies:
  - name: drop
    material: liquid
    shape: {type: disc, center: [0, 0], radius: 30}
    lattice: {type: hex, number_density: 1.0}
    # a = 0.05 sqrt(6 / 30^3)
    velocity: {expression: ["7.4536e-4 * x", "-7.4536e-4 * y"]}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  surface: {}
  surface_tension: {sigma: 1.0}
time:
  dt: 0.1
  adaptive: true
  end_time: 900
output:
  every_time: 25
