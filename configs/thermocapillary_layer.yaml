# Thermocapillary flow in a thin layer (reduced units, 2D): a liquid layer of depth d = 20
# spacings and length 10 d on a no-slip floor between closed end walls, with a free surface on top
# whose surface tension falls linearly along it, sigma = sigma0 + dsigma_dT (T - T_ref) with the
# temperature T = x held fixed on every particle (heat_conduction is listed only so that the
# particles carry a temperature; every particle holds its own). The tension gradient
# tau = dsigma/dx = dsigma_dT = -1e-3 drags the surface towards the cold (high-tension) end; the
# closed ends turn the flow back along the floor. Far from the ends the steady profile is
#   u(y) = (tau d / (4 mu)) (3 (y/d)^2 - 2 y/d)
# (y from the floor): the surface moves at U = tau d / (4 mu) = -2.5e-3 and the flow reverses at
# y = 2d/3. Gravity g = 0.05 keeps the surface flat (the return flow's pressure gradient
# 3 tau / (2 d) tilts it by 3 tau L / (2 d rho g) = 0.3 spacings over the length). Units: length
# in spacings, rho = 1, nu = 2.
# Not yet validated (measured with a scratch harness, the mean u of the particles within 10 of
# x = 100, row by row): the net flux is zero (|flux| < 0.02 U d) and the shear under the surface
# is tau / mu within 3 %, but the profile is 15-35 % of U away from u(y) at t = 600-3000 (the
# return flow peaks at -0.6 U near y = 5.5 instead of -U/3 at d/3) and not steady: the kinetic
# energy still falls slowly at t = 2000 and a burst at t = 2200 kicks a particle two spacings
# out of the surface.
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
  liquid: {density: 1.0, sound_speed: 5.0, viscosity: 2.0, specific_heat: 1.0, conductivity: 1.0}
  wall: {density: 1.0, sound_speed: 5.0, specific_heat: 1.0, conductivity: 1.0}
bodies:
  - name: layer
    material: liquid
    shape: {type: box, lo: [0, 0], hi: [200, 20]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
    temperature: {expression: "x"}
    hold_temperature: true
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
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -0.05]}
  surface: {}
  surface_tension: {sigma: 1.0, dsigma_dT: -1.0e-3, T_ref: 100, materials: [liquid]}
  heat_conduction: {}
time:
  dt: 0.1
  adaptive: true
  end_time: 2000
output:
  every_time: 100
