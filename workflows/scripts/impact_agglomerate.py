"""Snakemake script: generate the wet agglomerate of the impact scene."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.impact import generate_agglomerate
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    generate_agglomerate(
        snakemake.params.agglomerate,
        data=snakemake.output.data,
        info=snakemake.output.info,
    )
