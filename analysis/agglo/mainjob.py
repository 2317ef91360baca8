"""The README's main job."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from .paths import repo_root


def snakemake_command(config: Path, cores: int | None = None) -> list[str]:
    """The Snakemake command of a sweep over ``config`` (main job, validation sweeps).

    Parameters
    ----------
    config : pathlib.Path
        The sweep's config file.
    cores : int, optional
        Cores for Snakemake (default: all).
    """
    root = repo_root()
    # the Snakemake of this environment (the .venv's 9.x), not the first one on
    # PATH: Debian's 7.21 fetches licence texts from the network for --report
    return [
        sys.executable,
        "-m",
        "snakemake",
        "--snakefile",
        str(root / "Snakefile"),
        "--directory",
        str(root),
        "--cores",
        str(cores) if cores else "all",
        "--configfile",
        str(config),
        # a failed point does not stop the others (its outputs are absent,
        # never partial); the failed points are listed at the end with the
        # reason from their logs, and Snakemake exits non-zero
        "--keep-going",
        # after an interrupted sweep, the same command finishes what is missing
        "--rerun-incomplete",
    ]


def main_job(out: str = "results/main-job", cores: int | None = None) -> int:
    """Run the default Snakemake sweep (``workflows/config/default.yaml``).

    It generates the wet agglomerates, runs the default impact sweep through
    ``liggghts-agglo``, analyses the runs and ends in the master-curve figures
    and the HTML report under ``results/``.

    Parameters
    ----------
    out : str
        Folder for the report (relative to the repository root).
    cores : int, optional
        Cores for Snakemake (default: all).

    Returns
    -------
    int
        Exit status of Snakemake.
    """
    root = repo_root()
    cmd = snakemake_command(root / "workflows" / "config" / "default.yaml", cores)
    status = subprocess.call(cmd, cwd=root)
    if status != 0:
        return status
    report = root / out / "report.html"
    report.parent.mkdir(parents=True, exist_ok=True)
    status = subprocess.call(cmd + ["--report", str(report)], cwd=root)
    if status == 0:
        print(f"\nmain job done: figures in {root / 'results' / 'figures'}, report {report}")
    return status
