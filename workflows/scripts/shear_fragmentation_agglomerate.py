"""Snakemake script: the CCA agglomerate of the shear-fragmentation scene (unit radius)."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.shear_fragmentation import generate_agglomerate
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    generate_agglomerate(
        snakemake.params.agglomerate, table=snakemake.output.table, info=snakemake.output.info
    )
