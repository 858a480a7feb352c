# Taylor-Green vortex at Re = 100, the scene of PySPH's example `pysph.examples.taylor_green`
# (PySPH 1.0b1, Debian python3-pysph), in the same units, for postprocess/pysph_compare.py:
# periodic unit box (L = 1), U = 1, rho0 = 1, nu = U L / Re = 0.01, sound speed c0 = 10 U,
# 50 x 50 particles on a square lattice (first point at dx/2, as PySPH's), no jitter,
# u = -U cos(2 pi x) sin(2 pi y), v = U sin(2 pi x) cos(2 pi y), end time t = 2.
# Exact: velocity decays as exp(-8 pi^2 t / Re) (PySPH's exact_solution, b = -8 pi^2 / Re).
# Kernel support 3 dx, as PySPH's quintic spline with h = dx (its default hdx = 1).
# rheo's options (PySPH runs EDAC with a transport velocity and background pressure c0^2):
#  - RK1 kernel with shifting: measured at 50 x 50, the quintic and RK0 kernels have an L1 speed
#    error of 35-83 % already at t = 0.5 (tensile instability; with or without shifting, with or
#    without a background pressure of 2 or 100), and RK1 without shifting fails (density out of
#    band at t = 0.18);
#  - fixed dt = 0.4 dx / (c0 + U) (2750 steps to t = 2; PySPH takes 0.25 dx / (c0 + U), 4400
#    steps), with the leapfrog density update (effects.continuity.update, the default). Measured
#    here, L1 speed error at t = 2 (1 thread): 0.1 dx/(c0+U) 1.51 %, 0.25 0.91 %, 0.4 0.66 %,
#    0.5 0.79 %, 0.6 fails at step 150 (density 0.49 rho0). (Single runs: at 0.4 the measure
#    moves between 0.72 % and 0.88 % when dt changes by a relative 1e-11 to 5e-11, the
#    rounding of the single-precision kernel factor; with the factor in double 0.65-0.67 %.) The split update of MODEL.md section
#    10 needs 0.1 (1.08 %) and blows up at 0.25 (ARCHITECTURE.md says why);
#  - density diffusion xi = 0.3 h c0 (0.18; the reference scene's 0.3 with h = 3, c = 1 scaled):
#    with the default 0.1 h c0 / 3 the velocity noise grows from t = 1.2 (L1 error 29 % at t = 2).
# Another resolution N: --set bodies.0.lattice.spacing=1/N --set kernel.support_radius=3/N
#   --set time.dt=0.4/(11 N) --set effects.continuity.diffusion=9/N
#   (postprocess/pysph_compare.py --nx N does this).
title: Taylor-Green vortex, Re = 100, PySPH example units (benchmark)
dimension: 2
domain:
  lo: [0, 0]
  hi: [1, 1]
  boundary: [periodic, periodic]
kernel:
  type: rk1
  support_radius: 0.06          # 3 dx
  z_min: 8
materials:
  fluid:
    density: 1.0
    sound_speed: 10.0           # c0 = 10 U
    eos: {type: linear, background_pressure: 0.0}
    viscosity: 0.01             # nu = U L / Re with rho0 = 1
bodies:
  - name: fluid
    material: fluid
    shape: {type: box, lo: [0, 0], hi: [1, 1]}
    lattice: {type: square, spacing: 0.02, offset: 0.5}
    velocity: {preset: taylor_green, amplitude: 1.0}
effects:
  continuity: {diffusion: 0.18}   # 0.3 h c0
  pressure: {}
  viscosity: {}
  shifting: {}
time:
  dt: 7.2727272727273e-4        # 0.4 dx / (c0 + U), 2750 steps
  end_time: 2.0
output:
  every_time: 2.0               # frames at t = 0 and t = 2
  thermo_every: 100
  checkpoint: {at_end: false, every_wall: 0}
