# Out of range: an initial pressure expression that leaves the density negative somewhere (linear law: below -rho0 c^2 = -1e5).
# expect: 56_pressure_expression_negative_density.yaml:20:28: error: bodies[0].pressure.expression: '-4e5*x' at the particle at (0.25, 0.05): pressure -100000 gives density 0 under the material's equation of state: expected a pressure that leaves the density positive
# fixed-by: --set bodies.0.pressure=-5e4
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
    pressure: {expression: "-4e5*x"}
effects:
  continuity: {}
  pressure: {}

time:
  dt: 0.001
  steps: 10
