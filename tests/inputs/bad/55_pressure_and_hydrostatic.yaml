# Contradiction: a body given both an initial pressure field and a hydrostatic profile.
# expect: 55_pressure_and_hydrostatic.yaml:21:15: error: bodies[0].pressure: a body takes either 'pressure' or 'hydrostatic: true', not both
# fixed-by: --set bodies.0.hydrostatic=false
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
    hydrostatic: true
    pressure: {expression: "-1000*y"}
effects:
  continuity: {}
  pressure: {}
  gravity: {acceleration: [0, -9.81]}
time:
  dt: 0.001
  steps: 10
