# The impact paper at full scale, for a cluster (see docs/workflow.md): 31,470
# particles, dt = 2e-8 s, gamma_s in [1, 14.4] N/m, eta in [1, 3000] mPa s,
# v0 in [1, 5] m/s (the paper ran 234 combinations).  The paper gives no
# liquid volume; d_rupt/d_min = 0.1 is an assumption (middle of the erosion paper).
results: results-paper
engine:
  mpi_ranks: 16
  timeout_s: 172800
scenes:
  impact:
    agglomerate:
      n: 31470
      d_min: 6.0e-4
      density: 2600.0
      phi: 0.62
      seed: 1
      compaction_steps: 200000
      compaction_relax_steps: 50000
    fixed:
      gamma: 4.0
      eta: 1.0
      v0: 2.0
      drupt_over_dmin: 0.1
      kn: 1.0e+6
      kt: 8.0e+5
      gn: 0.5
      gt: 0.5
      mu: 0.5
      dt: 2.0e-8
      relax_steps: 200000
      # until the deposit is at rest in shape (as the validation sweep),
      # checked every 1 ms, at most 80 ms
      impact_time: 0.08
      rest_check_steps: 50000
      rest_window: 5
      rest_criterion: shape
      every: 200
      pair_every: 0
    sweep:
      gamma: [1.0, 2.0, 4.0, 8.0, 14.4]
      eta: {log: [0.001, 3.0, 6]}
      v0: [1.0, 2.0, 3.0, 4.0, 5.0]
