# Natural convection in a square cavity (de Vahl Davis 1983; ../shared/data/natural_convection_cavity.csv),
# reduced units: L = 1, alpha = kappa / (rho c_v) = 1, nu = 0.71 (Pr = 0.71), beta = 1, Delta T = 1,
# so Ra = g beta Delta T L^3 / (nu alpha) = g / 0.71: g = 710 gives Ra = 1e3 (Ra = 1e4: g = 7100 and
# sound_speed 843, 10 sqrt(g L), which keeps the hydrostatic compression at 1 %). The left wall is
# held at T = 1, the right at T = 0 (their inner columns at x = 0 and x = 1), floor and lid conduct
# nothing (conductivity 0 with the harmonic pair mean). Velocities come out in units of alpha / L.
# Nusselt number averaged over the cavity (= the hot wall's at steady state):
#   Nu = 1 + sum_fluid V u_x T / (alpha Delta T L)   (the convective flux added to conduction).
# Benchmark at Ra = 1e3: Nu = 1.118, u_max = 3.649 (vertical centreline), v_max = 3.697 (horizontal).
# Not yet within the benchmark's tolerance. Measured here (steady, averaged over t = 0.5-1.0, the
# fluid's weight taken off by a body force): 20, 30, 40, 60 across Nu = 1.065, 1.071, 1.074, 1.081
# (converging from below, towards about 1.09 in 1/N: 2.6 % low), u_max 2.78, 2.91, 2.96, 3.08 and
# v_max 2.80, 2.90, 3.00, 3.10 (16 % low at 60); the no-slip plane lies half a spacing inside the
# wall rows. The same coupling reproduces the exact profile of a vertical slot
# within 2 % (tests/validation/test_buoyancy.cpp): what is missing here is under investigation
# (docs/session-notes.md).
title: Natural convection in a square cavity, Ra = 1e3, Pr = 0.71 (reduced units)
dimension: 2
domain:
  lo: [-0.0875, -0.0875]
  hi: [1.0875, 1.0875]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 0.075
materials:
  air: {density: 1.0, sound_speed: 266.458, viscosity: 0.71, specific_heat: 1.0, conductivity: 1.0, expansion: {beta: 1.0, T_ref: 0.5}}
  wall: {density: 1.0, sound_speed: 266.458, specific_heat: 1.0, conductivity: 1.0}
  insulator: {density: 1.0, sound_speed: 266.458, specific_heat: 1.0, conductivity: 0.0}
bodies:
  - name: air
    material: air
    shape: {type: box, lo: [0.0125, 0.0125], hi: [0.9875, 0.9875]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.0}
    temperature: 0.5
  - name: hot
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-0.0625, -0.0625], hi: [0.0125, 1.0625]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.0}
    temperature: 1.0
    hold_temperature: true
  - name: cold
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0.9875, -0.0625], hi: [1.0625, 1.0625]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.0}
    temperature: 0.0
    hold_temperature: true
  - name: floor
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0.0125, -0.0625], hi: [0.9875, 0.0125]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.0}
    temperature: 0.5
  - name: lid
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0.0125, 0.9875], hi: [0.9875, 1.0625]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.0}
    temperature: 0.5
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -710]}
  buoyancy: {}
  heat_conduction: {mean: harmonic}
time:
  dt: 1.0
  adaptive: true
  end_time: 1.0
output:
  every_time: 0.1

