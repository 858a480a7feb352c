# Not finite: a temperature expression that takes the log of a negative number.
# expect: 53_temperature_expression_not_finite.yaml:21:31: error: bodies[0].temperature.expression: 'log(-1-x)' is NaN at the particle at (0.05, 0.05): expected a finite value at every particle
# fixed-by: --set bodies.0.temperature=1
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
    conductivity: 1
bodies:
  - name: block
    material: water
    shape: {type: box, lo: [0, 0], hi: [0.5, 0.5]}
    lattice: {type: square, spacing: 0.1}
    temperature: {expression: "log(-1-x)"}
effects:
  continuity: {}
  pressure: {}
  heat_conduction: {}
time:
  dt: 0.001
  steps: 10
