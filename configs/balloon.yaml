# Balloon, the RHEO reference scene (MODEL.md section 12), reduced units: a hex-lattice disc of
# radius 30 at (-10, 40) (number density 1, so m = 1) whose ring r > 27 is a solid skin bonded
# within 1.5 (k_b = 1,
# eps_c = 1, gamma_b = 1), filled with fluid, flying at v = (0.005, -0.04) onto a floor wall; no
# gravity. rheo/solid k = 1, r_c = 1, gamma = 1; quintic, h = 3; shifting; eta = 0.05,
# zeta = 0.05; dt = 0.1, 30000 steps. With --set materials.skin.bond.critical_strain=0.05 the
# balloon pops on impact.
# Without gravity the bounced balloon rises at about 0.022 for the rest of the run: the domain
# reaches y = 130 so that its top (y = 103 at t = 3000) stays inside.
title: Balloon hitting a floor (reduced units)
dimension: 2
domain:
  lo: [-70, -3]
  hi: [70, 130]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  fluid: {density: 1.0, sound_speed: 1.0, eos: linear, viscosity: 0.05}
  skin:
    density: 1.0
    sound_speed: 1.0
    eos: linear
    bond: {stiffness: 1.0, critical_strain: 1.0, damping: 1.0, radius: 1.5}
  floor: {density: 1.0, sound_speed: 1.0, eos: linear}
bodies:
  - name: inside
    material: fluid
    shape: {type: disc, center: [-10, 40], radius: 27}
    lattice: {type: hex, number_density: 1.0, origin: [-40, 10]}
    velocity: [0.005, -0.04]
  - name: skin
    material: skin
    phase: solid
    shape:
      type: disc
      center: [-10, 40]
      radius: 30
      exclude: [{type: disc, center: [-10, 40], radius: 27}]
    lattice: {type: hex, number_density: 1.0, origin: [-40, 10]}
    velocity: [0.005, -0.04]
  - name: floor
    material: floor
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-70, -3], hi: [70, 0]}
    lattice: {type: hex, number_density: 1.0, origin: [-70, -3]}
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  artificial_viscosity: {coefficient: 0.05}
  walls: {}
  surface: {}
  shifting: {}
  bonds: {}
  rheo_solid:
    pairs:
      - {materials: [skin, skin], k: 1.0, cutoff: 1.0, damping: 1.0}
      - {materials: [skin, floor], k: 1.0, cutoff: 1.0, damping: 1.0}
time:
  dt: 0.1
  steps: 30000
output:
  every_steps: 500
