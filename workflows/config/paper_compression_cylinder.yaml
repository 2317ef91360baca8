# The BPM paper §3.2 at its scale: cylinders of radius 10 mm and height 20 mm of
# spheres with r = 0.5 mm at the seed's packing density 0.63, cut from a
# periodic force-biased packing (a walled packing tops out near 0.62, see
# docs/models/bond_bpm.md): about 7570 spheres and 26 800 bonds of
# r_b = 0.25 mm (k_b = 0.5, b = 0.1). Particles M_A (25 GPa); bonds of two
# materials at random: M_C (E_C = 20 MPa) and M_D, the fraction K_DC,N of
# M_D and the modulus ratio K_DC,E = E_D/E_C swept (seed Table 1, Fig. 10);
# strengths 0.5 MPa; two realizations of each.
results: results/paper_compression_cylinder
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
      material_fraction: 0.5
      seed: 1
    fixed:
      Ep1: 2.5e+10
      Ep2: 2.5e+10
      nup: 0.2
      nub1: 0.2
      nub2: 0.2
      Eb1: 2.0e+7
      smax1: 5.0e+5
      smax2: 5.0e+5
      tmax1: 5.0e+5
      tmax2: 5.0e+5
      strain: 0.05
      speed: 0.02
    sweep:
      Eb_ratio: [0.25, 0.5, 2.0, 4.0]
      material_fraction: [0.0, 0.25, 0.5, 0.75, 1.0]
      seed: [1, 2]
