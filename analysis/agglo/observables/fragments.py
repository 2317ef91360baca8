"""Fragments of a broken agglomerate and the fragmentation number (the shear-fragmentation paper).

Engine-independent: every function takes particle tables (columns ``x y z``
and ``radius``, optionally ``step``) or arrays and returns DataFrames.

Definitions
-----------
fragment
    A connected component of the graph whose edges join spheres i, j with
    surface gap ``|x_i - x_j| - R_i - R_j <= threshold``; the scene uses
    ``threshold = 0.1 a`` (``fragment_gap_over_a``), a criterion that does not
    change with h0/a, and reports ``0.02 a`` (touching) and the van der Waals
    cut-off ``h_c`` beside it.
R_g
    Radius of gyration of a fragment's spheres as solid spheres of equal
    density: ``R_g^2 = sum_k m_k (|x_k - x_c|^2 + 3/5 R_k^2) / sum_k m_k``
    (a monomer has ``R_g = sqrt(3/5) a``).
packing density
    Solid volume over the volume of the homogeneous sphere with the same
    ``R_g``, radius ``sqrt(5/3) R_g``: ``phi = sum_k R_k^3 / (5/3 R_g^2)^(3/2)``
    (1 for a monomer).
coordination
    Mean number of touching neighbours (gap <= ``contact_gap``) per sphere.
Fa
    ``6 pi eta a^2 gdot / F_max`` with ``F_max = A a / (12 h0^2)``.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from .fitting import jackknife_stderr
from .neighbours import component_labels, surface_gap_pairs


def max_vdw_force(hamaker: ArrayLike, radius: ArrayLike, h0: ArrayLike) -> np.ndarray:
    """``F_max = A a / (12 h0^2)``: van der Waals force of two touching spheres of radius ``a``."""
    return (
        np.asarray(hamaker, dtype=float)
        * np.asarray(radius, dtype=float)
        / (12.0 * np.asarray(h0, float) ** 2)
    )


def fragmentation_number(
    eta: ArrayLike, gdot: ArrayLike, radius: ArrayLike, hamaker: ArrayLike, h0: ArrayLike
) -> np.ndarray:
    """``Fa = 6 pi eta a^2 gdot / F_max`` (the shear-fragmentation paper).

    Parameters
    ----------
    eta, gdot : array_like
        Viscosity [Pa s] and shear rate [1/s].
    radius : array_like
        Sphere radius ``a`` [m].
    hamaker, h0 : array_like
        Hamaker constant [J] and minimum separation [m].

    Returns
    -------
    numpy.ndarray
        The fragmentation number.
    """
    a = np.asarray(radius, dtype=float)
    return (
        6.0
        * math.pi
        * np.asarray(eta, float)
        * a
        * a
        * np.asarray(gdot, float)
        / max_vdw_force(hamaker, a, h0)
    )


def _pairs_within(pos: np.ndarray, rad: np.ndarray, gap: float) -> np.ndarray:
    return surface_gap_pairs(pos, rad, gap)[0]


def label_fragments(particles: pd.DataFrame, threshold: float) -> np.ndarray:
    """Fragment label of each sphere (0 .. n_fragments - 1).

    Parameters
    ----------
    particles : pandas.DataFrame
        One snapshot: columns ``x y z radius``.
    threshold : float
        Largest surface gap [m] that joins two spheres.

    Returns
    -------
    numpy.ndarray
        Integer labels, in the row order of ``particles``.
    """
    pos = particles[["x", "y", "z"]].to_numpy(dtype=float)
    rad = particles["radius"].to_numpy(dtype=float)
    return component_labels(len(pos), _pairs_within(pos, rad, threshold))


def fragment_table(particles: pd.DataFrame, threshold: float, contact_gap: float = 0.0) -> pd.DataFrame:
    """One row per fragment of one snapshot.

    Parameters
    ----------
    particles : pandas.DataFrame
        Columns ``x y z radius``.
    threshold : float
        Gap that joins two spheres into one fragment [m].
    contact_gap : float
        Gap up to which two spheres count as touching (coordination).

    Returns
    -------
    pandas.DataFrame
        ``fragment n rg rg_over_a packing_density coordination``; ``a`` is the
        mean radius of the fragment's spheres.
    """
    labels = label_fragments(particles, threshold)
    pos = particles[["x", "y", "z"]].to_numpy(dtype=float)
    rad = particles["radius"].to_numpy(dtype=float)
    contacts = np.zeros(len(pos))
    pairs = _pairs_within(pos, rad, contact_gap)
    np.add.at(contacts, pairs[:, 0], 1)
    np.add.at(contacts, pairs[:, 1], 1)
    rows = []
    for lab in np.unique(labels):
        idx = np.flatnonzero(labels == lab)
        m = rad[idx] ** 3
        xc = (pos[idx] * m[:, None]).sum(axis=0) / m.sum()
        rg2 = float(np.sum(m * (np.sum((pos[idx] - xc) ** 2, axis=1) + 0.6 * rad[idx] ** 2)) / m.sum())
        rg = math.sqrt(rg2)
        rows.append(
            {
                "fragment": int(lab),
                "n": len(idx),
                "rg": rg,
                "rg_over_a": rg / float(rad[idx].mean()),
                "packing_density": float(m.sum() / (5.0 / 3.0 * rg2) ** 1.5),
                "coordination": float(contacts[idx].mean()),
            }
        )
    return pd.DataFrame(rows)


def snapshot_summary(frames: pd.DataFrame, threshold: float, contact_gap: float = 0.0) -> pd.DataFrame:
    """Fragment statistics of every snapshot.

    Parameters
    ----------
    frames : pandas.DataFrame
        Columns ``step x y z radius`` (several snapshots).
    threshold, contact_gap : float
        See :func:`fragment_table`.

    Returns
    -------
    pandas.DataFrame
        One row per step: ``n_fragments``, ``largest`` (spheres in the largest
        fragment), mass-weighted means ``rg_over_a``, ``packing_density`` and
        the mean ``coordination`` over all spheres.
    """
    rows = []
    for step, snap in frames.groupby("step", sort=True):
        frag = fragment_table(snap, threshold, contact_gap)
        w = frag["n"] / frag["n"].sum()
        rows.append(
            {
                "step": int(step),
                "n_fragments": len(frag),
                "largest": int(frag["n"].max()),
                "rg_over_a": float((w * frag["rg_over_a"]).sum()),
                "packing_density": float((w * frag["packing_density"]).sum()),
                "coordination": float((w * frag["coordination"]).sum()),
            }
        )
    return pd.DataFrame(rows)


def steady_state(series: pd.DataFrame, window: int) -> pd.DataFrame:
    """Mean and standard deviation over the last ``window + 1`` snapshots.

    Parameters
    ----------
    series : pandas.DataFrame
        Output of :func:`snapshot_summary`.
    window : int
        Snapshots of the quasi-stationary window (the scene's stop rule).

    Returns
    -------
    pandas.DataFrame
        One row: ``<quantity>`` and ``<quantity>_std`` for ``n_fragments,
        largest, rg_over_a, packing_density, coordination``.
    """
    tail = series.sort_values("step").tail(window + 1)
    row: dict[str, float] = {}
    for col in ("n_fragments", "largest", "rg_over_a", "packing_density", "coordination"):
        row[col] = float(tail[col].mean())
        row[f"{col}_std"] = float(tail[col].std(ddof=0))
    return pd.DataFrame([row])


def _power_law(fa: np.ndarray, y: np.ndarray) -> tuple[float, float, float, int]:
    """``alpha, its fit stderr, prefactor, points`` of ``y = C Fa^alpha`` (NaN under 3 points)."""
    x = np.log(np.asarray(fa, dtype=float))
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y) & (y > 0)
    n = int(np.count_nonzero(ok))
    if n < 3 or np.ptp(x[ok]) == 0:
        return math.nan, math.nan, math.nan, n
    xs, ys = x[ok], np.log(y[ok])
    coef, cov = np.polyfit(xs, ys, 1, cov="unscaled")
    resid = ys - np.polyval(coef, xs)
    cov = cov * float(np.sum(resid**2)) / (len(xs) - 2)  # residual variance, n - 2 dof
    return float(coef[0]), float(np.sqrt(cov[0, 0])), float(np.exp(coef[1])), n


def exponent_table(
    table: pd.DataFrame, quantities: list[str], group: str | None = None, realization: str | None = None
) -> pd.DataFrame:
    """Power-law fits ``y = C Fa^alpha`` of steady observables, per group.

    Parameters
    ----------
    table : pandas.DataFrame
        One row per run with column ``Fa`` and the quantities.
    quantities : list of str
        Columns to fit.
    group : str, optional
        Column that labels the contexts (fitted separately, plus ``all``).
    realization : str, optional
        Column that labels independent realizations (the CCA seed). Where a group
        has two or more, ``alpha_stderr`` is the jackknife over realizations (each
        left out in turn, ``sqrt((R-1)/R sum (alpha_r - mean)^2)``): the runs of one
        realization share its initial structure, the realizations are independent.
        Otherwise it is the fit's own error; ``errors_from`` says which.

    Returns
    -------
    pandas.DataFrame
        ``quantity group alpha alpha_stderr alpha_stderr_fit prefactor points
        realizations errors_from``; NaN where a group has fewer than 3 runs.
    """
    rows = []
    groups = [("all", table)]
    if group is not None:
        groups += [(str(k), g) for k, g in table.groupby(group)]
    for q in quantities:
        for name, part in groups:
            alpha, err, prefactor, points = _power_law(part["Fa"], part[q])
            seeds = (
                sorted(part[realization].unique()) if realization is not None and realization in part else []
            )
            source, used = "fit", err
            if len(seeds) >= 2 and np.isfinite(alpha):
                jack = np.array(
                    [
                        _power_law(
                            part.loc[part[realization] != s, "Fa"], part.loc[part[realization] != s, q]
                        )[0]
                        for s in seeds
                    ]
                )
                if np.all(np.isfinite(jack)):
                    used, source = jackknife_stderr(jack), "realizations"
            rows.append(
                {
                    "quantity": q,
                    "group": name,
                    "alpha": alpha,
                    "alpha_stderr": used,
                    "alpha_stderr_fit": err,
                    "prefactor": prefactor,
                    "points": points,
                    "realizations": max(len(seeds), 1),
                    "errors_from": source,
                }
            )
    return pd.DataFrame(rows)


def exponent_agreement(fits: pd.DataFrame) -> pd.DataFrame:
    """Whether the contexts' exponents of each observable agree within their errors.

    Parameters
    ----------
    fits : pandas.DataFrame
        :func:`exponent_table` with groups (the row ``all`` is left out).

    Returns
    -------
    pandas.DataFrame
        Per quantity: ``contexts``, the error-weighted mean exponent ``alpha_mean`` and its
        error, ``chi2`` about it with ``dof`` = contexts - 1, its p-value ``p``, and
        ``max_pair_sigma``, the largest difference of two contexts over their errors in
        quadrature.
    """
    from scipy.stats import chi2 as chi2_dist

    rows = []
    for q, part in fits[fits["group"] != "all"].groupby("quantity", sort=False):
        ok = part[np.isfinite(part["alpha"]) & np.isfinite(part["alpha_stderr"]) & (part["alpha_stderr"] > 0)]
        a, s = ok["alpha"].to_numpy(float), ok["alpha_stderr"].to_numpy(float)
        if len(a) < 2:
            rows.append(
                {
                    "quantity": q,
                    "contexts": len(a),
                    "alpha_mean": math.nan,
                    "alpha_mean_stderr": math.nan,
                    "chi2": math.nan,
                    "dof": 0,
                    "p": math.nan,
                    "max_pair_sigma": math.nan,
                }
            )
            continue
        w = 1.0 / s**2
        mean = float(np.sum(w * a) / np.sum(w))
        chi2 = float(np.sum(w * (a - mean) ** 2))
        pair = max(
            abs(a[i] - a[j]) / math.hypot(s[i], s[j]) for i in range(len(a)) for j in range(i + 1, len(a))
        )
        rows.append(
            {
                "quantity": q,
                "contexts": len(a),
                "alpha_mean": mean,
                "alpha_mean_stderr": float(1.0 / math.sqrt(np.sum(w))),
                "chi2": chi2,
                "dof": len(a) - 1,
                "p": float(chi2_dist.sf(chi2, len(a) - 1)),
                "max_pair_sigma": float(pair),
            }
        )
    return pd.DataFrame(rows)
