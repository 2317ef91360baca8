# The rafts paper: 2D wet granular rafts in linear shear flow, in LIGGGHTS and YADE;
# cluster statistics and the N_c ~ gdot^-beta law.

if scene_enabled("raft"):
    RAFT = SCENES["raft"]
    RAFT_SPACE = paramspace("raft")

    rule raft_run:
        priority: PRIORITY["medium"]
        input:
            code=SCENE_CODE["raft"],
        output:
            **run_outputs("raft", f"{RESULTS}/raft/{{engine}}/runs/{RAFT_SPACE.wildcard_pattern}"),
        log:
            f"{RESULTS}/logs/raft_run/{{engine}}/{RAFT_SPACE.wildcard_pattern}.log",
        wildcard_constraints:
            engine="|".join(REGISTRY["raft"].engines),
        params:
            scene="raft",
            point=lambda wildcards: RAFT_SPACE.instance(wildcards),
            fixed=RAFT["fixed"],
            engine=ENGINE,
        threads: 1
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_run.py"


    rule raft_master_curve:
        input:
            summary=f"{RESULTS}/raft/summary.csv",
            runs=run_files("raft", "clusters.csv"),
        output:
            figure=figure_output("raft"),
            fit=f"{RESULTS}/raft/fit.csv",
        log:
            f"{RESULTS}/logs/raft_master_curve.log",
        params:
            scene="raft",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_figures.py"
