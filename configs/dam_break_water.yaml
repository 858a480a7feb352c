# Dam break of water in SI units, the Koshizuka & Oka (1996) geometry of VALIDATION.md:
# a column L = 0.146 m wide and 2L high against the left wall of a tank 4L long.
# Resolution L/40 (3200 fluid particles); runs in well under a minute on 2 cores.
# Sound speed 20 m/s, 10 x sqrt(g 2L) = 1.7 m/s and about 6 x the shallow-water front speed
# 2 sqrt(g 2L) = 3.4 m/s, the largest speed the flow can reach.
# Physical settings only: water's density and molecular viscosity (1e-3 Pa s), gravity; no
# artificial viscosity. Numerical choices: the sound speed above (the weakly compressible model's
# Mach number stays under 0.1: density errors under 1 %); density by continuity with the
# solver's default delta-SPH diffusion (it removes pressure noise, not momentum); adaptive dt
# (the CFL bound decides). The surge front follows the numerical solutions of the same ideal
# problem (Koshizuka & Oka's MPS computation and an SPH solution after Violeau 2012,
# tests/validation/data/dam_break_front.csv): within 1.6 % of their mean for T in [0.5, 2.7] at
# this resolution, 2.8 % at L/20, 2.5 % at L/80 (tests/validation, DamBreakFront; the front is
# the leading particle's centre plus half a spacing, the edge of the volume it stands for). The
# experiment lags all of them by 10-19 % (gate removal, bed friction, 3D effects), which a 2D
# laminar model does not represent.
# Compare with: postprocess/dam_break_front.py OUTDIR (front Z = x/L against T = t sqrt(2g/L)).
title: Dam break, water, Koshizuka & Oka geometry (SI)
dimension: 2
domain:
  lo: [-0.011, -0.011]
  hi: [0.595, 0.7]
  boundary: [wall, open]
kernel:
  type: quintic
  support_radius: 0.01095      # 3 dx
materials:
  water:
    density: 1000.0            # kg/m^3
    sound_speed: 20.0          # m/s
    eos: linear
    viscosity: 1.0e-3          # Pa s
  wall:
    density: 1000.0
    sound_speed: 20.0
    eos: linear
bodies:
  - name: column
    material: water
    shape: {type: box, lo: [0, 0], hi: [0.146, 0.292]}
    lattice: {type: square, spacing: 0.00365}
    hydrostatic: true
  - name: tank
    material: wall
    phase: solid
    motion: fixed
    shape:
      type: box
      lo: [-0.01095, -0.01095]
      hi: [0.59495, 0.40]
      exclude: [{type: box, lo: [0, 0], hi: [0.584, 0.5]}]
    lattice: {type: square, spacing: 0.00365, origin: [-0.01095, -0.01095]}
effects:
  continuity: {}
  pressure: {}
  viscosity: {}
  walls: {}
  gravity: {acceleration: [0, -9.81]}
time:
  dt: 1.0e-4                   # s, the largest step; the CFL bound decides
  adaptive: true
  end_time: 0.26               # s, T = t sqrt(2g/L) = 3.0
output:
  every_time: 0.01             # s: 23 frames before T = 2.7
