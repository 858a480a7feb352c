# Wrong type: continuity.diffusion is neither auto nor a number.
# expect: 54_diffusion_not_a_number.yaml:21:27: error: effects.continuity.diffusion: expected auto (0.1 h c / 3 per material) or a number >= 0, got 'lots'
# fixed-by: --set effects.continuity.diffusion=auto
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
  continuity: {diffusion: lots}
  pressure: {}
time:
  dt: 0.001
  steps: 10
