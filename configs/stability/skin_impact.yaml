# Stability case: a drop in a stiff oxide skin thrown at a plate (tests/stability).
# Hard because: the skin (effect oxide_skin, formed at the start) is five times stiffer than the
# drop's own pressure can strain gently (k = 50: the spring bound 0.1 sqrt(m / k) = 0.014 sets
# dt, a tenth of the fluid's), and the impact at 0.2 (Mach 0.05) strains it past its critical
# strain of 5 %: bonds tear all along the flattening bottom within a few steps, each tear
# releasing its spring force at once, while new bonds form against the plate and in the
# surface the tears open.
# Asserted: no NaN, no lost particle, fluid density ratio within 1 -+ 0.1 (Joukowsky v / c = 0.05
# plus the skin's squeeze); kinetic + potential + elastic + skin energy never above its initial
# value plus 1 % (the plate does no work; tearing and viscosity only remove energy); the skin
# tears (bonds broken) but holds most of the drop (at the end at least half of the bonds it
# started with are formed); no formed bond beyond its critical strain after any step; every
# bond between two free particles held alike on both ends (rest length and age bit for bit);
# no particle below the plate.
# Short form: 3000 steps (t = 42: the impact at t = 20 and the rebound). Long form: 30000 steps.
title: Stability - a drop in a stiff oxide skin thrown at a plate (reduced units)
dimension: 2
domain:
  lo: [-40, -4]
  hi: [40, 40]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  melt:
    density: 1.0
    sound_speed: 4.0
    eos: linear
    viscosity: 0.05
  plate:
    density: 1.0
    sound_speed: 4.0
    eos: linear
bodies:
  - name: drop
    material: melt
    shape: {type: disc, center: [0, 14], radius: 10}
    lattice: {type: hex, number_density: 1.0}
    velocity: {expression: ["0", "-0.2"]}
  - name: plate
    material: plate
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-40, -3], hi: [40, 0]}
    lattice: {type: square, spacing: 1.0, origin: [-40, -3], offset: 0.5}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  walls: {}
  surface: {}
  gravity: {acceleration: [0, -1.0e-3]}
  oxide_skin:
    cutoff: 1.5
    depth: 1.5
    formation_time: 0
    stiffness: 50.0
    critical_strain: 0.05
time:
  dt: 0.1
  adaptive: true
  steps: 3000
output:
  every_steps: 100
  bonds_as_lines: true
