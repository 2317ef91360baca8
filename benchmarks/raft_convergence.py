"""Run time against error of the raft scene (the rafts paper): time step, sampled strain, skin.

Two points of the default sweep (gdot = 1 and 2 / T0, realization 1, the
same initial state for every variant), each variant run with the scene's
own run function (rule raft_run) in LIGGGHTS (``--engine yade`` for YADE).
Settings: the time step ``dt`` (units of T0) and ``strain_sample`` (the
strain over which the statistics are sampled, after the default 20 of
skip; 10 samples).  Observables: N_c (mean cluster count), the fractal
dimension delta, the mean cluster size and bridges per particle.
Reference: dt = 2.5e-4 with 80 strain sampled.  The observables are time
averages of a chaotic flow: differences below their standard errors
(printed with the reference) are sampling noise, not numerical error.  In
LIGGGHTS also the neighbour skin (``skin``, the scene's 0.1 D), which changes
the cost and the trajectories only through round-off.  ``--study size``
instead runs the default settings at N = 652, 1304 (the default) and 2608
particles (the same area fraction), the largest as the reference.

    .venv/bin/python benchmarks/raft_convergence.py --jobs 2
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import convergence as cv
from agglo.scenes import raft as sc

ROOT = Path(__file__).resolve().parents[1]
FIXED = {"n": 1304, "area_fraction": 0.16, "rho": 0.2, "strain_skip": 20.0, "samples": 10}
POINTS = {"slow": {"gdot": 1.0, "realization": 1}, "fast": {"gdot": 2.0, "realization": 1}}
OBSERVABLES = ["N_c", "delta", "mean_cluster_size", "bridges_per_particle"]
DEFAULTS = {"dt": 1e-3, "strain_sample": 20.0}
AXES = {"dt": [2e-3, 1e-3, 5e-4], "strain_sample": [10.0, 20.0, 40.0]}
REFERENCE = {"dt": 2.5e-4, "strain_sample": 80.0}
SKINS = [0.05, 0.1, 0.2]  # skin / D, LIGGGHTS only


def run_one(args: tuple[str, str, dict[str, float], str, str]) -> dict[str, float | str]:
    """One point under one variant."""
    label, point_name, settings, out_root, engine = args
    outputs = cv.run_outputs(Path(out_root) / f"{label}_{point_name}", ("summary", "clusters", "euler"))
    s = sc.run_point(POINTS[point_name], {**FIXED, **settings}, {"timeout_s": 7200}, engine, outputs).iloc[0]
    return cv.variant_row(label, point_name, s, OBSERVABLES, "N_c_stderr", "delta_stderr")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engine", choices=sc.ENGINES, default="liggghts")
    parser.add_argument("--study", choices=("settings", "size"), default="settings")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument(
        "--figure", default=None, help="default docs/figures/raft_convergence.png (raft_size.png)"
    )
    args = parser.parse_args()
    if args.figure is None:
        name = "raft_size.png" if args.study == "size" else "raft_convergence.png"
        args.figure = str(ROOT / "docs" / "figures" / name)
    title = f"Time step, sampled strain{' and skin' if args.engine == 'liggghts' else ''} ({args.engine})"
    if args.study == "size":
        n0 = int(FIXED["n"])
        variants = cv.axis_variants({**DEFAULTS, "n": n0}, {"n": [n0 // 2, n0]}, {"n": 2 * n0})
        title = f"Particle number ({args.engine})"
    elif args.engine == "liggghts":
        variants = cv.axis_variants(
            {**DEFAULTS, "skin": sc.FIXED_DEFAULTS["skin"]}, {**AXES, "skin": SKINS}, REFERENCE
        )
    else:
        variants = cv.axis_variants(DEFAULTS, AXES, REFERENCE)
    with tempfile.TemporaryDirectory() as tmpname:
        rows = cv.run_variants(run_one, variants, list(POINTS), args.jobs, tmpname, args.engine)
    cv.axis_study(
        rows,
        variants,
        POINTS,
        OBSERVABLES,
        title,
        args.figure,
        f"raft ({args.engine}): largest error of N_c, delta, size, bridges vs run time",
    )
    ref = rows[rows["variant"] == "reference"]
    print(
        "reference's standard errors (sampling noise): "
        + "; ".join(
            f"{r['point']}: N_c ± {100 * r['N_c_stderr'] / r['N_c']:.1f} %, delta ± {100 * r['delta_stderr'] / r['delta']:.1f} %"
            for _, r in ref.iterrows()
        )
    )


if __name__ == "__main__":
    main()
