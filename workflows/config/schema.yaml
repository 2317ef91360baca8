$schema: "https://json-schema.org/draft/2020-12/schema"
description: agglo sweep configuration (validated by the Snakefile)
type: object
additionalProperties: false
required: [scenes]
properties:
  results:
    type: string
    default: results
    description: folder for all outputs (relative to the repository)
  engine:
    type: object
    additionalProperties: false
    default: {}
    properties:
      liggghts:
        type: string
        default: build/liggghts-agglo
        description: LIGGGHTS launcher
      mpi_ranks:
        type: integer
        minimum: 1
        default: 1
        description: MPI ranks per LIGGGHTS run (mpirun -np)
      timeout_s:
        type: number
        exclusiveMinimum: 0
        default: 1800
        description: wall-clock limit of one run; longer runs are killed and fail
      progress_s:
        type: number
        exclusiveMinimum: 0
        default: 30
        description: seconds between two progress lines in a run's log
      vtk_every:
        type: integer
        minimum: 0
        default: 0
        description: "steps between LIGGGHTS VTK dumps (dump custom/vtk) into each run's vtk/ folder; 0: none"
      pictures:
        type: boolean
        default: true
        description: "every run renders its particles.png; false: the runs keep what it would show and only the pictures rule renders (three runs a scene; `agglo picture RUN` for any other)"
  scenes:
    type: object
    additionalProperties: false
    minProperties: 1
    properties:
      impact:
        $ref: "#/definitions/impact"
      erosion:
        $ref: "#/definitions/erosion"
      shear_fragmentation:
        $ref: "#/definitions/shear_fragmentation"
      raft:
        $ref: "#/definitions/raft"
      compression:
        $ref: "#/definitions/compression"
definitions:
  axis:
    description: "a sweep axis: a list of values, or {log: [lo, hi, n]} / {lin: [lo, hi, n]}"
    oneOf:
      - type: array
        minItems: 1
        items: {type: number}
      - type: object
        additionalProperties: false
        required: [log]
        properties:
          log:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number, exclusiveMinimum: 0}
      - type: object
        additionalProperties: false
        required: [lin]
        properties:
          lin:
            type: array
            minItems: 3
            maxItems: 3
            items: {type: number}
  impact:
    type: object
    additionalProperties: false
    required: [agglomerate, fixed, sweep]
    properties:
      enabled: {type: boolean, default: true}
      agglomerate:
        type: object
        additionalProperties: false
        required: [n, d_min]
        properties:
          n: {type: integer, minimum: 30, description: particles of the agglomerate}
          d_min: {type: number, exclusiveMinimum: 0, description: "smallest diameter [m]; d in [d_min, 2 d_min]"}
          density: {type: number, exclusiveMinimum: 0, default: 2600.0, description: "particle density [kg/m^3]"}
          phi: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.66, default: 0.62, description: "packing fraction of the compacted agglomerate"}
          seed: {type: integer, minimum: 1, default: 1, description: "random seed of the generator"}
          compaction_steps: {type: integer, minimum: 100, default: 20000, description: "steps of the compaction run"}
          compaction_relax_steps: {type: integer, minimum: 0, default: 5000, description: "steps of relaxation after compaction"}
      fixed:
        type: object
        additionalProperties: false
        description: parameters of every run (a swept parameter overrides its value here)
        properties:
          gamma: {type: number, minimum: 0, description: "surface tension [N/m]"}
          eta: {type: number, minimum: 0, description: "viscosity [Pa s]"}
          v0: {type: number, minimum: 0, description: "initial speed toward the plane [m/s]"}
          drupt_over_dmin: {type: number, exclusiveMinimum: 0, description: "liquid content as d_rupt/d_min"}
          delta0_over_dmin: {type: number, exclusiveMinimum: 0, default: 5.0e-4, description: "lubrication roughness delta0 / d_min"}
          kn: {type: number, exclusiveMinimum: 0, default: 1.0e+6, description: "normal contact stiffness [N/m]"}
          kt: {type: number, exclusiveMinimum: 0, default: 8.0e+5, description: "tangential contact stiffness [N/m]"}
          gn: {type: number, minimum: 0, default: 0.5, description: "normal damping coefficient [kg/s]"}
          gt: {type: number, minimum: 0, default: 0.5, description: "tangential damping coefficient [kg/s]"}
          mu: {type: number, minimum: 0, default: 0.5, description: "friction coefficient"}
          g: {type: number, minimum: 0, default: 9.81, description: "gravity [m/s^2]"}
          dt: {type: number, exclusiveMinimum: 0, default: 5.0e-8, description: "time step [s] (the tangential limit of the smallest spheres is 1.5e-7 s with the seed's k_t, gamma_t: agglo dt)"}
          relax_steps: {type: integer, minimum: 0, default: 20000, description: "steps of bridge relaxation before the drop"}
          release_gap_over_radius: {type: number, exclusiveMinimum: 0, default: 0.5, description: "gap between the agglomerate and the plane at release, in agglomerate radii (free flight before the impact)"}
          impact_time: {type: number, exclusiveMinimum: 0, description: "time after release [s] (the maximum when rest_check_steps > 0)"}
          rest_check_steps: {type: integer, minimum: 0, default: 0, description: "steps between at-rest checks after the release; the run stops when the deposit is at rest (0: run impact_time)"}
          rest_window: {type: integer, minimum: 1, default: 5, description: "consecutive checks that must find the deposit at rest"}
          rest_ke_tol: {type: number, exclusiveMinimum: 0, default: 1.0e-4, description: "at rest: kinetic energy below this times max(its value at release, M g H0)"}
          rest_z_tol: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "at rest: top height moved by less than this times the initial height per check (and no bridge lost)"}
          rest_criterion: {type: string, enum: [energy, shape], default: energy, description: "at rest by kinetic energy and top height (energy), or in shape: the mean relative normal speed of every interacting pair (contacts and bridges) below rest_vn_tol x v0 and no bridge lost (shape: a deposit rolling as a body counts as at rest)"}
          rest_vn_tol: {type: number, exclusiveMinimum: 0, default: 1.0e-4, description: "at rest in shape: mean relative normal speed of the interacting pairs below this times v0 (rest_criterion shape)"}
          lubrication: {type: string, enum: [stable, explicit], default: stable, description: "lubrication scheme of the bridges (richefeu/capillary/viscous lubrication): stable or explicit"}
          skin_over_dmin: {type: number, exclusiveMinimum: 0, default: 0.2, description: "neighbour skin / d_min"}
          every: {type: integer, minimum: 1, default: 80, description: "steps between time-series samples (and sigma_zz; 80 x 5e-8 s = 4 us)"}
          pair_every: {type: integer, minimum: 0, default: 0, description: "steps between pair dumps of compute pair/gran/local (0: none; sigma_zz comes from the integrated forces)"}
      sweep:
        type: object
        minProperties: 1
        additionalProperties: false
        properties:
          gamma: {$ref: "#/definitions/axis"}
          eta: {$ref: "#/definitions/axis"}
          v0: {$ref: "#/definitions/axis"}
          drupt_over_dmin: {$ref: "#/definitions/axis"}
  erosion:
    type: object
    additionalProperties: false
    required: [bed, fixed, sweep]
    properties:
      enabled: {type: boolean, default: true}
      bed:
        type: object
        additionalProperties: false
        required: [d_min]
        properties:
          d_min: {type: number, exclusiveMinimum: 0, description: "smallest diameter [m]"}
          density: {type: number, exclusiveMinimum: 0, default: 2600.0, description: "particle density [kg/m^3]"}
          cell_over_dmin: {type: number, minimum: 6, default: 10.0, description: periodic cell edge / d_min}
          height_over_dmin: {type: number, minimum: 8, default: 20.0, description: loose bed height / d_min}
          sigma_p: {type: number, exclusiveMinimum: 0, default: 100.0, description: "normal stress on the top wall [Pa]"}
          kn: {type: number, exclusiveMinimum: 0, default: 1000.0, description: "normal contact stiffness of the preparation [N/m]"}
          gn: {type: number, minimum: 0, default: 0.05, description: "normal damping of the preparation [kg/s]"}
          prepare_steps: {type: integer, minimum: 100, default: 20000, description: "steps of the bed preparation (20,000 compact the default bed: its gap shrinks by 0.6 % over the last half; a bed k times as tall needs about k times the steps)"}
          heights:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            default: [0.33, 0.67]
            description: heights of agglomerates A and B as fractions of the gap
          n_wet: {type: integer, minimum: 2, default: 80, description: particles per agglomerate}
          seed: {type: integer, minimum: 1, default: 1, description: "random seed of the bed"}
      fixed:
        type: object
        additionalProperties: false
        properties:
          gamma: {type: number, minimum: 0, description: "surface tension [N/m]"}
          eta: {type: number, minimum: 0, description: "viscosity [Pa s]"}
          shear_velocity: {type: number, exclusiveMinimum: 0, description: "top wall velocity [m/s]"}
          drupt_over_dmin: {type: number, exclusiveMinimum: 0, description: "liquid content as d_rupt/d_min"}
          density_ratio: {type: number, exclusiveMinimum: 0, default: 1.0, description: "alpha_r = rho_dry / rho_wet"}
          delta0_over_dmin: {type: number, exclusiveMinimum: 0, default: 5.0e-4, description: "lubrication roughness delta0 / d_min"}
          kn: {type: number, exclusiveMinimum: 0, description: "normal contact stiffness [N/m]"}
          kt_over_kn: {type: number, exclusiveMinimum: 0, default: 0.8, description: "tangential / normal stiffness"}
          gn: {type: number, minimum: 0, description: "normal damping coefficient [kg/s]"}
          gt_over_gn: {type: number, minimum: 0, default: 1.0, description: "tangential / normal damping"}
          mu: {type: number, minimum: 0, default: 0.3, description: "friction coefficient"}
          dt: {type: number, exclusiveMinimum: 0, description: "time step [s]"}
          relax_steps: {type: integer, minimum: 0, default: 5000, description: "steps of bridge relaxation before the shear"}
          shear_time: {type: number, exclusiveMinimum: 0, description: "duration of the shear [s]"}
          every: {type: integer, minimum: 1, default: 200, description: "steps between time-series samples"}
          snap_every: {type: integer, minimum: 1, default: 5000, description: "steps between particle snapshots"}
          skin_over_dmin: {type: number, exclusiveMinimum: 0, default: 0.3, description: "neighbour skin / d_min"}
      sweep:
        type: object
        minProperties: 1
        additionalProperties: false
        properties:
          gamma: {$ref: "#/definitions/axis"}
          eta: {$ref: "#/definitions/axis"}
          shear_velocity: {$ref: "#/definitions/axis"}
          drupt_over_dmin: {$ref: "#/definitions/axis"}
          density_ratio: {$ref: "#/definitions/axis"}
  shear_fragmentation:
    type: object
    additionalProperties: false
    required: [agglomerate, fixed, sweep]
    properties:
      enabled: {type: boolean, default: true}
      agglomerate:
        type: object
        additionalProperties: false
        properties:
          n: {type: integer, minimum: 2, default: 256, description: spheres of the CCA agglomerate}
          df: {type: number, exclusiveMinimum: 1, exclusiveMaximum: 3, default: 1.8, description: fractal dimension D_f}
          kf: {type: number, exclusiveMinimum: 0, default: 1.3, description: fractal prefactor k_f}
          seed: {type: integer, minimum: 1, default: 1, description: "random seed of the CCA generator"}
      fixed:
        type: object
        additionalProperties: false
        description: parameters of every run (a swept parameter overrides its value here)
        properties:
          radius: {type: number, exclusiveMinimum: 0, default: 1.0e-6, description: "sphere radius a [m]"}
          density: {type: number, exclusiveMinimum: 0, default: 2650.0, description: "[kg/m^3]"}
          hamaker: {type: number, exclusiveMinimum: 0, default: 1.0e-20, description: "Hamaker constant A [J]"}
          h0: {type: number, exclusiveMinimum: 0, default: 4.0e-8, description: "minimum separation [m]"}
          hc_over_h0: {type: number, exclusiveMinimum: 1, default: 12.0, description: "vdW cut-off gap / h0"}
          eta: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "viscosity [Pa s]"}
          gdot: {type: number, exclusiveMinimum: 0, description: "shear rate [1/s]"}
          Fa: {type: number, exclusiveMinimum: 0, description: "fragmentation number (sets gdot when gdot is not given)"}
          poisson: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, default: 0.3, description: "Poisson's ratio"}
          restitution: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5, description: "coefficient of restitution"}
          friction: {type: number, minimum: 0, default: 0.3, description: "friction coefficient"}
          youngs_modulus: {type: number, exclusiveMinimum: 0, description: "[Pa]; default: from overlap_at_fmax"}
          overlap_at_fmax: {type: number, exclusiveMinimum: 0, maximum: 0.2, default: 0.02, description: "overlap/a under F_max (sets E)"}
          dt_safety: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: "dt / stability limit"}
          check_strain: {type: number, exclusiveMinimum: 0, default: 1.0, description: "strain between checks"}
          min_strain: {type: number, minimum: 0, default: 10.0, description: "strain before the steady state may be declared"}
          window: {type: integer, minimum: 1, default: 5, description: "checks of the steady-state window"}
          max_strain: {type: number, exclusiveMinimum: 0, default: 40.0, description: "strain at most"}
          ztol: {type: number, exclusiveMinimum: 0, default: 0.02, description: "relative coordination tolerance"}
          skin_over_a: {type: number, exclusiveMinimum: 0, default: 0.5, description: "neighbour skin / a"}
          fragment_gap_over_a: {type: number, exclusiveMinimum: 0, default: 0.1, description: "largest surface gap / a joining two spheres into one fragment (observables and the steady-state check)"}
      sweep:
        type: object
        minProperties: 1
        additionalProperties: false
        properties:
          seed: {$ref: "#/definitions/axis", description: "CCA realizations: one agglomerate per seed"}
          gdot: {$ref: "#/definitions/axis"}
          Fa: {$ref: "#/definitions/axis"}
          eta: {$ref: "#/definitions/axis"}
          hamaker: {$ref: "#/definitions/axis"}
          h0: {$ref: "#/definitions/axis"}
          radius: {$ref: "#/definitions/axis"}
  raft:
    type: object
    additionalProperties: false
    required: [fixed, sweep]
    properties:
      enabled: {type: boolean, default: true}
      engines:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [liggghts, yade]}
        default: [liggghts, yade]
        description: "engines that run every point (liggghts, yade)"
      fixed:
        type: object
        additionalProperties: false
        description: "raft units: D = sigma = mu = 1, T0 = mu D/sigma"
        properties:
          n: {type: integer, minimum: 2, default: 1304, description: "disks of the raft"}
          area_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.16, description: "area fraction of the disks"}
          ratio: {type: number, minimum: 1, default: 1.05, description: "R_> / R_<"}
          sstar: {type: number, exclusiveMinimum: 0, default: 0.1, description: "rupture gap s* [D] (YADE: 0.1 only)"}
          A: {type: number, exclusiveMinimum: 0, default: 100.0, description: "soft-core prefactor [sigma D^1/2]"}
          sigma: {type: number, exclusiveMinimum: 0, default: 1.0, description: "surface tension unit"}
          mu: {type: number, exclusiveMinimum: 0, default: 1.0, description: "viscosity unit"}
          rho: {type: number, exclusiveMinimum: 0, default: 1.0, description: "sphere density [mu^2/(sigma D)]; 1 from the rafts paper's inertia estimate (inertia prominent from gdot ~ mu/(rho_p D^2) ~ 1/T0)"}
          dt: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "[T0]"}
          gdot: {type: number, exclusiveMinimum: 0, description: "[1/T0]"}
          realization: {type: integer, minimum: 1, default: 1, description: "random realization"}
          strain_skip: {type: number, minimum: 0, default: 100.0, description: "strain before sampling"}
          strain_sample: {type: number, exclusiveMinimum: 0, default: 100.0, description: "strain of sampling"}
          samples: {type: integer, minimum: 1, default: 20, description: "snapshots sampled"}
          kn_yade: {type: number, exclusiveMinimum: 0, default: 7000.0, description: "YADE linear repulsion [sigma]"}
          time_scale: {type: number, exclusiveMinimum: 0, default: 100.0, description: "YADE time-unit rescale"}
          disk_eps: {type: number, exclusiveMinimum: 0, default: 1.7320508075688772, description: "disk diameter [D] of the experiment's clusters"}
          n_min_delta: {type: integer, minimum: 2, default: 5, description: "smallest cluster of the fractal-dimension fit"}
          skin: {type: number, exclusiveMinimum: 0, default: 0.1, description: "LIGGGHTS neighbour skin [D]"}
      sweep:
        type: object
        minProperties: 1
        additionalProperties: false
        properties:
          gdot: {$ref: "#/definitions/axis"}
          realization: {$ref: "#/definitions/axis"}
          rho: {$ref: "#/definitions/axis"}
          area_fraction: {$ref: "#/definitions/axis"}
  compression:
    type: object
    additionalProperties: false
    required: [agglomerate, fixed, sweep]
    properties:
      enabled: {type: boolean, default: true}
      engines:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [liggghts, yade]}
        default: [liggghts, yade]
      agglomerate:
        type: object
        additionalProperties: false
        properties:
          shape: {enum: [sphere, cylinder], default: sphere, description: "sphere or cylinder"}
          packing: {enum: [walls, cut], default: walls, description: "walls: packed inside the container; cut: cut from a periodic packing (bulk density, rough surface)"}
          radius: {type: number, exclusiveMinimum: 0, default: 2.0e-3, description: "[m]"}
          height: {type: number, exclusiveMinimum: 0, default: 4.0e-3, description: "cylinder height [m]"}
          eta: {type: number, exclusiveMinimum: 0, maximum: 0.66, default: 0.58, description: packing density}
          r1: {type: number, exclusiveMinimum: 0, default: 5.0e-4, description: "radius of the large spheres [m]"}
          r2: {type: number, exclusiveMinimum: 0, default: 2.5e-4, description: "radius of the small spheres [m]"}
          mixing: {type: number, minimum: 0, maximum: 1, default: 0.5, description: "volume fraction a of r1 (Eq. 7)"}
          binder_fraction: {type: number, exclusiveMinimum: 0, default: 0.05, description: "binder volume / particle volume, b (Eq. 2)"}
          kb: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.4, description: "bond radius factor, r_b = kb min(r, r')"}
          material_fraction: {type: number, minimum: 0, maximum: 1, default: 0.0, description: "fraction of bonds of material 2"}
          density: {type: number, exclusiveMinimum: 0, default: 2500.0, description: "particle density [kg/m^3]"}
          seed: {type: integer, minimum: 1, default: 1, description: "random seed of the packing and the bond materials"}
          overlap: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "residual overlap (relative to the smaller radius) at which the packing ends, spheres in contact (the BPM paper's §1.1); absent: spheres apart"}
          bonds: {enum: [binder, threshold], default: binder, description: "binder: the binder-volume rule (Eq. 2, spheres); threshold: the distance rule of the seed's cylinders"}
          bonds_per_particle: {type: number, exclusiveMinimum: 0, default: 4.02, description: "bonds / particles the distance threshold is chosen for (bonds: threshold; seed §3.3: 4.02)"}
      fixed:
        type: object
        additionalProperties: false
        properties:
          Ep1: {type: number, exclusiveMinimum: 0, default: 2.5e+8, description: "Young's modulus of particle material 1 [Pa]"}
          Ep2: {type: number, exclusiveMinimum: 0, default: 2.5e+8, description: "Young's modulus of particle material 2 [Pa]"}
          nup: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, default: 0.25, description: "Poisson's ratio of the particles"}
          e: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5, description: "coefficient of restitution"}
          mu: {type: number, minimum: 0, default: 0.3, description: "friction coefficient"}
          Eb1: {type: number, exclusiveMinimum: 0, default: 4.0e+7, description: "Young's modulus of bond material 1 [Pa]"}
          Eb2: {type: number, exclusiveMinimum: 0, default: 1.0e+7, description: "Young's modulus of bond material 2 [Pa]"}
          nub1: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, default: 0.3, description: "Poisson's ratio of bond material 1"}
          nub2: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, default: 0.3, description: "Poisson's ratio of bond material 2"}
          smax1: {type: number, minimum: 0, default: 1.0e+6, description: "tensile strength of bond material 1 [Pa]"}
          smax2: {type: number, minimum: 0, default: 1.0e+6, description: "tensile strength of bond material 2 [Pa]"}
          tmax1: {type: number, minimum: 0, default: 1.0e+6, description: "shear strength of bond material 1 [Pa]"}
          tmax2: {type: number, minimum: 0, default: 1.0e+6, description: "shear strength of bond material 2 [Pa]"}
          beta: {type: number, minimum: 0, default: 0.0, description: "bond damping ratio (default 0: ideally elastic bonds, the BPM paper's §1.2)"}
          criterion: {type: string, enum: [sum, separate, difference], default: sum, description: "bond breakage: sum (the BPM paper's Eqs. 5-6: axial + bending, shear + torsion), separate (each stress alone), difference (|bending - axial|, |torsion - shear|); LIGGGHTS only"}
          Eb_ratio: {type: number, exclusiveMinimum: 0, description: "E_D/E_C: sets Eb2 = Eb_ratio Eb1"}
          speed: {type: number, exclusiveMinimum: 0, default: 0.02, description: "plate speed [m/s]"}
          strain: {type: number, exclusiveMinimum: 0, default: 0.12, description: "plate travel / height"}
          stop_drop: {type: number, minimum: 0, exclusiveMaximum: 1, default: 0.0, description: "end the run once the force fell below (1 - stop_drop) of its peak after breakage; 0: run the whole strain"}
          stop_broken: {type: number, minimum: 0, exclusiveMaximum: 1, default: 1.0e-3, description: "fraction of the bonds that must have broken before a drop ends the run"}
          dt_safety: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: "dt / the bond and Rayleigh limit"}
          samples: {type: integer, minimum: 10, default: 300, description: "force-displacement samples"}
          skin_over_rmax: {type: number, exclusiveMinimum: 0, default: 0.2, description: "LIGGGHTS neighbour skin / r_max"}
      sweep:
        type: object
        minProperties: 1
        additionalProperties: false
        properties:
          mixing: {$ref: "#/definitions/axis"}
          material_fraction: {$ref: "#/definitions/axis"}
          Eb_ratio: {$ref: "#/definitions/axis"}
          Eb1: {$ref: "#/definitions/axis"}
          Ep1: {$ref: "#/definitions/axis"}
          speed: {$ref: "#/definitions/axis"}
          seed: {$ref: "#/definitions/axis"}
