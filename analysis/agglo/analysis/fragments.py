"""Fragments of a broken agglomerate and the fragmentation number (seed 000).

Engine-independent: every function takes particle tables (columns ``x y z``
and ``radius``, optionally ``step``) or arrays and returns DataFrames.

Definitions
-----------
fragment
    A connected component of the graph whose edges join spheres i, j with
    surface gap ``|x_i - x_j| - R_i - R_j <= threshold``; the scene uses the
    van der Waals cut-off ``h_c`` (spheres that attract each other).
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
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree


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
    """``Fa = 6 pi eta a^2 gdot / F_max`` (seed 000).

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
    tree = cKDTree(pos)
    reach = 2.0 * float(rad.max()) + gap
    pairs = tree.query_pairs(reach, output_type="ndarray")
    if len(pairs) == 0:
        return pairs.reshape(0, 2)
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    keep = d - rad[pairs[:, 0]] - rad[pairs[:, 1]] <= gap
    return pairs[keep]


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
    n = len(pos)
    pairs = _pairs_within(pos, rad, threshold)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    return labels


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


def exponent_table(table: pd.DataFrame, quantities: list[str], group: str | None = None) -> pd.DataFrame:
    """Power-law fits ``y = C Fa^alpha`` of steady observables, per group.

    Parameters
    ----------
    table : pandas.DataFrame
        One row per run with column ``Fa`` and the quantities.
    quantities : list of str
        Columns to fit.
    group : str, optional
        Column that labels the contexts (fitted separately, plus ``all``).

    Returns
    -------
    pandas.DataFrame
        ``quantity group alpha alpha_stderr prefactor points``; NaN where a
        group has fewer than 3 runs.
    """
    rows = []
    groups = [("all", table)]
    if group is not None:
        groups += [(str(k), g) for k, g in table.groupby(group)]
    for q in quantities:
        for name, part in groups:
            x = np.log(part["Fa"].to_numpy(float))
            y = part[q].to_numpy(float)
            ok = np.isfinite(x) & np.isfinite(y) & (y > 0)
            if np.count_nonzero(ok) < 3 or np.ptp(x[ok]) == 0:
                rows.append(
                    {
                        "quantity": q,
                        "group": name,
                        "alpha": np.nan,
                        "alpha_stderr": np.nan,
                        "prefactor": np.nan,
                        "points": int(np.count_nonzero(ok)),
                    }
                )
                continue
            xs, ys = x[ok], np.log(y[ok])
            coef, cov = np.polyfit(xs, ys, 1, cov="unscaled")
            resid = ys - np.polyval(coef, xs)
            cov = cov * float(np.sum(resid**2)) / (len(xs) - 2)  # residual variance, n - 2 dof
            rows.append(
                {
                    "quantity": q,
                    "group": name,
                    "alpha": float(coef[0]),
                    "alpha_stderr": float(np.sqrt(cov[0, 0])),
                    "prefactor": float(np.exp(coef[1])),
                    "points": int(np.count_nonzero(ok)),
                }
            )
    return pd.DataFrame(rows)
