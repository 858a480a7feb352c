# A 3D melt: an ice block melting in a water bath at 10 C, with water's density maximum at
# 3.98 C (the 3D form of ice_in_water.yaml, whose header gives the units and the density law).
# The tank is 1.2 on a side (42 particles across, three wall layers held at 10 C), the ice a
# 12-particle cube (0.34 on a side) at 0 C, anchored at the centre; 110 592 particles. The cold
# melt water sinks from the block.
# 7054 steps, 1541 s wall on 2 cores (shared with another run for most of it); 95 % of the ice
# (1648 of 1728 particles) melted by t = 2.5. A slice through the centre (the particle layer at z = 20.5 spacings):
#   /usr/bin/python3 postprocess/plot_frame.py OUTDIR --slice-z 0.586 --vmin 0 --vmax 10 -o FILE.png
title: An ice block melting in a 10 C water bath, 3D (reduced units, temperatures in Celsius)
dimension: 3
domain:
  lo: [-0.1, -0.1, -0.1]
  hi: [1.3, 1.3, 1.3]
  boundary: [open, open, open]
kernel:
  type: quintic
  support_radius: 0.0857142857
materials:
  water: {density: 1.0, sound_speed: 20, viscosity: 0.07, specific_heat: 1.0, conductivity: 0.05,
          melt_temperature: 0.0, latent_heat: 80.0, expansion: {beta2: 8.0e-6, T_ref: 3.98}}
  tank: {density: 1.0, sound_speed: 20, specific_heat: 1.0, conductivity: 0.05}
bodies:
  - name: water
    material: water
    shape: {type: box, lo: [0, 0, 0], hi: [1.2, 1.2, 1.2], exclude: [{type: box, lo: [0.428571429, 0.428571429, 0.428571429], hi: [0.771428571, 0.771428571, 0.771428571]}]}
    lattice: {type: cubic, spacing: 0.0285714286, origin: [0, 0, 0], offset: 0.5}
    temperature: 10
  - name: ice
    material: water
    phase: solid
    motion: anchored
    shape: {type: box, lo: [0.428571429, 0.428571429, 0.428571429], hi: [0.771428571, 0.771428571, 0.771428571]}
    lattice: {type: cubic, spacing: 0.0285714286, origin: [0, 0, 0], offset: 0.5}
    temperature: 0.0
  - name: tank
    material: tank
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-0.0857142857, -0.0857142857, -0.0857142857], hi: [1.28571429, 1.28571429, 1.28571429], exclude: [{type: box, lo: [0, 0, 0], hi: [1.2, 1.2, 1.2]}]}
    lattice: {type: cubic, spacing: 0.0285714286, origin: [0, 0, 0], offset: 0.5}
    temperature: 10
    hold_temperature: true
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -10000, 0]}
  body_force: {acceleration: [0, 10000, 0], materials: [water]}
  shifting: {}
  buoyancy: {}
  heat_conduction: {mean: harmonic}
  phase_change: {}
time:
  dt: 1.0
  adaptive: true
  end_time: 2.5
output:
  every_time: 0.25

