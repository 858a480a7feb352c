# Not finite: a velocity expression that divides by zero at some particle.
# expect: 52_velocity_expression_not_finite.yaml:20:29: error: bodies[0].velocity.expression[0]: '1/(x-x)' is inf at the particle at (0.05, 0.05): expected a finite value at every particle
# fixed-by: --set bodies.0.velocity=[0,0]
dimension: 2
domain:
  lo: [0, 0]
  hi: [1, 1]
kernel:
  type: quintic
  support_radius: 0.3
materials:
  water:
    density: 1000
    sound_speed: 10
bodies:
  - name: block
    material: water
    shape: {type: box, lo: [0, 0], hi: [0.5, 0.5]}
    lattice: {type: square, spacing: 0.1}
    velocity: {expression: ["1/(x-x)", "0"]}
effects:
  continuity: {}
  pressure: {}
time:
  dt: 0.001
  steps: 10
