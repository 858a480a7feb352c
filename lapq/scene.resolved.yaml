# /work/main/configs/laplace_drop.yaml with every default filled in and every --set applied
# rheo 0.1.0 (commit bdc4710e486b, GNU 12.2.0, Release; heat and solids, OpenMP 4.5, no MPI, no sanitizers)
dimension: 2
title: Laplace pressure of a static drop (reduced units)
domain:
  lo: [-40, -40]
  hi: [40, 40]
  boundary: [open, open]
kernel:
  type: quintic
  support_radius: 3
  z_min: 0
materials:
  liquid:
    density: 1
    sound_speed: 2
    eos:
      type: linear
      background_pressure: 0
    viscosity: 2
    specific_heat: 1
    conductivity: 0
    melt_temperature: 0
    latent_heat: 0
effects:
  continuity:
    diffusion: auto
    form: fluctuation
    update: leapfrog
  pressure:
    cfl: 0.25
  viscosity:
    c_visc: 0.125
  surface:
    divr_threshold: 1.5
    splash_coordination: 4
  surface_tension:
    sigma: 1
    dsigma_dT: 0
    T_ref: 0
    materials: []
    c_st: 0.25
bodies:
  - name: drop
    material: liquid
    phase: fluid
    motion: free
    shape:
      type: disc
      center: [0, 0]
      radius: 20
    lattice:
      type: square
      spacing: 1
      offset: 0.5
      jitter: 0
      seed: 1
    allow_overlap: false
    velocity: [0, 0]
    hydrostatic: false
time:
  dt: 0.10000000000000001
  adaptive: true
  end_time: 600
  c_force: 0.25
  dt_min: 9.9999999999999995e-08
output:
  every_steps: 500
  thermo_every: 10
  log_every: -1
  fields: [velocity, density, pressure, phase, material, id]
  bonds_as_lines: false
  vtu_pieces: one
  formats: [vtu]
  checkpoint:
    every_time: -1
    every_wall: 600
    keep: 2
    at_end: true
numerics:
  reorder_every: 20
  neighbor_skin: 0.14999999999999999
  check_every: 1
  density_low: 0.5
  density_high: 2
  max_speed: -1
  lost: error
  bulk_fast_path: true
  rebalance_tolerance: 0.050000000000000003
