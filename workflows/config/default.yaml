# Default sweep: the README's main job (a few minutes on 2 cores).
# Scaled down from the impact paper: 300 particles instead of 31,470, a 2.5x larger
# time step (5e-8 s, a third of the tangential contact limit of the smallest
# spheres: docs/scenes/impact.md "Time step"), until at rest (at most 20 ms),
# v0 chosen so that the points lie in the seed's I_CS range.
results: results
engine:
  mpi_ranks: 1
  timeout_s: 900
  # only the report's three pictures a scene are rendered (`agglo picture RUN` renders any other)
  pictures: false
scenes:
  impact:
    agglomerate:
      n: 300
      d_min: 6.0e-4
      density: 2600.0
      phi: 0.62
      seed: 1
      compaction_steps: 10000
      compaction_relax_steps: 3000
    fixed:
      gamma: 4.0
      eta: 0.1
      v0: 2.0
      drupt_over_dmin: 0.1
      dt: 5.0e-8
      relax_steps: 20000
      # released 0.1 radii above the plane (the 0.4 m/s drop reaches it after
      # 0.9 ms), until the deposit is at rest in shape (checked every 1 ms, 5
      # calm checks in a row), at most 15 ms after the release
      release_gap_over_radius: 0.1
      impact_time: 0.015
      rest_check_steps: 20000
      rest_window: 5
      rest_criterion: shape
      every: 80
      pair_every: 0
    sweep:
      gamma: [1.0, 14.4]
      eta: [0.01, 1.0]
      # I_CS = (v_i/D_0) <d> (rho <d>/gamma_s)^(1/2) falls as the agglomerate
      # grows: on these 300 spheres (D_0 about 7 mm) v0 0.4 and 1 m/s put the
      # points at I_CS 0.018-0.15, inside the range the impact paper's parameters span
      # on its 31,470 spheres (0.010-0.18; docs/validation/impact.md); its own
      # v0 of 1-5 m/s would give 0.04-0.8 here
      v0: [0.4, 1.0]
  erosion:
    # Scaled down from the erosion paper: ~600 bed particles instead of 20,000,
    # agglomerates of 60 instead of 300, soft contacts (k_n = 1e3 N/m, still
    # k_n/(sigma_p d) = 1e4) and a 0.3 s shear; see docs/scenes/erosion.md.
    bed:
      d_min: 8.0e-4
      cell_over_dmin: 11.0
      height_over_dmin: 26.0
      sigma_p: 100.0
      kn: 1000.0
      gn: 0.05
      prepare_steps: 20000
      heights: [0.3, 0.7]
      n_wet: 60
    fixed:
      gamma: 0.072
      eta: 0.001
      shear_velocity: 0.3
      drupt_over_dmin: 0.125
      kn: 1000.0
      gn: 0.05
      # 0.65 of the tangential contact limit of the smallest dry spheres
      # (5e-6 s was above it: docs/scenes/erosion.md "Time step")
      dt: 2.5e-6
      relax_steps: 10000
      shear_time: 0.3
      every: 400
      snap_every: 4000
    sweep:
      gamma: [0.036, 0.072, 0.288]
      shear_velocity: [0.1, 0.6]
  shear_fragmentation:
    # Scaled down from the shear-fragmentation paper (see docs/scenes/shear_fragmentation.md):
    # 256 spheres, h0 = 40 nm instead of ~0.4 nm (a/h0 = 25-50) and soft
    # contacts of one Young's modulus for every run (355.47 Pa: overlap 2 %
    # of a under F_max at a = 1 um, A = 1e-20 J), so that a run to the
    # quasi-stationary state takes ~10^5 steps; fragments: gaps <= 0.1 a.
    agglomerate:
      n: 256
      df: 1.8
      kf: 1.3
      seed: 1
    fixed:
      density: 2650.0
      h0: 4.0e-8
      hc_over_h0: 12.0
      eta: 1.0e-3
      friction: 0.3
      youngs_modulus: 355.47
      fragment_gap_over_a: 0.1
      dt_safety: 0.2
      min_strain: 10.0
      window: 5
      max_strain: 40.0
    sweep:
      radius: [1.0e-6, 2.0e-6]
      hamaker: [1.0e-20, 4.0e-20]
      Fa: [0.07, 0.2, 0.6]
  raft:
    # Shortened from the rafts paper (see docs/scenes/raft.md): strain 20 + 20
    # sampled instead of 100 + 100, one realization instead of 20, three
    # shear rates; both engines from the same initial state; rho_p = 1 and
    # dt = 2e-3 T0 as the validation sweep (docs/validation/raft.md).
    engines: [liggghts, yade]
    fixed:
      n: 1304
      area_fraction: 0.16
      rho: 1.0
      dt: 2.0e-3
      strain_skip: 20.0
      strain_sample: 20.0
      samples: 10
    sweep:
      gdot: [0.5, 1.0, 2.0]
      realization: [1]
  compression:
    # Scaled down from the BPM paper (see docs/scenes/compression.md): a sphere of
    # 1.6 mm with 144 equal particles (r = 0.25 mm) instead of the
    # 7200-particle cylinder, generated as the seed's (spheres in contact,
    # the distance-threshold bonds at its 4.02 bonds per particle, elastic
    # bonds); half of the bonds of material 2 whose Young's modulus is swept
    # against material 1 (seed Table 1: E_D/E_C).
    engines: [liggghts, yade]
    agglomerate:
      shape: sphere
      radius: 1.6e-3
      eta: 0.55
      r1: 2.5e-4
      r2: 2.5e-4
      mixing: 1.0
      overlap: 5.0e-3
      bonds: threshold
      bonds_per_particle: 4.02
      kb: 0.4
      material_fraction: 0.5
      seed: 1
    fixed:
      Eb1: 4.0e+7
      strain: 0.12
      speed: 0.02
    sweep:
      Eb_ratio: [0.25, 1.0, 4.0]
