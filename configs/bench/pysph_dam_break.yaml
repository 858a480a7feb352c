# 2D dam break of PySPH's example `pysph.examples.dam_break_2d` (PySPH 1.0b1, Debian
# python3-pysph; its default WCSPH scheme), the same geometry and particles, for
# postprocess/pysph_compare.py. PySPH's coordinates minus dx/2 on both axes, so that the wall
# faces are x = 0 and y = 0 here (PySPH puts its innermost wall particles at 0):
#  - fluid column: 34 x 67 particles (2278, PySPH's count) on PySPH's lattice (get_2d_block
#    spaces 34 points over 1 m: 1/33 m), first row and column one wall dx from the innermost
#    wall particles, mass 0.9 kg/m each (PySPH's m = dx^2 rho0): 34/33 m wide, 67/33 m high
#    from the wall faces;
#  - tank: 4 layers of fixed wall particles on the same lattice (PySPH's num_layers = 4), floor
#    and two side walls 4.11 m high, inner faces at x = 0 and x = 3.99 m (1660 particles);
#  - water: rho0 = 1000, Tait EoS gamma = 7 (tait_water), c0 = 10 sqrt(2 g 2) = 62.64 m/s,
#    inviscid (PySPH's nu = 0), Monaghan artificial viscosity alpha = 0.1 on fluid pairs (PySPH
#    also applies it to fluid-wall pairs; here that wall friction put the front 12 % behind the
#    numerical references, against PySPH's 3.7 %, and without it the front is 2.7 % off: the
#    error is measured against the references of tests/validation/data/dam_break_front.csv for
#    T in [0.5, 2.7]), gravity 9.81.
# End time 0.7 s (T = t sqrt(2 g / L) = 3.05, the end of the Koshizuka & Oka data), not PySPH's
# tf = 2.5 s: PySPH 1.0b1's run of that (2 OpenMP threads, once here) lost its step after the
# surge hit the right wall (adaptive dt from 1.8e-4 s to 1e-5 s at t = 0.8-1.0 s) and died with
# a segmentation fault at t = 1.01 s. This scene runs to 2.5 s with `numerics: {lost: remove}`:
# the jet that climbs the right wall overtops its 4.11 m at t = 1.15 s and 30 particles leave
# the domain (without it, that ends the run as a numerical failure, at any step size).
# Kernel: rheo's quintic spline with support 3 dx (PySPH: WendlandQuintic C2, support
# 2h = 2.6 dx). Adaptive step, CFL 1.0 on hh = dx: dt = dx / (c0 + v_max), 2.6 times PySPH's
# (adaptive, CFL 0.3 on h = 1.3 dx, 0.39 dx / c0). Measured on this scene, to t = 0.7 s
# (front error against the numerical references for T in [0.5, 2.7]; largest density error):
# CFL 0.4 2.65 % (3924 steps; 4.0 %), 1.0 2.66 % (1570; 1.6 %), 1.4 2.67 %, 2.0 2.69 % (785;
# 0.9 %), and from 2.5 the run is no longer stable (the force bound takes over, the front 4.9 %
# off): the acoustic limit of this kernel with the kick-drift-kick update is about 2 dx / c0, and
# 1.0 keeps half of it in hand. Spacings 1.5 times these: 3.11 % at 0.4, 3.14 % at 1.0, 3.18 % at
# 2.0. To 2.5 s (lost particles removed) CFL 1.0 and 0.4 give the same kinetic energy within 2.4 %
# at t = 0.3-2.45 s. (With the split density update of MODEL.md section 10, continuity.update:
# split, CFL 0.3 gave 25.6 %, and before the leapfrog update the quintic was unstable from CFL
# 0.25.) The largest step is set high so that the CFL bound decides.
# Only PySPH's default dx = 0.03 is mirrored: the example computes its particle mass and h
# from the module's dx, so its --dx option changes the lattice but not m and h.
title: Dam break, PySPH dam_break_2d geometry (benchmark)
dimension: 2
domain:
  lo: [-0.1201, -0.1201]
  hi: [4.1101, 12.0]
  boundary: [wall, open]
kernel:
  type: quintic
  support_radius: 0.09           # 3 dx
materials:
  water:
    density: 1000.0
    sound_speed: 62.64
    eos: tait_water
  wall:
    density: 1000.0
    sound_speed: 62.64
    eos: tait_water
bodies:
  - name: column
    material: water
    shape: {type: box, lo: [0, 0], hi: [1.0303, 2.0303]}
    lattice: {type: square, spacing: 0.030303030303, origin: [-0.00015, -0.00015], offset: 0.5}
    mass: 0.9
    hydrostatic: true
  - name: tank
    material: wall
    phase: solid
    motion: fixed
    shape:
      type: box
      lo: [-0.12, -0.12]
      hi: [4.11, 4.11]
      exclude: [{type: box, lo: [0, 0], hi: [3.99, 4.2]}]
    lattice: {type: square, spacing: 0.03, offset: 0.5, origin: [-0.12, -0.12]}
effects:
  continuity: {}
  pressure: {cfl: 1.0}
  artificial_viscosity: {coefficient: 0.1, reconstruct: false}
  walls: {}
  gravity: {acceleration: [0, -9.81]}
time:
  dt: 1.0e-3                     # s, the largest step; the CFL bound decides
  adaptive: true
  end_time: 0.7                # s
output:
  every_time: 0.01
  thermo_every: 100
  # 71 frames in 0.7 s of a small scene: LZ4 writes them in half zlib's time (a third of the
  # loop went to frames at 1.5 times the spacing with zlib), for 40 % more bytes.
  compression: lz4
  checkpoint: {at_end: false, every_wall: 0}
numerics:
  # The large step moves particles far between builds: with the default skin (0.15 of the
  # support) the lists were rebuilt every 3.9 steps, with 0.3 every 7.3, the loop 7 % shorter at
  # 1.5 times the spacing (2 threads). The skin changes which candidates are kept, not the
  # pairs or their order: the frames are the same bytes.
  neighbor_skin: 0.3
