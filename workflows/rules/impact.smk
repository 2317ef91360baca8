# The impact paper: wet agglomerate impacting a plane; the I_CS master curves.

if scene_enabled("impact"):
    IMPACT = SCENES["impact"]
    IMPACT_SPACE = paramspace("impact")

    rule impact_agglomerate:
        priority: PRIORITY["generator"]
        output:
            data=f"{RESULTS}/impact/agglomerate/agglomerate.data",
            info=f"{RESULTS}/impact/agglomerate/generator.json",
        log:
            f"{RESULTS}/logs/impact_agglomerate.log",
        params:
            agglomerate=IMPACT["agglomerate"],
            engine=ENGINE,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/impact_agglomerate.py"

    rule impact_run:
        priority: PRIORITY["long"]
        input:
            code=SCENE_CODE["impact"],
            data=rules.impact_agglomerate.output.data,
            info=rules.impact_agglomerate.output.info,
        output:
            **run_outputs("impact", f"{RESULTS}/impact/runs/{IMPACT_SPACE.wildcard_pattern}"),
        log:
            f"{RESULTS}/logs/impact_run/{IMPACT_SPACE.wildcard_pattern}.log",
        params:
            scene="impact",
            point=lambda wildcards: IMPACT_SPACE.instance(wildcards),
            fixed=IMPACT["fixed"],
            engine=ENGINE,
        threads: ENGINE.get("mpi_ranks", 1)
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_run.py"


    rule impact_master_curve:
        input:
            summary=f"{RESULTS}/impact/summary.csv",
        output:
            figure=figure_output("impact"),
            fit=f"{RESULTS}/impact/fit.csv",
        log:
            f"{RESULTS}/logs/impact_master_curve.log",
        params:
            scene="impact",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_figures.py"
