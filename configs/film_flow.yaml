# A viscous film flowing down an incline (reduced units, 2D): a layer of depth d = 20 spacings on
# a no-slip floor, periodic along the slope, with a free surface. Gravity has a component
# g_x = 2.5e-5 along the slope and g_y = 0.05 across it. The steady profile is the half
# parabola of Nusselt's film,
#   u(y) = (g_x / nu) (d y - y^2 / 2),   surface speed U = g_x d^2 / (2 nu) = 2.5e-3,
# reached after a few d^2 / nu = 200. The across-slope gravity holds a hydrostatic pressure of
# rho g_y d = 1 at the floor, 2000 times the shear stress rho g_x d: with the plain pressure sum,
# a lattice sheared by the flow turns part of that vertical gradient into a horizontal force, and
# the film runs 50-90 % too fast, oscillating over thousands of time units. `corrected_gradient`
# differentiates the linear hydrostatic pressure exactly and the profile holds within 2 % of U
# (tests/validation, FilmFlow). Units: length in spacings, rho = 1, nu = 2.
title: Viscous film on an incline (reduced units)
dimension: 2
domain:
  lo: [0, -3.5]
  hi: [100, 40]
  boundary: [periodic, open]
kernel:
  type: quintic
  support_radius: 3.0
materials:
  liquid: {density: 1.0, sound_speed: 5.0, viscosity: 2.0}
  wall: {density: 1.0, sound_speed: 5.0}
bodies:
  - name: film
    material: liquid
    shape: {type: box, lo: [0, 0], hi: [100, 20]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
    hydrostatic: true
  - name: floor
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, -3], hi: [100, 0]}
    lattice: {type: square, spacing: 1.0, origin: [0, 0], offset: 0.5}
effects:
  continuity: {}
  pressure: {corrected_gradient: true}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [2.5e-5, -0.05]}
  surface: {}
time:
  dt: 0.1
  adaptive: true
  end_time: 800
output:
  every_time: 100
