# The BPM paper: bonded agglomerates compressed between plates, LIGGGHTS and YADE.

if scene_enabled("compression"):
    COMPRESSION = SCENES["compression"]
    COMPRESSION_SPACE = paramspace("compression")

    rule compression_run:
        input:
            code=SCENE_CODE["compression"],
        output:
            **run_outputs("compression", f"{RESULTS}/compression/{{engine}}/runs/{COMPRESSION_SPACE.wildcard_pattern}"),
        log:
            f"{RESULTS}/logs/compression_run/{{engine}}/{COMPRESSION_SPACE.wildcard_pattern}.log",
        wildcard_constraints:
            engine="|".join(REGISTRY["compression"].engines),
        params:
            scene="compression",
            point=lambda wildcards: COMPRESSION_SPACE.instance(wildcards),
            inputs=COMPRESSION["agglomerate"],
            fixed=COMPRESSION["fixed"],
            engine=ENGINE,
        threads: 1
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_run.py"


    rule compression_figures:
        input:
            summary=f"{RESULTS}/compression/summary.csv",
            runs=run_files("compression", "curve.csv"),
        output:
            figure=figure_output("compression"),
        log:
            f"{RESULTS}/logs/compression_figures.log",
        params:
            scene="compression",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_figures.py"
