"""Snakemake script: the Fa master curves of the shear-fragmentation paper with power-law fits."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.shear_fragmentation import master_curves
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    master_curves(snakemake.input[0], figure=snakemake.output.figure, fit=snakemake.output.fit)
