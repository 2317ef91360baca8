# Every scene's run, collect and figure rules, from the registry (agglo.scenes.registry):
#   <scene>_run            one point (and engine, for a scene with several): the run's files
#   <scene>_collect        results/<scene>/summary.csv, one row per run
#   <scene>_master_curve   its figure and fit.csv (<scene>_figures for a scene that fits nothing)
# A scene's own .smk file holds the rule of its shared input, if it has one, and names it in
# RUN_INPUTS; everything else a scene's rules need is its registry entry.

for _scene in [s for s in REGISTRY if scene_enabled(s)]:
    _sc = REGISTRY[_scene]
    _space = paramspace(_scene)
    _engine = "{engine}/" if _sc.per_engine else ""
    _shared = _sc.input is not None and _sc.input.shared
    _figures = f"{_scene}_master_curve" if _sc.fit else f"{_scene}_figures"

    rule:
        name:
            f"{_scene}_run"
        priority: PRIORITY.get(_sc.priority, 0)
        input:
            code=SCENE_CODE[_scene],
            **RUN_INPUTS.get(_scene, {}),
        output:
            **run_outputs(_scene, _sc.run_dir(RESULTS, _space.wildcard_pattern)),
        log:
            f"{RESULTS}/logs/{_scene}_run/{_engine}{_space.wildcard_pattern}.log",
        wildcard_constraints:
            engine="|".join(_sc.engines),
        params:
            scene=_scene,
            point=lambda wildcards, space=_space: space.instance(wildcards),
            fixed=SCENES[_scene]["fixed"],
            engine=ENGINE,
            # a scene that builds its input per run gets the config's section of it
            inputs=SCENES[_scene].get(_sc.input.section, {}) if _sc.input and not _shared else {},
        threads: ENGINE.get("mpi_ranks", 1) if _sc.mpi else 1
        resources:
            runtime=lambda wildcards: int(ENGINE.get("timeout_s", 1800) / 60) + 1,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_run.py"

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

    rule:
        name:
            _figures
        input:
            summary=f"{RESULTS}/{_scene}/summary.csv",
            runs=run_files(_scene, _sc.figure_runs) if _sc.figure_runs else [],
        output:
            figure=figure_output(_scene),
            **({"fit": f"{RESULTS}/{_scene}/fit.csv"} if _sc.fit else {}),
        log:
            f"{RESULTS}/logs/{_figures}.log",
        params:
            scene=_scene,
        conda:
            "../envs/agglo.yaml"
        script:
            "../scripts/scene_figures.py"
