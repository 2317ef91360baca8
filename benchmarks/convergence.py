"""Run time against error: the shared part of the scene convergence benchmarks.

A scene benchmark runs one parameter point under several settings (time
step, run length, sampling, size ...), each a *variant*, and hands this
module a table with one row per variant: the settings, ``wall_seconds`` and
the observables.  This module measures every observable's relative error
against a reference variant run in the same script, finds the Pareto front
of (run time, largest error), the cheapest variants within 1 % and 5 %, and
draws error against run time.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd


def errors(table: pd.DataFrame, observables: Sequence[str], reference: int) -> pd.DataFrame:
    """Relative error of each observable against the reference row.

    Parameters
    ----------
    table : pandas.DataFrame
        One row per variant, with ``wall_seconds`` and the observables.
    observables : sequence of str
        Columns compared.
    reference : int
        Index (label) of the reference row.

    Returns
    -------
    pandas.DataFrame
        The table with ``err_<observable>`` columns, ``max_err`` (the largest
        of them), ``cost`` (run time over the reference's) and ``pareto``
        (True on the front: no other variant is both cheaper and more
        accurate).
    """
    if reference not in table.index:
        raise ValueError(f"reference = {reference!r} is not a row of the table")
    out = table.copy()
    ref = table.loc[reference]
    cols = []
    for name in observables:
        scale = abs(float(ref[name]))
        if scale == 0:
            raise ValueError(f"the reference's {name} is 0: no relative error")
        out[f"err_{name}"] = (table[name] - ref[name]).abs() / scale
        cols.append(f"err_{name}")
    out["max_err"] = out[cols].max(axis=1)
    out["cost"] = table["wall_seconds"] / float(ref["wall_seconds"])
    others = out.drop(index=reference)
    front = []
    for _, row in others.iterrows():
        dominated = (
            (others["wall_seconds"] <= row["wall_seconds"])
            & (others["max_err"] <= row["max_err"])
            & ((others["wall_seconds"] < row["wall_seconds"]) | (others["max_err"] < row["max_err"]))
        ).any()
        front.append(not dominated)
    out["pareto"] = False
    out.loc[others.index, "pareto"] = front
    return out


def cheapest_within(table: pd.DataFrame, tolerance: float) -> pd.Series | None:
    """The cheapest non-reference variant whose largest error is within ``tolerance`` (or None)."""
    ok = table[(table["max_err"] <= tolerance) & (table["max_err"] > 0)]
    if ok.empty:
        return None
    return ok.loc[ok["wall_seconds"].idxmin()]


def markdown(table: pd.DataFrame, settings: Sequence[str], observables: Sequence[str]) -> str:
    """A markdown table: settings, run time and its ratio, each observable with its error."""
    head = [*settings, "run time [s]", "/ reference", *observables, "largest error", "Pareto"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        cells = [f"{r[s]:g}" if isinstance(r[s], (int, float, np.floating)) else str(r[s]) for s in settings]
        cells += [f"{r['wall_seconds']:.1f}", f"{r['cost']:.2f}"]
        cells += [f"{r[o]:.4g} ({100 * r[f'err_{o}']:.1f} %)" for o in observables]
        cells += [f"{100 * r['max_err']:.1f} %", "yes" if r["pareto"] else ""]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure(table: pd.DataFrame, label: str, path: str | Path, title: str) -> Path:
    """Largest relative error against run time (the reference left out), Pareto front joined."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = table[table["max_err"] > 0]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.scatter(data["wall_seconds"], 100 * data["max_err"], color="C0")
    for _, r in data.iterrows():
        ax.annotate(
            str(r[label]),
            (r["wall_seconds"], 100 * r["max_err"]),
            fontsize=7,
            xytext=(3, 3),
            textcoords="offset points",
        )
    front = data[data["pareto"]].sort_values("wall_seconds")
    ax.plot(front["wall_seconds"], 100 * front["max_err"], color="C1", label="Pareto front")
    for tol in (1, 5):
        ax.axhline(tol, color="grey", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("run time [s]")
    ax.set_ylabel("largest relative error [%]")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def variant_row(
    label: str, point: str, summary: pd.Series, observables: Sequence[str], *extra: str
) -> dict[str, float | str]:
    """One row of a study: the variant, the point, the run time and the observables (and the
    ``extra`` columns) of a scene's one-row summary."""
    return {
        "variant": label,
        "point": point,
        "wall_seconds": float(summary["wall_seconds"]),
        **{o: float(summary[o]) for o in (*observables, *extra)},
    }


def summary_floats(summary: pd.Series, *names: str, **renamed: str) -> dict[str, float]:
    """Columns of a scene's one-row summary as floats: ``names`` as they are, ``renamed`` as
    ``new=old``."""
    return {**{n: float(summary[n]) for n in names}, **{k: float(summary[v]) for k, v in renamed.items()}}


# the columns an erosion study reports of each run
EROSION_COLUMNS = ("K_e_over_gdot", "K_e_A", "K_e_B", "gdot", "gdot_measured", "wall_seconds")


def run_outputs(folder: str | Path, tables: Sequence[str]) -> dict[str, str]:
    """The ``outputs`` mapping a scene's ``run_point`` writes: ``<table>.csv`` each, ``params.json``."""
    folder = Path(folder)
    return {**{k: str(folder / f"{k}.csv") for k in tables}, "params": str(folder / "params.json")}


def combine(
    rows: pd.DataFrame, variants: dict[str, dict[str, float]], observables: Sequence[str]
) -> pd.DataFrame:
    """One row per variant from one row per variant and point: the variant's settings, the run
    time summed over the points and each observable of point ``p`` as column ``<observable>_<p>``."""
    out = []
    for label, fixed in variants.items():
        sel = rows[rows["variant"] == label]
        row: dict[str, float | str] = {
            "variant": label,
            **fixed,
            "wall_seconds": float(sel["wall_seconds"].sum()),
        }
        for _, r in sel.iterrows():
            for o in observables:
                row[f"{o}_{r['point']}"] = r[o]
        out.append(row)
    return pd.DataFrame(out)


def report(
    table: pd.DataFrame,
    settings: Sequence[str],
    reference: int,
    title: str,
    points: dict[str, dict[str, float]],
    observables: Sequence[str],
) -> pd.DataFrame:
    """Print the errors against the reference (markdown), the points and the cheapest variants
    within 1 % and 5 %; returns :func:`errors`' table."""
    columns = [f"{o}_{p}" for p in points for o in observables]
    result = errors(table, columns, reference)
    print(f"### {title}\n")
    print(
        "Points: "
        + "; ".join(f"{p} = " + ", ".join(f"{k} {v:g}" for k, v in q.items()) for p, q in points.items())
    )
    print()
    print(markdown(result, settings, columns))
    for tol in (0.01, 0.05):
        best = cheapest_within(result, tol)
        what = (
            "none" if best is None else f"{best['variant']} ({best['cost']:.2f} x the reference's run time)"
        )
        print(f"\ncheapest within {100 * tol:.0f} %: {what}")
    print()
    return result


def axis_variants(
    defaults: dict[str, float | str],
    axes: dict[str, Sequence[float | str]],
    reference: dict[str, float | str],
) -> dict[str, dict[str, float | str]]:
    """Variants of a study over several settings at once: the scene's defaults, each setting
    varied alone over its values (the others at their defaults), and the reference (every
    setting at its most accurate value, ``reference``).  Labels ``default``, ``<name>=<value>``
    and ``reference``; every variant carries every setting.  A reference equal to the
    defaults is a repeat of the default run (its run-to-run spread)."""
    out: dict[str, dict[str, float | str]] = {"default": dict(defaults)}
    for name, values in axes.items():
        if name not in defaults:
            raise ValueError(f"axis {name!r} has no default among {sorted(defaults)}")
        for v in values:
            if v != defaults[name]:
                shown = f"{v:g}" if isinstance(v, (int, float)) else str(v)
                out[f"{name}={shown}"] = {**defaults, name: v}
    out["reference"] = {**defaults, **reference}
    return out


def run_variants(
    run_one: Callable[[tuple], dict[str, float | str]],
    variants: dict[str, dict[str, float]],
    points: Sequence[str],
    jobs: int,
    *extra: str,
) -> pd.DataFrame:
    """Every variant on every point through ``run_one((label, point, settings, *extra))`` (a
    module-level function: it runs in a process pool of ``jobs``); one row per variant and point."""
    tasks = [(label, p, fixed, *extra) for label, fixed in variants.items() for p in points]
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        return pd.DataFrame(list(pool.map(run_one, tasks)))


def axis_study(
    rows: pd.DataFrame,
    variants: dict[str, dict[str, float]],
    points: dict[str, dict[str, float]],
    observables: Sequence[str],
    title: str,
    figure_path: str | Path,
    figure_title: str,
) -> pd.DataFrame:
    """:func:`combine`, :func:`report` against the ``reference`` variant and :func:`figure`
    of an :func:`axis_variants` study; prints the figure's path, returns the errors' table."""
    table = combine(rows, variants, observables)
    ref = int(table.index[table["variant"] == "reference"][0])
    result = report(table, ["variant"], ref, title, points, observables)
    path = figure(result, "variant", figure_path, figure_title)
    print(f"figure: {path.name}\n")
    return result
