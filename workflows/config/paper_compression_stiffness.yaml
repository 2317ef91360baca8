# The BPM paper §3.3 at its scale: the cylinder of paper_compression_cylinder.yaml
# (radius 10 mm, height 20 mm, r = 0.5 mm, packing density 0.63, cut from a
# periodic packing) with one bond material M_D and particles M_A of 25 GPa;
# the bond modulus E_D swept from 0.2 to 80 MPa (K_DA,E = E_D/E_A from 8e-6
# to 3.2e-3). The figure draws the seed's K = 15.721 E_D^0.729 (Eq. 13) and
# eps = 2078.5 E_D^-0.789 (Eq. 14) next to the runs.
results: results/paper_compression_stiffness
engine:
  mpi_ranks: 4
  timeout_s: 172800
scenes:
  compression:
    engines: [liggghts, yade]
    agglomerate:
      shape: cylinder
      packing: cut
      radius: 1.0e-2
      height: 2.0e-2
      eta: 0.63
      r1: 5.0e-4
      r2: 5.0e-4
      mixing: 1.0
      binder_fraction: 0.1
      kb: 0.5
      material_fraction: 0.0
      seed: 1
    fixed:
      Ep1: 2.5e+10
      Ep2: 2.5e+10
      nup: 0.2
      nub1: 0.2
      nub2: 0.2
      smax1: 5.0e+5
      smax2: 5.0e+5
      tmax1: 5.0e+5
      tmax2: 5.0e+5
      strain: 0.05
      speed: 0.02
    sweep:
      Eb1: {log: [2.0e+5, 8.0e+7, 6]}
      seed: [1, 2]
