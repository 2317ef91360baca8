# The BPM paper §2 at its scale: spherical agglomerates of radius 4 mm from
# particles of r1 = 0.5 mm and r2 = 0.25 mm, binder fraction 0.1, k_b = 0.4,
# the mixing ratio a (volume fraction of r1) swept over [0, 1], several
# realizations; both engines.  Hundreds to ~2500 particles per agglomerate.
results: results/paper_compression_mixing
engine:
  mpi_ranks: 1
  timeout_s: 86400
scenes:
  compression:
    engines: [liggghts, yade]
    agglomerate:
      shape: sphere
      radius: 4.0e-3
      eta: 0.6
      r1: 5.0e-4
      r2: 2.5e-4
      mixing: 0.5
      binder_fraction: 0.1
      kb: 0.4
      material_fraction: 0.0
      seed: 1
    fixed:
      Eb1: 4.0e+7
      Eb2: 4.0e+7
      strain: 0.15
      speed: 0.02
    sweep:
      mixing: {lin: [0.0, 1.0, 6]}
      seed: [1, 2, 3]
