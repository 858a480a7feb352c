# Three ice blocks dropped into a warm pool. The blocks
# melt while the pool, standing on a floor held at T = -6, freezes from below into a bonded solid
# crust. Same set-up as ice_cubes.yaml except the cold floor (hold_temperature) and a conductivity
# of 0.03 so both fronts are visible within the run; 20000 steps, about 1.5 minutes on 2 cores.
# Watch it in ParaView: colour by temperature, phase or liquid_fraction.
title: Melting ice blocks in a pool that freezes on a cold floor (reduced units)
dimension: 2
domain:
  lo: [-24, -2]
  hi: [24, 120]
  boundary: [periodic, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  water:
    density: 1.0
    sound_speed: 1.0
    eos: linear
    viscosity: 0.05
    specific_heat: 1.0
    conductivity: 0.03
    melt_temperature: 1.0
    latent_heat: 1.0
    bond: {stiffness: 1.0, critical_strain: 1.0, damping: 1.0, radius: 1.5}
  floor:
    density: 1.0
    sound_speed: 1.0
    eos: linear
    specific_heat: 1.0
    conductivity: 0.03
    melt_temperature: 1.0
bodies:
  - name: pool
    material: water
    shape: {type: box, lo: [-24, 1], hi: [24, 30]}
    lattice: {type: square, spacing: 1.0}
    temperature: 7.0
    hydrostatic: true
  - name: floor
    material: floor
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-24, -2], hi: [24, 1]}
    lattice: {type: square, spacing: 1.0}
    temperature: -6.0
    hold_temperature: true
  - name: cube1
    material: water
    phase: solid
    shape: {type: box, lo: [-15, 70], hi: [-5, 80]}
    lattice: {type: square, spacing: 1.0}
    temperature: 0.0
    velocity: [0, -0.02]
  - name: cube2
    material: water
    phase: solid
    shape: {type: box, lo: [-5, 80], hi: [5, 90]}
    lattice: {type: square, spacing: 1.0}
    temperature: 0.0
    velocity: [0, -0.02]
  - name: cube3
    material: water
    phase: solid
    shape: {type: box, lo: [5, 90], hi: [15, 100]}
    lattice: {type: square, spacing: 1.0}
    temperature: 0.0
    velocity: [0, -0.02]
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  artificial_viscosity: {coefficient: 0.05}
  walls: {}
  surface: {}
  shifting: {}
  gravity: {acceleration: [0, -5.0e-4]}
  heat_conduction: {}
  phase_change: {}
  bonds: {}
  rheo_solid:
    pairs:
      - {materials: [water, water], k: 1.0, cutoff: 1.0, damping: 1.0}
      - {materials: [water, floor], k: 1.0, cutoff: 1.0, damping: 1.0}
time:
  dt: 0.1
  steps: 20000
output:
  every_steps: 500
  bonds_as_lines: true
