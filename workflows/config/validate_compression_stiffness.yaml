# Validation sweep of the compression scene against the BPM paper §3.3 (Fig. 11,
# Eqs. 13-14), docs/validation/compression.md: the seed's cylinder at its own
# scale.  Radius 10 mm, height 20 mm, particles of r = 0.5 mm (M_A: 25 GPa as
# §3.3 states, nu 0.2, 2500 kg/m^3, friction 0.3), packed inside the cylinder
# by the force-biased algorithm until the largest overlap is 0.5 % of r
# (spheres in contact; the seed does not give its threshold), 7200 of them
# (the seed's count: 0.60 of the cylinder's volume; the seed's "0.63" is read
# as the interior's density, measured there), bonds of r_b = 0.25 mm by the
# distance threshold that gives the seed's 4.02 bonds per particle (28 944
# bonds; "almost 29 000"), one bond material M_D, ideally elastic (no damping),
# strengths 0.5 MPa (Table 1).  E_D from 0.2 to 80 MPa (6 values: 20 MPa
# is the seed's point of Figs. 10 and 12, 40 MPa that of Fig. 8), 3
# realizations each (packing and bonds).  Plate 0.05 m/s (quasi-static:
# docs/validation/compression.md), until the force fell by 15 % after
# breakage (the breakage rule needs 10 %) or strain 0.025.
#   .venv/bin/python -m agglo validate compression_stiffness
results: results-validate-compression-stiffness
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
      speed: 0.05
      strain: 0.025
      stop_drop: 0.15
      stop_broken: 0.001
      samples: 400
    sweep:
      Eb1: [2.0e+5, 1.0e+6, 5.0e+6, 2.0e+7, 4.0e+7, 8.0e+7]
      seed: [1, 2, 3]
