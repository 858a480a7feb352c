# Natural convection in a square cavity (de Vahl Davis 1983; ../shared/data/natural_convection_cavity.csv),
# reduced units: L = 1, alpha = kappa / (rho c_v) = 1, nu = 0.71 (Pr = 0.71), beta = 1, Delta T = 1,
# so Ra = g beta Delta T L^3 / (nu alpha) = g / 0.71: g = 710 gives Ra = 1e3. Sound speed
# 3 sqrt(g L) = 79.94: the fastest flow is at most 0.26 sqrt(g L) at Ra = 1e3-1e6 (de Vahl
# Davis' v_max), so the Mach number stays below 0.09; 10 sqrt(g L) takes 3 times the steps and
# is no closer (tests/validation/test_buoyancy.cpp). Other Ra: g = 0.71 Ra in gravity and
# body_force, and sound_speed 3 sqrt(g) in the three materials.
# The fluid fills [0, 1]^2 (40 x 40 particles); the left wall (three rows, x < 0) is held at
# T = 1, the right (x > 1) at T = 0, with `held: mirrored` so that these temperatures hold on the
# wall faces x = 0 and x = 1 (where the walls' mirrored velocity puts the no-slip plane too);
# floor and lid conduct nothing (conductivity 0 with the harmonic pair mean). A body force takes
# the fluid's weight off (the reduced pressure of the Boussinesq equations), leaving the buoyancy
# (T - 1/2) g. RK1 with shifting: the pressure gradient of the flow turning at floor and lid
# needs the first-order correction (quintic alone: 14 % slow at any resolution).
# Velocities come out in units of alpha / L; the Nusselt number averaged over the cavity (= the
# hot wall's at steady state): Nu = 1 + sum_fluid V u_x T / (alpha Delta T L).
# Benchmark (Nu, u_max on the vertical centreline, v_max on the horizontal) and this scene at
# 40 across, steady, averaged over the second half of the run (tests/validation/test_buoyancy.cpp):
#   Ra = 1e3, to t = 1:    1.118, 3.649, 3.697;    +0.42 %, -0.45 %, -0.05 %
#   Ra = 1e4, to t = 0.5:  2.243, 16.178, 19.617;  -0.39 %, -1.50 %, -0.69 %
#   Ra = 1e5, to t = 0.2:  4.519, 34.73, 68.59;    60 across -0.18 %, -0.95 %, -0.89 %
#   Ra = 1e6, to t = 0.1:  8.800, 64.63, 219.36;   100 across -0.65 %, -0.51 %, -0.77 %
title: Natural convection in a square cavity, Ra = 1e3, Pr = 0.71 (reduced units)
dimension: 2
domain:
  lo: [-0.0875, -0.0875]
  hi: [1.0875, 1.0875]
  boundary: [open, open]
kernel:
  type: rk1
  z_min: 8
  support_radius: 0.075
materials:
  air: {density: 1.0, sound_speed: 79.94, viscosity: 0.71, specific_heat: 1.0, conductivity: 1.0, expansion: {beta: 1.0, T_ref: 0.5}}
  wall: {density: 1.0, sound_speed: 79.94, specific_heat: 1.0, conductivity: 1.0}
  insulator: {density: 1.0, sound_speed: 79.94, specific_heat: 1.0, conductivity: 0.0}
bodies:
  - name: air
    material: air
    shape: {type: box, lo: [0, 0], hi: [1, 1]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.5}
    temperature: 0.5
  - name: hot
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-0.075, -0.075], hi: [0, 1.075]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.5}
    temperature: 1.0
    hold_temperature: true
  - name: cold
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [1, -0.075], hi: [1.075, 1.075]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.5}
    temperature: 0.0
    hold_temperature: true
  - name: floor
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, -0.075], hi: [1, 0]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.5}
    temperature: 0.5
  - name: lid
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, 1], hi: [1, 1.075]}
    lattice: {type: square, spacing: 0.025, origin: [0, 0], offset: 0.5}
    temperature: 0.5
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -710]}
  body_force: {acceleration: [0, 710], materials: [air]}
  shifting: {}
  buoyancy: {}
  heat_conduction: {mean: harmonic, held: mirrored}
time:
  dt: 1.0
  adaptive: true
  end_time: 1.0
output:
  every_time: 0.1

