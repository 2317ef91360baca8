"""Raft scene (the rafts paper): both engines on the same run, inertia, YADE's time rescale.

One point (gdot = 1/T0, the same initial state, strain 20 + 20 sampled) run

- in LIGGGHTS and in YADE (speed in steps/s, N_c, delta, mean cluster size);
- in LIGGGHTS with the sphere density 0.2 (default) and 0.05 mu^2/(sigma D):
  if the dynamics is overdamped, the statistics do not depend on the mass;
- in YADE with time_scale 100 (default) and 1 (the collider quirk).

    .venv/bin/python benchmarks/raft_engines.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pandas as pd

from agglo.scenes import raft as scene

POINT = {"gdot": 1.0, "realization": 1}
FIXED = {"strain_skip": 20.0, "strain_sample": 20.0, "samples": 10}
CASES = [
    ("LIGGGHTS, rho = 0.2", "liggghts", {}),
    ("YADE, rho = 0.2, time_scale 100", "yade", {}),
    ("LIGGGHTS, rho = 0.05", "liggghts", {"rho": 0.05}),
    ("YADE, rho = 0.2, time_scale 1", "yade", {"time_scale": 1.0}),
]


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, engine, extra) in enumerate(CASES):
            out = {f: str(Path(tmp) / f"r{k}" / f"{f}.csv") for f in ("summary", "clusters", "euler")}
            out["params"] = str(Path(tmp) / f"r{k}" / "params.json")
            s = scene.run_point(POINT, {**FIXED, **extra}, {"timeout_s": 3600}, engine, out).iloc[0]
            rows.append(
                {
                    "case": name,
                    **{
                        q: s[q]
                        for q in (
                            "N_c",
                            "N_c_stderr",
                            "delta",
                            "delta_stderr",
                            "mean_cluster_size",
                            "bridges_per_particle",
                            "steps_per_second",
                        )
                    },
                }
            )
    t = pd.DataFrame(rows)
    print("| case | N_c | δ | mean size | bridges/particle | steps/s |")
    print("|---|---|---|---|---|---|")
    for _, r in t.iterrows():
        print(
            f"| {r['case']} | {r['N_c']:.2f} ± {r['N_c_stderr']:.2f} | {r['delta']:.2f} ± {r['delta_stderr']:.2f} | "
            f"{r['mean_cluster_size']:.2f} | {r['bridges_per_particle']:.3f} | {r['steps_per_second']:.0f} |"
        )


if __name__ == "__main__":
    main()
