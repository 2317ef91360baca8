"""Snakemake script: the sheared bed of the erosion scene with its wet agglomerates."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.erosion import build_bed
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    build_bed(dict(snakemake.params.bed), data=snakemake.output.data, info=snakemake.output.info)
