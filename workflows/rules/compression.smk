# The BPM paper: bonded agglomerates compressed between plates, LIGGGHTS and YADE.

if scene_enabled("compression"):
    COMPRESSION = SCENES["compression"]
    COMPRESSION_SPACE = paramspace("compression")
    COMPRESSION_ENGINES = COMPRESSION.get("engines", ["liggghts", "yade"])

    rule compression_run:
        input:
            code=SCENE_CODE["compression"],
        output:
            summary=f"{RESULTS}/compression/{{engine}}/runs/{COMPRESSION_SPACE.wildcard_pattern}/summary.csv",
            curve=f"{RESULTS}/compression/{{engine}}/runs/{COMPRESSION_SPACE.wildcard_pattern}/curve.csv",
            params=f"{RESULTS}/compression/{{engine}}/runs/{COMPRESSION_SPACE.wildcard_pattern}/params.json",
        log:
            f"{RESULTS}/logs/compression_run/{{engine}}/{COMPRESSION_SPACE.wildcard_pattern}.log",
        wildcard_constraints:
            engine="liggghts|yade",
        params:
            point=lambda wildcards: COMPRESSION_SPACE.instance(wildcards),
            agglomerate=COMPRESSION["agglomerate"],
            fixed=COMPRESSION["fixed"],
            engine=ENGINE,
        threads: 1
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/compression_run.py"

    rule compression_collect:
        input:
            expand(
                f"{RESULTS}/compression/{{engine}}/runs/{{params}}/summary.csv",
                engine=COMPRESSION_ENGINES,
                params=COMPRESSION_SPACE.instance_patterns,
            ),
        output:
            f"{RESULTS}/compression/summary.csv",
        log:
            f"{RESULTS}/logs/compression_collect.log",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/collect.py"

    rule compression_figures:
        input:
            summary=rules.compression_collect.output,
            curves=expand(
                f"{RESULTS}/compression/{{engine}}/runs/{{params}}/curve.csv",
                engine=COMPRESSION_ENGINES,
                params=COMPRESSION_SPACE.instance_patterns,
            ),
        output:
            figure=report(f"{RESULTS}/figures/compression_breakage.png", category="compression (bonded agglomerates)"),
        log:
            f"{RESULTS}/logs/compression_figures.log",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/compression_figures.py"
