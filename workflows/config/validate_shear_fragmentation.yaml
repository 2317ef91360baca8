# Validation sweep of the shear-fragmentation scene (the shear-fragmentation paper),
# docs/validation/shear_fragmentation.md: its claim that the exponents of the
# Fa power laws do not depend on the particle size a or the chemical context
# (A, h0), tested with a contact stiffness that does not scale with the
# adhesion: one Young's modulus for every run (355.47 Pa: overlap 2 % of a
# under F_max at a = 1 um, A = 1e-20 J; 1.3-5 % in the other contexts), so
# that two runs at the same Fa are no rescaling of each other.  Two sizes x
# two Hamaker constants at h0 = 40 nm (the scale-down; the h0 ladder is
# validate_shear_fragmentation_h0.yaml), 6 Fa over 0.02-1, 5 CCA
# realizations each (256 spheres, D_f 1.8, k_f 1.3); fragments: surface
# gaps <= 0.1 a (the runs also report 0.02 a and h_c).
#   .venv/bin/python -m agglo validate shear_fragmentation
results: results-validate-shear-fragmentation
engine:
  mpi_ranks: 1
  timeout_s: 7200
scenes:
  shear_fragmentation:
    agglomerate:
      n: 256
      df: 1.8
      kf: 1.3
    fixed:
      density: 2650.0
      h0: 4.0e-8
      hc_over_h0: 12.0
      eta: 1.0e-3
      friction: 0.3
      youngs_modulus: 355.47
      fragment_gap_over_a: 0.1
      dt_safety: 0.2
      min_strain: 10.0
      window: 5
      max_strain: 40.0
    sweep:
      radius: [1.0e-6, 2.0e-6]
      hamaker: [1.0e-20, 4.0e-20]
      Fa: {log: [0.02, 1.0, 6]}
      seed: [1, 2, 3, 4, 5]
