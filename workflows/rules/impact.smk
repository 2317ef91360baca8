# The impact paper: wet agglomerate impacting a plane; the I_CS master curves.

if scene_enabled("impact"):
    IMPACT = SCENES["impact"]

    rule impact_agglomerate:
        priority: PRIORITY["generator"]
        output:
            data=f"{RESULTS}/impact/agglomerate/agglomerate.data",
            info=f"{RESULTS}/impact/agglomerate/generator.json",
        log:
            f"{RESULTS}/logs/impact_agglomerate.log",
        params:
            scene="impact",
            inputs=IMPACT["agglomerate"],
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_input.py"

    # the shared input of the run rule (workflows/rules/runs.smk)
    RUN_INPUTS["impact"] = dict(data=rules.impact_agglomerate.output.data, info=rules.impact_agglomerate.output.info)
