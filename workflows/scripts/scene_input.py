"""Snakemake script: the input a scene's runs share (agglomerate, bed), through the registry's
generator of the scene (``agglo.scenes.registry``: outputs ``[0]`` the data, ``info`` the report)."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.registry import SCENES
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    SCENES[snakemake.params.scene].generate(
        dict(snakemake.params.inputs), data=snakemake.output[0], info=snakemake.output.info
    )
