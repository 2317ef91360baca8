# The h0 ladder of the shear-fragmentation validation
# (docs/validation/shear_fragmentation.md): the scene runs at h0 = 40 nm
# (a/h0 = 25) where the shear-fragmentation paper has ~0.4 nm; here a/h0 = 25, 79, 250 at one
# Fa (0.2), a = 1 um, A = 1e-20 J, 3 CCA realizations.  A fixed Young's
# modulus cannot serve the ladder (F_max grows as h0^-2: 355 Pa would press
# the spheres 43 % of a into each other at a/h0 = 250), so each rung keeps the
# overlap under F_max at 2 % of a; h_c = 12 h0; fragments: gaps <= 0.1 a.
# The cost of a rung grows as a/h0 (steps per strain 2a/(Fa h0) / dt_safety).
#   .venv/bin/python -m agglo validate shear_fragmentation_h0
results: results-validate-shear-fragmentation-h0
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
      radius: 1.0e-6
      hamaker: 1.0e-20
      hc_over_h0: 12.0
      eta: 1.0e-3
      friction: 0.3
      overlap_at_fmax: 0.02
      fragment_gap_over_a: 0.1
      dt_safety: 0.2
      min_strain: 10.0
      window: 5
      max_strain: 40.0
      Fa: 0.2
    sweep:
      h0: [4.0e-8, 1.26e-8, 4.0e-9]
      seed: [1, 2, 3]
