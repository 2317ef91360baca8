"""Snakemake script: the sheared bed of the erosion scene with its wet agglomerates."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "analysis"))  # noqa: F821

from agglo.scenes.erosion import build_bed  # noqa: E402
from agglo.workflow import log_to  # noqa: E402

with log_to(snakemake.log[0]):  # noqa: F821
    build_bed(dict(snakemake.params.bed), data=snakemake.output.data, info=snakemake.output.info)  # noqa: F821
