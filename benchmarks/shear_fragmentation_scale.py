"""Effect of the shear-fragmentation scene's scale-down and step on its observables.

One point of the default sweep (a = 1 um, A = 1e-20 J, gdot = 6/s, the
default 256-sphere CCA agglomerate) run with the default settings and with
each scale-down undone part of the way: stiffer contacts (overlap under
F_max 0.5 % of a instead of 2 %), half the time step, a shorter vdW range
(h0 = 20 nm instead of 40 nm at the same Fa), a second CCA seed.  Prints the
steady observables and the run time of each, relative to the default run.

    .venv/bin/python benchmarks/shear_fragmentation_scale.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pandas as pd

from agglo.scenes import shear_fragmentation as scene

BASE = {"radius": 1e-6, "hamaker": 1e-20, "gdot": 6.0}
VARIANTS = {
    "default (overlap 2 %, dt_safety 0.2, h0 40 nm)": {},
    "dt_safety 0.1": {"dt_safety": 0.1},
    "stiffer contacts: overlap 0.5 %": {"overlap_at_fmax": 0.005},
    "h0 = 20 nm, same Fa": {"h0": 2e-8, "gdot": 24.0},
}


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        for seed in (1, 2):
            scene.generate_agglomerate({"n": 256, "seed": seed}, t / f"agg{seed}.csv", t / f"agg{seed}.json")
        cases = [(name, v, 1) for name, v in VARIANTS.items()] + [("default, CCA seed 2", {}, 2)]
        for k, (name, extra, seed) in enumerate(cases):
            point = {**BASE, **{key: v for key, v in extra.items() if key in ("gdot", "h0")}}
            fixed = {key: v for key, v in extra.items() if key not in point}
            out = {f: str(t / f"r{k}" / f"{f}.csv") for f in ("summary", "series")}
            out["params"] = str(t / f"r{k}" / "params.json")
            s = scene.run_point(
                point, fixed, {"timeout_s": 3000}, t / f"agg{seed}.csv", t / f"agg{seed}.json", out
            )
            row = s.iloc[0]
            rows.append(
                {"case": name, **{q: row[q] for q in ["Fa", *scene.OBSERVABLES, "steps", "wall_seconds"]}}
            )
    table = pd.DataFrame(rows)
    base = table.iloc[0]
    print("| case | Fa | fragments | R_g/a | φ | Z | steps | run time / default |")
    print("|---|---|---|---|---|---|---|---|")
    for _, r in table.iterrows():
        print(
            f"| {r['case']} | {r['Fa']:.3g} | {r['n_fragments']:.1f} | {r['rg_over_a']:.2f} | "
            f"{r['packing_density']:.3f} | {r['coordination']:.2f} | {int(r['steps'])} | "
            f"{r['wall_seconds'] / base['wall_seconds']:.2f} |"
        )


if __name__ == "__main__":
    main()
