"""Snakemake script: one tidy table of all run summaries of a scene."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1] / "analysis"))  # noqa: F821

from agglo.workflow import collect_summaries, log_to  # noqa: E402

with log_to(snakemake.log[0]):  # noqa: F821
    collect_summaries(list(snakemake.input), snakemake.output[0])  # noqa: F821
