"""What sets the erosion rate's amplitude (the erosion paper, docs/validation/erosion.md): contact
stiffness, liquid volume and confining stress, one change at a time.

The validation sweep's fit has A = 0.285 against the published 0.045.  This
script runs one point of the default sweep (xi = 2: gamma_s = 0.072 N/m,
sigma_p = 100 Pa; v = 0.3 m/s) on the default sweep's bed, with the scene's
own run function, under the changes the paper makes and this project's
scale-down does not:

- the contact stiffness k_n (the scene's 1e3 N/m, then 1e4 and 1e5 N/m,
  towards the paper's 1e6): the damping coefficients scaled by
  sqrt(k_n) (the same restitution), the time step by 1/sqrt(k_n) (the same
  fraction of the contact limit);
- the rupture distance d_rupt/d_min (the scene's 0.125; the paper's range
  0.075-0.175), i.e. the bridge volume;
- the confining stress sigma_p (which the paper does not give; the
  scene's 100 Pa, then 1000 Pa on a bed made at that stress) at the same
  cohesion index, inertial number and k_n/(sigma_p d): gamma_s x 10, the
  shear velocity x 10^1/2 over the same strain;
- the contact damping at the paper's damping ratio (0.68 for two d_min
  spheres from its Table 1, against the scene's 1.34);
- the cell's width around the same agglomerates (the scene's agglomerate of
  60 is half as wide as its periodic cell): a cell twice as wide.  The bed's
  height, which needs a bed compacted at each height, is
  ``erosion_bed.py --study height``.

Prints K_e/gdot, I and I_m of each run and the ratio of K_e/gdot to the
default run's; K_e of one run scatters by about +-35 % (the two
agglomerates of a run and changes of the time step, docs/scenes/erosion.md),
so only factors well beyond that identify a cause.

    .venv/bin/python benchmarks/erosion_sensitivity.py --jobs 2
"""

from __future__ import annotations

import argparse
import math
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pandas as pd

import convergence as cv
from agglo.observables import fitting
from agglo.observables.dimensionless import modified_inertial_number
from agglo.scenes import erosion as sc
from erosion_convergence import BED, variant_settings

POINT = {"gamma": 0.072, "shear_velocity": 0.3}
BASE = {"eta": 0.001, "drupt_over_dmin": 0.125, "kn": 1000.0, "gn": 0.05, "shear_time": 0.4}
DT = 2.5e-6  # the scene's step at k_n = 1e3 N/m
# gamma_n / (2 sqrt(k_n m*)) for two d_min spheres: the paper's (0.8 N s/m, 1e6 N/m) over the scene's
M_STAR = 0.5 * 2600.0 * math.pi / 6 * 8e-4**3
PAPER_ZETA = (0.8 / (2 * math.sqrt(1e6 * M_STAR))) / (BASE["gn"] / (2 * math.sqrt(BASE["kn"] * M_STAR)))


def stiffer(kn: float) -> dict[str, float]:
    """k_n with the same restitution and the same fraction of the contact limit."""
    s = math.sqrt(kn / BASE["kn"])
    return {"kn": kn, "gn": BASE["gn"] * s, **variant_settings(DT / s)}


def confined(factor: float) -> tuple[dict[str, float], dict[str, float], dict[str, float]]:
    """sigma_p times ``factor`` at the same xi, I and k_n/(sigma_p d): the bed's and the run's
    settings and the point (gamma_s times factor, v times factor^1/2, the same strain)."""
    s = math.sqrt(factor)
    bed = {
        "sigma_p": BED["sigma_p"] * factor,
        "kn": BED["kn"] * factor,
        "gn": BED["gn"] * s,
        "prepare_steps": int(round(BED["prepare_steps"] * s)),  # the same preparation time
    }
    run = {**stiffer(BASE["kn"] * factor), "shear_time": BASE["shear_time"] / s}
    point = {"gamma": POINT["gamma"] * factor, "shear_velocity": POINT["shear_velocity"] * s}
    return bed, run, point


CASES: dict[str, tuple[dict[str, float], dict[str, float], dict[str, float]]] = {
    "scene (k_n 1e3 N/m, d_rupt 0.125 d_min)": ({}, variant_settings(DT), POINT),
    "k_n 1e4 N/m": ({}, stiffer(1e4), POINT),
    "k_n 1e5 N/m": ({}, stiffer(1e5), POINT),
    "d_rupt 0.075 d_min": ({}, {**variant_settings(DT), "drupt_over_dmin": 0.075}, POINT),
    "d_rupt 0.175 d_min": ({}, {**variant_settings(DT), "drupt_over_dmin": 0.175}, POINT),
    "sigma_p 1000 Pa (same xi, I, k_n/(sigma_p d))": confined(10.0),
    # the erosion paper Table 1: gamma_n = 0.8 N s/m on k_n = 1e6 N/m, a damping ratio of 0.68 for two
    # d_min spheres; the scene's 0.05 N s/m on 1e3 N/m is 1.34 (overdamped)
    "gamma_n, gamma_t for the paper's damping ratio": (
        {},
        {**variant_settings(DT), "gn": BASE["gn"] * PAPER_ZETA},
        POINT,
    ),
    # the same agglomerates of 60 in a cell twice as wide
    "cell 22 d_min (x 2 wide)": ({"cell_over_dmin": 2 * BED["cell_over_dmin"]}, variant_settings(DT), POINT),
}


def run_one(args: tuple[int, str, str, str]) -> dict[str, float | str]:
    """One case (on the shared bed, or on its own when it changes the bed)."""
    index, label, bed_dir, out_root = args
    bed_changes, settings, point = CASES[label]
    folder = Path(out_root) / f"case{index}"
    bed = Path(bed_dir)
    if bed_changes:
        bed = folder / "bed"
        sc.build_bed({**BED, **bed_changes}, bed / "bed.data", bed / "bed.json")
    outputs = cv.run_outputs(folder, ("summary", "series", "erosion"))
    s = sc.run_point(
        point, {**BASE, **settings}, {"timeout_s": 7200}, bed / "bed.data", bed / "bed.json", outputs
    ).iloc[0]
    return {"case": label, **cv.summary_floats(s, *cv.EROSION_COLUMNS, "I", "St", "xi")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument(
        "--cases",
        default="",
        help="comma-separated substrings: run only the cases whose label contains one (the scene's "
        "own case always runs: the ratios are to it)",
    )
    args = parser.parse_args()
    wanted = [w.strip() for w in args.cases.split(",") if w.strip()]
    labels = [
        label for k, label in enumerate(CASES) if k == 0 or not wanted or any(w in label for w in wanted)
    ]
    with tempfile.TemporaryDirectory() as tmpname:
        tmp = Path(tmpname)
        sc.build_bed(BED, tmp / "bed" / "bed.data", tmp / "bed" / "bed.json")
        tasks = [(k, label, str(tmp / "bed"), str(tmp)) for k, label in enumerate(labels)]
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            table = pd.DataFrame(list(pool.map(run_one, tasks)))
    beta = fitting.PUBLISHED["erosion"]["beta"]
    table["I_m"] = modified_inertial_number(table["I"], table["St"], table["xi"], beta)
    base = table.iloc[0]
    print(
        "### Erosion: contact stiffness, liquid volume, confining stress, damping, cell width (xi = 2, v 0.3 m/s, 0.4 s)\n"
    )
    print(
        "| case | K_e/gdot | / scene | K_e A, B [1/s] | measured gdot, v/h [1/s] | I | I_m | run time [s] |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for _, r in table.iterrows():
        print(
            f"| {r['case']} | {r['K_e_over_gdot']:.4g} | {r['K_e_over_gdot'] / base['K_e_over_gdot']:.2f} | "
            f"{r['K_e_A']:.3g}, {r['K_e_B']:.3g} | {r['gdot_measured']:.3g}, {r['gdot']:.3g} | {r['I']:.3g} | {r['I_m']:.3g} | {r['wall_seconds']:.0f} |"
        )
    print()


if __name__ == "__main__":
    main()
