# Default sweep: the README's main job (a few minutes on 2 cores).
# Scaled down from seed 003: 600 particles instead of 31,470, a 10x larger
# time step (2e-7 s, ~25 steps per contact period), short runs; see
# docs/scenes/impact.md.
results: results
engine:
  mpi_ranks: 1
  timeout_s: 900
scenes:
  impact:
    agglomerate:
      n: 600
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
      dt: 2.0e-7
      relax_steps: 5000
      impact_time: 0.01
      every: 20
      pair_every: 100
    sweep:
      gamma: [1.0, 4.0, 14.4]
      eta: [0.01, 1.0]
      v0: [1.0, 2.5, 4.0]
