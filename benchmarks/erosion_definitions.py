"""The committed erosion validation sweep read on the erosion paper's own definitions (issue 25, item 1).

The sweep in docs/validation/erosion/ was summarised before the scene took the
paper's definitions: K_e was the mean of agglomerates A and B, and the shear
rate in I, St and K_e/gdot was the slope of the bed's measured v_x(z) profile
(0.38-0.89 of v/h).  Its ``summary.csv`` holds every ingredient, so the same
runs are re-read here without rerunning them: K_e = K_e_A (the paper's "wet
agglomerate A"), gdot = v/h (``gdot_nominal``), I and St scaled by
v/h over the measured rate (both are linear in gdot), and the scene's own
master curve refits the I_m collapse.

    .venv/bin/python benchmarks/erosion_definitions.py \
        docs/validation/erosion/summary.csv docs/validation/erosion/seed_definitions

writes ``summary.csv``, ``fit.csv`` and ``erosion_master_curve.png`` there and
prints the fits on both readings and the one-change-at-a-time steps.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "analysis"))

from agglo.observables import fitting  # noqa: E402
from agglo.observables.dimensionless import modified_inertial_number  # noqa: E402
from agglo.scenes.erosion import master_curve  # noqa: E402


def over_published(table: pd.DataFrame) -> pd.Series:
    """Each run's K_e/gdot over the published curve at its I_m (NaN below the published I_0)."""
    pub = fitting.PUBLISHED["erosion"]
    i_m = modified_inertial_number(table["I"], table["St"], table["xi"], pub["beta"])
    curve = fitting.cutoff_power_law(i_m, pub["a"], pub["x0"], pub["alpha"])
    curve = pd.Series(np.asarray(curve, dtype=float), index=table.index)
    return table["K_e_over_gdot"] / curve.where(curve > 0)


def seed_definitions(old: pd.DataFrame, agglomerate: str = "A", imposed: bool = True) -> pd.DataFrame:
    """A summary written before the change, on the paper's definitions: K_e of one agglomerate
    (``agglomerate``, or ``mean`` for the old mean) and, when ``imposed``, gdot = v/h."""
    t = old.copy()
    measured = t["gdot"].where(t["gdot"] > 0, t["gdot_nominal"])
    gdot = t["gdot_nominal"] if imposed else measured
    t["gdot_measured"] = old["gdot"]
    t["I"] = old["I"] * gdot / measured
    t["St"] = old["St"] * gdot / measured
    t["K_e"] = t[f"K_e_{agglomerate}"] if agglomerate != "mean" else (t["K_e_A"] + t["K_e_B"]) / 2
    t["gdot"] = gdot
    t["K_e_over_gdot"] = t["K_e"] / gdot
    return t


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary", type=Path)
    parser.add_argument("out", type=Path)
    args = parser.parse_args()
    old = pd.read_csv(args.summary)
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for label, agg, imposed in (
        ("before: mean of A and B, measured gdot", "mean", False),
        ("agglomerate A, measured gdot", "A", False),
        ("mean of A and B, gdot = v/h", "mean", True),
        ("the paper's: agglomerate A, gdot = v/h", "A", True),
        ("agglomerate B, gdot = v/h", "B", True),
    ):
        table = seed_definitions(old, agg, imposed)
        final = label.startswith("the paper's")
        path = args.out / ("summary.csv" if final else "tmp_summary.csv")
        table.to_csv(path, index=False)
        fig = args.out / ("erosion_master_curve.png" if final else "tmp.png")
        fit = master_curve(path, fig, args.out / ("fit.csv" if final else "tmp_fit.csv"))
        values = dict(zip(fit["parameter"], zip(fit["value"], fit["stderr"])))
        ratio = over_published(table)
        if final:
            table.assign(over_published=ratio).to_csv(path, index=False)
        rows.append(
            {
                "reading": label,
                **{f"{p}": v for p, (v, _) in values.items()},
                **{f"{p}_err": e for p, (_, e) in values.items()},
                "median_over_published": float(ratio.median()),
                "min_over_published": float(ratio.min()),
                "max_over_published": float(ratio.max()),
            }
        )
        if not final:
            for p in (path, fig, args.out / "tmp_fit.csv"):
                p.unlink(missing_ok=True)
    table = pd.DataFrame(rows)
    table.to_csv(args.out / "readings.csv", index=False)
    print("| reading | A | I_0 | α_e | K_e/γ̇ over the published curve: median (range) |")
    print("|---|---|---|---|---|")
    for r in table.itertuples():
        print(
            f"| {r.reading} | {r.a:.3g} ± {r.a_err:.2g} | {r.x0:.3g} ± {r.x0_err:.2g} | {r.alpha:.3g} ± "
            f"{r.alpha_err:.2g} | {r.median_over_published:.2f} ({r.min_over_published:.2f}-{r.max_over_published:.2f}) |"
        )


if __name__ == "__main__":
    main()
