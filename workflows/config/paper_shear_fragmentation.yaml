# The shear-fragmentation paper at (nearly) its own scale, for a cluster (SLURM profile, see
# docs/workflow.md): 1000-sphere CCA agglomerates, h0 = 0.4 nm, stiffer
# contacts (overlap 0.2 % of a under F_max), the hydrodynamic context
# (gdot, eta), the chemical context (A) and the particle size a swept.
# Cost: about 10 a/(h0 Fa) / dt_safety steps per unit strain with the vdW
# stiffness (k_vdw = 2 F_max/h0): 1.3e7 steps per strain at Fa = 0.01, a = 1 um;
# days per run on one core.  Scale h0 up (docs/scenes/shear_fragmentation.md)
# for a workstation.
results: results/paper_shear_fragmentation
engine:
  mpi_ranks: 4
  timeout_s: 604800
scenes:
  shear_fragmentation:
    agglomerate:
      n: 1000
      df: 1.8
      kf: 1.3
      seed: 1
    fixed:
      density: 2650.0
      h0: 4.0e-10
      hc_over_h0: 12.0
      eta: 1.0e-3
      friction: 0.3
      overlap_at_fmax: 0.002
      dt_safety: 0.2
      min_strain: 20.0
      window: 10
      max_strain: 200.0
    sweep:
      radius: [5.0e-7, 1.0e-6, 2.0e-6]
      hamaker: [1.0e-20, 4.0e-20]
      gdot: {log: [1.0e+3, 1.0e+5, 5]}
