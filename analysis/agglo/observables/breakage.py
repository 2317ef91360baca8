"""Breakage of a bonded agglomerate under compression (the BPM paper), engine-independent.

Input: a force-displacement table (``displacement`` of the top plate [m]
into the agglomerate, ``force`` on it [N], optionally ``broken`` bonds) and
bond tables; output: DataFrames.

Definitions
-----------
breakage point
    The first local maximum of the force, of at least ``floor`` (default
    20 %) of the curve's largest force, after which the force drops by at
    least ``drop`` (default 10 %) of that maximum before it rises above it
    again, with bonds broken between the maximum and that drop (where the
    curve has a ``broken`` column: a drop without a broken bond is an elastic
    oscillation, such as the start-up of a plate at the seed's scale with
    soft bonds); if none, the largest force past the first 10 % of the
    plate travel (a soft agglomerate's force may stay below the plate's
    start-up spike to the end).  Breakage force ``F_b`` and
    displacement ``s_b`` there.  The floor skips the start-up transient of a
    plate set moving at full speed (a force spike of a few % of F_b at the
    seed's scale, followed by a dip while the plate seats).
breakage energy
    Work of the plate up to the breakage point, the trapezoidal integral of
    F ds from 0 to s_b; also per mass of the agglomerate.
stiffness
    Slope of a least-squares line through the points with
    ``lo F_b <= F <= hi F_b`` (default 10-50 %) on the rise to the breakage
    point, after the last force below ``lo F_b``.
strain at breakage
    ``s_b / H0`` with H0 the initial height of the agglomerate.
fragments
    Connected components of the particles over the intact bonds; the largest
    and second-largest by particle count (or mass).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .neighbours import component_labels


def breakage_point(curve: pd.DataFrame, drop: float = 0.1, floor: float = 0.2) -> int:
    """Row position (0-based, in displacement order) of the breakage point; see the module doc."""
    return _breakage(curve.sort_values("displacement"), drop, floor)[0]


def _breakage(c: pd.DataFrame, drop: float, floor: float) -> tuple[int, bool]:
    """The breakage point of a curve sorted by displacement, and whether a drop marked it
    (False: the no-breakage fallback)."""
    f = c["force"].to_numpy(dtype=float)
    if len(f) == 0:
        raise ValueError("breakage_point: the force-displacement curve is empty")
    broken = c["broken"].to_numpy(dtype=float) if "broken" in c else None
    least = floor * float(np.max(f))
    for k in range(1, len(f) - 1):
        if f[k] >= least and f[k] >= f[k - 1] and f[k] > f[k + 1]:
            after = f[k + 1 :]
            above = np.flatnonzero(after > f[k])
            window = after[: above[0]] if len(above) else after
            low = np.flatnonzero(window <= (1.0 - drop) * f[k])
            if not len(low):
                continue
            # a drop without a broken bond is an elastic oscillation (the plate's start-up)
            if broken is not None and not broken[k + 1 + low[0]] > broken[k]:
                continue
            return k, True
    # no breakage: the largest force past the first 10 % of the plate travel (a soft
    # agglomerate's curve may stay below the plate's start-up spike)
    s = c["displacement"].to_numpy(dtype=float)
    past = np.flatnonzero(s - s[0] >= 0.1 * (s[-1] - s[0]))
    start = int(past[0]) if len(past) and past[0] < len(f) - 1 else 0
    return start + int(np.argmax(f[start:])), False


def summarize(
    curve: pd.DataFrame,
    height: float,
    mass: float,
    drop: float = 0.1,
    fit_range: tuple[float, float] = (0.1, 0.5),
    bonds_total: int | None = None,
    floor: float = 0.2,
) -> pd.DataFrame:
    """Breakage force, energy (and per mass), stiffness, strain and broken fraction of one test.

    Parameters
    ----------
    curve : pandas.DataFrame
        ``displacement force`` (and ``broken``: bonds broken so far).
    height : float
        Initial height H0 of the agglomerate [m], > 0.
    mass : float
        Its mass [kg], > 0.
    drop : float
        Relative drop after a maximum that marks breakage.
    fit_range : tuple of float
        Force range (fractions of F_b) of the stiffness fit.
    floor : float
        Smallest maximum (fraction of the largest force) that can be the breakage point.
    bonds_total : int, optional
        Bonds at the start (for the broken fraction at breakage).

    Returns
    -------
    pandas.DataFrame
        One row: ``breakage_force breakage_displacement breakage_energy
        breakage_energy_per_mass stiffness breakage_strain
        broken_fraction_at_breakage broke`` (``broke``: the force dropped
        after the breakage point; False when it is the maximum of a curve
        that never dropped).
    """
    if not height > 0 or not mass > 0:
        raise ValueError(f"height = {height!r} and mass = {mass!r} must be > 0")
    c = curve.sort_values("displacement").reset_index(drop=True)
    k, broke = _breakage(c, drop, floor)  # c is sorted by displacement
    s = c["displacement"].to_numpy(float)
    f = c["force"].to_numpy(float)
    fb, sb = float(f[k]), float(s[k])
    energy = float(np.sum(0.5 * (f[1 : k + 1] + f[:k]) * np.diff(s[: k + 1]))) if k > 0 else 0.0
    lo, hi = fit_range
    # the rise into the fit window that leads to the breakage point: after the last force
    # below lo F_b (a start-up spike that passes through the window before is left out)
    below = np.flatnonzero(f[: k + 1] < lo * fb)
    first = int(below[-1]) + 1 if len(below) else 0
    sel = np.zeros(k + 1, dtype=bool)
    sel[first:] = (f[first : k + 1] >= lo * fb) & (f[first : k + 1] <= hi * fb)
    stiffness = (
        float(np.polyfit(s[: k + 1][sel], f[: k + 1][sel], 1)[0]) if np.count_nonzero(sel) >= 2 else np.nan
    )
    broken = np.nan
    if bonds_total and "broken" in c:
        broken = float(c["broken"].iloc[k]) / bonds_total

    return pd.DataFrame(
        [
            {
                "breakage_force": fb,
                "breakage_displacement": sb,
                "breakage_energy": energy,
                "breakage_energy_per_mass": energy / mass,
                "stiffness": stiffness,
                "breakage_strain": sb / height,
                "broken_fraction_at_breakage": broken,
                "broke": broke,
            }
        ]
    )


def fragments(n_particles: int, intact_pairs: np.ndarray, weights: np.ndarray | None = None) -> pd.DataFrame:
    """Fragments over the intact bonds, largest first.

    Parameters
    ----------
    n_particles : int
        Particles (indices 0 .. n - 1).
    intact_pairs : numpy.ndarray
        (m, 2) index pairs of the bonds still intact.
    weights : numpy.ndarray, optional
        Per-particle mass (default: count).

    Returns
    -------
    pandas.DataFrame
        ``fragment particles weight`` sorted by weight, descending.
    """
    labels = component_labels(n_particles, intact_pairs)
    w = np.ones(n_particles) if weights is None else np.asarray(weights, dtype=float)
    count = np.bincount(labels, minlength=labels.max() + 1)
    mass = np.bincount(labels, weights=w, minlength=labels.max() + 1)
    table = pd.DataFrame({"fragment": np.arange(len(count)), "particles": count, "weight": mass})
    return table.sort_values(["weight", "particles"], ascending=False).reset_index(drop=True)
