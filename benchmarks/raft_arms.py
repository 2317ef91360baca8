"""The raft validation's two arms against its main sweep (docs/validation/raft.md).

- inertia: the main sweep (rho_p = 1) and validate_raft_rho.yaml (rho_p = 0.2) on the
  same realizations and shear rates: N_c, delta, the mean cluster size per rate, and beta
  of each over the rates both ran;
- engines: validate_raft_engines.yaml, YADE beside LIGGGHTS on the same initial states:
  the same per-rate table and beta, and whether its LIGGGHTS runs repeat the main sweep's
  (a serial LIGGGHTS run is deterministic).

    .venv/bin/python benchmarks/raft_arms.py MAIN_RESULTS RHO_RESULTS ENGINES_RESULTS

Each argument is a sweep's results folder (the config's ``results``); prints markdown.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "analysis"))

from agglo.scenes import raft  # noqa: E402


def clusters_of(results: str | Path) -> pd.DataFrame:
    return raft.load_clusters(raft.sweep_cluster_files(results))


def per_rate(clusters: pd.DataFrame, label: str) -> pd.DataFrame:
    """N_c, delta (errors from the realizations), mean size and realizations per rate, and beta."""
    fits = raft.pooled_fits(clusters)
    rows = []
    b = clusters[clusters["method"] == "bridges"]
    for eng, part in fits.groupby("engine"):
        beta = part[part["quantity"] == "beta"].iloc[0]
        for gdot in sorted(part["gdot"].dropna().unique()):
            nc = part[(part["quantity"] == "N_c") & (part["gdot"] == gdot)].iloc[0]
            de = part[(part["quantity"] == "delta") & (part["gdot"] == gdot)].iloc[0]
            sizes = b[(b["engine"] == eng) & (b["gdot"] == gdot)]["n"]
            rows.append(
                {
                    "case": f"{label}, {eng}",
                    "gdot": gdot,
                    "N_c": nc["value"],
                    "N_c_err": nc["stderr"],
                    "delta": de["value"],
                    "delta_err": de["stderr"],
                    "mean_size": float(sizes.mean()),
                    "realizations": int(nc["realizations"]),
                    "beta": beta["value"],
                    "beta_err": beta["stderr"],
                }
            )
    return pd.DataFrame(rows)


def table(rows: pd.DataFrame) -> str:
    head = "| case | γ̇ T0 | N_c | δ | mean size | realizations |\n|---|---|---|---|---|---|"
    body = [
        f"| {r.case} | {r.gdot:g} | {r.N_c:.3g} ± {r.N_c_err:.2g} | {r.delta:.3f} ± {r.delta_err:.3f} | "
        f"{r.mean_size:.3g} | {r.realizations} |"
        for r in rows.itertuples()
    ]
    betas = rows.drop_duplicates("case")
    tail = ["", "| case | β over its rates |", "|---|---|"] + [
        f"| {r.case} | {r.beta:.3f} ± {r.beta_err:.3f} |" for r in betas.itertuples()
    ]
    return "\n".join([head, *body, *tail])


def main() -> None:
    main_dir, rho_dir, engines_dir = sys.argv[1:4]
    full = clusters_of(main_dir)
    for name, folder, label in (("inertia", rho_dir, "rho_p = 0.2"), ("engines", engines_dir, "YADE arm")):
        if not raft.sweep_cluster_files(folder):
            print(f"### {name}: no runs under {folder}\n")
            continue
        arm = clusters_of(folder)
        keys = arm[["gdot", "realization"]].drop_duplicates()
        same = full.merge(keys, on=["gdot", "realization"])
        rows = pd.concat([per_rate(same, "rho_p = 1 (main sweep)"), per_rate(arm, label)], ignore_index=True)
        print(f"### {name}: the same realizations and rates\n\n{table(rows)}\n")
        if name == "engines":
            lig = arm[arm["engine"] == "liggghts"]
            if len(lig):
                cols = ["gdot", "realization", "step", "method", "cluster", "n", "rg"]
                mine = full.merge(lig[["gdot", "realization"]].drop_duplicates(), on=["gdot", "realization"])
                a = lig[cols].sort_values(cols[:5]).reset_index(drop=True)
                b = mine[cols].sort_values(cols[:5]).reset_index(drop=True)
                equal = (
                    len(a) == len(b)
                    and np.allclose(a["rg"].fillna(-1), b["rg"].fillna(-1))
                    and (a["n"] == b["n"]).all()
                )
                print(f"LIGGGHTS runs of the engines arm repeat the main sweep's clusters exactly: {equal}\n")


if __name__ == "__main__":
    main()
