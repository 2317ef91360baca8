"""Run time against error of the impact scene (the impact paper): time step, run length, sampling.

One 600-particle agglomerate (the default sweep's generator settings), two
points of the default sweep at the ends of its I_CS range; every variant
runs both points with the scene's own run function (rule impact_run).
Observables: sigma_p/sigma_c (Eq. 11 over the capillary bonds, the five
largest samples of a 4 us sampling), D_stop/D_0 and Z_lost.

- ``--study dt``: the time step at a fixed 10 ms after release, 1 ms of
  relaxation and 2 us sampling (the 4 us series is every second sample);
  reference: the smallest dt.
- ``--study length``: the run length at one dt (``--dt``), reference the
  longest run.
- ``--study size``: the agglomerate's size (``--sizes`` particles) at one
  point (gamma_s 14.4 N/m, eta 10 mPa s, v0 3 m/s, which comes to rest
  within about 11 ms at 1000 particles), each run until the deposit is at rest
  (at most 40 ms), at ``--dt``; no reference (a different agglomerate is a
  different system): the table shows the trend.
- ``--study settings``: the neighbour skin (0.1, 0.2, 0.4 d_min) and the
  lubrication scheme (stable, explicit) at ``--dt``, 10 ms after release;
  the reference is a repeat of the default (skin 0.2 d_min, stable): the
  skin changes only the cost (and the trajectory at round-off), the
  scheme the lubrication's discretisation.
- ``--study sampling``: sigma_p from one run (``--dt``) sampled every
  1 us, subsampled to 2, 4, 8 and 20 us: a reading of the paper, not a
  numerical error (finer sampling finds higher peaks).

Prints markdown tables (errors against the reference, Pareto front, the
cheapest variants within 1 % and 5 %) and draws docs/figures/impact_convergence.png
(``--study dt``).

    .venv/bin/python benchmarks/impact_convergence.py --study dt --jobs 2
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import pandas as pd

import convergence as cv
from agglo.observables import impact as obs
from agglo.scenes import impact as sc

ROOT = Path(__file__).resolve().parents[1]
AGGLOMERATE = {
    "n": 600,
    "d_min": 6e-4,
    "density": 2600.0,
    "phi": 0.62,
    "seed": 1,
    "compaction_steps": 10000,
    "compaction_relax_steps": 3000,
}
POINTS = {  # low and high I_CS
    "lo": {"gamma": 14.4, "eta": 1.0, "v0": 1.0},
    "hi": {"gamma": 1.0, "eta": 0.01, "v0": 4.0},
}
FIXED = {"drupt_over_dmin": 0.1}
OBSERVABLES = ["sigma_p_over_sigma_c", "D_stop_over_D0", "Z_lost"]


def run_one(args: tuple[str, str, dict[str, float], str, str]) -> dict[str, float]:
    """One point under one variant; returns the observables (sigma_p at a 4 us sampling)."""
    label, point_name, fixed, agg_dir, out_root = args
    agg = Path(agg_dir)
    outputs = cv.run_outputs(Path(out_root) / f"{label}_{point_name}", ("summary", "series", "stress"))
    summary = sc.run_point(
        POINTS[point_name],
        {**FIXED, **fixed},
        {"timeout_s": 7200},
        agg / "agglomerate.data",
        agg / "generator.json",
        outputs,
    ).iloc[0]
    stress = pd.read_csv(outputs["stress"])
    dt = float(fixed["dt"])
    stride = max(int(round(4e-6 / (dt * float(fixed["every"])))), 1)
    sub = stress.iloc[::stride]
    s_p = obs.peak_strength(sub)[0]
    return {
        "variant": label,
        "point": point_name,
        "wall_seconds": float(summary["wall_seconds"]),
        "sigma_p_over_sigma_c": s_p / float(summary["sigma_c"]),
        "D_stop_over_D0": float(summary["D_stop_over_D0"]),
        "Z_lost": float(summary["Z_lost"]),
        "I_CS": float(summary["I_CS"]),
        "stress_csv": outputs["stress"],
        "sigma_c": float(summary["sigma_c"]),
    }


def variant_settings(dt: float, impact_time: float, sample: float) -> dict[str, float]:
    """Scene parameters of one variant: 1 ms of relaxation, sampling every ``sample`` seconds."""
    return {
        "dt": dt,
        "impact_time": impact_time,
        "relax_steps": int(round(1e-3 / dt)),
        "every": max(int(round(sample / dt)), 1),
    }


def run_sizes(sizes: list[int], dt: float, tmp: Path) -> pd.DataFrame:
    """One point run to rest with agglomerates of each size (made here with the same settings)."""
    point = {"gamma": 14.4, "eta": 0.01, "v0": 3.0}
    rows = []
    for n in sizes:
        agg = tmp / f"agg{n}"
        agg.mkdir(parents=True, exist_ok=True)
        info = sc.generate_agglomerate(
            {**AGGLOMERATE, "n": n}, agg / "agglomerate.data", agg / "generator.json"
        )
        fixed = {
            **FIXED,
            **variant_settings(dt, 0.04, 4e-6),
            "rest_check_steps": int(round(1e-3 / dt)),
        }
        outputs = cv.run_outputs(tmp / f"n{n}", ("summary", "series", "stress"))
        s = sc.run_point(
            point, fixed, {"timeout_s": 7200}, agg / "agglomerate.data", agg / "generator.json", outputs
        )
        r = s.iloc[0]
        rows.append(
            {
                "n": n,
                "D0 [mm]": 1e3 * float(r["D0"]),
                "I_CS": float(r["I_CS"]),
                "sigma_p_over_sigma_c": float(r["sigma_p_over_sigma_c"]),
                "D_stop_over_D0": float(r["D_stop_over_D0"]),
                "Z_lost": float(r["Z_lost"]),
                "at_rest": float(r["at_rest"]),
                "t_end [ms]": 1e3 * float(r["t_end"]),
                "wall_seconds": float(r["wall_seconds"]),
                "packing_fraction": float(info["packing_fraction"]),
            }
        )
    return pd.DataFrame(rows)


def run_variants(variants: dict[str, dict[str, float]], jobs: int, tmp: Path) -> pd.DataFrame:
    """Every variant on every point (the agglomerate made once); one row per variant and point."""
    agg = tmp / "agglomerate"
    agg.mkdir(parents=True, exist_ok=True)
    sc.generate_agglomerate(AGGLOMERATE, agg / "agglomerate.data", agg / "generator.json")
    return cv.run_variants(run_one, variants, list(POINTS), jobs, str(agg), str(tmp))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", choices=("dt", "length", "size", "settings", "sampling"), default="dt")
    parser.add_argument("--sizes", default="250,500,1000,2000", help="particles of --study size")
    parser.add_argument("--dts", default="2e-7,1.4e-7,1e-7,5e-8,2.5e-8", help="time steps of --study dt [s]")
    parser.add_argument(
        "--dt", type=float, default=5e-8, help="time step of --study length/size/sampling [s]"
    )
    parser.add_argument("--times", default="0.005,0.01,0.02,0.04", help="run lengths of --study length [s]")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--figure", default=str(ROOT / "docs" / "figures" / "impact_convergence.png"))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmpname:
        tmp = Path(tmpname)
        if args.study == "dt":
            dts = [float(x) for x in args.dts.split(",")]
            variants = {f"dt={dt:g}": variant_settings(dt, 0.01, 2e-6) for dt in dts}
            table = cv.combine(run_variants(variants, args.jobs, tmp), variants, OBSERVABLES)
            ref = int(table["dt"].idxmin())
            result = cv.report(table, ["dt"], ref, "Time step (10 ms after release)", POINTS, OBSERVABLES)
            path = cv.figure(
                result, "variant", args.figure, "impact: largest error of sigma_p, D_stop, Z_lost vs run time"
            )
            print(f"figure: {path.relative_to(ROOT)}")
        elif args.study == "length":
            times = [float(x) for x in args.times.split(",")]
            variants = {f"T={t * 1e3:g} ms": variant_settings(args.dt, t, 2e-6) for t in times}
            table = cv.combine(run_variants(variants, args.jobs, tmp), variants, OBSERVABLES)
            ref = int(table["impact_time"].idxmax())
            title = f"Run length after release (dt = {args.dt:g} s)"
            cv.report(table, ["impact_time"], ref, title, POINTS, OBSERVABLES)
        elif args.study == "settings":
            base = variant_settings(args.dt, 0.01, 2e-6)
            axes = {"skin_over_dmin": [0.1, 0.2, 0.4], "lubrication": ["stable", "explicit"]}
            variants = {
                k: {**base, **v}
                for k, v in cv.axis_variants(
                    {"skin_over_dmin": 0.2, "lubrication": "stable"},
                    axes,
                    {"skin_over_dmin": 0.2, "lubrication": "stable"},
                ).items()
            }
            rows = run_variants(variants, args.jobs, tmp)
            title = f"Neighbour skin and lubrication scheme (dt = {args.dt:g} s, 10 ms)"
            cv.axis_study(
                rows,
                variants,
                POINTS,
                OBSERVABLES,
                title,
                ROOT / "docs" / "figures" / "impact_settings.png",
                "impact: largest error against a repeat of the default vs run time",
            )
        elif args.study == "size":
            table = run_sizes([int(x) for x in args.sizes.split(",")], args.dt, tmp)
            print(
                f"### Agglomerate size (gamma_s 14.4 N/m, eta 10 mPa s, v0 3 m/s, dt = {args.dt:g} s, to rest)\n"
            )
            print("| " + " | ".join(table.columns) + " |")
            print("|" + "---|" * len(table.columns))
            for _, r in table.iterrows():
                print("| " + " | ".join(f"{v:.4g}" for v in r.to_numpy()) + " |")
            print()
        else:
            variants = {"sampled 1 us": variant_settings(args.dt, 0.01, 1e-6)}
            rows = run_variants(variants, args.jobs, tmp)
            print(f"### sigma_p/sigma_c against the sampling interval (dt = {args.dt:g} s, 10 ms)\n")
            print("| sampling [us] | " + " | ".join(rows["point"]) + " |")
            print("|---|" + "---|" * len(rows))
            for us in (1, 2, 4, 8, 20):
                cells = []
                for _, r in rows.iterrows():
                    stress = pd.read_csv(r["stress_csv"]).iloc[::us]
                    cells.append(f"{obs.peak_strength(stress)[0] / r['sigma_c']:.3g}")
                print(f"| {us} | " + " | ".join(cells) + " |")
            print()


if __name__ == "__main__":
    main()
