# Non-finite number: a NaN in a vector.
# expect: 49_nan_in_vector.yaml:7:11: error: domain.hi[1]: expected a finite number, got '.nan'
# fixed-by: --set domain.hi=[1,1]
dimension: 2
domain:
  lo: [0, 0]
  hi: [1, .nan]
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
effects:
  continuity: {}
  pressure: {}
time:
  dt: 0.001
  steps: 10
