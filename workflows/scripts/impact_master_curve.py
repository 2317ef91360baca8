"""Snakemake script: the I_CS master curves of seed 003 with fits."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "analysis"))  # noqa: F821

from agglo.scenes.impact import master_curves  # noqa: E402
from agglo.workflow import log_to  # noqa: E402

with log_to(snakemake.log[0]):  # noqa: F821
    master_curves(snakemake.input[0], figure=snakemake.output.figure, fit=snakemake.output.fit)  # noqa: F821
