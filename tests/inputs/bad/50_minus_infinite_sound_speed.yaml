# Non-finite number: -.inf for the sound speed.
# expect: 50_minus_infinite_sound_speed.yaml:14:18: error: materials.water.sound_speed: expected a finite number, got '-.inf'
# fixed-by: --set materials.water.sound_speed=10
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
    sound_speed: -.inf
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
