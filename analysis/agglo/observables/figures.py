"""Figures of the master curves, in one consistent style."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

STYLE = {
    "figure.dpi": 120,
    "savefig.dpi": 150,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "legend.fontsize": 8,
}


def new_figure(ncols: int, width: float = 4.2, height: float = 3.6) -> tuple[plt.Figure, np.ndarray]:
    """A row of ``ncols`` panels in the project style."""
    plt.rcParams.update(STYLE)
    fig, axes = plt.subplots(1, ncols, figsize=(width * ncols, height), squeeze=False)
    return fig, axes[0]


def master_curve_panel(
    ax: plt.Axes,
    data: pd.DataFrame,
    x: str,
    y: str,
    *,
    yerr: str | None = None,
    group: str | None = None,
    fit: Callable[[np.ndarray], np.ndarray] | None = None,
    fit_label: str = "fit",
    published: Callable[[np.ndarray], np.ndarray] | None = None,
    published_label: str = "published",
    xlabel: str | None = None,
    ylabel: str | None = None,
    logx: bool = True,
    logy: bool = False,
) -> None:
    """Data (optionally grouped by a column), the fitted and the published curve."""
    groups: Sequence[tuple[object, pd.DataFrame]] = list(data.groupby(group)) if group else [(None, data)]
    for key, part in groups:
        label = (
            f"{group} = {key:g}"
            if group and isinstance(key, (int, float))
            else (str(key) if group else "runs")
        )
        ax.errorbar(
            part[x], part[y], yerr=part[yerr] if yerr else None, fmt="o", ms=4, capsize=2, label=label
        )
    finite = data[x][np.isfinite(data[x]) & (data[x] > 0)] if logx else data[x]
    if len(finite):
        lo, hi = float(finite.min()), float(finite.max())
        grid = np.geomspace(lo / 1.5, hi * 1.5, 200) if logx else np.linspace(lo, hi, 200)
        if published is not None:
            ax.plot(grid, published(grid), "k--", lw=1.2, label=published_label)
        if fit is not None:
            ax.plot(grid, fit(grid), "C3-", lw=1.5, label=fit_label)
    from matplotlib.ticker import NullFormatter

    if logx:
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
    if logy:
        ax.set_yscale("log")
        ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel(xlabel or x)
    ax.set_ylabel(ylabel or y)
    ax.legend()
