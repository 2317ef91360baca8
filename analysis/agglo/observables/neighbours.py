"""Neighbour pairs and clusters: the kernel every observable that clusters particles uses.

Engine-independent and array-in, array-out: :func:`surface_gap_pairs` finds the
pairs of spheres whose surfaces are within a gap (a k-d tree, so memory grows
with the pairs, not with N^2), :func:`component_labels` the connected
components of a pair graph. The raft's periodic, sheared 2D boxes tile their
images first (:mod:`agglo.observables.clusters2d`) and then use the same
components.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree


def surface_gap_pairs(
    positions: ArrayLike, radii: ArrayLike, gap: float, strict: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs ``i < j`` of spheres whose surface gap ``|x_i - x_j| - R_i - R_j`` is at most
    ``gap`` (below it when ``strict``), and those gaps.

    Parameters
    ----------
    positions : array_like
        (n, d) centres.
    radii : array_like
        (n,) radii.
    gap : float
        Largest surface gap of a pair (negative: overlaps deeper than ``-gap`` only).
    strict : bool
        ``gap_ij < gap`` instead of ``<=``.

    Returns
    -------
    pairs : numpy.ndarray
        (m, 2) integer pairs, ``i < j``.
    gaps : numpy.ndarray
        (m,) their surface gaps.
    """
    pos = np.asarray(positions, dtype=float)
    rad = np.asarray(radii, dtype=float)
    if len(pos) < 2:
        return np.zeros((0, 2), dtype=int), np.zeros(0)
    reach = 2.0 * float(rad.max()) + gap
    if reach <= 0:
        return np.zeros((0, 2), dtype=int), np.zeros(0)
    cand = cKDTree(pos).query_pairs(reach, output_type="ndarray")
    if len(cand) == 0:
        return cand.reshape(0, 2), np.zeros(0)
    g = np.linalg.norm(pos[cand[:, 0]] - pos[cand[:, 1]], axis=1) - rad[cand[:, 0]] - rad[cand[:, 1]]
    keep = g < gap if strict else g <= gap
    return cand[keep], g[keep]


def component_labels(n: int, pairs: ArrayLike) -> np.ndarray:
    """Connected components of the graph of ``pairs`` on ``n`` nodes: a label 0 .. k - 1 per node
    (nodes without a pair are components of their own)."""
    p = np.asarray(pairs, dtype=int).reshape(-1, 2)
    graph = coo_matrix((np.ones(len(p)), (p[:, 0], p[:, 1])), shape=(n, n))
    return connected_components(graph, directed=False)[1]


def component_count(n: int, pairs: ArrayLike) -> int:
    """The number of connected components of the graph of ``pairs`` on ``n`` nodes."""
    return int(component_labels(n, pairs).max()) + 1 if n else 0
