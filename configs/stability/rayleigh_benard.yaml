# Stability case: Rayleigh-Benard convection at Ra = 1e6 with a Boussinesq force of +-50 % of
# gravity (tests/stability).
# Hard because: a closed box of fluid (30 x 30 particles, L = 30, alpha = 1, Pr = 0.71, beta Delta T = 1,
# g = 26.3) is heated from below
# (floor held at T = 1) and cooled from above (lid at T = 0): the layer is unstable far beyond
# the onset (Ra_c = 1708), thin thermal boundary layers break into plumes that cross the box at
# about sqrt(g beta Delta T L) = 28 (crossing in about a time unit) within 3000 steps, and the walls' hydrostatic
# correction must follow each fluid neighbour's buoyancy (warm fluid weighs half, cold 1.5 times
# its rest weight).
# Asserted: no NaN, no lost particle, fluid density ratio within 1 -+ 0.05 (hydrostatic head
# g L / c^2 = 0.01 plus the plumes' Mach number 0.1 squared, doubled); every temperature within
# [0, 1] (conduction and held walls keep the maximum principle); convection starts (the
# largest speed exceeds 0.1 sqrt(g beta Delta T L)) and carries heat (the fluid's mean
# temperature stays within [0.25, 0.75]).
# Short form: 3000 steps. Long form: 30000 steps.
title: Stability - Rayleigh-Benard convection at Ra = 1e6 (reduced units)
dimension: 2
domain:
  lo: [-3.5, -3.5]
  hi: [33.5, 33.5]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3
materials:
  fluid: {density: 1.0, sound_speed: 280.872, viscosity: 0.71, specific_heat: 1.0, conductivity: 1.0, expansion: {beta: 1.0, T_ref: 0.5}}
  wall: {density: 1.0, sound_speed: 280.872, specific_heat: 1.0, conductivity: 1.0}
  insulator: {density: 1.0, sound_speed: 280.872, specific_heat: 1.0, conductivity: 0.0}
bodies:
  - name: fluid
    material: fluid
    shape: {type: box, lo: [0.5, 0.5], hi: [29.5, 29.5]}
    lattice: {type: square, spacing: 1, origin: [0, 0], offset: 0}
    temperature: {expression: '1 - y / 30 + 0.05 * sin(2 * pi * x / 30) * sin(pi * y / 30)'}
  - name: floor
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-2.5, -2.5], hi: [32.5, 0.5]}
    lattice: {type: square, spacing: 1, origin: [0, 0], offset: 0}
    temperature: 1.0
    hold_temperature: true
  - name: lid
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-2.5, 29.5], hi: [32.5, 32.5]}
    lattice: {type: square, spacing: 1, origin: [0, 0], offset: 0}
    temperature: 0.0
    hold_temperature: true
  - name: sides
    material: insulator
    phase: solid
    motion: fixed
    shape:
      type: box
      lo: [-2.5, 0.5]
      hi: [32.5, 29.5]
      exclude: [{type: box, lo: [0.5, 0], hi: [29.5, 30]}]
    lattice: {type: square, spacing: 1, origin: [0, 0], offset: 0}
    temperature: 0.5
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -26.2963]}
  buoyancy: {}
  heat_conduction: {mean: harmonic}
time:
  dt: 1.0
  adaptive: true
  steps: 3000
output:
  every_steps: 300
