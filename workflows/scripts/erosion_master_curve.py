"""Snakemake script: the I_m master curve of seed 001 with the collapse fit."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "analysis"))  # noqa: F821

from agglo.scenes.erosion import master_curve  # noqa: E402
from agglo.workflow import log_to  # noqa: E402

with log_to(snakemake.log[0]):  # noqa: F821
    master_curve(snakemake.input[0], figure=snakemake.output.figure, fit=snakemake.output.fit)  # noqa: F821
