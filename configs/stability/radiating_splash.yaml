# Stability case: a hot melt splashing while it radiates and convects its heat away (tests/stability).
# Hard because: a 20 x 20 column at T = 10 is thrown at u0 = 0.15 c against the right wall of a
# cold tank (T = 1, conducting) and breaks into a plunging jet and spray, while its free
# surface radiates to surroundings at T_inf = 1 with emissivity 1 (sigma = 0.01: the radiative
# stiffness 4 sigma T^3 = 40 at the start) and convects (h = 0.5). The radiation bound
# (c_surface m c_v / (A (h + 4 eps sigma T^3))) sets dt at the start, not the acoustic one; once
# the surface has cooled, the flow keeps bringing particles at T = 10 from the inside to the
# surface, and splash particles carry the area of a circle of their volume, at a dt (0.1) 40 times
# what explicit radiation from them would allow (the exchange is linearly implicit).
# Asserted: no NaN, no lost particle, density ratio within 1 -+ 0.47 (as the dam-break impact);
# every temperature stays within [T_inf, T0] (explicit radiation overshooting below the
# surroundings, or conduction above the hottest particle, would break it); thermal energy +
# heat_out - heat_in constant to 1e-10 relative; the melt loses more than 10 % of its heat above
# T_inf; the radiation bound is the active one at the first step.
# Short form: 3000 steps. Long form: 30000 steps.
title: Stability - radiating, splashing melt (reduced units)
dimension: 2
domain:
  lo: [-3, -3]
  hi: [63, 120]
  boundary: [wall, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  melt: {density: 1.0, sound_speed: 1.0, eos: linear, viscosity: 0.02, specific_heat: 1.0, conductivity: 0.05}
  wall: {density: 1.0, sound_speed: 1.0, eos: linear, specific_heat: 1.0, conductivity: 0.05}
bodies:
  - name: column
    material: melt
    shape: {type: box, lo: [0, 0], hi: [20, 20]}
    lattice: {type: square, spacing: 1.0}
    velocity: [0.15, 0]
    temperature: 10.0
  - name: tank
    material: wall
    phase: solid
    motion: fixed
    shape:
      type: box
      lo: [-3, -3]
      hi: [63, 40]
      exclude: [{type: box, lo: [0, 0], hi: [60, 41]}]
    lattice: {type: square, spacing: 1.0}
    temperature: 1.0
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  artificial_viscosity: {coefficient: 0.1}
  walls: {}
  gravity: {acceleration: [0, -2.0e-3]}
  surface: {}
  heat_conduction: {}
  surface_heat: {materials: [melt], h: 0.5, T_inf: 1.0, emissivity: 1.0, sigma: 0.01}
time:
  dt: 0.1
  adaptive: true
  steps: 3000
output:
  every_steps: 100
