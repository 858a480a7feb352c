# Stability case: a power-law fluid with a high viscosity contrast (tests/stability).
# Hard because: a shear-thinning column (eta0 = 2 below shear rate 1e-4, then K gd^(n-1) with
# n = 0.3, continuous at gd0) collapses next to a water column of eta = 0.002: 1000 times less
# viscous. Where the paste is at rest its viscosity is eta0 and the viscous bound is 40 times
# below the water's CFL bound; where it shears it thins by two orders of magnitude, so the
# viscosity of neighbouring particles jumps by up to 1000 across the interface and changes by
# orders of magnitude from step to step.
# Asserted: no NaN, no lost particle, density ratio within 1 -+ 0.39 (Joukowsky at the
# Ritter dam-break front speed 2 sqrt(g H) = 0.358, plus g H / c^2), kinetic + potential + elastic energy
# never above its initial value plus 1 % (viscosity only dissipates; fixed walls do no work);
# every particle's viscosity lies between the law's limits (eta(gd_max) <= eta <= eta0 for the
# paste, 0.002 for the water); the contrast really occurs (max eta / min eta >= 100) and the
# paste really thins (some paste particle below eta0 / 10).
# Short form: 2000 steps. Long form: 20000 steps.
title: Stability - power-law fluid next to water (reduced units)
dimension: 2
domain:
  lo: [-3, -3]
  hi: [43, 60]
  boundary: [wall, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  paste:
    density: 1.0
    sound_speed: 1.0
    eos: linear
    viscosity: {type: power_law, eta0: 2.0, shear_rate0: 1.0e-4, K: 0.0031697, n: 0.3}
  water: {density: 1.0, sound_speed: 1.0, eos: linear, viscosity: 0.002}
  wall: {density: 1.0, sound_speed: 1.0, eos: linear}
bodies:
  - name: paste
    material: paste
    shape: {type: box, lo: [0, 0], hi: [10, 16]}
    lattice: {type: square, spacing: 1.0}
  - name: water
    material: water
    shape: {type: box, lo: [10, 0], hi: [20, 16]}
    lattice: {type: square, spacing: 1.0}
  - name: tank
    material: wall
    phase: solid
    motion: fixed
    shape:
      type: box
      lo: [-3, -3]
      hi: [43, 25]
      exclude: [{type: box, lo: [0, 0], hi: [40, 26]}]
    lattice: {type: square, spacing: 1.0}
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  artificial_viscosity: {coefficient: 0.05}
  walls: {}
  gravity: {acceleration: [0, -2.0e-3]}
time:
  dt: 0.1
  adaptive: true
  steps: 2000
output:
  every_steps: 100
