"""Run time against error of the compression scene (the BPM paper): time step, plate speed, skin.

The default sweep's bonded agglomerate (a 1.6 mm sphere of 144 spheres,
half of the bonds of material 2), two points of the default sweep (E_D/E_C
= 0.25 and 4), each variant run with the scene's own run function (rule
compression_run) in LIGGGHTS (``--engine yade`` for YADE).  Settings:
``dt_safety`` (the fraction of the bond network's period / Rayleigh time
the step is) and the plate ``speed`` [m/s].  Observables: breakage force,
stiffness, strain at breakage, breakage energy.  Reference: dt_safety 0.05
at 0.005 m/s.  In LIGGGHTS also the neighbour skin (``skin_over_rmax``, the
scene's 0.2; YADE's Verlet distance is its own), which changes the cost and
the results only through round-off.

    .venv/bin/python benchmarks/compression_convergence.py --jobs 2
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import convergence as cv
from agglo.scenes import compression as sc

ROOT = Path(__file__).resolve().parents[1]
AGGLOMERATE = {  # the default sweep's generator settings (workflows/config/default.yaml)
    "shape": "sphere",
    "radius": 1.6e-3,
    "eta": 0.55,
    "r1": 2.5e-4,
    "r2": 2.5e-4,
    "mixing": 1.0,
    "binder_fraction": 0.05,
    "kb": 0.4,
    "material_fraction": 0.5,
    "seed": 1,
}
EB1 = 4.0e7
FIXED = {"Eb1": EB1, "strain": 0.12}
POINTS = {"soft": {"Eb2": 0.25 * EB1}, "stiff": {"Eb2": 4.0 * EB1}}
OBSERVABLES = ["breakage_force", "stiffness", "breakage_strain", "breakage_energy"]
DEFAULTS = {"dt_safety": 0.2, "speed": 0.02}
AXES = {"dt_safety": [0.4, 0.2, 0.1], "speed": [0.04, 0.02, 0.01]}
SKINS = [0.1, 0.2, 0.4]  # skin_over_rmax, LIGGGHTS only
REFERENCE = {"dt_safety": 0.05, "speed": 0.005}


def run_one(args: tuple[str, str, dict[str, float], str, str, str]) -> dict[str, float | str]:
    """One point under one variant."""
    label, point_name, settings, prefix, out_root, engine = args
    outputs = cv.run_outputs(Path(out_root) / f"{label}_{point_name}", ("summary", "curve", "bonds"))
    s = sc.run_point(
        POINTS[point_name], {**FIXED, **settings}, {"timeout_s": 7200}, prefix, outputs, which=engine
    ).iloc[0]
    return cv.variant_row(label, point_name, s, OBSERVABLES)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engine", choices=("liggghts", "yade"), default="liggghts")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--figure", default=str(ROOT / "docs" / "figures" / "compression_convergence.png"))
    args = parser.parse_args()
    if args.engine == "liggghts":
        variants = cv.axis_variants(
            {**DEFAULTS, "skin_over_rmax": sc.FIXED_DEFAULTS["skin_over_rmax"]},
            {**AXES, "skin_over_rmax": SKINS},
            REFERENCE,
        )
    else:
        variants = cv.axis_variants(DEFAULTS, AXES, REFERENCE)
    with tempfile.TemporaryDirectory() as tmpname:
        tmp = Path(tmpname)
        sc.generate_agglomerate(AGGLOMERATE, tmp / "agg")
        rows = cv.run_variants(
            run_one, variants, list(POINTS), args.jobs, str(tmp / "agg"), str(tmp), args.engine
        )
    cv.axis_study(
        rows,
        variants,
        POINTS,
        OBSERVABLES,
        f"Time step, plate speed{' and skin' if args.engine == 'liggghts' else ''} ({args.engine})",
        args.figure,
        f"compression ({args.engine}): largest error of F_b, K, strain, E_b vs run time",
    )


if __name__ == "__main__":
    main()
