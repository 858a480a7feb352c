# An ice block melting in a water bath, with water's density maximum at 3.98 C.
# Temperatures in Celsius; the rest in reduced units (tank 1.2 x 1.2, rho0 = c_v = 1, alpha = 0.05,
# nu = 0.07, latent heat 80 in units of c_v x 1 C, as water's 334 kJ/kg over 4.18 kJ/(kg K), so
# the Stefan number c_v (T_w - 0) / L is water's: 0.125 at T_w = 10 C).
# The density is water's law rho(T) / rho0 = 1 - 8.0e-6 (T - 3.98)^2 (beta2, `expansion`), which
# makes water at 0 C as light as water at about 8 C: melt water sinks in a bath warmer than
# that and rises in one colder than 4 C. The buoyancy acts through a body force on the fluid
# (Boussinesq: only the force sees the density change), `(rho(T)/rho0 - 1) g`; the fluid's weight
# is taken off by a body force (the reduced pressure), and g = 1e4 makes the small density
# differences (3e-4 at most) drive a flow on the time scale of the melting (the velocity scale
# sqrt(g Delta rho/rho0 L) ~ 0.2).
# The ice (0.2 x 0.2, at 0 C) is `anchored`: held where it is (as if on a holder) and freed as it
# melts. The tank's walls are held at the bath temperature (a thermostat). At 10 C (this file)
# the ice is gone by t = 2 and its melt water sinks along the block's sides at about 0.05 (a
# fifth to a half of the fastest speed); in a bath at 2 C
#   --set bodies.0.temperature=2 --set bodies.2.temperature=2
# the ice melts slowly (Ste = 0.025) and the cold water rises (tests/validation/test_ice_water.cpp).
# About 30 s on 2 cores.
title: An ice block melting in water with its density maximum at 3.98 C (reduced units)
dimension: 2
domain:
  lo: [-0.07, -0.07]
  hi: [1.27, 1.27]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 0.06
materials:
  water: {density: 1.0, sound_speed: 20, viscosity: 0.07, specific_heat: 1.0, conductivity: 0.05,
          melt_temperature: 0.0, latent_heat: 80.0, expansion: {beta2: 8.0e-6, T_ref: 3.98}}
  tank: {density: 1.0, sound_speed: 20, specific_heat: 1.0, conductivity: 0.05}
bodies:
  - name: water
    material: water
    shape: {type: box, lo: [0, 0], hi: [1.2, 1.2], exclude: [{type: box, lo: [0.5, 0.5], hi: [0.7, 0.7]}]}
    lattice: {type: square, spacing: 0.02, origin: [0, 0], offset: 0.5}
    temperature: 10
  - name: ice
    material: water
    phase: solid
    motion: anchored
    shape: {type: box, lo: [0.5, 0.5], hi: [0.7, 0.7]}
    lattice: {type: square, spacing: 0.02, origin: [0, 0], offset: 0.5}
    temperature: 0.0
  - name: tank
    material: tank
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-0.06, -0.06], hi: [1.26, 1.26], exclude: [{type: box, lo: [0, 0], hi: [1.2, 1.2]}]}
    lattice: {type: square, spacing: 0.02, origin: [0, 0], offset: 0.5}
    temperature: 10
    hold_temperature: true
effects:
  continuity: {diffusion: 0.1}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -10000]}
  body_force: {acceleration: [0, 10000], materials: [water]}
  shifting: {}
  buoyancy: {}
  heat_conduction: {mean: harmonic}
  phase_change: {}
time:
  dt: 1.0
  adaptive: true
  end_time: 2
output:
  every_time: 0.25

