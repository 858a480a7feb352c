# Melting of gallium in a cavity heated from the side (Gau & Viskanta 1986;
# tests/validation/data/gallium_melting.csv gives the geometry, the properties and the data).
# Reduced units: length W = 88.9 mm (the cavity's width; its height H = 63.5 mm = 5/7 W), time
# W^2 / alpha (so the Fourier number Fo = t), temperature (T - T_m) / (T_hot - T_m) with
# T_m = 29.78 C and T_hot = 38 C: the hot wall is at 1, the cold wall and the initial solid at
# (28.3 - 29.78) / 8.22 = -0.18. With rho = c_v = kappa = 1 (alpha = 1):
#   Pr = mu c_p / k = 1.81e-3 x 381.5 / 32 = 0.02158      (viscosity)
#   Ste = c_p (T_hot - T_m) / L = 381.5 x 8.22 / 80160 = 0.03912, latent_heat = 1 / Ste
#   Ra = g beta (T_hot - T_m) H^3 / (nu alpha) = 6.06e5, so g beta = Ra Pr / H^3 = 35873 (beta = 1)
#   tau = Ste Fo: tau = 0.07 is t = 1.789 (about 17 minutes of the experiment).
# The solid is `anchored`: held where it is (the experiment's solid is attached to the container)
# and freed particle by particle as it melts. A body force takes the melt's weight off (the
# reduced pressure of the Boussinesq equations), leaving the buoyancy (T - 1/2) g. The hot wall
# (x < 0) and the cold wall (x > 1) are held at their temperatures on their faces (`held:
# mirrored`); floor and lid conduct nothing. RK1 with shifting as in cavity_convection.yaml.
# Sound speed 2000: the thin melt layer of the first moments (one to three particles wide) flows
# at up to about 150; at 1000 with the artificial viscosity the run fails at t = 0.28 (Mach 0.2 in
# that layer). The artificial viscosity (reconstructed, 0.05) is what keeps the layer stable:
# without it the run failed at t = 0.078 (sound speed 1000) and t = 0.092 (2500), 28 across.
# Measured melted fraction (liquid_mass / (5/7)) against the 2D simulation of Blais & Ilinca
# (2018) for 0.005 <= tau <= 0.07: within 6.3 % at 28 across and 2.3 % at 42 across (this file)
# (tests/validation/test_gallium.cpp, the 42 in label validation_long); fronts at the top,
# centre and bottom over tau = 0.04-0.07 at 42 across 0.51, 0.42, 0.23 W, experiment 0.61, 0.45,
# 0.25 (postprocess/gallium.py plots them). 42 across: 1260 gallium particles, 628 000 steps,
# about 7 minutes on 2 cores.
title: Gallium melting in a cavity heated from the side (Gau & Viskanta 1986), reduced units
dimension: 2
domain:
  lo: [-0.0833333333, -0.0833333333]
  hi: [1.08333333, 0.797619048]
  boundary: [open, open]
kernel:
  type: rk1
  z_min: 8
  support_radius: 0.0714285714
materials:
  gallium: {density: 1.0, sound_speed: 2000, viscosity: 0.0215785937, specific_heat: 1.0, conductivity: 1.0,
            melt_temperature: 0.0, latent_heat: 25.5617951, expansion: {beta: 1.0, T_ref: 0.5}}
  wall: {density: 1.0, sound_speed: 2000, specific_heat: 1.0, conductivity: 1.0}
  insulator: {density: 1.0, sound_speed: 2000, specific_heat: 1.0, conductivity: 0.0}
bodies:
  - name: gallium
    material: gallium
    phase: solid
    motion: anchored
    shape: {type: box, lo: [0, 0], hi: [1, 0.714285714]}
    lattice: {type: square, spacing: 0.0238095238, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
  - name: hot
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [-0.0714285714, -0.0714285714], hi: [0, 0.785714286]}
    lattice: {type: square, spacing: 0.0238095238, origin: [0, 0], offset: 0.5}
    temperature: 1.0
    hold_temperature: true
  - name: cold
    material: wall
    phase: solid
    motion: fixed
    shape: {type: box, lo: [1, -0.0714285714], hi: [1.07142857, 0.785714286]}
    lattice: {type: square, spacing: 0.0238095238, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
    hold_temperature: true
  - name: floor
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, -0.0714285714], hi: [1, 0]}
    lattice: {type: square, spacing: 0.0238095238, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
  - name: lid
    material: insulator
    phase: solid
    motion: fixed
    shape: {type: box, lo: [0, 0.714285714], hi: [1, 0.785714286]}
    lattice: {type: square, spacing: 0.0238095238, origin: [0, 0], offset: 0.5}
    temperature: -0.180048662
effects:
  continuity: {diffusion: 0.1}
  artificial_viscosity: {coefficient: 0.05}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -35870.4244]}
  body_force: {acceleration: [0, 35870.4244], materials: [gallium]}
  shifting: {}
  buoyancy: {}
  heat_conduction: {mean: harmonic, held: mirrored}
  phase_change: {}
time:
  dt: 1.0
  adaptive: true
  end_time: 1.79
output:
  every_time: 0.1

