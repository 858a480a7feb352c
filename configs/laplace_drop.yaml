# A static drop under surface tension (reduced units, 2D): the Laplace pressure.
# A disc of radius 20 spacings (1264 particles of volume 1), zero gravity, sigma = 1, started at
# rest on a square lattice at the rest density. Surface tension (effect surface_tension, on the
# surface particles that effect surface finds) squeezes it until its pressure is the Laplace
# pressure, sigma / R in 2D (2 sigma / R in 3D), R the radius of the disc of the drop's volume;
# viscosity damps the start-up oscillation. Units: length in lattice spacings, rho0 = 1, and
# sigma (energy per area: force in 2D, force/length in 3D) = 1, so the time unit is
# sqrt(rho0 dx^3 / sigma); the pressure is in sigma / dx.
# Measured (tests/validation/test_surface_tension.cpp, the mean pressure within R/2 of the centre
# over a settled interval against sigma / R, R the radius of the drop's volume): +0.22 % at
# radius 20 (t in [400, 600]; capillary number mu u_max / sigma = 7e-4), -1.18 % at radius 40
# (t in [500, 700]), -0.45 % at radius 40 settled (t in [2000, 2500], Ca = 1.1e-4, long form).
# The start on a lattice rings: the square lattice's n = 4 shape mode (period about 70) has
# decayed by t = 400; the thermo column mean_curvature then reads 0.05014 = 1 / 19.94.
title: Laplace pressure of a static drop (reduced units)
dimension: 2
domain:
  lo: [-40, -40]
  hi: [40, 40]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  liquid:
    density: 1.0
    sound_speed: 2.0
    eos: linear
    viscosity: 2.0
bodies:
  - name: drop
    material: liquid
    shape: {type: disc, center: [0, 0], radius: 20}
    lattice: {type: square, spacing: 1.0}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  surface: {}
  surface_tension: {sigma: 1.0}
time:
  dt: 0.1
  adaptive: true
  end_time: 600
output:
  every_steps: 500
