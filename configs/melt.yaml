# The main scene (README quick start): an ice block melting in a 10 C water bath whose floor, a
# slab of ice held at -10 C, freezes the water above it. Temperatures in Celsius; the rest in
# reduced units (bath 1.2 x 1.2, rho0 = c_v = 1, thermal diffusivity 0.01, kinematic viscosity
# 0.02, latent heat 80 in units of c_v x 1 C, as water's 334 kJ/kg over 4.18 kJ/(kg K)): the
# Stefan numbers are water's, 0.125 for the melting block (the bath 10 C above melting) and for
# the freezing floor (10 C below).
# Buoyancy with water's density maximum at 3.98 C (`expansion`: rho/rho0 = 1 - 8e-6 (T - 3.98)^2;
# Boussinesq, only the body force sees it, and a body force takes the fluid's weight off): water
# at 0 C is as light as water at about 8 C, so in this 10 C bath the block's melt water is the
# densest water there. It sinks below the block in a narrow plume and spreads over the floor,
# filling the bath from below with water at 0-4 C; the plume melts the block faster than
# conduction alone (half of it by t = 3, against 40 %). Water at 0-4 C next to the crust is
# lighter than the 4 C water above it, so it overturns there too, and the crust grows more
# slowly than by conduction alone (118 against 152 particles at t = 3).
# g = 1e4 makes the small density differences (1.6e-4 between 0 and 10 C) drive the flow on the
# time scale of the melting: the Rayleigh number of the bath, g (Delta rho/rho0) L^3 / (nu alpha),
# is about 1.4e4 (Prandtl number 2).
# Compare with `--unset effects.buoyancy` (tests/validation/test_ice_water.cpp, MainScene...).
# The block and the floor are `anchored` solids: held where they are while solid (the block as
# if on a holder); water that freezes against them is anchored too, and the block is freed as it
# melts. The bath's walls and lid are held at 10 C (a thermostat). About 40 s on 2 cores;
# colour by `temperature` or `phase` in ParaView. The same bath without the cold floor, at 10 C
# and at 2 C (where the melt water rises): configs/ice_in_water.yaml.
title: Ice melting in a 10 C water bath over a freezing floor (reduced units)
dimension: 2
domain:
  lo: [-0.07, -0.07]
  hi: [1.27, 1.27]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 0.06
materials:
  water: {density: 1.0, sound_speed: 20, viscosity: 0.02, specific_heat: 1.0, conductivity: 0.01,
          melt_temperature: 0.0, latent_heat: 80.0, expansion: {beta2: 8.0e-6, T_ref: 3.98}}
  tank: {density: 1.0, sound_speed: 20, specific_heat: 1.0, conductivity: 0.01}
bodies:
  - name: water
    material: water
    shape: {type: box, lo: [0, 0.06], hi: [1.2, 1.2], exclude: [{type: box, lo: [0.5, 0.76], hi: [0.7, 0.96]}]}
    lattice: {type: square, spacing: 0.02, origin: [0, 0], offset: 0.5}
    temperature: 10
  - name: ice
    material: water
    phase: solid
    motion: anchored
    shape: {type: box, lo: [0.5, 0.76], hi: [0.7, 0.96]}
    lattice: {type: square, spacing: 0.02, origin: [0, 0], offset: 0.5}
    temperature: 0.0
  - name: floor
    material: water
    phase: solid
    motion: anchored
    shape: {type: box, lo: [0, 0], hi: [1.2, 0.06]}
    lattice: {type: square, spacing: 0.02, origin: [0, 0], offset: 0.5}
    temperature: -10
    hold_temperature: true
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
  end_time: 6
output:
  every_time: 0.25
