# The shear-fragmentation paper: fractal agglomerates breaking in simple shear; the Fa master curves.

if scene_enabled("shear_fragmentation"):
    SHEARFRAG = SCENES["shear_fragmentation"]
    SHEARFRAG_SPACE = paramspace("shear_fragmentation")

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
            agglomerate=lambda wildcards: {
                **SHEARFRAG["agglomerate"],
                **({"seed": int(float(wildcards.seed))} if SHEARFRAG_SEEDED else {}),
            },
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/shear_fragmentation_agglomerate.py"

    rule shear_fragmentation_run:
        priority: PRIORITY["short"]
        input:
            code=SCENE_CODE["shear_fragmentation"],
            data=realization_input(SHEARFRAG_AGG, SHEARFRAG_SEEDED, "cca_unit_radius.csv"),
            info=realization_input(SHEARFRAG_AGG, SHEARFRAG_SEEDED, "cca.json"),
        output:
            **run_outputs("shear_fragmentation", f"{RESULTS}/shear_fragmentation/runs/{SHEARFRAG_SPACE.wildcard_pattern}"),
        log:
            f"{RESULTS}/logs/shear_fragmentation_run/{SHEARFRAG_SPACE.wildcard_pattern}.log",
        params:
            scene="shear_fragmentation",
            point=lambda wildcards: SHEARFRAG_SPACE.instance(wildcards),
            fixed=SHEARFRAG["fixed"],
            engine=ENGINE,
        threads: ENGINE.get("mpi_ranks", 1)
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_run.py"


    rule shear_fragmentation_master_curve:
        input:
            summary=f"{RESULTS}/shear_fragmentation/summary.csv",
        output:
            figure=figure_output("shear_fragmentation"),
            fit=f"{RESULTS}/shear_fragmentation/fit.csv",
        log:
            f"{RESULTS}/logs/shear_fragmentation_master_curve.log",
        params:
            scene="shear_fragmentation",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_figures.py"
