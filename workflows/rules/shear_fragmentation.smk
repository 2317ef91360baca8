# The shear-fragmentation paper: fractal agglomerates breaking in simple shear; the Fa master curves.

if scene_enabled("shear_fragmentation"):
    SHEARFRAG = SCENES["shear_fragmentation"]

    # CCA realizations: a sweep axis `seed` gives every seed its own agglomerate
    SHEARFRAG_SEEDED = "seed" in SHEARFRAG["sweep"]
    SHEARFRAG_AGG = os.path.join(RESULTS, "shear_fragmentation", "agglomerate")

    rule shear_fragmentation_agglomerate:
        priority: PRIORITY["generator"]
        output:
            table=realization_path(SHEARFRAG_AGG, SHEARFRAG_SEEDED, "cca_unit_radius.csv"),
            info=realization_path(SHEARFRAG_AGG, SHEARFRAG_SEEDED, "cca.json"),
        log:
            realization_path(os.path.join(RESULTS, "logs"), SHEARFRAG_SEEDED, "shear_fragmentation_agglomerate.log"),
        params:
            scene="shear_fragmentation",
            inputs=lambda wildcards: {
                **SHEARFRAG["agglomerate"],
                **({"seed": int(float(wildcards.seed))} if SHEARFRAG_SEEDED else {}),
            },
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_input.py"

    # the shared input of the run rule (workflows/rules/runs.smk): the run's realization
    RUN_INPUTS["shear_fragmentation"] = dict(
        data=realization_input(SHEARFRAG_AGG, SHEARFRAG_SEEDED, "cca_unit_radius.csv"),
        info=realization_input(SHEARFRAG_AGG, SHEARFRAG_SEEDED, "cca.json"),
    )
