# The erosion paper: wet agglomerates eroded in a sheared dry bed; the I_m master curve.

if scene_enabled("erosion"):
    EROSION = SCENES["erosion"]

    rule erosion_bed:
        priority: PRIORITY["generator"]
        output:
            data=f"{RESULTS}/erosion/bed/bed.data",
            info=f"{RESULTS}/erosion/bed/bed.json",
        log:
            f"{RESULTS}/logs/erosion_bed.log",
        params:
            scene="erosion",
            inputs=EROSION["bed"],
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_input.py"

    # the shared input of the run rule (workflows/rules/runs.smk)
    RUN_INPUTS["erosion"] = dict(data=rules.erosion_bed.output.data, info=rules.erosion_bed.output.info)
