# Wrong shape: an initial pressure given as a map without 'expression'.
# expect: 57_pressure_map_without_expression.yaml:21:15: error: bodies[0].pressure.expression: missing required key
# expect: 57_pressure_map_without_expression.yaml:21:16: error: bodies[0].pressure.value: unknown key
# fixed-by: --set bodies.0.pressure=10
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
    pressure: {value: 10}
effects:
  continuity: {}
  pressure: {}

time:
  dt: 0.001
  steps: 10
