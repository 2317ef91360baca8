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
  scenes:
    type: object
    additionalProperties: false
    minProperties: 1
    properties:
      impact:
        $ref: "#/definitions/impact"
      erosion:
        $ref: "#/definitions/erosion"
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
          density: {type: number, exclusiveMinimum: 0, default: 2600.0}
          phi: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.66, default: 0.62}
          seed: {type: integer, minimum: 1, default: 1}
          compaction_steps: {type: integer, minimum: 100, default: 20000}
          compaction_relax_steps: {type: integer, minimum: 0, default: 5000}
      fixed:
        type: object
        additionalProperties: false
        description: parameters of every run (a swept parameter overrides its value here)
        properties:
          gamma: {type: number, minimum: 0, description: "surface tension [N/m]"}
          eta: {type: number, minimum: 0, description: "viscosity [Pa s]"}
          v0: {type: number, minimum: 0, description: "initial speed toward the plane [m/s]"}
          drupt_over_dmin: {type: number, exclusiveMinimum: 0, description: "liquid content as d_rupt/d_min"}
          delta0_over_dmin: {type: number, exclusiveMinimum: 0, default: 0.0005}
          kn: {type: number, exclusiveMinimum: 0, default: 1.0e+6}
          kt: {type: number, exclusiveMinimum: 0, default: 8.0e+5}
          gn: {type: number, minimum: 0, default: 0.5}
          gt: {type: number, minimum: 0, default: 0.5}
          mu: {type: number, minimum: 0, default: 0.5}
          g: {type: number, minimum: 0, default: 9.81}
          dt: {type: number, exclusiveMinimum: 0, default: 2.0e-7}
          relax_steps: {type: integer, minimum: 0, default: 5000}
          impact_time: {type: number, exclusiveMinimum: 0, description: "time after release [s]"}
          every: {type: integer, minimum: 1, default: 20}
          pair_every: {type: integer, minimum: 1, default: 200}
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
          density: {type: number, exclusiveMinimum: 0, default: 2600.0}
          cell_over_dmin: {type: number, minimum: 6, default: 10.0, description: periodic cell edge / d_min}
          height_over_dmin: {type: number, minimum: 8, default: 20.0, description: loose bed height / d_min}
          sigma_p: {type: number, exclusiveMinimum: 0, default: 100.0, description: "normal stress on the top wall [Pa]"}
          kn: {type: number, exclusiveMinimum: 0, default: 1000.0}
          gn: {type: number, minimum: 0, default: 0.05}
          prepare_steps: {type: integer, minimum: 100, default: 30000}
          heights:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
            description: heights of agglomerates A and B as fractions of the gap
          n_wet: {type: integer, minimum: 2, default: 80, description: particles per agglomerate}
          seed: {type: integer, minimum: 1, default: 1}
      fixed:
        type: object
        additionalProperties: false
        properties:
          gamma: {type: number, minimum: 0}
          eta: {type: number, minimum: 0}
          shear_velocity: {type: number, exclusiveMinimum: 0, description: "top wall velocity [m/s]"}
          drupt_over_dmin: {type: number, exclusiveMinimum: 0}
          density_ratio: {type: number, exclusiveMinimum: 0, default: 1.0, description: "alpha_r = rho_dry / rho_wet"}
          delta0_over_dmin: {type: number, exclusiveMinimum: 0, default: 0.0005}
          kn: {type: number, exclusiveMinimum: 0}
          kt_over_kn: {type: number, exclusiveMinimum: 0, default: 0.8}
          gn: {type: number, minimum: 0}
          gt_over_gn: {type: number, minimum: 0, default: 1.0}
          mu: {type: number, minimum: 0, default: 0.3}
          dt: {type: number, exclusiveMinimum: 0}
          relax_steps: {type: integer, minimum: 0, default: 5000}
          shear_time: {type: number, exclusiveMinimum: 0}
          every: {type: integer, minimum: 1, default: 200}
          snap_every: {type: integer, minimum: 1, default: 5000}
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
