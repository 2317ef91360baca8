"""Snakemake script: one erosion run at one parameter point."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.erosion import run_point
from agglo.workflow import log_to

with log_to(snakemake.log[0], outputs=dict(snakemake.output)):
    run_point(
        point=dict(snakemake.params.point),
        fixed=dict(snakemake.params.fixed),
        engine=dict(snakemake.params.engine),
        data=snakemake.input.data,
        info=snakemake.input.info,
        outputs=dict(snakemake.output),
    )
