# The inertia arm of the raft validation (docs/validation/raft.md): the same
# protocol and initial states as validate_raft.yaml (realizations 1-2, the
# shear rates from 0.1/T0: the budget of one session) at the
# default sweep's rho_p = 0.2 mu^2/(sigma D) instead of 1, to measure what the
# particles' mass (which the paper does not state) does to N_c, beta, delta.
#   .venv/bin/python -m agglo validate raft_rho   (writes docs/validation/raft/rho/)
results: results-validate-raft-rho
engine:
  mpi_ranks: 1
  timeout_s: 7200
scenes:
  raft:
    engines: [liggghts]
    fixed:
      n: 1304
      area_fraction: 0.16
      rho: 0.2
      dt: 2.0e-3
      strain_skip: 100.0
      strain_sample: 100.0
      samples: 20
    sweep:
      gdot: [0.1, 0.2, 0.5, 1.0, 2.0]
      realization: [1, 2]
