"""Virtual microstructures of bonded agglomerates (the BPM paper §1.1 and §2.1).

Two stages, as in the seed:

1. :func:`force_biased_packing`: spheres placed at random in a sphere or a
   cylinder and moved apart by virtual forces (after Mościński and Bargieł,
   1989): in every iteration each pair whose *outer* spheres (radii ``s r``,
   ``s >= 1``) overlap is pushed apart along its centre line by half the
   overlap each, with the same weight for every size (no segregation); a
   sphere that pokes out of the container is pushed back; the outer scale
   ``s`` contracts towards 1 while the pushes relax the structure.  The
   container's volume is the spheres' volume over the target packing
   density, so the density is the target once every sphere is inside; the
   algorithm stops when the largest overlap of the true spheres is below
   ``tol`` (relative to the smaller radius).
2. :func:`bond_network`: bonds from the relative-neighbourhood graph and its
   minimum spanning tree under ``d = max(0, |x - x'| - r - r' - l)`` (Eq. 1),
   plus every edge of "length" zero; the threshold ``l*`` minimises
   ``|sum of bond volumes - b V_particles|`` (Eq. 2).  The MST of the RNG is
   the MST of the complete graph under d (an MST edge never has a third
   vertex closer to both ends), so it is built from near pairs directly.

Bond radius ``r_b = k_b min(r, r')``; bond volume: the cylinder of radius
r_b between the centres minus its parts inside the two spheres
(:func:`bond_volume`).  All lengths in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree
from scipy.spatial import cKDTree

from ..observables.neighbours import component_count

# ---------------------------------------------------------------- containers


@dataclass
class Container:
    """A sphere (``height`` None) of ``radius``, or a cylinder of ``radius`` and ``height`` along z.

    Centred at the origin.
    """

    radius: float
    height: float | None = None

    @property
    def volume(self) -> float:
        """Volume [m^3]."""
        if self.height is None:
            return 4.0 / 3.0 * math.pi * self.radius**3
        return math.pi * self.radius**2 * self.height

    def push_inside(self, x: np.ndarray, r: np.ndarray) -> np.ndarray:
        """Move spheres (centres x, radii r) so that they lie inside; returns the new centres."""
        x = x.copy()
        if self.height is None:
            dist = np.linalg.norm(x, axis=1)
            out = dist + r > self.radius
            scale = np.where(out, (self.radius - r) / np.maximum(dist, 1e-300), 1.0)
            return x * scale[:, None]
        rho = np.linalg.norm(x[:, :2], axis=1)
        out = rho + r > self.radius
        scale = np.where(out, (self.radius - r) / np.maximum(rho, 1e-300), 1.0)
        x[:, :2] *= scale[:, None]
        half = 0.5 * self.height
        x[:, 2] = np.clip(x[:, 2], -half + r, half - r)
        return x

    def random_points(self, n: int, r: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """n random centres, uniform in the part of the container where sphere k fits whole
        (rejection sampling; no sphere starts on the wall)."""
        r = np.broadcast_to(np.asarray(r, dtype=float), (n,))
        pts = np.empty((n, 3))
        todo = np.arange(n)
        while len(todo):
            m = len(todo)
            if self.height is None:
                cand = rng.uniform(-self.radius, self.radius, (m, 3))
                ok = np.linalg.norm(cand, axis=1) + r[todo] <= self.radius
            else:
                cand = np.column_stack(
                    [rng.uniform(-self.radius, self.radius, (m, 2)), rng.uniform(-0.5, 0.5, m) * self.height]
                )
                ok = (np.linalg.norm(cand[:, :2], axis=1) + r[todo] <= self.radius) & (
                    np.abs(cand[:, 2]) + r[todo] <= 0.5 * self.height
                )
            pts[todo[ok]] = cand[ok]
            todo = todo[~ok]
        return pts


def bidisperse_radii(
    container_volume: float, eta: float, r1: float, r2: float, mixing: float, rng: np.random.Generator
) -> np.ndarray:
    """Radii r1 (volume fraction ``mixing`` = a, seed Eq. 7) and r2 drawn at random until the
    spheres' volume reaches ``eta`` times the container's.

    ``p = a r2^3 / (a r2^3 + (1 - a) r1^3)`` is the probability of r1.
    """
    if not 0.0 <= mixing <= 1.0:
        raise ValueError(f"mixing = {mixing!r} is not allowed: the volume fraction a of r1 must be in [0, 1]")
    if not (r1 > 0 and r2 > 0):
        raise ValueError(f"radii r1 = {r1!r}, r2 = {r2!r} are not allowed: they must be > 0")
    p = mixing * r2**3 / (mixing * r2**3 + (1.0 - mixing) * r1**3) if 0 < mixing < 1 else float(mixing)
    target = eta * container_volume
    out: list[float] = []
    vol = 0.0
    while vol < target:
        r = r1 if rng.random() < p else r2
        v = 4.0 / 3.0 * math.pi * r**3
        if vol + v > target and abs(vol + v - target) > abs(vol - target):
            break
        out.append(r)
        vol += v
    return np.array(out)


def mean_radius_eq10(mixing: float, r2: float) -> float:
    """The BPM paper Eq. 10 for r1 = 2 r2: ``(8 - 6a)/(8 - 7a) r2``."""
    return (8.0 - 6.0 * mixing) / (8.0 - 7.0 * mixing) * r2


@dataclass
class Packing:
    """A packing of spheres in a container (result of :func:`force_biased_packing`)."""

    x: np.ndarray
    r: np.ndarray
    container: Container
    iterations: int
    max_overlap: float  # relative to the smaller radius of the pair
    eta_target: float
    info: dict = field(default_factory=dict)

    @property
    def packing_density(self) -> float:
        """Sphere volume over container volume."""
        return float(np.sum(4.0 / 3.0 * math.pi * self.r**3) / self.container.volume)


def _relax(
    x: np.ndarray,
    r: np.ndarray,
    eta: float,
    tol: float,
    max_iter: int,
    contraction_steps: int,
    relax: float,
    confine: Any = None,
    box: np.ndarray | None = None,
    stop_before_push: bool = False,
) -> tuple[np.ndarray, int, float]:
    """The force-biased iteration: push overlapping outer spheres apart while s falls to 1.

    ``confine(x, s)`` keeps the centres in a walled container; ``box`` (side
    lengths) makes the space periodic instead.  Returns centres, iterations
    and the last largest relative overlap.  With ``stop_before_push`` the
    stop test is made on the configuration that is returned (the largest
    overlap of the result is below ``tol``); otherwise on the one before the
    last push.
    """
    s0 = s = eta ** (-1.0 / 3.0)
    rmax = float(r.max())
    max_ov = math.inf
    it = 0
    while it < max_iter:
        it += 1
        tree = cKDTree(x, boxsize=box) if box is not None else cKDTree(x)
        pairs = tree.query_pairs(2.0 * rmax * s, output_type="ndarray")
        if len(pairs):
            i, j = pairs[:, 0], pairs[:, 1]
            d = x[j] - x[i]
            if box is not None:
                d -= box * np.round(d / box)
            dist = np.linalg.norm(d, axis=1)
            reach = s * (r[i] + r[j])
            hit = dist < reach
            i, j, d, dist, reach = i[hit], j[hit], d[hit], dist[hit], reach[hit]
            true_ov = (r[i] + r[j] - dist) / np.minimum(r[i], r[j])
            max_ov = float(true_ov.max()) if len(true_ov) else 0.0
            if stop_before_push and s <= 1.0 + 1e-12 and max_ov < tol:
                break
            n = d / np.maximum(dist, 1e-300)[:, None]
            push = 0.5 * relax * (reach - dist)
            disp = np.zeros_like(x)
            np.add.at(disp, i, -push[:, None] * n)
            np.add.at(disp, j, push[:, None] * n)
            x = x + disp
        else:
            max_ov = 0.0
        if box is not None:
            x = np.mod(x, box)
        if confine is not None:
            x = confine(x, s)
        if s <= 1.0 + 1e-12 and max_ov < tol:
            break
        s = max(1.0, s - (s0 - 1.0) / contraction_steps)
    return x, it, max_ov


def cut_packing(
    container: Container,
    eta: float,
    r1: float,
    r2: float,
    mixing: float,
    seed: int = 1,
    tol: float = 5e-3,
    max_iter: int = 20000,
    contraction_steps: int = 500,
    relax: float = 0.8,
    overlap: float | None = None,
) -> Packing:
    """A container-shaped piece cut from a periodic force-biased packing (no wall layer).

    Spheres with the bidisperse radii of :func:`bidisperse_radii` fill the
    container's bounding box, made periodic, at packing density ``eta``; the
    force-biased iteration runs without walls, and the spheres whose
    *centres* lie in the container are kept.  The piece has the bulk density
    of the packing (up to the number fluctuation of a dense packing, well
    below 1 % for thousands of spheres), which a walled packing cannot reach
    near random close packing (its wall layer is looser); its surface is
    rough: spheres stick out of the container by up to their radius, and
    ``packing_density`` counts them whole.

    Parameters
    ----------
    container : Container
        Sphere or cylinder; its bounding box is the periodic cell.
    eta : float
        Packing density of the periodic packing, in (0, 0.66].
    r1, r2, mixing : float
        Radii [m] and the volume fraction a of r1 (seed Eq. 7).
    seed : int
        Random seed of the radii and the initial placement.
    tol, max_iter, contraction_steps, relax, overlap
        As in :func:`force_biased_packing`.

    Returns
    -------
    Packing
        ``info`` holds the cell, the number of spheres in it and the
        :func:`overlap_statistics` of the cell (``cell_*``) and of the piece.

    Raises
    ------
    ValueError
        For eta outside (0, 0.66], a cell smaller than four of the largest
        spheres, or an overlap outside (0, 1).
    """
    if not 0 < eta <= 0.66:
        raise ValueError(f"eta = {eta!r} is not allowed: the packing density must be in (0, 0.66]")
    _check_overlap(overlap)
    if overlap is not None:
        tol, contraction_steps = overlap, CONTACT_CONTRACTION_STEPS
    half_h = 0.5 * container.height if container.height is not None else container.radius
    box = np.array([2 * container.radius, 2 * container.radius, 2 * half_h])
    if box.min() < 8.0 * max(r1, r2):
        raise ValueError(
            f"the container ({box.min():.3g} m across) is not allowed: it must be at least 8 radii across"
        )
    rng = np.random.default_rng(seed)
    r = bidisperse_radii(float(np.prod(box)), eta, r1, r2, mixing, rng)
    eta_box = float(np.sum(4.0 / 3.0 * math.pi * r**3) / np.prod(box))
    x = rng.uniform(0.0, 1.0, (len(r), 3)) * box
    x, it, _ = _relax(
        x, r, eta_box, tol, max_iter, contraction_steps, relax, box=box, stop_before_push=overlap is not None
    )
    c = x - 0.5 * box
    if container.height is None:
        keep = np.linalg.norm(c, axis=1) <= container.radius
    else:
        keep = (np.linalg.norm(c[:, :2], axis=1) <= container.radius) & (np.abs(c[:, 2]) <= half_h)
    xk, rk = c[keep], r[keep]
    cell = overlap_statistics(x, r, box)
    piece = overlap_statistics(xk, rk)
    return Packing(
        xk,
        rk,
        container,
        it,
        piece["max_overlap"],
        eta,
        info={
            "boundary": "cut",
            "cell": box.tolist(),
            "cell_spheres": len(r),
            "cell_density": eta_box,
            "overlap_target": overlap,
            **{"cell_" + k: v for k, v in cell.items()},
            **piece,
        },
    )


def _max_overlap(x: np.ndarray, r: np.ndarray) -> float:
    """Largest overlap of two spheres relative to the smaller radius (0 when none touch)."""
    return overlap_statistics(x, r)["max_overlap"]


def overlap_statistics(x: np.ndarray, r: np.ndarray, box: np.ndarray | None = None) -> dict[str, float]:
    """Overlaps of the touching pairs, relative to the smaller radius of each pair.

    Parameters
    ----------
    x, r : numpy.ndarray
        Centres (n, 3) and radii (n,) [m].
    box : numpy.ndarray, optional
        Side lengths of a periodic cell.

    Returns
    -------
    dict
        ``max_overlap``, ``mean_overlap`` (over the overlapping pairs; 0 when
        none) and ``contacts_per_particle`` (2 x overlapping pairs / n: the
        mean number of particles each one touches).
    """
    tree = cKDTree(x, boxsize=box) if box is not None else cKDTree(x)
    pairs = tree.query_pairs(2.0 * float(r.max()), output_type="ndarray")
    if not len(pairs):
        return {"max_overlap": 0.0, "mean_overlap": 0.0, "contacts_per_particle": 0.0}
    d = x[pairs[:, 1]] - x[pairs[:, 0]]
    if box is not None:
        d -= box * np.round(d / box)
    dist = np.linalg.norm(d, axis=1)
    ov = (r[pairs[:, 0]] + r[pairs[:, 1]] - dist) / np.minimum(r[pairs[:, 0]], r[pairs[:, 1]])
    touch = ov[ov > 0]
    return {
        "max_overlap": max(0.0, float(ov.max())),
        "mean_overlap": float(touch.mean()) if len(touch) else 0.0,
        "contacts_per_particle": 2.0 * len(touch) / len(r),
    }


CONTACT_CONTRACTION_STEPS = 100
"""Contraction of the outer scale for a packing that ends at a residual overlap (``overlap``).

Measured on the seed's cylinder scaled to 944 spheres at 0.63: with the outer
spheres shrunk over 500 iterations the pushes leave the true spheres apart
(1.1 touching neighbours per sphere at a 0.5 % stop); over 100 iterations
(or at once) the packing jams first and the overlaps are then reduced, as in
MUSEN's generator, and ends with 4.7 touching neighbours per sphere.
"""


def _check_overlap(overlap: float | None) -> None:
    if overlap is not None and not 0.0 < overlap < 1.0:
        raise ValueError(
            f"overlap = {overlap!r} is not allowed: the residual overlap (relative to the smaller "
            "radius of a pair) must be in (0, 1)"
        )


def force_biased_packing(
    radii: np.ndarray,
    container: Container,
    seed: int = 1,
    tol: float = 5e-3,
    max_iter: int = 20000,
    contraction_steps: int = 1000,
    relax: float = 0.8,
    overlap: float | None = None,
) -> Packing:
    """Force-biased packing of the given spheres in the container (see the module doc).

    Parameters
    ----------
    radii : numpy.ndarray
        Sphere radii [m].
    container : Container
        The volume; the packing density is ``sum(4/3 pi r^3) / volume``.
    seed : int
        Random seed of the initial placement.
    tol : float
        Stop when the largest overlap of two spheres is below ``tol`` times
        the smaller radius of the pair.
    max_iter : int
        Iterations at most.
    contraction_steps : int
        Iterations over which the outer scale s falls linearly to 1.
    relax : float
        Fraction of the half overlap by which a pair is pushed apart per
        iteration (< 1 damps the oscillation of jammed neighbours).
    overlap : float, optional
        Residual overlap (relative to the smaller radius) at which the
        packing ends, as MUSEN's generator (the BPM paper §1.1): the outer scale
        contracts over :data:`CONTACT_CONTRACTION_STEPS` iterations, so that
        the spheres jam, and the iteration stops as soon as the largest
        overlap is below ``overlap`` (``tol`` and ``contraction_steps`` are
        then not used).  The spheres end in contact.

    Returns
    -------
    Packing
        Centres, radii, iterations and the largest relative overlap;
        ``info`` has the :func:`overlap_statistics`.

    Raises
    ------
    ValueError
        When the packing density is above 0.66 (beyond random close packing),
        the spheres do not fit in the container, or the overlap is outside (0, 1).
    """
    _check_overlap(overlap)
    if overlap is not None:
        tol, contraction_steps = overlap, CONTACT_CONTRACTION_STEPS
    r = np.asarray(radii, dtype=float)
    eta = float(np.sum(4.0 / 3.0 * math.pi * r**3) / container.volume)
    if eta > 0.66:
        raise ValueError(f"packing density {eta:.3f} is not allowed: a random packing needs <= 0.66")
    if container.height is not None and 2 * r.max() > container.height:
        raise ValueError("the cylinder is lower than the largest sphere")
    rng = np.random.default_rng(seed)
    x = container.random_points(len(r), r, rng)
    x, it, _ = _relax(
        x,
        r,
        eta,
        tol,
        max_iter,
        contraction_steps,
        relax,
        confine=lambda y, s: container.push_inside(y, s * r if s > 1.0 else r),
        stop_before_push=overlap is not None,
    )
    x = container.push_inside(x, r)
    stats = overlap_statistics(x, r)
    return Packing(
        x,
        r,
        container,
        it,
        stats["max_overlap"],
        eta,
        info={"boundary": "walls", "overlap_target": overlap, **stats},
    )


# ---------------------------------------------------------------- bonds


def bond_volume(dist: np.ndarray, r1: np.ndarray, r2: np.ndarray, rb: np.ndarray) -> np.ndarray:
    """Volume of the bond cylinder (radius rb, between the centres) outside the two spheres.

    Inside sphere k the cylinder occupies a disc-cylinder of length
    ``h_k = sqrt(r_k^2 - rb^2)`` plus a spherical cap of height ``r_k - h_k``;
    the rest of the centre distance is binder.  Clipped at 0 for
    overlapping spheres.
    """
    dist, r1, r2, rb = (np.asarray(a, dtype=float) for a in (dist, r1, r2, rb))
    inside = np.zeros_like(dist)
    for rk in (r1, r2):
        h = np.sqrt(np.maximum(rk * rk - rb * rb, 0.0))
        cap = rk - h
        inside += math.pi * rb * rb * h + math.pi * cap * cap * (3.0 * rk - cap) / 3.0
    return np.maximum(0.0, math.pi * rb * rb * dist - inside)


def _edges(x: np.ndarray, r: np.ndarray, reach: float) -> tuple[np.ndarray, np.ndarray]:
    pairs = cKDTree(x).query_pairs(reach, output_type="ndarray")
    gap = np.linalg.norm(x[pairs[:, 1]] - x[pairs[:, 0]], axis=1) - r[pairs[:, 0]] - r[pairs[:, 1]]
    return pairs, gap


def _graph(n: int, pairs: np.ndarray, gap: np.ndarray, l: float) -> np.ndarray:
    """Edge indices of G^(l): every pair with gap <= l, plus the MST edges under d."""
    d = np.maximum(0.0, gap - l)
    zero = d <= 0.0
    # MST under d: zero edges get a tiny weight so that scipy keeps them as edges
    w = np.where(zero, 1e-300, d)
    mst = minimum_spanning_tree(coo_matrix((w, (pairs[:, 0], pairs[:, 1])), shape=(n, n))).tocoo()
    index = {(int(a), int(b)): k for k, (a, b) in enumerate(pairs)}
    mst_edges = [index.get((min(a, b), max(a, b))) for a, b in zip(mst.row, mst.col)]
    chosen = np.zeros(len(pairs), dtype=bool)
    chosen[zero] = True
    chosen[[k for k in mst_edges if k is not None]] = True
    return np.flatnonzero(chosen)


@dataclass
class BondNetwork:
    """Bonds of a packing: index pairs, radii, materials, lengths, volumes and the threshold."""

    pairs: np.ndarray
    radius: np.ndarray
    material: np.ndarray
    length: np.ndarray
    volume: np.ndarray
    threshold: float
    binder_target: float

    def coordination(self, n: int) -> tuple[float, float]:
        """Mean and standard deviation of the number of bonds per particle."""
        z = np.bincount(self.pairs.ravel(), minlength=n)
        return float(z.mean()), float(z.std())


def bond_network(
    packing: Packing,
    binder_fraction: float,
    kb: float,
    material_fraction: float = 0.0,
    seed: int = 1,
    l_max_over_r: float = 1.0,
) -> BondNetwork:
    """Bonds after the BPM paper §2.1 with the threshold l* of Eq. 2.

    Parameters
    ----------
    packing : Packing
        The particles.
    binder_fraction : float
        b: bond volume over particle volume, > 0.
    kb : float
        Bond radius factor, ``r_b = kb min(r, r')``, in (0, 1].
    material_fraction : float
        Fraction of bonds of material 2 (at random), in [0, 1].
    seed : int
        Random seed of the material assignment.
    l_max_over_r : float
        Largest threshold tried, in units of the mean radius.

    Returns
    -------
    BondNetwork

    Raises
    ------
    ValueError
        For b <= 0, kb outside (0, 1], a material fraction outside [0, 1], or a
        binder fraction that no threshold in [0, l_max] reaches (the message
        gives the reachable range).
    """
    if not binder_fraction > 0:
        raise ValueError(f"binder_fraction = {binder_fraction!r} is not allowed: b must be > 0")
    _check_bond_options(kb, material_fraction)
    x, r = packing.x, packing.r
    n = len(r)
    l_max = l_max_over_r * float(r.mean())
    pairs, gap = _candidate_pairs(x, r, l_max)
    rb_all, dist_all, vol_all = _pair_geometry(r, pairs, gap, kb)
    target = binder_fraction * float(np.sum(4.0 / 3.0 * math.pi * r**3))

    def total(l: float) -> float:
        return float(vol_all[_graph(n, pairs, gap, l)].sum())

    best = _reachable_threshold(
        gap,
        l_max,
        total,
        target,
        lambda lo, hi: f"binder_fraction = {binder_fraction!r} is not allowed for this packing: thresholds 0 .. "
        f"{l_max:.3g} m give b = {lo / (target / binder_fraction):.4g} .. {hi / (target / binder_fraction):.4g}",
    )
    return _network(n, pairs, gap, best, rb_all, dist_all, vol_all, material_fraction, seed, binder_fraction)


def threshold_bond_network(
    packing: Packing,
    kb: float,
    bonds_per_particle: float | None = None,
    threshold: float | None = None,
    material_fraction: float = 0.0,
    seed: int = 1,
    l_max_over_r: float = 1.0,
) -> BondNetwork:
    """Bonds by a distance threshold, the rule of the seed's cylinders (the BPM paper §1.1, §3).

    A bond joins every pair whose surfaces are at most ``l`` apart ("a bond
    between two primary particles is generated if the distance between those
    is smaller than a specific threshold"), plus the minimum-spanning-tree
    edges under Eq. 1 that the graph rule of §1.1 adds for connectivity.
    ``l`` is given (``threshold``) or chosen so that the number of bonds over
    the number of particles is closest to ``bonds_per_particle`` (§3.3:
    4.02; 7200 spheres with "almost 29 000" bonds, §3.1, is the same ratio;
    the mean number of bonds *at* a particle is twice it).

    Parameters
    ----------
    packing : Packing
        The particles.
    kb : float
        Bond radius factor, ``r_b = kb min(r, r')``, in (0, 1].
    bonds_per_particle : float, optional
        Target bonds / particles, > 0 (exactly one of it and ``threshold``).
    threshold : float, optional
        The surface distance l [m], >= 0.
    material_fraction, seed, l_max_over_r
        As in :func:`bond_network`.

    Returns
    -------
    BondNetwork
        ``threshold`` is the l used; ``binder_target`` is NaN (no binder target).

    Raises
    ------
    ValueError
        For both or neither of ``bonds_per_particle`` and ``threshold``, a
        negative threshold, a target <= 0 or one that no threshold in
        [0, l_max] reaches (the message gives the reachable range), kb outside
        (0, 1] or a material fraction outside [0, 1].
    """
    if (bonds_per_particle is None) == (threshold is None):
        raise ValueError(
            "give exactly one of bonds_per_particle and threshold for the distance-threshold bonds"
        )
    if threshold is not None and not threshold >= 0:
        raise ValueError(
            f"threshold = {threshold!r} is not allowed: the bond distance threshold must be >= 0 m"
        )
    if bonds_per_particle is not None and not bonds_per_particle > 0:
        raise ValueError(f"bonds_per_particle = {bonds_per_particle!r} is not allowed: it must be > 0")
    _check_bond_options(kb, material_fraction)
    x, r = packing.x, packing.r
    n = len(r)
    l_max = max(l_max_over_r * float(r.mean()), float(threshold or 0.0))
    pairs, gap = _candidate_pairs(x, r, l_max)
    rb_all, dist_all, vol_all = _pair_geometry(r, pairs, gap, kb)
    if threshold is None:

        def count(l: float) -> float:
            return float(len(_graph(n, pairs, gap, l)))

        threshold = _reachable_threshold(
            gap,
            l_max,
            count,
            float(bonds_per_particle) * n,
            lambda lo, hi: f"bonds_per_particle = {bonds_per_particle!r} is not allowed for this packing: "
            f"thresholds 0 .. {l_max:.3g} m give {lo / n:.4g} .. {hi / n:.4g} bonds per particle",
        )
    return _network(
        n, pairs, gap, float(threshold), rb_all, dist_all, vol_all, material_fraction, seed, math.nan
    )


def _check_bond_options(kb: float, material_fraction: float) -> None:
    if not 0 < kb <= 1:
        raise ValueError(f"kb = {kb!r} is not allowed: the bond radius factor must be in (0, 1]")
    if not 0 <= material_fraction <= 1:
        raise ValueError(f"material_fraction = {material_fraction!r} is not allowed: it must be in [0, 1]")


def _candidate_pairs(x: np.ndarray, r: np.ndarray, l_max: float) -> tuple[np.ndarray, np.ndarray]:
    """Pairs within ``2 r_max + l_max`` (more, until they connect every sphere) and their surface gaps."""
    n = len(r)
    reach = 2.0 * float(r.max()) + l_max
    pairs, gap = _edges(x, r, reach)
    while component_count(n, pairs) > 1:
        reach *= 1.5
        pairs, gap = _edges(x, r, reach)
    return pairs, gap


def _pair_geometry(
    r: np.ndarray, pairs: np.ndarray, gap: np.ndarray, kb: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bond radius ``kb min(r, r')``, centre distance and bond volume of each candidate pair."""
    rb = kb * np.minimum(r[pairs[:, 0]], r[pairs[:, 1]])
    dist = gap + r[pairs[:, 0]] + r[pairs[:, 1]]
    return rb, dist, bond_volume(dist, r[pairs[:, 0]], r[pairs[:, 1]], rb)


def _reachable_threshold(gap: np.ndarray, l_max: float, measure: Any, target: float, refuse: Any) -> float:
    """:func:`_closest_threshold`, after checking that thresholds 0 .. l_max reach ``target``
    (else ``ValueError(refuse(measure(0), measure(l_max)))``)."""
    lo, hi = measure(0.0), measure(l_max)
    if not lo <= target <= hi:
        raise ValueError(refuse(lo, hi))
    return _closest_threshold(gap, l_max, measure, target)


def _closest_threshold(gap: np.ndarray, l_max: float, measure: Any, target: float) -> float:
    """The gap l in [0, l_max] whose ``measure(l)`` (non-decreasing, in steps at the gaps) is
    closest to ``target``: bisection over the sorted gaps, then the closer side."""
    cand = np.concatenate([[0.0], np.unique(np.clip(gap[(gap >= 0) & (gap <= l_max)], 0, None))])
    lo, hi = 0, len(cand) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if measure(cand[mid]) < target:
            lo = mid
        else:
            hi = mid
    return float(min((cand[lo], cand[hi]), key=lambda l: abs(measure(l) - target)))


def _network(
    n: int,
    pairs: np.ndarray,
    gap: np.ndarray,
    l: float,
    rb_all: np.ndarray,
    dist_all: np.ndarray,
    vol_all: np.ndarray,
    material_fraction: float,
    seed: int,
    binder_target: float,
) -> BondNetwork:
    chosen = _graph(n, pairs, gap, l)
    rng = np.random.default_rng(seed)
    material = np.where(rng.random(len(chosen)) < material_fraction, 2, 1)
    return BondNetwork(
        pairs[chosen], rb_all[chosen], material, dist_all[chosen], vol_all[chosen], float(l), binder_target
    )


def bond_eigenvalues(
    m_i: np.ndarray,
    r_i: np.ndarray,
    m_j: np.ndarray,
    r_j: np.ndarray,
    rb: np.ndarray,
    length: np.ndarray,
    youngs: np.ndarray,
    poisson: np.ndarray,
) -> np.ndarray:
    """Largest squared angular frequency of each bond alone (two free spheres, ``fix bond/bpm``'s law).

    In mass-weighted coordinates (inertia ``0.4 m r^2``) the bond's
    stiffness splits into the axial spring ``k_n = E A/L0`` on the
    translations along the axis, the torsion ``G J/L0`` on the spins about
    it, and per transverse direction the shear ``G A/L0`` of the centre's
    displacement ``dy - (L0/2)(th_i + th_j)`` (the forces act at the bond
    centre, arm L0/2) together with the bending ``E I/L0`` of ``th_j - th_i``;
    the result is the largest of ``k_n (1/m_i + 1/m_j)``, ``k_r (1/I_i +
    1/I_j)`` and the larger eigenvalue of the shear-bending pair.

    Parameters
    ----------
    m_i, r_i, m_j, r_j : numpy.ndarray
        Masses [kg] and radii [m] of the two spheres.
    rb, length : numpy.ndarray
        Bond radius and initial length L0 [m].
    youngs, poisson : numpy.ndarray
        The bond material's E [Pa] and nu.

    Returns
    -------
    numpy.ndarray
        lambda_b [1/s^2], one per bond.
    """
    m_i, r_i, m_j, r_j, rb, length, youngs, poisson = (
        np.asarray(a, dtype=float) for a in (m_i, r_i, m_j, r_j, rb, length, youngs, poisson)
    )
    shear = youngs / (2.0 * (1.0 + poisson))
    area, second = math.pi * rb**2, 0.25 * math.pi * rb**4
    kn, kt, kb, kr = (
        youngs * area / length,
        shear * area / length,
        youngs * second / length,
        2 * shear * second / length,
    )
    inv_m = 1.0 / m_i + 1.0 / m_j
    inv_ii, inv_ij = 1.0 / (0.4 * m_i * r_i**2), 1.0 / (0.4 * m_j * r_j**2)
    a = kt * (inv_m + 0.25 * length**2 * (inv_ii + inv_ij))
    b = kb * (inv_ii + inv_ij)
    c = np.sqrt(kt * kb) * 0.5 * length * np.abs(inv_ii - inv_ij)
    block = 0.5 * (a + b) + np.sqrt(0.25 * (a - b) ** 2 + c**2)
    return np.maximum.reduce([kn * inv_m, kr * (inv_ii + inv_ij), block])


def bond_omega_squared_bound(n: int, pairs: np.ndarray, eigenvalues: np.ndarray) -> float:
    """Upper bound of the bond network's largest squared angular frequency: ``max_i sum_{b at i} lambda_b``.

    With ``K = sum_b K_b`` (each K_b positive semi-definite, acting on its
    two spheres only) ``u^T K u <= sum_b lambda_b |u_b|^2 = sum_i |u_i|^2
    sum_{b at i} lambda_b``; tight for chains (their fastest mode loads every
    bond as an isolated bond's fastest mode).  Velocity Verlet is stable for
    undamped bonds below ``dt = 2/omega``.

    Parameters
    ----------
    n : int
        Number of spheres.
    pairs : numpy.ndarray
        (m, 2) sphere indices of the bonds.
    eigenvalues : numpy.ndarray
        :func:`bond_eigenvalues` of the bonds.
    """
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    total = np.bincount(pairs[:, 0], weights=eigenvalues, minlength=n) + np.bincount(
        pairs[:, 1], weights=eigenvalues, minlength=n
    )
    return float(total.max()) if len(total) else 0.0


def write_bpm(
    packing: Packing,
    bonds: BondNetwork,
    prefix: str | Path,
    density: float,
    particle_material: np.ndarray | None = None,
) -> dict[str, float]:
    """Write the inputs of both engines and return the report.

    ``<prefix>.data`` (LIGGGHTS data file), ``<prefix>_bonds.txt`` (the bond
    list of ``fix bond/bpm``: ``id1 id2 r_b material L0``),
    ``<prefix>_particles.csv`` (id type radius x y z) and
    ``<prefix>_bonds.csv`` (id1 id2 radius material length); ids from 1.
    """
    from ..io import write_data
    from ..workflow import atomic_write_csv

    prefix = Path(prefix)
    n = len(packing.r)
    ptype = np.ones(n, dtype=int) if particle_material is None else np.asarray(particle_material, dtype=int)
    parts = pd.DataFrame(
        {"x": packing.x[:, 0], "y": packing.x[:, 1], "z": packing.x[:, 2], "d": 2 * packing.r, "type": ptype}
    )
    c = packing.container
    half_h = 0.5 * c.height if c.height is not None else c.radius
    # room for the agglomerate to spread under compression (plates inside the box)
    pad = max(4.0 * float(packing.r.max()), 0.6 * c.radius)
    box = (-c.radius - pad, c.radius + pad, -c.radius - pad, c.radius + pad, -half_h - pad, half_h + pad)
    # two particle materials (types 1, 2) always, so that decks can give both
    write_data(prefix.with_suffix(".data"), parts, box, density, ntypes=max(2, int(ptype.max())))
    atomic_write_csv(
        prefix.with_name(prefix.name + "_particles.csv"),
        pd.DataFrame(
            {
                "id": np.arange(1, n + 1),
                "type": ptype,
                "radius": packing.r,
                "x": packing.x[:, 0],
                "y": packing.x[:, 1],
                "z": packing.x[:, 2],
            }
        ),
    )
    atomic_write_csv(
        prefix.with_name(prefix.name + "_bonds.csv"),
        pd.DataFrame(
            {
                "id1": bonds.pairs[:, 0] + 1,
                "id2": bonds.pairs[:, 1] + 1,
                "radius": bonds.radius,
                "material": bonds.material,
                "length": bonds.length,
            }
        ),
    )
    from ..workflow import atomic_write_text

    lines = ["# fix bond/bpm bond list written by agglo.generators.bpm: id1 id2 r_b material L0"]
    for (a, b), rb, mat, length in zip(bonds.pairs, bonds.radius, bonds.material, bonds.length):
        lines.append(f"{int(a) + 1} {int(b) + 1} {float(rb)!r} {int(mat)} {float(length)!r}")
    atomic_write_text(prefix.with_name(prefix.name + "_bonds.txt"), "\n".join(lines) + "\n")
    zmean, zsd = bonds.coordination(n)
    stats = overlap_statistics(packing.x, packing.r)
    return {
        "particles": float(n),
        "bonds": float(len(bonds.pairs)),
        "bonds_per_particle": len(bonds.pairs) / n,
        "packing_density": packing.packing_density,
        "max_overlap": stats["max_overlap"],
        "mean_overlap": stats["mean_overlap"],
        "contacts_per_particle": stats["contacts_per_particle"],
        "iterations": float(packing.iterations),
        "coordination_mean": zmean,
        "coordination_sd": zsd,
        "binder_fraction": float(bonds.volume.sum() / np.sum(4 / 3 * math.pi * packing.r**3)),
        "threshold": bonds.threshold,
        "mean_radius": float(packing.r.mean()),
    }
