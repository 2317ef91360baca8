# Validation sweep of the impact scene (the impact paper), docs/validation/impact.md:
# as close to the paper as about an hour on 2 cores allows.  1000 particles
# (the paper: 31,470), the paper's time-step scale (5e-8 s; the seed's 2e-8 s
# differs from it by < 1 % in sigma_p and 4 % in Z_lost at 600 particles,
# docs/scenes/impact.md), runs until the deposit is at rest in shape (checked
# every 1 ms; at most 80 ms = t g/v0 of 0.16-0.8), the paper's ranges: gamma_s
# 1 and 14.4 N/m, eta 10 mPa s and 3 Pa s, v0 1, 3, 5 m/s.
#   .venv/bin/python -m agglo validate impact      (runs it, writes docs/validation/impact/)
results: results-validate
engine:
  mpi_ranks: 1
  timeout_s: 7200
scenes:
  impact:
    agglomerate:
      n: 1000
      d_min: 6.0e-4
      density: 2600.0
      phi: 0.62
      seed: 1
      compaction_steps: 20000
      compaction_relax_steps: 5000
    fixed:
      gamma: 4.0
      eta: 0.1
      v0: 2.0
      drupt_over_dmin: 0.1
      dt: 5.0e-8
      relax_steps: 20000
      impact_time: 0.08
      rest_check_steps: 20000
      rest_window: 5
      # at rest in shape: the interacting pairs' mean relative normal speed below
      # 1e-4 v0 and no bridge lost for 5 ms (a deposit that rolls as a body,
      # fragments in flight, never meet a kinetic-energy test)
      rest_criterion: shape
      rest_vn_tol: 1.0e-4
      every: 80
      pair_every: 0
    sweep:
      gamma: [1.0, 14.4]
      eta: [0.01, 3.0]
      v0: [1.0, 3.0, 5.0]
