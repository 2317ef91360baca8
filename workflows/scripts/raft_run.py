"""Snakemake script: one raft run (one engine, one parameter point)."""

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.raft import run_point
from agglo.workflow import log_to

with log_to(snakemake.log[0], outputs=dict(snakemake.output)):
    run_point(
        point=dict(snakemake.params.point),
        fixed=dict(snakemake.params.fixed),
        engine=dict(snakemake.params.engine),
        which=snakemake.wildcards.engine,
        outputs=dict(snakemake.output),
    )
