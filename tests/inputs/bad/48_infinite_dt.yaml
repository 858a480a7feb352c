# Non-finite number: dt is .inf.
# expect: 48_infinite_dt.yaml:24:7: error: time.dt: expected a finite number, got '.inf'
# fixed-by: --set time.dt=0.001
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
effects:
  continuity: {}
  pressure: {}
time:
  dt: .inf
  steps: 10
