"""What sets the impact strength sigma_p/sigma_c (the impact paper): one change at a time.

The size ladder's four points (``benchmarks/impact_ladder.yaml``) on its
1000-sphere agglomerate, each run 6 ms after the release (the peak is over
within about 1 ms of the contact), under the base settings and variants
that change one thing: the time step (the seed's 2e-8 s), the contact
(no contact damping, k_n and k_t x0.1 and x10), the liquid volume
(d_rupt/d_min 0.05 and 0.2; the seed gives none) and the lubrication
roughness (delta0 x10; the seed gives none).  Every run also reports the
readings of Eq. 11 and of the peak that need no other run
(``agglo.validation.IMPACT_READINGS``: all pairs, the bridges' own forces,
the compressive bonds, the five samples around the peak, coarser sampling)
and the agglomerate's height at the peak (a bound on a current V_a).

Writes ``docs/validation/impact/strength/variants.csv`` (one row per variant
and point: sigma_p/sigma_c under every reading, the published Eq. 14 at the
run's I_CS and their ratio) and prints the medians per variant.

    .venv/bin/python benchmarks/impact_strength.py --work /tmp/impact-strength --jobs 1
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from agglo import validation
from agglo.scenes import impact as sc
from agglo.workflow import atomic_write_csv
from convergence import run_outputs

ROOT = Path(__file__).resolve().parents[1]
LADDER = ROOT / "benchmarks" / "impact_ladder.yaml"
TABLE = ROOT / "docs" / "validation" / "impact" / "strength" / "variants.csv"
N = 1000
BASE: dict[str, Any] = {
    "drupt_over_dmin": 0.1,
    "dt": 5e-8,
    "relax_steps": 20000,
    "impact_time": 0.006,
    "every": 80,
}
# label -> the settings it changes (every 4 us of sampling at each dt)
VARIANTS: dict[str, dict[str, Any]] = {
    "base": {},
    "dt 2e-8 s (the seed's)": {"dt": 2e-8, "every": 200, "relax_steps": 50000},
    "no contact damping (gamma_n = gamma_t = 0)": {"gn": 0.0, "gt": 0.0},
    "k_n, k_t x0.1": {"kn": 1e5, "kt": 8e4},
    "k_n, k_t x10 (dt 1.5e-8 s)": {"kn": 1e7, "kt": 8e6, "dt": 1.5e-8, "every": 267, "relax_steps": 66667},
    "d_rupt/d_min 0.05": {"drupt_over_dmin": 0.05},
    "d_rupt/d_min 0.2": {"drupt_over_dmin": 0.2},
    "delta0 x10 (5e-3 d_min)": {"delta0_over_dmin": 5e-3},
}


def run_one(args: tuple[str, dict[str, float], str, str]) -> dict[str, Any]:
    """One variant on one point; returns its row."""
    label, point, agg_dir, work = args
    agg = Path(agg_dir)
    folder = (
        Path(work)
        / label.split(" (")[0].replace(" ", "_").replace(",", "").replace("/", "_")
        / ("_".join(f"{k}{v:g}" for k, v in point.items()))
    )
    outputs = run_outputs(folder, ("summary", "series", "stress"))
    if not Path(outputs["summary"]).exists():
        sc.run_point(
            point,
            {**BASE, **VARIANTS[label]},
            {"timeout_s": 7200},
            agg / "agglomerate.data",
            agg / "generator.json",
            outputs,
        )
    summary = pd.read_csv(outputs["summary"]).iloc[0]
    readings = validation.impact_readings([(summary, pd.read_csv(outputs["stress"]))]).iloc[0]
    published = validation.impact_published("sigma_p_over_sigma_c", float(summary["I_CS"]))
    row: dict[str, Any] = {"variant": label, **point, "I_CS": float(summary["I_CS"]), "published": published}
    for key in validation.IMPACT_READINGS:
        row[f"{key}_over_sigma_c"] = float(readings[f"{key}_over_sigma_c"])
    row["ratio_to_published"] = row["sigma_p_over_sigma_c"] / published
    row["height_at_peak_over_H0"] = float(summary["height_at_peak_over_H0"])
    row["wall_seconds"] = float(summary["wall_seconds"])
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", required=True, help="folder of the runs (kept; resumes)")
    parser.add_argument("--agglomerate", default="", help="folder with agglomerate.data and generator.json")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument(
        "--points", default="", help="comma-separated indices of the ladder's points (default: all)"
    )
    args = parser.parse_args()
    cfg = yaml.safe_load(LADDER.read_text())
    points = [{k: float(v) for k, v in p.items()} for p in cfg["points"]]
    if args.points:
        points = [points[int(k)] for k in args.points.split(",")]
    work = Path(args.work)
    agg = Path(args.agglomerate) if args.agglomerate else work / "agglomerate"
    if not (agg / "generator.json").exists():
        agg.mkdir(parents=True, exist_ok=True)
        sc.generate_agglomerate(
            {**cfg["agglomerate"], "n": N}, agg / "agglomerate.data", agg / "generator.json"
        )
    tasks = [(label, p, str(agg), str(work)) for label in VARIANTS for p in points]
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        table = pd.DataFrame(list(pool.map(run_one, tasks)))
    atomic_write_csv(TABLE, table)
    base = table[table["variant"] == "base"].set_index(["gamma", "eta", "v0"])["sigma_p_over_sigma_c"]
    table["ratio_to_base"] = [
        r["sigma_p_over_sigma_c"] / base.loc[(r["gamma"], r["eta"], r["v0"])] for _, r in table.iterrows()
    ]
    print("| variant | sigma_p / published (median, range) | sigma_p / base (median) |")
    print("|---|---|---|")
    for label, sel in table.groupby("variant", sort=False):
        r = sel["ratio_to_published"]
        print(
            f"| {label} | {np.median(r):.3g} ({r.min():.3g}-{r.max():.3g}) | {np.median(sel['ratio_to_base']):.3g} |"
        )
    base_rows = table[table["variant"] == "base"]
    print("\n| reading (base runs) | median / published |\n|---|---|")
    for key in validation.IMPACT_READINGS:
        ratio = base_rows[f"{key}_over_sigma_c"] / base_rows["published"]
        print(f"| {key} | {np.median(ratio):.3g} |")
    print(
        f"\nheight at the peak / at release: {base_rows['height_at_peak_over_H0'].min():.3f}-"
        f"{base_rows['height_at_peak_over_H0'].max():.3f}"
    )


if __name__ == "__main__":
    main()
