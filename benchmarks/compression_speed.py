"""Effect of the plate speed on the compression of the default bonded agglomerate (the BPM paper).

LIGGGHTS, the default sweep's agglomerate (144 spheres, Eb_ratio 1), plate
speeds from 0.005 to 0.04 m/s: breakage force, stiffness, strain and energy,
and the run time relative to the default 0.02 m/s.

    .venv/bin/python benchmarks/compression_speed.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pandas as pd

from agglo.scenes import compression as sc

AGG = {
    "radius": 1.6e-3,
    "r1": 2.5e-4,
    "r2": 2.5e-4,
    "mixing": 1.0,
    "eta": 0.55,
    "material_fraction": 0.5,
    "seed": 1,
}
SPEEDS = (0.005, 0.01, 0.02, 0.04)


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        sc.generate_agglomerate(AGG, t / "agg")
        for v in SPEEDS:
            out = {k: str(t / f"v{v}" / f"{k}.csv") for k in ("summary", "curve", "bonds")}
            out["params"] = str(t / f"v{v}" / "params.json")
            s = sc.run_point(
                {"speed": v}, {"Eb2": 4e7, "strain": 0.12}, {"timeout_s": 3600}, t / "agg", out
            ).iloc[0]
            rows.append(s)
    table = pd.DataFrame(rows)
    base = table[table["speed"] == 0.02].iloc[0]
    print("| speed [m/s] | F_b [N] | K [N/m] | strain at F_b | E_b [J] | run time / 0.02 m/s |")
    print("|---|---|---|---|---|---|")
    for _, r in table.iterrows():
        print(
            f"| {r['speed']:g} | {r['breakage_force']:.3f} | {r['stiffness']:.0f} | {r['breakage_strain']:.4f} | "
            f"{r['breakage_energy']:.3g} | {r['wall_seconds'] / base['wall_seconds']:.2f} |"
        )


if __name__ == "__main__":
    main()
