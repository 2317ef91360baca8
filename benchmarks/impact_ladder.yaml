# Size ladder of the impact scene (the impact paper), docs/validation/impact.md:
# the same four points (gamma_s, eta, v0) with agglomerates of 1000 to 8000
# spheres (the seed's: 31,470), every run to rest in shape, at the
# validation sweep's settings.  The points span the seed's I_CS range at the
# seed's D_0 (I_CS ~ 1/D_0: 0.010-0.18) and both viscosity regimes.
#   .venv/bin/python benchmarks/impact_ladder.py --work /tmp/impact-ladder [--sizes 16000 --ranks 2]
# (resumes: a run with a summary is not run again; writes
# docs/validation/impact/ladder/summary.csv as the runs finish)
sizes: [1000, 2000, 4000, 8000, 16000]   # 16000: on 2 MPI ranks (--ranks 2)
points:
  - {gamma: 14.4, eta: 3.0, v0: 1.0}
  - {gamma: 14.4, eta: 0.01, v0: 5.0}
  - {gamma: 1.0, eta: 3.0, v0: 3.0}
  - {gamma: 1.0, eta: 0.01, v0: 5.0}
agglomerate:
  d_min: 6.0e-4
  density: 2600.0
  phi: 0.62
  seed: 1
  compaction_steps: 20000
  compaction_relax_steps: 5000
fixed:
  drupt_over_dmin: 0.1
  dt: 5.0e-8
  relax_steps: 20000
  impact_time: 0.1
  rest_check_steps: 20000
  rest_window: 5
  rest_criterion: shape
  rest_vn_tol: 1.0e-4
  every: 80
  pair_every: 0
