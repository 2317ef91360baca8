# The erosion paper: wet agglomerates eroded in a sheared dry bed; the I_m master curve.

if scene_enabled("erosion"):
    EROSION = SCENES["erosion"]
    EROSION_SPACE = paramspace("erosion")

    rule erosion_bed:
        priority: PRIORITY["generator"]
        output:
            data=f"{RESULTS}/erosion/bed/bed.data",
            info=f"{RESULTS}/erosion/bed/bed.json",
        log:
            f"{RESULTS}/logs/erosion_bed.log",
        params:
            bed=EROSION["bed"],
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/erosion_bed.py"

    rule erosion_run:
        priority: PRIORITY["long"]
        input:
            code=SCENE_CODE["erosion"],
            data=rules.erosion_bed.output.data,
            info=rules.erosion_bed.output.info,
        output:
            **run_outputs("erosion", f"{RESULTS}/erosion/runs/{EROSION_SPACE.wildcard_pattern}"),
        log:
            f"{RESULTS}/logs/erosion_run/{EROSION_SPACE.wildcard_pattern}.log",
        params:
            scene="erosion",
            point=lambda wildcards: EROSION_SPACE.instance(wildcards),
            fixed=EROSION["fixed"],
            engine=ENGINE,
        threads: ENGINE.get("mpi_ranks", 1)
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_run.py"


    rule erosion_master_curve:
        input:
            summary=f"{RESULTS}/erosion/summary.csv",
        output:
            figure=figure_output("erosion"),
            fit=f"{RESULTS}/erosion/fit.csv",
        log:
            f"{RESULTS}/logs/erosion_master_curve.log",
        params:
            scene="erosion",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_figures.py"
