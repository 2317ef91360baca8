# The erosion paper at full scale, for a cluster (see docs/workflow.md and
# docs/scenes/erosion.md): Table 1 of the paper (d_min = 800 um, rho = 2600,
# ~20,000 particles, mu = 0.3, k_n = 1e6 N/m, k_t = 8e5 N/m, gamma_n =
# gamma_t = 0.8 N s/m, dt = 7e-7 s, theta = 0), two agglomerates of 300,
# xi in [1, 8], eta in [1, 3000] mPa s, d_rupt/d_min in [0.075, 0.175].
# The paper does not state sigma_p; 1 kPa is assumed (gamma_s = xi sigma_p
# <d> / pi = 0.35 xi N/m).  Shear velocities span I ~ 0.003-0.3.  The paper
# varied one parameter at a time (197 runs); this sweep is the full product
# (432 points): trim the axes to taste.
# Time step: the paper's 7e-7 s is 3.1x the tangential contact limit of its
# smallest spheres in LIGGGHTS' integrator (k_t = 8e5 N/m, gamma_t = 0.8 N s/m
# on the contact points' mass m*/3.5: 2.25e-7 s, `agglo dt`); 1e-7 s (0.44
# of it) is used, with the relaxation, samples and snapshots at the paper's
# times.
results: results-paper
engine:
  mpi_ranks: 16
  timeout_s: 172800
scenes:
  erosion:
    bed:
      d_min: 8.0e-4
      density: 2600.0
      cell_over_dmin: 27.0
      height_over_dmin: 75.0
      sigma_p: 1000.0
      kn: 1.0e+6
      gn: 0.8
      prepare_steps: 400000
      heights: [0.3, 0.7]
      n_wet: 300
    fixed:
      gamma: 0.7
      eta: 0.001
      shear_velocity: 0.2
      drupt_over_dmin: 0.125
      density_ratio: 1.0
      kn: 1.0e+6
      kt_over_kn: 0.8
      gn: 0.8
      gt_over_gn: 1.0
      mu: 0.3
      dt: 1.0e-7
      relax_steps: 700000
      shear_time: 2.0
      every: 14000
      snap_every: 700000
    sweep:
      gamma: [0.35, 0.7, 1.4, 2.8]
      shear_velocity: [0.05, 0.2, 0.8, 3.0]
      eta: [0.001, 0.1, 3.0]
      drupt_over_dmin: [0.075, 0.125, 0.175]
      density_ratio: [0.5, 1.0, 2.0]
