"""Run time against error of the shear-fragmentation scene (the shear-fragmentation paper): time step, run length, skin.

The default sweep's CCA agglomerate (256 spheres), two points of the default
sweep at the ends of its Fa range (a = 1 um, A = 1e-20 J, gdot = 2/s and
18/s), each variant run with the scene's own run function (rule
shear_fragmentation_run) until quasi-stationary.  Settings: ``dt_safety``
(the fraction of the smallest mechanism limit the step is) and
``min_strain`` (the strain before the steadiness test may stop the run;
``max_strain`` is kept at 4x it).  Observables: the scene's steady means —
fragment count, R_g/a of the largest fragment, its packing density and
coordination.  Reference: dt_safety 0.05 with min_strain 20.  The neighbour
skin (``skin_over_a``, the scene's 0.5) changes the cost, and the results
only through round-off.

    .venv/bin/python benchmarks/shear_fragmentation_convergence.py --jobs 2
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import convergence as cv
from agglo.scenes import shear_fragmentation as sc

ROOT = Path(__file__).resolve().parents[1]
AGGLOMERATE = {"n": 256, "df": 1.8, "kf": 1.3, "seed": 1}
FIXED = {  # the default sweep's fixed settings (workflows/config/default.yaml)
    "density": 2650.0,
    "h0": 4.0e-8,
    "hc_over_h0": 12.0,
    "eta": 1.0e-3,
    "friction": 0.3,
    "overlap_at_fmax": 0.02,
    "window": 5,
}
POINTS = {
    "lo": {"radius": 1e-6, "hamaker": 1e-20, "gdot": 2.0},
    "hi": {"radius": 1e-6, "hamaker": 1e-20, "gdot": 18.0},
}
OBSERVABLES = list(sc.OBSERVABLES)
DEFAULTS = {"dt_safety": 0.2, "min_strain": 10.0, "skin_over_a": sc.FIXED_DEFAULTS["skin_over_a"]}
AXES = {"dt_safety": [0.4, 0.2, 0.1], "min_strain": [5.0, 10.0, 20.0], "skin_over_a": [0.25, 0.5, 1.0]}
REFERENCE = {"dt_safety": 0.05, "min_strain": 20.0}


def run_one(args: tuple[str, str, dict[str, float], str, str]) -> dict[str, float | str]:
    """One point under one variant."""
    label, point_name, settings, agg_dir, out_root = args
    agg = Path(agg_dir)
    outputs = cv.run_outputs(Path(out_root) / f"{label}_{point_name}", ("summary", "series"))
    fixed = {**FIXED, **settings, "max_strain": 4.0 * settings["min_strain"]}
    s = sc.run_point(
        POINTS[point_name], fixed, {"timeout_s": 7200}, agg / "agg.csv", agg / "agg.json", outputs
    ).iloc[0]
    return cv.variant_row(label, point_name, s, OBSERVABLES)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument(
        "--figure", default=str(ROOT / "docs" / "figures" / "shear_fragmentation_convergence.png")
    )
    args = parser.parse_args()
    variants = cv.axis_variants(DEFAULTS, AXES, REFERENCE)
    with tempfile.TemporaryDirectory() as tmpname:
        tmp = Path(tmpname)
        sc.generate_agglomerate(AGGLOMERATE, tmp / "agg" / "agg.csv", tmp / "agg" / "agg.json")
        rows = cv.run_variants(run_one, variants, list(POINTS), args.jobs, str(tmp / "agg"), str(tmp))
    cv.axis_study(
        rows,
        variants,
        POINTS,
        OBSERVABLES,
        "Time step, run length (to quasi-stationary) and neighbour skin",
        args.figure,
        "shear fragmentation: largest error of n_frag, R_g, phi, Z vs run time",
    )


if __name__ == "__main__":
    main()
