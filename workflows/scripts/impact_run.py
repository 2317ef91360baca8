"""Snakemake script: one impact run at one parameter point."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.impact import run_point
from agglo.workflow import log_to

with log_to(snakemake.log[0]):  # noqa: F821
    run_point(
        point=dict(snakemake.params.point),  # noqa: F821
        fixed=dict(snakemake.params.fixed),  # noqa: F821
        engine=dict(snakemake.params.engine),  # noqa: F821
        data=snakemake.input.data,  # noqa: F821
        info=snakemake.input.info,  # noqa: F821
        outputs=dict(snakemake.output),  # noqa: F821
    )
