"""Snakemake script: one shear-fragmentation run at one parameter point."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.shear_fragmentation import run_point
from agglo.workflow import log_to

with log_to(snakemake.log[0], outputs=dict(snakemake.output)):
    run_point(
        point=dict(snakemake.params.point),
        fixed=dict(snakemake.params.fixed),
        engine=dict(snakemake.params.engine),
        agglomerate=snakemake.input.table,
        info=snakemake.input.info,
        outputs=dict(snakemake.output),
    )
