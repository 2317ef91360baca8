"""Size ladder of the impact scene (the impact paper): the same points with agglomerates of growing N.

Reads ``benchmarks/impact_ladder.yaml`` (sizes, points, the agglomerate's and
the runs' settings), makes one agglomerate per size with the scene's
generator and runs every point on it with the scene's run function (rule
``impact_run``), until the deposit is at rest in shape.  Resumes: a run whose
``summary.csv`` exists in ``--work``, or whose row is in the committed table, is not
run again (a later session goes on from the committed table).  After every run the
table ``docs/validation/impact/ladder/summary.csv`` is rewritten: one row per
run with N, D_0, D_0/<d>, I_CS, I_CS carried to the seed's D_0 (I_CS ~ 1/D_0
at fixed gamma_s, eta, v_i: D_0 grows as N^(1/3)), the observables, the
readings of sigma_p (``agglo.validation.IMPACT_READINGS``), at_rest and the
run time.

    .venv/bin/python benchmarks/impact_ladder.py --work /tmp/impact-ladder --jobs 1
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from agglo import validation
from agglo.scenes import impact as sc
from agglo.workflow import atomic_write_csv, atomic_write_text
from convergence import run_outputs

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "benchmarks" / "impact_ladder.yaml"
TABLE = ROOT / "docs" / "validation" / "impact" / "ladder" / "summary.csv"


def run_folder(work: Path, n: int, point: dict[str, float]) -> Path:
    """The folder of one run: ``<work>/n<N>/gamma~../eta~../v0~..``."""
    return work / f"n{n}" / "/".join(f"{k}~{float(v):g}" for k, v in point.items())


def run_one(args: tuple[int, dict[str, float], dict[str, Any], dict[str, Any], str]) -> Path:
    """One point on the size-``n`` agglomerate; returns its folder."""
    n, point, fixed, engine, work = args
    folder = run_folder(Path(work), n, point)
    agg = Path(work) / f"n{n}" / "agglomerate"
    outputs = run_outputs(folder, ("summary", "series", "stress"))
    sc.run_point(point, fixed, engine, agg / "agglomerate.data", agg / "generator.json", outputs)
    return folder


def ladder_row(n: int, folder: Path) -> dict[str, float]:
    """One run's row of the ladder table (from its summary and stress table)."""
    summary = pd.read_csv(folder / "summary.csv").iloc[0]
    stress = pd.read_csv(folder / "stress.csv")
    readings = validation.impact_readings([(summary, stress)]).iloc[0]
    d_mean = float(summary["gamma"]) / float(summary["sigma_c"])
    D0 = float(summary["D0"])
    row = {
        "n": n,
        **{k: float(summary[k]) for k in ("gamma", "eta", "v0", "v_i")},
        "D0": D0,
        "D0_over_d": D0 / d_mean,
        "I_CS": float(summary["I_CS"]),
        "I_CS_at_seed_D0": float(summary["I_CS"]) * (n / validation.SEED_IMPACT_N) ** (1.0 / 3.0),
        **{
            k: float(summary[k])
            for k in (
                "sigma_p_over_sigma_c",
                "D_stop_over_D0",
                "D_stop_all_over_D0",
                "deposit_fraction",
                "Z_lost",
            )
        },
        **{
            k: float(v)
            for k, v in readings.items()
            if k.endswith("_over_sigma_c") and k != "sigma_p_over_sigma_c"
        },
        "N_b_peak": float(summary["N_b_peak"]),
        "at_rest": float(summary["at_rest"]),
        "t_end": float(summary["t_end"]),
        "wall_seconds": float(summary["wall_seconds"]),
    }
    return row


KEY = ["n", "gamma", "eta", "v0"]


def committed_runs() -> set[tuple[float, ...]]:
    """The (n, gamma, eta, v0) of the runs the committed ladder table already has (a later
    session goes on from them)."""
    if not TABLE.exists():
        return set()
    return {tuple(float(v) for v in row) for row in pd.read_csv(TABLE)[KEY].itertuples(index=False)}


def run_key(n: int, point: dict[str, float]) -> tuple[float, ...]:
    """A run's (n, gamma, eta, v0), as in :func:`committed_runs`."""
    return (float(n), *(float(point[k]) for k in KEY[1:]))


def write_table(work: Path, sizes: list[int], points: list[dict[str, float]]) -> pd.DataFrame:
    """Rewrite the ladder table from every finished run in ``work`` and the rows already
    committed (a run made in ``work`` replaces its committed row)."""
    rows = [
        ladder_row(n, run_folder(work, n, p))
        for n in sizes
        for p in points
        if (run_folder(work, n, p) / "summary.csv").exists()
    ]
    table = pd.DataFrame(rows)
    if TABLE.exists():
        table = pd.concat([table, pd.read_csv(TABLE)], ignore_index=True)
    if len(table):
        table = table.drop_duplicates(KEY, keep="first").sort_values(KEY).reset_index(drop=True)
        atomic_write_csv(TABLE, table)
    return table


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(CONFIG))
    parser.add_argument("--work", required=True, help="folder of the runs (kept; resumes)")
    parser.add_argument("--jobs", type=int, default=1, help="runs at a time")
    parser.add_argument("--ranks", type=int, default=1, help="MPI ranks per run")
    parser.add_argument("--sizes", default="", help="comma-separated subset of the config's sizes")
    parser.add_argument("--points", default="", help="comma-separated indices of the config's points to run")
    parser.add_argument(
        "--tables-only", action="store_true", help="rewrite the tables and figure from --work"
    )
    args = parser.parse_args()
    cfg = yaml.safe_load(Path(args.config).read_text())
    all_sizes = [int(n) for n in cfg["sizes"]]
    sizes = [n for n in all_sizes if not args.sizes or str(n) in args.sizes.split(",")]
    points = [{k: float(v) for k, v in p.items()} for p in cfg["points"]]
    work = Path(args.work)
    engine = {"timeout_s": 14400, "mpi_ranks": args.ranks}
    done = committed_runs()
    for n in [] if args.tables_only else sizes:
        agg = work / f"n{n}" / "agglomerate"
        chosen = [points[int(k)] for k in args.points.split(",")] if args.points else points
        pending = [
            p
            for p in chosen
            if not (run_folder(work, n, p) / "summary.csv").exists() and run_key(n, p) not in done
        ]
        if pending and not (agg / "generator.json").exists():
            agg.mkdir(parents=True, exist_ok=True)
            sc.generate_agglomerate(
                {**cfg["agglomerate"], "n": n}, agg / "agglomerate.data", agg / "generator.json"
            )
        todo = pending
        if not todo:
            continue
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            for folder in pool.map(run_one, [(n, p, cfg["fixed"], engine, str(work)) for p in todo]):
                print(f"done: {folder}", flush=True)
                write_table(work, all_sizes, points)
    table = write_table(work, all_sizes, points)
    print(table.to_string(index=False))
    if table["n"].nunique() >= 2:
        repro = validation.impact_ladder_reproduction(table)
        atomic_write_csv(TABLE.with_name("reproduction.csv"), repro)
        atomic_write_text(TABLE.with_name("reproduction.md"), validation.impact_ladder_markdown(repro) + "\n")
        validation.impact_ladder_figure(table, TABLE.with_name("impact_ladder.png"))
        print(validation.impact_ladder_markdown(repro))


if __name__ == "__main__":
    main()
