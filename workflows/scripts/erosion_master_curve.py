"""Snakemake script: the I_m master curve of the erosion paper with the collapse fit."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.erosion import master_curve
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    master_curve(snakemake.input[0], figure=snakemake.output.figure, fit=snakemake.output.fit)
