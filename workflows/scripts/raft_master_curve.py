"""Snakemake script: P(N), its collapse, N vs R_g and N_c vs gdot of the rafts paper, both engines."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.raft import master_curves
from agglo.workflow import log_to

with log_to(snakemake.log[0]):
    master_curves(
        list(snakemake.input.clusters),
        snakemake.input.summary[0],
        figure=snakemake.output.figure,
        fit=snakemake.output.fit,
    )
