"""Command line: ``agglo doctor``, ``agglo main-job``."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from . import __version__


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``agglo`` command (also ``python -m agglo``).

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status.
    """
    parser = argparse.ArgumentParser(prog="agglo", description="agglo: DEM studies of particle agglomerates")
    parser.add_argument("--version", action="version", version=f"agglo {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser(
        "doctor", help="report LIGGGHTS, YADE, MPI, Snakemake and the plugin; say how to fix what is missing"
    )
    job = sub.add_parser("main-job", help="the README's main job (demo run through liggghts-agglo)")
    job.add_argument("--out", default="results/main-job", help="output folder (default: %(default)s)")
    args = parser.parse_args(argv)
    if args.command == "doctor":
        from .doctor import report

        return report()
    if args.command == "main-job":
        from .mainjob import main_job

        return main_job(args.out)
    parser.error(f"unknown command {args.command}")
    return 2


if __name__ == "__main__":
    sys.exit(main())
