"""The BPM paper at its scale: one change at a time from the stiffness sweep's point E_D = 20 MPa.

The point of ``workflows/config/validate_compression_stiffness.yaml`` (the
seed's cylinder, 7200 spheres in contact, 4.02 bonds per particle, 25 GPa,
ideally elastic bonds, plate 0.05 m/s), seed 1, with each of these changed
alone:

- ``speed=0.025``, ``speed=0.1``: the plate at 0.5x and 2x (quasi-static?);
- ``beta=0.1``: damped bonds (every config before the seed-scale work);
- ``Ep=2.5e9``: the particles of Table 1 instead of §3.3's 25 GPa;
- ``apart``: the same count packed with the default schedule, which leaves
  the spheres apart (about one touching neighbour each): the effect of the
  particle contacts;
- ``overlap=0.02``: the packing ended at a largest overlap of 2 % of r
  instead of 0.5 % (the seed does not give its threshold);
- ``cut0.63``: the seed's 0.63 read as the density of the whole cylinder (a
  piece cut from a periodic packing, rough ends, about 7550 spheres);
- ``e=0.1``, ``e=0.9``: the particles' restitution (their Hertz-Tsuji
  damping, which the seed does not give) at 0.1 and 0.9 instead of 0.5.
- ``criterion=separate``, ``criterion=difference``: bonds that break on each
  stress alone, or on the difference of the bending and the axial (torsion
  and shear) stresses, instead of the paper's sums (Eqs. 5-6): the two
  other forms in which MUSEN's elastic bond has checked breakage.

The base point itself is the sweep's run (Eb1 = 2e7, seed 1).  Each variant's
summary goes to ``<out>/<variant>/summary.csv`` (a finished variant is not
run again), the table of all of them to ``<out>/checks.csv``.

    .venv/bin/python benchmarks/compression_seed_checks.py --jobs 2 [--only speed=0.1,beta=0.1]
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from convergence import run_outputs  # noqa: E402

from agglo.paths import repo_root  # noqa: E402
from agglo.scenes import compression as sc  # noqa: E402

CONFIG = "workflows/config/validate_compression_stiffness.yaml"

# variant -> (agglomerate changes, fixed changes)
VARIANTS: dict[str, tuple[dict[str, Any], dict[str, Any]]] = {
    "speed=0.025": ({}, {"speed": 0.025}),
    "speed=0.1": ({}, {"speed": 0.1}),
    "beta=0.1": ({}, {"beta": 0.1}),
    "Ep=2.5e9": ({}, {"Ep1": 2.5e9, "Ep2": 2.5e9}),
    "apart": ({"overlap": None}, {}),
    "overlap=0.02": ({"overlap": 2.0e-2}, {}),
    "cut0.63": ({"packing": "cut", "eta": 0.63}, {}),
    "e=0.1": ({}, {"e": 0.1}),
    "e=0.9": ({}, {"e": 0.9}),
    "criterion=separate": ({}, {"criterion": "separate"}),
    "criterion=difference": ({}, {"criterion": "difference"}),
}


def run_one(task: tuple[str, str]) -> pd.DataFrame:
    """One variant (``task``: label, output folder); its one-row summary with the label."""
    label, out = task
    cfg = yaml.safe_load((repo_root() / CONFIG).read_text())["scenes"]["compression"]
    agg_change, fixed_change = VARIANTS[label]
    agglomerate = {**cfg["agglomerate"], **agg_change}
    fixed = {**cfg["fixed"], **fixed_change}
    folder = Path(out) / label
    summary = folder / "summary.csv"
    if summary.exists():  # finished before: its breakage quantities by the present analysis
        return sc.resummarize(folder).assign(variant=label)
    folder.mkdir(parents=True, exist_ok=True)
    outputs = run_outputs(folder, ("summary", "curve", "bonds"))
    point = {"Eb1": 2.0e7, "seed": 1}
    sc.sweep_point(point, agglomerate, fixed, {"mpi_ranks": 1, "timeout_s": 14400}, "liggghts", outputs)
    return sc.resummarize(folder).assign(variant=label)


def main(argv: list[str] | None = None) -> int:
    """Run the variants (in a pool of ``--jobs``) and write ``checks.csv``."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="results-validate-compression-checks", help="output folder")
    ap.add_argument("--jobs", type=int, default=1, help="variants run at once")
    ap.add_argument("--only", default="", help="comma-separated variants (default: all)")
    args = ap.parse_args(argv)
    labels = [v for v in args.only.split(",") if v] or list(VARIANTS)
    unknown = [v for v in labels if v not in VARIANTS]
    if unknown:
        ap.error(f"--only: unknown variant(s) {unknown}; the variants are {list(VARIANTS)}")
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(run_one, [(v, args.out) for v in labels]))
    table = pd.concat(rows, ignore_index=True)
    table.insert(0, "variant", table.pop("variant"))
    Path(args.out).mkdir(parents=True, exist_ok=True)
    table.to_csv(Path(args.out) / "checks.csv", index=False)
    cols = ["variant", "breakage_force", "stiffness", "breakage_strain", "broke", "particles", "wall_seconds"]
    print(table[[c for c in cols if c in table]].to_string(index=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
