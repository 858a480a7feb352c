# An oxidised drop on a plate under gravity (reduced units): a drop of radius 12 set on a plate
# grows an oxide skin (effect oxide_skin: particles within 1.5 spacings of the free surface bond
# to each other and to the plate after a formation time of 5) that holds the drop up, where the
# same drop without it spreads over the plate like a dam break (run it with
# `--set "!effects.oxide_skin" --set output.bonds_as_lines=false`).
# Sizes: hydrostatic pressure at the bottom rho g 2R = 0.024, which a skin tension of about
# P R = 0.3 holds; with a few bonds per spacing across the skin, k = 10 keeps the strain near
# 1 %, well below the critical strain 0.2. Sound speed 2 = 13 sqrt(g 2R) (Mach < 0.1).
# Measured (tests/validation/test_oxide_skin.cpp): see configs/README.md, oxide skins.
title: Oxidised drop on a plate (reduced units)
dimension: 2
domain:
  lo: [-60, -4]
  hi: [60, 40]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  melt:
    density: 1.0
    sound_speed: 2.0
    eos: linear
    viscosity: 0.1
  plate:
    density: 1.0
    sound_speed: 2.0
    eos: linear
bodies:
  - name: drop
    material: melt
    shape: {type: disc, center: [0, 12.6], radius: 12}
    lattice: {type: hex, number_density: 1.0}
  - name: plate
    material: plate
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-60, -3], hi: [60, 0]}
    lattice: {type: square, spacing: 1.0, origin: [-60, -3], offset: 0.5}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  walls: {}
  surface: {}
  gravity: {acceleration: [0, -1.0e-3]}
  oxide_skin:
    cutoff: 1.5
    depth: 1.5
    formation_time: 5.0
    stiffness: 10.0
    critical_strain: 0.2
    damping: 0.5
time:
  dt: 0.1
  adaptive: true
  end_time: 1000
output:
  every_time: 50
  bonds_as_lines: true
