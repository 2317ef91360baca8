# Seed 004 §3 near its scale: cylinders of radius 10 mm and height 20 mm of
# 7320 spheres (r = 0.5 mm) at packing density 0.61 (0.63 is out of reach
# for a walled random packing, see docs/models/bond_bpm.md), bonds of
# r_b = 0.25 mm (k_b = 0.5), two bond materials at random (fraction of
# material 2 swept) and their modulus ratio E_D/E_C swept (seed Table 1).
results: results/paper_compression_cylinder
engine:
  mpi_ranks: 4
  timeout_s: 172800
scenes:
  compression:
    engines: [liggghts, yade]
    agglomerate:
      shape: cylinder
      radius: 1.0e-2
      height: 2.0e-2
      eta: 0.61
      r1: 5.0e-4
      r2: 5.0e-4
      mixing: 1.0
      binder_fraction: 0.1
      kb: 0.5
      material_fraction: 0.5
      seed: 1
    fixed:
      Ep1: 2.5e+10
      Ep2: 2.5e+10
      Eb1: 2.0e+7
      strain: 0.05
      speed: 0.02
    sweep:
      Eb_ratio: [0.25, 0.5, 1.0, 2.0, 4.0]
      material_fraction: [0.0, 0.25, 0.5, 0.75, 1.0]
