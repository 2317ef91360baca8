"""Snakemake script: the particle pictures of a few runs of one scene in one figure."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.pictures import scene_montage
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    scene_montage(snakemake.wildcards.scene, snakemake.input[0], snakemake.output[0])
