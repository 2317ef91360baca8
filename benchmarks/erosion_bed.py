"""The erosion rate against the bed's preparation: its compaction and its height (the erosion paper).

The scene compacts a loose bed under sigma_p (frictionless, damped,
``prepare_steps`` steps) and carves the two wet agglomerates out of it.  A
bed twice as tall, prepared with twice the steps, stayed at a packing
fraction of 0.47 where the default bed had 0.56; and the default bed itself
is not compacted: 20,000 steps leave it at 0.564, 80,000 and 160,000 give
0.669 and 0.670 (the validation bed: 0.605 after its 30,000 steps, 0.666 and
0.668 after 4x and 8x).  The agglomerates of a loose bed have fewer bridges
per particle.  The erosion paper compacts its bed isotropically before carving.

``--study compaction``: the default sweep's point (xi = 2: gamma_s = 0.072
N/m, sigma_p = 100 Pa; v = 0.3 m/s, 0.4 s) on the default bed prepared with
the scene's 20,000 steps and with 80,000 (compacted), beds of two packing
seeds each.  ``--study height``: compacted beds (steps x 4 h^2) of 1 and 2
times the default height, the same cell and agglomerates of 60 at 0.3 and
0.7 of the height, at the same nominal shear rate v/h (v scaled with h),
two seeds each.  Each row: the bed's packing fraction, the mean number of
bridges per wet particle at the start (pairs of wet particles within
d_rupt), K_e/gdot (gdot = v/h, as the scene), the two
agglomerates' K_e, the measured and nominal shear rates.

    .venv/bin/python benchmarks/erosion_bed.py --study compaction|height --jobs 2
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping
import json
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

import convergence as cv
from agglo.scenes import erosion as sc
from erosion_convergence import variant_settings
from erosion_sensitivity import BASE, BED, DT, POINT

SEEDS = (1, 2)
STUDIES: dict[str, list[tuple[int, int]]] = {  # (height factor, preparation steps factor)
    "compaction": [(1, 1), (1, 4)],
    "height": [(1, 4), (2, 16)],  # 4x the height (64x the steps) runs ~20 min a bed here
}


def bridges_per_wet_particle(data: Path, info: Mapping, drupt: float) -> float:
    """Mean number of wet partners within d_rupt (same agglomerate type), periodic in x and y."""
    lines = data.read_text().splitlines()
    start = next(k for k, ln in enumerate(lines) if ln.strip() == "Atoms") + 2
    rows = [ln.split() for ln in lines[start:] if ln.strip()]
    rows = [r for r in rows if len(r) >= 7]
    a = np.array([[float(x) for x in r[:7]] for r in rows])  # id type diameter density x y z
    cell = float(info["cell"])
    counts = []
    for wet_type in (sc.TYPE_A, sc.TYPE_B):
        p = a[a[:, 1] == wet_type]
        d = p[:, 4:7][:, None, :] - p[:, 4:7][None, :, :]
        d[..., :2] -= cell * np.round(d[..., :2] / cell)
        gap = np.linalg.norm(d, axis=2) - 0.5 * (p[:, 2][:, None] + p[:, 2][None, :])
        np.fill_diagonal(gap, np.inf)
        counts.append((gap <= drupt).sum(axis=1))
    return float(np.mean(np.concatenate(counts)))


def run_one(args: tuple[int, int, int, str, float]) -> dict[str, float]:
    """One bed (height factor, preparation factor, seed) and its run."""
    factor, prep, seed, out_root, shear_time = args
    folder = Path(out_root) / f"h{factor}_p{prep}_s{seed}"
    bed_cfg = {
        **BED,
        "seed": seed,
        "height_over_dmin": factor * BED["height_over_dmin"],
        "prepare_steps": prep * BED["prepare_steps"],
    }
    report = sc.build_bed(bed_cfg, folder / "bed" / "bed.data", folder / "bed" / "bed.json")
    point = {**POINT, "shear_velocity": factor * POINT["shear_velocity"]}
    outputs = cv.run_outputs(folder, ("summary", "series", "erosion"))
    s = sc.run_point(
        point,
        {**BASE, **variant_settings(DT), "shear_time": shear_time},
        {"timeout_s": 7200},
        folder / "bed" / "bed.data",
        folder / "bed" / "bed.json",
        outputs,
    ).iloc[0]
    drupt = BASE["drupt_over_dmin"] * BED["d_min"]
    info = json.loads((folder / "bed" / "bed.json").read_text())
    return {
        "height": factor * BED["height_over_dmin"],
        "prepare_steps": prep * BED["prepare_steps"],
        "seed": seed,
        "packing_fraction": float(report["packing_fraction"]),
        "bridges": bridges_per_wet_particle(folder / "bed" / "bed.data", info, drupt),
        **cv.summary_floats(s, *cv.EROSION_COLUMNS, C_e_A="C_e_final_A", C_e_B="C_e_final_B"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", choices=sorted(STUDIES), default="compaction")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--shear-time", type=float, default=BASE["shear_time"], help="seconds of shear")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmpname:
        # the largest beds first: they take longest
        tasks = [(f, p, s, tmpname, args.shear_time) for f, p in reversed(STUDIES[args.study]) for s in SEEDS]
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            table = pd.DataFrame(list(pool.map(run_one, tasks)))
    table = table.sort_values(["height", "prepare_steps", "seed"]).reset_index(drop=True)
    first = table.iloc[0]
    base_rows = table[
        (table["height"] == first["height"]) & (table["prepare_steps"] == first["prepare_steps"])
    ]
    base = float(base_rows["K_e_over_gdot"].mean())
    print(
        f"### Erosion rate against the bed's {args.study} (xi = 2, v/h as the default sweep's, "
        f"{args.shear_time:g} s)\n"
    )
    print(
        "| bed height / d_min (loose) | preparation steps | seed | packing fraction | bridges per wet particle "
        "| K_e/gdot | / first bed (mean) | K_e A, B [1/s] | C_e A, B at the end | measured gdot, v/h [1/s] | run time [s] |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for _, r in table.iterrows():
        print(
            f"| {r['height']:.0f} | {r['prepare_steps']:.0f} | {r['seed']:.0f} | {r['packing_fraction']:.3f} "
            f"| {r['bridges']:.2f} | {r['K_e_over_gdot']:.4g} | {r['K_e_over_gdot'] / base:.2f} "
            f"| {r['K_e_A']:.3g}, {r['K_e_B']:.3g} | {r['C_e_A']:.3f}, {r['C_e_B']:.3f} "
            f"| {r['gdot_measured']:.3g}, {r['gdot']:.3g} "
            f"| {r['wall_seconds']:.0f} |"
        )
    print()
    means = table.groupby(["height", "prepare_steps"])["K_e_over_gdot"].agg(["mean", "min", "max"])
    print("| bed height / d_min | preparation steps | mean K_e/gdot | / first bed | range |")
    print("|---|---|---|---|---|")
    for (h, p), r in means.iterrows():
        print(
            f"| {h:.0f} | {p:.0f} | {r['mean']:.4g} | {r['mean'] / base:.2f} | {r['min']:.3g}-{r['max']:.3g} |"
        )
    print()


if __name__ == "__main__":
    main()
