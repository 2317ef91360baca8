"""Snakemake script: force-displacement curves and breakage quantities of the BPM paper."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.compression import figures
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    figures(snakemake.input.summary[0], list(snakemake.input.curves), figure=snakemake.output.figure)
