"""Snakemake script: a scene's figures (and fit) from its collected table and the runs named
by the rule's ``runs`` input (any file of each run), through the registry."""

from pathlib import Path

# agglo is importable: the Snakefile puts analysis/ on PYTHONPATH
from agglo.scenes.registry import SCENES
from agglo.workflow import log_to

# one folder per run, in the rule's order
runs = list(dict.fromkeys(str(Path(f).parent) for f in snakemake.input.get("runs", [])))
with log_to(snakemake.log[0]):
    SCENES[snakemake.params.scene].draw(
        Path(str(snakemake.input.summary)).parent, Path(snakemake.output.figure).parent, runs or None
    )
