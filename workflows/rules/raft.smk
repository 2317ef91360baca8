# The rafts paper: 2D wet granular rafts in linear shear flow, in LIGGGHTS and YADE;
# cluster statistics and the N_c ~ gdot^-beta law.

if scene_enabled("raft"):
    RAFT = SCENES["raft"]
    RAFT_SPACE = paramspace("raft")
    RAFT_ENGINES = RAFT.get("engines", ["liggghts", "yade"])

    rule raft_run:
        priority: PRIORITY["medium"]
        input:
            code=SCENE_CODE["raft"],
        output:
            summary=f"{RESULTS}/raft/{{engine}}/runs/{RAFT_SPACE.wildcard_pattern}/summary.csv",
            clusters=f"{RESULTS}/raft/{{engine}}/runs/{RAFT_SPACE.wildcard_pattern}/clusters.csv",
            euler=f"{RESULTS}/raft/{{engine}}/runs/{RAFT_SPACE.wildcard_pattern}/euler.csv",
            params=f"{RESULTS}/raft/{{engine}}/runs/{RAFT_SPACE.wildcard_pattern}/params.json",
        log:
            f"{RESULTS}/logs/raft_run/{{engine}}/{RAFT_SPACE.wildcard_pattern}.log",
        wildcard_constraints:
            engine="liggghts|yade",
        params:
            point=lambda wildcards: RAFT_SPACE.instance(wildcards),
            fixed=RAFT["fixed"],
            engine=ENGINE,
        threads: 1
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/raft_run.py"

    rule raft_collect:
        input:
            expand(
                f"{RESULTS}/raft/{{engine}}/runs/{{params}}/summary.csv",
                engine=RAFT_ENGINES,
                params=RAFT_SPACE.instance_patterns,
            ),
        output:
            f"{RESULTS}/raft/summary.csv",
        log:
            f"{RESULTS}/logs/raft_collect.log",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/collect.py"

    rule raft_master_curve:
        input:
            summary=rules.raft_collect.output,
            clusters=expand(
                f"{RESULTS}/raft/{{engine}}/runs/{{params}}/clusters.csv",
                engine=RAFT_ENGINES,
                params=RAFT_SPACE.instance_patterns,
            ),
        output:
            figure=report(f"{RESULTS}/figures/raft_cluster_statistics.png", category="2D wet rafts"),
            fit=f"{RESULTS}/raft/fit.csv",
        log:
            f"{RESULTS}/logs/raft_master_curve.log",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/raft_master_curve.py"
