"""Snakemake script: one tidy table of all run summaries of a scene."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.workflow import collect_summaries, log_to

with log_to(snakemake.log[0]):
    collect_summaries(list(snakemake.input), snakemake.output[0])
