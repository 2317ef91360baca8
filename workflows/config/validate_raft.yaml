# Validation sweep of the raft scene (the rafts paper), docs/validation/raft.md: the
# paper's protocol (its §2.2: T_s = 200/gdot, sampled over [0.5 T_s, T_s], 20
# samples a run) on the paper's 1304 particles at area fraction 0.16, with
# 5 realizations per shear rate (the paper: 20) and 6 shear rates
# 0.05-2 /T0 (the experiments' 7.3 s^-1 is 0.072/T0).  rho_p = 1 mu^2/(sigma D):
# the paper's "inertial forces become prominent for gdot >= mu/(rho_p D^2)
# ~ 105 s^-1" with its 1/T0 = 101 s^-1 gives rho_p ~ 0.96 in its units
# (validate_raft_rho.yaml runs the default sweep's 0.2).  dt = 2e-3 T0:
# docs/scenes/raft.md "Run time against error" (equivalent to 1e-3).
# LIGGGHTS only; validate_raft_engines.yaml runs YADE beside it on a subset.
#   .venv/bin/python -m agglo validate raft      (runs it, writes docs/validation/raft/)
results: results-validate-raft
engine:
  mpi_ranks: 1
  timeout_s: 7200
scenes:
  raft:
    engines: [liggghts]
    fixed:
      n: 1304
      area_fraction: 0.16
      rho: 1.0
      dt: 2.0e-3
      strain_skip: 100.0
      strain_sample: 100.0
      samples: 20
    sweep:
      gdot: [0.05, 0.1, 0.2, 0.5, 1.0, 2.0]
      realization: [1, 2, 3, 4, 5]
