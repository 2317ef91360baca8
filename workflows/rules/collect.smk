# Every scene's collect rule, from the registry: its runs' summaries into one table
# (results/<scene>/summary.csv), one row per run.

for _scene in [s for s in REGISTRY if scene_enabled(s)]:

    rule:
        name:
            f"{_scene}_collect"
        input:
            run_files(_scene, "summary.csv"),
        output:
            f"{RESULTS}/{_scene}/summary.csv",
        log:
            f"{RESULTS}/logs/{_scene}_collect.log",
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/collect.py"
