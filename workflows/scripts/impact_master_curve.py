"""Snakemake script: the I_CS master curves of the impact paper with fits."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.impact import master_curves
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    master_curves(snakemake.input[0], figure=snakemake.output.figure, fit=snakemake.output.fit)
