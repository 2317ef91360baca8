# The rafts paper at the paper's protocol, for a cluster (SLURM profile, see
# docs/workflow.md): 1304 particles at area fraction 0.16 in L = 80 D, strain
# 100 + 100 sampled (20 samples), 20 realizations per shear rate, both
# engines.  Cost per run on one core: LIGGGHTS ~2900 steps/s, YADE ~1250
# steps/s; strain 200 at gdot = 0.1/T0 is 2e6 steps (12 min / 27 min),
# at gdot = 0.02/T0 1e7 steps (1 h / 2.2 h).
results: results/paper_raft
engine:
  mpi_ranks: 1
  timeout_s: 86400
scenes:
  raft:
    engines: [liggghts, yade]
    fixed:
      n: 1304
      area_fraction: 0.16
      rho: 1.0
      dt: 1.0e-3
      strain_skip: 100.0
      strain_sample: 100.0
      samples: 20
    sweep:
      gdot: {log: [0.02, 1.0, 6]}
      realization: {lin: [1, 20, 20]}
