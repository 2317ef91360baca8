"""Snakemake script: generate the wet agglomerate of the impact scene."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "analysis"))  # noqa: F821

from agglo.scenes.impact import generate_agglomerate  # noqa: E402
from agglo.workflow import log_to  # noqa: E402

with log_to(snakemake.log[0]):  # noqa: F821
    generate_agglomerate(
        snakemake.params.agglomerate,  # noqa: F821
        data=snakemake.output.data,  # noqa: F821
        info=snakemake.output.info,  # noqa: F821
    )
