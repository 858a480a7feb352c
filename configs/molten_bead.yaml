# A molten bead (reduced units): a bonded solid bar (16 x 8) at T = 0.9 on a warm plate (held
# at T = 1.2), heated through its volume until it melts (at t = 100); surface tension pulls the
# melt into a round bead instead of letting it slump flat as in melt_bar.yaml. Compare with
# `--set '!effects.surface_tension'`. Measured over t = 1000-2000: the bead's top between 12.6
# and 14.7 and its width between 11.2 and 13.9 (it still rocks; a disc of its area is 12.8
# across); without tension the melt lies 4.9-5.7 high and spreads to 27.9.
# Sizes: sigma = 0.05 and gravity 5e-5 give a Bond number rho g L^2 / sigma = 0.064 on the bar's
# height L = 8: tension wins over gravity. The Ohnesorge number
# mu / sqrt(rho sigma R) = 0.05 / sqrt(0.05 x 6) = 0.09 is below 0.1, so the scene has the
# reconstructed artificial viscosity with coefficient 1 (configs/README.md, surface tension).
# The bar melts everywhere at about the same time (a square drop of melt), so `shifting` keeps
# its particles ordered while it rounds (the square drop of the surface-tension validation
# needs it too). Heating only the free surface (`surface_only`, as melt_bar.yaml) melts a film
# one or two particles thick over the solid core first, which surface tension does not yet
# handle: a particle was thrown out of the domain at t = 355.
# kappa = 0.1, c_v = 1, T_m = 1, L = 0.1 (as melt_bar.yaml); heating 0.002 per unit mass.
title: A molten bead (reduced units)
dimension: 2
domain:
  lo: [-40, -3]
  hi: [40, 40]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  metal:
    density: 1.0
    sound_speed: 1.0
    eos: linear
    viscosity: 0.05
    specific_heat: 1.0
    conductivity: 0.1
    melt_temperature: 1.0
    latent_heat: 0.1
    bond: {stiffness: 1.0, critical_strain: 1.0, damping: 1.0, radius: 1.5}
  plate:
    density: 1.0
    sound_speed: 1.0
    eos: linear
    specific_heat: 1.0
    conductivity: 0.1
bodies:
  - name: bar
    material: metal
    phase: solid
    shape: {type: box, lo: [-8, 0], hi: [8, 8]}
    lattice: {type: square, spacing: 1.0}
    temperature: 0.9
  - name: plate
    material: plate
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-40, -3], hi: [40, 0]}
    lattice: {type: square, spacing: 1.0}
    temperature: 1.2
    hold_temperature: true
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  artificial_viscosity: {coefficient: 1.0}
  walls: {}
  surface: {}
  shifting: {}
  surface_tension: {sigma: 0.05, materials: [metal]}
  gravity: {acceleration: [0, -5.0e-5]}
  heat_conduction: {}
  phase_change: {}
  heating: {rate: 0.002, materials: [metal]}
  bonds: {}
  rheo_solid:
    pairs:
      - {materials: [metal, metal], k: 1.0, cutoff: 1.0, damping: 1.0}
      - {materials: [metal, plate], k: 1.0, cutoff: 1.0, damping: 1.0}
time:
  dt: 0.1
  adaptive: true
  end_time: 2000
output:
  every_time: 100
