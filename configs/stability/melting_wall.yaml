# Stability case: an anchored solid melting against a hot wall into a thin, fast, low-Prandtl
# layer whose viscosity depends on temperature (tests/stability).
# Hard because: configs/gallium_melting.yaml at 21 particles across (Ra = 6e5, Pr = 0.022 at the
# hot wall) with five times the Stefan number (latent_heat 5, Ste = 0.2): the melt appears one
# particle column at a time between the held hot wall and the anchored solid, and in a layer one
# to three particles wide the buoyancy drives it at up to about 100 (Mach 0.05), turning at the
# floor and lid within the layer; the viscosity is Arrhenius (ten times larger at the melting
# point than at the hot wall, 20 times at the cold wall) with a mushy zone (100 times in a
# freezing particle), so the viscous time step bound differs by a factor 20 from particle to
# particle.
# Asserted: no NaN, no lost particle, fluid density ratio within 1 -+ 0.05; every gallium
# temperature within [T_cold, 1] (maximum principle); the solid that is still anchored has not moved; melting
# advances (melted fraction above 0.05, short form; 0.15, long form: measured 0.090 and 0.262).
# Short form: 3000 steps. Long form: 30000 steps.
title: Stability - an anchored solid melting into a thin low-Prandtl layer (reduced units)
dimension: 2
domain:
  lo: [-0.166666667, -0.166666667]
  hi: [1.16666667, 0.880952381]
  boundary: [open, open]
kernel:
  type: rk1
  z_min: 8
  support_radius: 0.142857143
materials:
  gallium: {density: 1.0, sound_speed: 2000, viscosity: {type: arrhenius, eta: 0.0215785937, T_ref: 1.0, activation: 13.8, T_zero: -2.0, mushy_ratio: 100}, specific_heat: 1.0, conductivity: 1.0,
            melt_temperature: 0.0, latent_heat: 5.0, expansion: {beta: 1.0, T_ref: 0.5}}
  wall: {density: 1.0, sound_speed: 2000, specific_heat: 1.0, conductivity: 1.0}
  insulator: {density: 1.0, sound_speed: 2000, specific_heat: 1.0, conductivity: 0.0}
bodies:
  - name: gallium
    material: gallium
    phase: solid
    motion: anchored
    shape: {type: box, lo: [0, 0], hi: [1, 0.714285714]}
    lattice: {type: square, spacing: 0.0476190476, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
  - name: hot
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-0.142857143, -0.142857143], hi: [0, 0.857142857]}
    lattice: {type: square, spacing: 0.0476190476, origin: [0, 0], offset: 0.5}
    temperature: 1.0
    hold_temperature: true
  - name: cold
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [1, -0.142857143], hi: [1.14285714, 0.857142857]}
    lattice: {type: square, spacing: 0.0476190476, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
    hold_temperature: true
  - name: floor
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, -0.142857143], hi: [1, 0]}
    lattice: {type: square, spacing: 0.0476190476, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
  - name: lid
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, 0.714285714], hi: [1, 0.857142857]}
    lattice: {type: square, spacing: 0.0476190476, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
effects:
  continuity: {diffusion: 0.1}
  artificial_viscosity: {coefficient: 0.05}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -35870.4244]}
  body_force: {acceleration: [0, 35870.4244], materials: [gallium]}
  shifting: {}
  buoyancy: {}
  heat_conduction: {mean: harmonic, held: mirrored}
  phase_change: {}
time:
  dt: 1.0
  adaptive: true
  steps: 3000
output:
  every_steps: 1000

