# Wrong type: materials as a list instead of a map.
# expect: 51_materials_as_list.yaml:12:12: error: materials: expected a map of materials by name, got a list
# expect: 51_materials_as_list.yaml:15:15: error: bodies[0].material: unknown material 'water'
# fixed-by: --set 'materials={water: {density: 1000, sound_speed: 10}}'
dimension: 2
domain:
  lo: [0, 0]
  hi: [1, 1]
kernel:
  type: quintic
  support_radius: 0.3
materials: [fluid, water]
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
