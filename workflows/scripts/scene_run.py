"""Snakemake script: one sweep point of a scene, through the registry's run path
(``agglo.scenes.registry``: the same call as ``agglo run SCENE``)."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.registry import SCENES
from agglo.workflow import log_to

with log_to(snakemake.log[0], outputs=dict(snakemake.output)):
    SCENES[snakemake.params.scene].run(
        point=dict(snakemake.params.point),
        fixed=dict(snakemake.params.fixed),
        engine=dict(snakemake.params.engine),
        outputs=dict(snakemake.output),
        which=snakemake.wildcards.get("engine"),
        data=snakemake.input.get("data"),
        info=snakemake.input.get("info"),
        inputs=dict(snakemake.params.get("inputs") or {}),
    )
