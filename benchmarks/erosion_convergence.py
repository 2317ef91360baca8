"""Run time against error of the erosion scene (the erosion paper): the time step and the neighbour skin.

The default sweep's bed (made here with its generator settings), two points
of the default sweep (low and high inertial number); every variant runs both
points with the scene's own run function (rule erosion_run), 0.4 s of shear,
relaxation, sampling and snapshots at fixed times (25 ms, 1 ms, 10 ms).
Observables: K_e (mean of the two agglomerates), the bed's mean contact
forces <f_n>/(<d>^2 sigma_p) and <f_t>/(<d>^2 sigma_p) (compute
contact/forces) and the wall's sigma_zz/sigma_p.  Reference: the smallest dt.
The skin (``skin_over_dmin``, the scene's 0.3) varies at the scene's dt: it
changes the cost, and the results only through round-off (LIGGGHTS rebuilds
the lists before any pair can be missed), which a sheared bed amplifies.

    .venv/bin/python benchmarks/erosion_convergence.py --jobs 2
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import convergence as cv
from agglo.scenes import erosion as sc

ROOT = Path(__file__).resolve().parents[1]
BED = {
    "d_min": 8e-4,
    "cell_over_dmin": 11.0,
    "height_over_dmin": 26.0,
    "sigma_p": 100.0,
    "kn": 1000.0,
    "gn": 0.05,
    "prepare_steps": 20000,
    "heights": [0.3, 0.7],
    "n_wet": 60,
}
FIXED = {"eta": 0.001, "drupt_over_dmin": 0.125, "kn": 1000.0, "gn": 0.05, "shear_time": 0.4}
POINTS = {
    "lo": {"gamma": 0.072, "shear_velocity": 0.1},
    "hi": {"gamma": 0.072, "shear_velocity": 0.6},
}
SCENE_DT = 2.5e-6  # workflows/config/default.yaml
OBSERVABLES = ["K_e", "fn_dry_star", "ft_dry_star", "sigma_zz_over_sigma_p"]


def run_one(args: tuple[str, str, dict[str, float], str, str]) -> dict[str, float | str]:
    """One point under one variant."""
    label, point_name, fixed, bed_dir, out_root = args
    bed = Path(bed_dir)
    outputs = cv.run_outputs(Path(out_root) / f"{label}_{point_name}", ("summary", "series", "erosion"))
    s = sc.run_point(
        POINTS[point_name],
        {**FIXED, **fixed},
        {"timeout_s": 7200},
        bed / "bed.data",
        bed / "bed.json",
        outputs,
    ).iloc[0]
    return {
        "variant": label,
        "point": point_name,
        "wall_seconds": float(s["wall_seconds"]),
        "K_e": float(s["K_e"]),
        "fn_dry_star": float(s["fn_dry_star"]),
        "ft_dry_star": float(s["ft_dry_star"]),
        "sigma_zz_over_sigma_p": float(s["sigma_zz"]) / BED["sigma_p"],
        "I": float(s["I"]),
    }


def variant_settings(dt: float) -> dict[str, float]:
    """Scene parameters at one dt: relaxation 25 ms, samples every 1 ms, snapshots every 10 ms."""
    return {
        "dt": dt,
        "relax_steps": int(round(0.025 / dt)),
        "every": int(round(1e-3 / dt)),
        "snap_every": int(round(1e-2 / dt)),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dts", default="5e-6,2.5e-6,1.25e-6,6.25e-7", help="time steps [s]")
    parser.add_argument(
        "--skins",
        default="0.15,0.6",
        help="neighbour skins / d_min at the scene's dt (the default 0.3 is its run)",
    )
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--figure", default=str(ROOT / "docs" / "figures" / "erosion_convergence.png"))
    args = parser.parse_args()
    dts = [float(x) for x in args.dts.split(",")]
    skin0 = float(sc.FIXED_DEFAULTS["skin_over_dmin"])
    variants = {f"dt={dt:g}": {**variant_settings(dt), "skin_over_dmin": skin0} for dt in dts}
    for skin in (float(x) for x in args.skins.split(",") if x.strip()):
        if skin != skin0:
            variants[f"skin_over_dmin={skin:g}"] = {**variant_settings(SCENE_DT), "skin_over_dmin": skin}
    with tempfile.TemporaryDirectory() as tmpname:
        tmp = Path(tmpname)
        sc.build_bed(BED, tmp / "bed" / "bed.data", tmp / "bed" / "bed.json")
        rows = cv.run_variants(run_one, variants, list(POINTS), args.jobs, str(tmp / "bed"), str(tmp))
    table = cv.combine(rows, variants, OBSERVABLES)
    ref = int(table["dt"].idxmin())
    result = cv.report(
        table, ["dt", "skin_over_dmin"], ref, "Time step and skin (0.4 s of shear)", POINTS, OBSERVABLES
    )
    path = cv.figure(
        result, "variant", args.figure, "erosion: largest error of K_e, <f_n>, <f_t>, sigma_zz vs run time"
    )
    print(f"\nfigure: {path.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
