# The engines arm of the raft validation (docs/validation/raft.md): YADE beside
# LIGGGHTS on the same initial states (realizations 1-3) at three shear rates,
# the protocol and rho_p of validate_raft.yaml, to measure on the same runs
# what YADE's deviations from the paper's laws (linear repulsion instead of
# 3A/2 sqrt(overlap), bridge force off while the spheres overlap) do.
#   .venv/bin/python -m agglo validate raft_engines   (writes docs/validation/raft/engines/)
results: results-validate-raft-engines
engine:
  mpi_ranks: 1
  timeout_s: 7200
scenes:
  raft:
    engines: [liggghts, yade]
    fixed:
      n: 1304
      area_fraction: 0.16
      rho: 1.0
      dt: 2.0e-3
      strain_skip: 100.0
      strain_sample: 100.0
      samples: 20
    sweep:
      gdot: [0.2, 0.5, 1.0]
      realization: [1, 2, 3]
