# The stiffness sweep's cylinder (validate_compression_stiffness.yaml: the BPM
# paper §3.3 at its own scale) with bonds that break on the difference of the
# stresses, |bending - axial| (in tension) and |torsion - shear| against the
# strengths: the form in which an earlier public MUSEN source checks the
# elastic bond's breakage, instead of the paper's sums (Eqs. 5-6).  The
# stiffer E_D that break (20, 40, 80 MPa), 3 realizations each; strain 0.035
# (at 20 MPa the force peaks near 0.019 and falls slowly).
# docs/validation/compression.md, "Which breakage criterion".
#   .venv/bin/python -m agglo validate compression_criterion
results: results-validate-compression-criterion
engine:
  mpi_ranks: 1
  timeout_s: 14400
scenes:
  compression:
    engines: [liggghts]
    agglomerate:
      shape: cylinder
      packing: walls
      radius: 1.0e-2
      height: 2.0e-2
      eta: 0.60
      r1: 5.0e-4
      r2: 5.0e-4
      mixing: 1.0
      overlap: 5.0e-3
      bonds: threshold
      bonds_per_particle: 4.02
      kb: 0.5
      material_fraction: 0.0
      density: 2500.0
      seed: 1
    fixed:
      Ep1: 2.5e+10
      Ep2: 2.5e+10
      nup: 0.2
      mu: 0.3
      nub1: 0.2
      nub2: 0.2
      smax1: 5.0e+5
      smax2: 5.0e+5
      tmax1: 5.0e+5
      tmax2: 5.0e+5
      beta: 0.0
      criterion: difference
      speed: 0.05
      strain: 0.035
      stop_drop: 0.15
      stop_broken: 0.001
      samples: 560
    sweep:
      Eb1: [2.0e+7, 4.0e+7, 8.0e+7]
      seed: [1, 2, 3]
