# Validation sweep of the compression scene against the BPM paper §3.2 (Fig. 10),
# docs/validation/compression.md: the cylinder of validate_compression_
# stiffness.yaml with particles M_A of 2.5 GPa (Table 1, the modulus it lists)
# and two bond materials at random: M_C (E_C = 20 MPa) and M_D, the fraction
# K_DC,N of M_D and K_DC,E = E_D/E_C on a 3 x 3 grid (K_DC,N 0.25, 0.5, 1 and
# K_DC,E 0.5, 2, 4: the seed's statements are about the ends, ~215 N, and
# the middle, 183 N at K_DC,E = 4), two realizations each.  K_DC,N = 0 (all
# M_C at 20 MPa) is one cylinder for every ratio: the 2.5 GPa variant of
# benchmarks/compression_seed_checks.py.
#   .venv/bin/python -m agglo validate compression_bonds
results: results-validate-compression-bonds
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
      material_fraction: 0.5
      density: 2500.0
      seed: 1
    fixed:
      Ep1: 2.5e+9
      Ep2: 2.5e+9
      nup: 0.2
      mu: 0.3
      nub1: 0.2
      nub2: 0.2
      Eb1: 2.0e+7
      smax1: 5.0e+5
      smax2: 5.0e+5
      tmax1: 5.0e+5
      tmax2: 5.0e+5
      beta: 0.0
      speed: 0.05
      strain: 0.03
      stop_drop: 0.15
      stop_broken: 0.001
      samples: 400
    sweep:
      Eb_ratio: [0.5, 2.0, 4.0]
      material_fraction: [0.25, 0.5, 1.0]
      seed: [1, 2]
