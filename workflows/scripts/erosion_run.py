"""Snakemake script: one erosion run at one parameter point."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "analysis"))  # noqa: F821

from agglo.scenes.erosion import run_point  # noqa: E402
from agglo.workflow import log_to  # noqa: E402

with log_to(snakemake.log[0]):  # noqa: F821
    run_point(
        point=dict(snakemake.params.point),  # noqa: F821
        fixed=dict(snakemake.params.fixed),  # noqa: F821
        engine=dict(snakemake.params.engine),  # noqa: F821
        data=snakemake.input.data,  # noqa: F821
        info=snakemake.input.info,  # noqa: F821
        outputs=dict(snakemake.output),  # noqa: F821
    )
