# Validation sweep of the erosion scene (the erosion paper), docs/validation/erosion.md:
# as close to the paper as about half an hour on 2 cores allows.  A bed of
# ~1700 particles (the paper: 20,000), agglomerates of 150 (300), 1.2 s of
# shear (strain 10-50) at the converged time step (2.5e-6 s,
# docs/scenes/erosion.md "Time step"), the paper's cohesion indices
# xi = 1, 2, 4, 8 (gamma_s = 0.036-0.288 N/m at sigma_p = 100 Pa) and
# inertial numbers I ~ 0.03-0.2, eta = 1 mPa s.  The soft contacts of the
# default sweep (k_n = 1e3 N/m, k_n/(sigma_p d) = 1e4) are kept.
#   .venv/bin/python -m agglo validate erosion      (runs it, writes docs/validation/erosion/)
results: results-validate
engine:
  mpi_ranks: 1
  timeout_s: 7200
scenes:
  erosion:
    bed:
      d_min: 8.0e-4
      cell_over_dmin: 16.0
      height_over_dmin: 30.0
      sigma_p: 100.0
      kn: 1000.0
      gn: 0.05
      prepare_steps: 30000
      heights: [0.3, 0.7]
      n_wet: 150
    fixed:
      gamma: 0.072
      eta: 0.001
      shear_velocity: 0.3
      drupt_over_dmin: 0.125
      kn: 1000.0
      gn: 0.05
      dt: 2.5e-6
      relax_steps: 10000
      shear_time: 1.2
      every: 400
      snap_every: 8000
    sweep:
      gamma: [0.036, 0.072, 0.144, 0.288]
      shear_velocity: [0.1, 0.3, 0.6]
