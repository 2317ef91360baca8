"""Error of the lubrication schemes in a packing (operator splitting), against run time.

The wet cluster of ``tests/decks/wet_cluster.in`` (64 bridged spheres, d = 1 mm,
expanding and shearing, a dry sphere hitting it) with eta = 1 Pa s, delta0 =
4e-7 m: the explicit lubrication limit ``2 m*/c = 4.7e-7 s`` at contact is far
below the contact's (Rayleigh time 4.4e-5 s).  Reference: `explicit` at 1/100
of that limit.  Error: largest position difference at t = 2e-4 s over d, and
the difference in bridges lost; steps stand for run time (the
same deck, the same cost per step).  Prints a markdown table.

    .venv/bin/python benchmarks/lubrication_packing.py
"""

from __future__ import annotations

import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from agglo import capillary as cap
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS
from stability_map import wet_cluster_variables

D, ETA, DELTA0 = 1e-3, 1.0, 4e-7
MEFF = 2600 * math.pi / 6 * D**3 / 2
LIMIT = cap.explicit_lubrication_dt_limit(MEFF, D / 2, D / 2, ETA, DELTA0)
T_END = 2e-4


def run(scheme: str, dt: float, work: Path) -> tuple[np.ndarray, float, float]:
    n = int(round(T_END / dt))
    start = time.perf_counter()
    run_deck(
        DECKS / "wet_cluster.in", work, wet_cluster_variables(scheme, ETA, 0.072, T_END / n, n), timeout=600
    )
    wall = time.perf_counter() - start
    frame = read_dump(work / "end.dump")
    last = frame[frame["step"] == frame["step"].max()].sort_values("id")
    return last[["x", "y", "z"]].to_numpy(), float(last["c_br[2]"].sum()), wall


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        ref, ref_lost, ref_wall = run("explicit", LIMIT / 100, Path(tmp) / "ref")
        print(f"explicit limit 2 m*/c = {LIMIT:.3g} s; reference: explicit at limit/100 ({ref_wall:.2f} s)")
        print("| dt / limit | steps | scheme | max \\|x - x_ref\\| / d | bridges lost - ref |")
        print("|---|---|---|---|---|")
        for factor in (0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0):
            for scheme in ("explicit", "stable"):
                try:
                    x, lost, wall = run(scheme, factor * LIMIT, Path(tmp) / f"{scheme}{factor}")
                    err = float(np.abs(x - ref).max() / D)
                    cell = f"{err:.2e}" if np.isfinite(err) else "diverges"
                    steps = int(round(T_END / (factor * LIMIT)))
                    print(f"| {factor:g} | {steps} | {scheme} | {cell} | {lost - ref_lost:+.0f} |")
                except Exception as exc:  # noqa: BLE001 - a diverging run is a result here
                    print(f"| {factor:g} | | {scheme} | diverges ({type(exc).__name__}) | |")


if __name__ == "__main__":
    main()
