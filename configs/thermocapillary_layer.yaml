# Thermocapillary flow in a thin layer (reduced units, 2D): a liquid layer of depth d = 20
# spacings and length 10 d on a no-slip floor between closed end walls, with a free surface on top
# whose surface tension falls linearly along it, sigma = sigma0 + dsigma_dT (T - T_ref). The walls
# hold T = x and the liquid conducts, so its temperature stays T = x (the Peclet number U d / kappa
# is 0.025; the Marangoni number tau d^2 / (mu kappa) 0.1, far below any instability). The
# tension gradient tau = dsigma/dx = dsigma_dT = -1e-3 drags the surface towards the cold
# (high-tension) end; the closed ends turn the flow back along the floor. Far from the ends the
# steady profile is
#   u(y) = (tau d / (4 mu)) (3 (y/d)^2 - 2 y/d)
# (y from the floor): the surface moves at U = tau d / (4 mu) = -2.5e-3 and the flow reverses at
# y = 2d/3. Gravity g = 0.05 keeps the surface flat (the return flow's pressure gradient
# 3 tau / (2 d) tilts it by 3 tau L / (2 d rho g) = 0.3 spacings over the length).
# Numerical choices: `corrected_gradient` (the hydrostatic pressure at the floor is 1000 times
# the surface shear stress; with the plain pressure sum the sheared lattice turns part of its
# gradient into a horizontal force and the profile is 20-30 % of U off, see configs/README.md);
# sound speed 10 (the hydrostatic density stratification g d / c^2 is 1 %; at c = 5 the rows'
# mean speeds are a further 1 % of U off); sigma0 = 0.2 (only tau drives the flow; a larger sigma0
# pulls harder at the menisci on the end walls); a hydrostatic start.
# Measured (tests/validation, ThermocapillaryLayer): the row-mean u within half a depth of the
# middle, averaged over t in [600, 1200], is within 2.1 % of U of u(y) on every row.
# Units: length in spacings, rho = 1, nu = 2.
title: Thermocapillary flow in a thin layer (reduced units)
dimension: 2
domain:
  lo: [-3.5, -3.5]
  hi: [203.5, 40]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  liquid: {density: 1.0, sound_speed: 10.0, viscosity: 2.0, specific_heat: 1.0, conductivity: 2.0}
  wall: {density: 1.0, sound_speed: 10.0, specific_heat: 1.0, conductivity: 1.0}
bodies:
  - name: layer
    material: liquid
    shape: {type: box, lo: [0, 0], hi: [200, 20]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
    temperature: {expression: "x"}
    hydrostatic: true
  - name: floor
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-3, -3], hi: [203, 0]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
    temperature: {expression: "x"}
    hold_temperature: true
  - name: left
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-3, 0], hi: [0, 30]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
    temperature: {expression: "x"}
    hold_temperature: true
  - name: right
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [200, 0], hi: [203, 30]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
    temperature: {expression: "x"}
    hold_temperature: true
effects:
  continuity: {}
  pressure: {corrected_gradient: true}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -0.05]}
  surface: {}
  surface_tension: {sigma: 0.2, dsigma_dT: -1.0e-3, T_ref: 100, materials: [liquid]}
  heat_conduction: {}
time:
  dt: 0.1
  adaptive: true
  end_time: 1200
output:
  every_time: 100
