"""Clusters of 2D rafts in a sheared periodic (Lees-Edwards) box (the rafts paper).

Engine-independent: positions come as arrays or DataFrames (columns ``x y``
and, where needed, ``radius``), bonds as arrays of index pairs; every
function returns arrays or DataFrames.

The box is ``[0, L)^2`` with the Lees-Edwards offset ``shift``: the image of
a point across the upper y boundary sits at ``(x + shift, y + L)`` (flow x,
gradient y; ``shift = gdot L t`` modulo L).  Distances use the minimum image
of that lattice; clusters are unwrapped by walking their bonds, so a
cluster that crosses the boundary has its true shape, and a cluster that
wraps onto itself (percolates) is flagged.

Definitions (the rafts paper)
----------------------
gyration tensor (Eq. 5)
    ``M = <r r> - <r><r>`` over the cluster's unwrapped centres;
    ``R_g = (tr M)^(1/2)`` (Eq. 6), anisotropy ``M_> / M_<``.
P(N)
    Probability that a cluster has N or more particles (cumulative).
N_c
    ``P(N) ~ exp(-N/N_c)``: ``-1/slope`` of ``ln P`` against N over
    ``0.001 <= P <= 0.1``.
delta
    Fractal dimension from ``N ~ R_g^delta`` over clusters of ``N >= n_min``.
chi(eps)
    Euler characteristic (components minus holes) of the union of disks of
    diameter eps centred at the particles, from the alpha complex of the
    periodic Delaunay triangulation (homotopy-equivalent to the union).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import breadth_first_order
from scipy.spatial import Delaunay, cKDTree

from .neighbours import component_labels


def minimum_image(d: np.ndarray, box: float, shift: float = 0.0) -> np.ndarray:
    """Minimum-image separation vectors ``d`` (n, 2) in a Lees-Edwards box."""
    d = np.array(d, dtype=float, copy=True)
    ny = np.rint(d[:, 1] / box)
    d[:, 1] -= ny * box
    d[:, 0] -= ny * shift
    d[:, 0] -= np.rint(d[:, 0] / box) * box
    return d


def wrap_into_box(positions: ArrayLike, box: float, shift: float = 0.0) -> np.ndarray:
    """Map points into ``[0, L)^2`` with the Lees-Edwards lattice ``(L, 0)``, ``(shift, L)``."""
    p = np.array(positions, dtype=float, copy=True).reshape(-1, 2)
    ny = np.floor(p[:, 1] / box)
    p[:, 1] -= ny * box
    p[:, 0] -= ny * shift
    p[:, 0] -= np.floor(p[:, 0] / box) * box
    # round-off can leave a coordinate equal to L
    p[p >= box] -= box
    return p


def _tiled(pos: np.ndarray, box: float, shift: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The 3x3 images of the box: points, original index, image offsets (i, j)."""
    pts, idx, off = [], [], []
    for j in (-1, 0, 1):
        for i in (-1, 0, 1):
            pts.append(pos + np.array([i * box + j * shift, j * box]))
            idx.append(np.arange(len(pos)))
            off.append(np.tile([i, j], (len(pos), 1)))
    return np.vstack(pts), np.concatenate(idx), np.vstack(off)


def contact_pairs(
    positions: ArrayLike, reach: float | ArrayLike, box: float, shift: float = 0.0
) -> np.ndarray:
    """Index pairs (i < j) closer than ``reach`` (a number, or per-pair via radii sums) under periodicity.

    Parameters
    ----------
    positions : array_like
        (n, 2) centres in ``[0, L)^2``.
    reach : float
        Largest centre distance of a pair.
    box, shift : float
        Box edge L and Lees-Edwards offset.

    Returns
    -------
    numpy.ndarray
        (m, 2) pairs.
    """
    pos = np.asarray(positions, dtype=float)
    pts, idx, _ = _tiled(wrap_into_box(pos, box, shift), box, shift % box)
    tree = cKDTree(pts)
    central = np.arange(4 * len(pos), 5 * len(pos))  # image (0, 0)
    pairs = set()
    for a, neigh in zip(central, tree.query_ball_point(pts[central], float(reach))):
        i = idx[a]
        for b in neigh:
            j = idx[b]
            if i != j:
                pairs.add((min(i, j), max(i, j)))
    return np.array(sorted(pairs), dtype=int).reshape(-1, 2)


def label_clusters(n: int, bonds: ArrayLike) -> np.ndarray:
    """Connected components of the bond graph on n particles: labels 0 .. n_clusters - 1."""
    return component_labels(n, bonds)


def unwrap_clusters(
    positions: ArrayLike, bonds: ArrayLike, box: float, shift: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unwrapped coordinates of every cluster, walked along its bonds.

    Returns
    -------
    unwrapped : numpy.ndarray
        (n, 2) positions, each cluster continuous (root at its box position).
    labels : numpy.ndarray
        Cluster label of each particle.
    wraps : numpy.ndarray
        Per cluster: True when a bond closes a loop around the box
        (a percolating cluster, whose R_g is not defined).
    """
    pos = wrap_into_box(positions, box, shift)
    b = np.asarray(bonds, dtype=int).reshape(-1, 2)
    n = len(pos)
    labels = label_clusters(n, b)
    sym = np.vstack([b, b[:, ::-1]])
    graph = coo_matrix((np.ones(len(sym)), (sym[:, 0], sym[:, 1])), shape=(n, n)).tocsr()
    out = pos.copy()
    done = np.zeros(n, dtype=bool)
    for lab in np.unique(labels):
        root = int(np.flatnonzero(labels == lab)[0])
        order, pred = breadth_first_order(graph, root, directed=False, return_predecessors=True)
        for node in order[1:]:
            p = pred[node]
            out[node] = out[p] + minimum_image((pos[node] - pos[p])[None, :], box, shift)[0]
        done[order] = True
    # a bond whose unwrapped vector differs from its minimum image closes a loop around the box
    wraps = np.zeros(labels.max() + 1 if n else 0, dtype=bool)
    if len(b):
        direct = out[b[:, 1]] - out[b[:, 0]]
        mi = minimum_image(pos[b[:, 1]] - pos[b[:, 0]], box, shift)
        bad = np.any(np.abs(direct - mi) > 1e-9 * box, axis=1)
        wraps[np.unique(labels[b[bad, 0]])] = True
    return out, labels, wraps


def radius_of_gyration_2d(points: ArrayLike) -> float:
    """``(tr M)^(1/2)`` of the rafts paper Eqs. 5-6 for unwrapped centres (n, 2)."""
    p = np.asarray(points, dtype=float)
    c = p - p.mean(axis=0)
    return math.sqrt(float(np.mean(np.sum(c * c, axis=1))))


def cluster_table(positions: ArrayLike, bonds: ArrayLike, box: float, shift: float = 0.0) -> pd.DataFrame:
    """Size, R_g and anisotropy of every cluster (the rafts paper Eqs. 5-6).

    Returns
    -------
    pandas.DataFrame
        ``cluster n rg anisotropy wraps``; ``rg`` and ``anisotropy`` are NaN for
        a cluster that wraps the box; a monomer has ``rg = 0`` and anisotropy 1.
    """
    unwrapped, labels, wraps = unwrap_clusters(positions, bonds, box, shift)
    rows = []
    for lab in np.unique(labels):
        p = unwrapped[labels == lab]
        c = p - p.mean(axis=0)
        m = c.T @ c / len(p)
        ev = np.linalg.eigvalsh(m)
        rg = math.sqrt(max(0.0, float(np.trace(m))))
        aniso = float(ev[1] / ev[0]) if ev[0] > 1e-300 else (1.0 if ev[1] <= 1e-300 else math.inf)
        rows.append(
            {
                "cluster": int(lab),
                "n": len(p),
                "rg": math.nan if wraps[lab] else rg,
                "anisotropy": math.nan if wraps[lab] else aniso,
                "wraps": bool(wraps[lab]),
            }
        )
    return pd.DataFrame(rows)


def cumulative_distribution(sizes: ArrayLike) -> pd.DataFrame:
    """P(N): fraction of clusters with N or more particles, for each N present.

    Returns
    -------
    pandas.DataFrame
        ``N P``, N ascending.
    """
    s = np.sort(np.asarray(sizes, dtype=int))
    values = np.unique(s)
    p = 1.0 - np.searchsorted(s, values, side="left") / len(s)
    return pd.DataFrame({"N": values, "P": p})


def tail_fit(distribution: pd.DataFrame, p_lo: float = 0.001, p_hi: float = 0.1) -> dict[str, float]:
    """``N_c`` of the exponential tail ``P ~ exp(-N/N_c)`` over ``p_lo <= P <= p_hi``.

    Returns
    -------
    dict
        ``N_c``, ``N_c_stderr``, ``points``; NaN with fewer than 3 points.
    """
    d = distribution[(distribution["P"] >= p_lo) & (distribution["P"] <= p_hi)]
    if len(d) < 3:
        return {"N_c": math.nan, "N_c_stderr": math.nan, "points": len(d)}
    coef, cov = np.polyfit(d["N"].to_numpy(float), np.log(d["P"].to_numpy(float)), 1, cov="unscaled")
    resid = np.log(d["P"].to_numpy(float)) - np.polyval(coef, d["N"].to_numpy(float))
    var = float(np.sum(resid**2)) / max(1, len(d) - 2)
    k, dk = -coef[0], math.sqrt(cov[0, 0] * var)
    return {"N_c": 1.0 / k, "N_c_stderr": dk / k**2, "points": len(d)}


def fractal_dimension(table: pd.DataFrame, n_min: int = 5, n_max: int | None = None) -> dict[str, float]:
    """delta of ``N ~ R_g^delta``: slope of ln N against the mean ln R_g of each size.

    Parameters
    ----------
    table : pandas.DataFrame
        Clusters with ``n`` and ``rg`` (several snapshots may be concatenated).
    n_min, n_max : int
        Sizes used.

    Returns
    -------
    dict
        ``delta``, ``delta_stderr``, ``sizes`` (distinct N used).
    """
    t = table[np.isfinite(table["rg"]) & (table["n"] >= n_min) & (table["rg"] > 0)]
    if n_max is not None:
        t = t[t["n"] <= n_max]
    g = t.groupby("n")["rg"].apply(lambda r: float(np.mean(np.log(r))))
    if len(g) < 3:
        return {"delta": math.nan, "delta_stderr": math.nan, "sizes": len(g)}
    x, y = g.to_numpy(), np.log(g.index.to_numpy(float))
    coef, cov = np.polyfit(x, y, 1, cov="unscaled")
    resid = y - np.polyval(coef, x)
    var = float(np.sum(resid**2)) / (len(x) - 2)
    return {"delta": float(coef[0]), "delta_stderr": float(math.sqrt(cov[0, 0] * var)), "sizes": len(g)}


def _alpha_filtration(pos: np.ndarray, box: float, shift: float) -> tuple[int, np.ndarray, np.ndarray]:
    """Filtration values (radii) of the periodic Delaunay edges and triangles.

    Returns the number of vertices, the edge values and the triangle values
    of the simplices whose centroid lies in the central box (one copy each).
    """
    n = len(pos)
    pts, _, _ = _tiled(wrap_into_box(pos, box, shift), box, shift % box)
    tri = Delaunay(pts)
    simplices = tri.simplices
    a, b, c = pts[simplices[:, 0]], pts[simplices[:, 1]], pts[simplices[:, 2]]
    # circumradius R = |ab| |bc| |ca| / (4 area)
    ab, bc, ca = np.linalg.norm(b - a, axis=1), np.linalg.norm(c - b, axis=1), np.linalg.norm(a - c, axis=1)
    area = 0.5 * np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    circ = ab * bc * ca / (4.0 * np.maximum(area, 1e-300))
    cent = (a + b + c) / 3.0

    def inside(p: np.ndarray) -> np.ndarray:
        # central sheared cell: 0 <= y < L, shift*y/L... the cell is the box [0, L)^2 itself
        return (p[:, 1] >= 0) & (p[:, 1] < box) & (p[:, 0] >= 0) & (p[:, 0] < box)

    tri_values = circ[inside(cent)]
    # every (edge, triangle, opposite vertex) of the triangulation, grouped by edge: an edge is
    # Gabriel (its value half its length) unless an opposite vertex lies in its diametral
    # circle; otherwise its value is the smallest circumradius of its triangles
    u = simplices[:, [0, 1, 2]].ravel()
    v = simplices[:, [1, 2, 0]].ravel()
    w = simplices[:, [2, 0, 1]].ravel()
    t = np.repeat(np.arange(len(simplices)), 3)
    m = np.int64(len(pts))
    keys = np.minimum(u, v).astype(np.int64) * m + np.maximum(u, v)
    unique, group = np.unique(keys, return_inverse=True)
    dots = np.einsum("ij,ij->i", pts[u] - pts[w], pts[v] - pts[w])
    violated = np.zeros(len(unique), dtype=bool)
    np.logical_or.at(violated, group, dots <= 0.0)
    best = np.full(len(unique), np.inf)
    np.minimum.at(best, group, circ[t])
    eu, ev = unique // m, unique % m
    keep = inside(0.5 * (pts[eu] + pts[ev]))
    half = 0.5 * np.linalg.norm(pts[eu] - pts[ev], axis=1)
    values = np.where(violated, best, half)[keep]
    return n, np.asarray(values), tri_values


def euler_characteristic(
    positions: ArrayLike, eps: Sequence[float] | np.ndarray, box: float, shift: float = 0.0
) -> pd.DataFrame:
    """chi(eps) and chi/N of the union of disks of diameter eps (periodic box).

    Parameters
    ----------
    positions : array_like
        (n, 2) centres.
    eps : sequence of float
        Disk diameters.
    box, shift : float
        Box edge and Lees-Edwards offset.

    Returns
    -------
    pandas.DataFrame
        ``eps chi chi_per_particle``.
    """
    pos = np.asarray(positions, dtype=float)
    n, e_vals, t_vals = _alpha_filtration(pos, box, shift)
    e_sorted, t_sorted = np.sort(e_vals), np.sort(t_vals)
    eps = np.asarray(eps, dtype=float)
    r = 0.5 * eps
    chi = n - np.searchsorted(e_sorted, r, side="right") + np.searchsorted(t_sorted, r, side="right")
    return pd.DataFrame({"eps": eps, "chi": chi.astype(int), "chi_per_particle": chi / n})
