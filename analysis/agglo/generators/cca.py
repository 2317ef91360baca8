"""Tunable cluster-cluster aggregation (CCA) of mono-sized spheres (the shear-fragmentation paper).

After the tunable algorithm of Filippov, Zurita and Rosner (J. Colloid
Interface Sci. 229, 2000): an agglomerate of N spheres of radius ``a`` is
built by merging two sub-agglomerates of ``floor(N/2)`` and ``ceil(N/2)``
spheres (each built the same way, recursively), placed so that

* they touch (one pair of spheres exactly in contact) without overlapping,
* their centres of mass are ``Gamma`` apart, with ``Gamma`` chosen so that the
  merged cluster obeys ``N = k_f (R_g / a)^D_f`` exactly (parallel-axis
  theorem)::

      Gamma^2 = N^2 a^2 / (N1 N2) (N / k_f)^(2 / D_f) - N R_g1^2 / N2 - N R_g2^2 / N1

Where no touching configuration exists at that ``Gamma`` (always for the
smallest clusters: two monomers must sit at ``Gamma = 2a``), the nearest
feasible ``Gamma`` is used and the merge is counted in ``clamped_merges``.
``R_g`` is the radius of gyration of the centres (point masses).

The estimator of the produced fractal dimension (:func:`fractal_fit`) is the
least-squares slope of ``ln N_k`` against ``ln(R_g,k / a)`` over the
sub-clusters of the aggregation tree with ``N_k >= 16``, each ``R_g,k``
measured from the final coordinates of its spheres; its intercept gives
``k_f``.  :func:`correlation_dimension` gives an independent internal
estimate from the pair-distance distribution.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from ..io import write_data

_TOUCH = 1e-9  # relative slack of the overlap test and of the contact criterion


@dataclass
class CCAResult:
    """An agglomerate made by :func:`make_cca`.

    Attributes
    ----------
    positions : numpy.ndarray
        (N, 3) centres [m], centre of mass at the origin.
    radius : float
        Sphere radius ``a`` [m].
    df_target, kf_target : float
        The prescribed fractal dimension and prefactor.
    clusters : list of numpy.ndarray
        Index arrays of the sub-clusters of the aggregation tree (the whole
        agglomerate last).
    clamped_merges : int
        Merges made at a feasible ``Gamma`` other than the prescribed one.
    seed : int
        The random seed.
    """

    positions: np.ndarray
    radius: float
    df_target: float
    kf_target: float
    clusters: list[np.ndarray] = field(repr=False)
    clamped_merges: int
    seed: int

    @property
    def n(self) -> int:
        """Number of spheres."""
        return len(self.positions)

    def report(self) -> dict[str, float]:
        """Measured structure: D_f and k_f (tree fit), R_g/a, coordination, ...

        Returns
        -------
        dict
            ``n, radius, df_target, kf_target, df_fit, df_stderr, kf_fit,
            kf_at_target_df, rg_over_a, coordination, correlation_dimension,
            clamped_merges, seed``.
        """
        fit = fractal_fit(self.positions, self.clusters, self.radius)
        rg = radius_of_gyration(self.positions)
        return {
            "n": float(self.n),
            "radius": self.radius,
            "df_target": self.df_target,
            "kf_target": self.kf_target,
            "df_fit": fit["df"],
            "df_stderr": fit["df_stderr"],
            "kf_fit": fit["kf"],
            "kf_at_target_df": self.n * (self.radius / rg) ** self.df_target,
            "rg_over_a": rg / self.radius,
            "coordination": coordination(self.positions, self.radius),
            "correlation_dimension": correlation_dimension(self.positions, self.radius),
            "clamped_merges": float(self.clamped_merges),
            "seed": float(self.seed),
        }


def radius_of_gyration(positions: np.ndarray) -> float:
    """Radius of gyration of point masses at ``positions`` (N, 3)."""
    p = np.asarray(positions, dtype=float)
    return float(np.sqrt(np.mean(np.sum((p - p.mean(axis=0)) ** 2, axis=1))))


def coordination(positions: np.ndarray, radius: float, tol: float = 1e-6) -> float:
    """Mean number of touching neighbours (centre distance <= 2a (1 + tol))."""
    tree = cKDTree(positions)
    pairs = tree.query_pairs(2.0 * radius * (1.0 + tol))
    return 2.0 * len(pairs) / len(positions)


def fractal_fit(positions: np.ndarray, clusters: list[np.ndarray], radius: float, n_min: int = 16) -> dict:
    """D_f and k_f from ``ln N_k = ln k_f + D_f ln(R_g,k / a)`` over the tree.

    Parameters
    ----------
    positions : numpy.ndarray
        (N, 3) centres.
    clusters : list of numpy.ndarray
        Index arrays of the sub-clusters.
    radius : float
        Sphere radius ``a``.
    n_min : int
        Smallest sub-cluster used.

    Returns
    -------
    dict
        ``df``, ``df_stderr``, ``kf``, ``points`` (number of sub-clusters).
    """
    sizes, rgs = [], []
    for idx in clusters:
        if len(idx) >= n_min:
            sizes.append(len(idx))
            rgs.append(radius_of_gyration(positions[idx]) / radius)
    if len(set(sizes)) < 2:
        return {"df": math.nan, "df_stderr": math.nan, "kf": math.nan, "points": len(sizes)}
    x, y = np.log(rgs), np.log(sizes)
    coef, cov = (
        np.polyfit(x, y, 1, cov=True) if len(x) > 3 else (np.polyfit(x, y, 1), np.full((2, 2), np.nan))
    )
    return {
        "df": float(coef[0]),
        "df_stderr": float(np.sqrt(cov[0, 0])),
        "kf": float(np.exp(coef[1])),
        "points": len(sizes),
    }


def correlation_dimension(
    positions: np.ndarray, radius: float, r_lo: float = 4.0, r_hi_rg: float = 1.0
) -> float:
    """Slope of ln C(r) against ln r, C = pairs closer than r, over ``[r_lo a, r_hi_rg R_g]``.

    An internal estimate, independent of the construction; for N of a few
    hundred its scaling range is short and it reads lower than D_f
    (the cut-off of the pair distribution bends C(r) near R_g).
    """
    p = np.asarray(positions, dtype=float)
    rg = radius_of_gyration(p)
    lo, hi = r_lo * radius, r_hi_rg * rg
    if hi <= 1.5 * lo:
        return math.nan
    tree = cKDTree(p)
    radii = np.geomspace(lo, hi, 12)
    counts = tree.count_neighbors(tree, radii) - len(p)
    ok = counts > 0
    if np.count_nonzero(ok) < 3:
        return math.nan
    return float(np.polyfit(np.log(radii[ok]), np.log(counts[ok]), 1)[0])


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A uniformly distributed rotation matrix (from a random unit quaternion)."""
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation matrix that turns unit vector ``a`` into unit vector ``b``."""
    v = np.cross(a, b)
    c = float(np.dot(a, b))
    s = float(np.linalg.norm(v))
    if s < 1e-12:
        if c > 0:
            return np.eye(3)
        # half turn about any axis perpendicular to a
        perp = np.cross(a, [1.0, 0.0, 0.0])
        if np.linalg.norm(perp) < 1e-6:
            perp = np.cross(a, [0.0, 1.0, 0.0])
        perp /= np.linalg.norm(perp)
        return 2.0 * np.outer(perp, perp) - np.eye(3)
    k = v / s
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * kx + (1 - c) * (kx @ kx)


def _perpendicular_unit(axis: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A random unit vector perpendicular to the unit vector ``axis``."""
    while True:
        t = rng.normal(size=3)
        t -= np.dot(t, axis) * axis
        n = np.linalg.norm(t)
        if n > 1e-9:
            return t / n


def _target_gamma(n1: int, n2: int, rg1: float, rg2: float, a: float, df: float, kf: float) -> float:
    n = n1 + n2
    g2 = n * n * a * a / (n1 * n2) * (n / kf) ** (2.0 / df) - n * rg1**2 / n2 - n * rg2**2 / n1
    return math.sqrt(g2) if g2 > 0 else 0.0


def _try_merge(
    pa: np.ndarray, pb: np.ndarray, gamma: float, a: float, rng: np.random.Generator, tries: int
) -> np.ndarray | None:
    """Place cluster b (COM at origin) touching cluster a (COM at origin) with COMs gamma apart.

    Returns b's new positions, or None when no try succeeded.
    """
    ra = np.linalg.norm(pa, axis=1)
    rb = np.linalg.norm(pb, axis=1)
    tree = cKDTree(pa)
    dmin = 2.0 * a * (1.0 - _TOUCH)
    for _ in range(tries):
        i = int(rng.integers(len(pa)))
        lo = np.maximum(gamma - rb, abs(ra[i] - 2.0 * a))
        hi = np.minimum(gamma + rb, ra[i] + 2.0 * a)
        feasible = np.flatnonzero(hi >= lo - 1e-12 * a)
        if len(feasible) == 0:
            continue
        j = int(feasible[rng.integers(len(feasible))])
        rho = float(rng.uniform(lo[j], hi[j])) if hi[j] > lo[j] else 0.5 * float(lo[j] + hi[j])
        # c_j = p_i + 2a n, |c_j| = rho
        if ra[i] < 1e-12 * a:
            n_hat = rng.normal(size=3)
            n_hat /= np.linalg.norm(n_hat)
        else:
            pi_hat = pa[i] / ra[i]
            cos_t = np.clip((rho * rho - ra[i] ** 2 - 4.0 * a * a) / (4.0 * a * ra[i]), -1.0, 1.0)
            n_hat = cos_t * pi_hat + math.sqrt(max(0.0, 1.0 - cos_t * cos_t)) * _perpendicular_unit(
                pi_hat, rng
            )
        cj = pa[i] + 2.0 * a * n_hat
        rho = float(np.linalg.norm(cj))
        # COM of b: distance gamma from the origin, rb[j] from c_j
        if rho < 1e-12 * a:
            continue
        c_hat = cj / rho
        x = (gamma * gamma - rb[j] ** 2 + rho * rho) / (2.0 * rho)
        h2 = gamma * gamma - x * x
        if h2 < -1e-9 * a * a:
            continue
        com_b = x * c_hat + math.sqrt(max(0.0, h2)) * _perpendicular_unit(c_hat, rng)
        rot = _random_rotation(rng)
        q = pb @ rot.T
        if rb[j] > 1e-12 * a:
            want = (cj - com_b) / np.linalg.norm(cj - com_b)
            have = q[j] / np.linalg.norm(q[j])
            q = q @ _rotation_between(have, want).T
        placed = q + com_b
        dist, _ = tree.query(placed, k=1)
        if np.all(dist >= dmin):
            return placed
    return None


def make_cca(n: int, df: float, kf: float, radius: float = 1.0, seed: int = 1, tries: int = 300) -> CCAResult:
    """Build an agglomerate of ``n`` spheres by tunable cluster-cluster aggregation.

    Parameters
    ----------
    n : int
        Number of spheres, >= 2.
    df : float
        Target fractal dimension, in (1, 3).
    kf : float
        Target prefactor, > 0.
    radius : float
        Sphere radius ``a`` [m], > 0.
    seed : int
        Random seed: the same seed gives the same agglomerate.
    tries : int
        Random placements tried per merge before ``Gamma`` is relaxed.

    Returns
    -------
    CCAResult
        Positions (centre of mass at the origin), the aggregation tree and
        the count of merges made at a relaxed ``Gamma``.

    Raises
    ------
    ValueError
        For ``n < 2``, ``df`` outside (1, 3), ``kf <= 0`` or ``radius <= 0``.
    """
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n = {n!r} is not allowed: an agglomerate needs an integer n >= 2 spheres")
    if not 1.0 < df < 3.0:
        raise ValueError(f"df = {df!r} is not allowed: the fractal dimension D_f must be in (1, 3)")
    if not kf > 0:
        raise ValueError(f"kf = {kf!r} is not allowed: the prefactor k_f must be > 0")
    if not radius > 0:
        raise ValueError(f"radius = {radius!r} is not allowed: it must be > 0")
    rng = np.random.default_rng(seed)
    clusters: list[np.ndarray] = []
    clamped = 0

    def build(m: int, offset: int) -> np.ndarray:
        nonlocal clamped
        if m == 1:
            return np.zeros((1, 3))
        m1 = m // 2
        pa = build(m1, offset)
        pb = build(m - m1, offset + m1)
        rg1, rg2 = radius_of_gyration(pa), radius_of_gyration(pb)
        gamma = _target_gamma(m1, m - m1, rg1, rg2, radius, df, kf)
        gmax = float(np.max(np.linalg.norm(pa, axis=1)) + np.max(np.linalg.norm(pb, axis=1))) + 2.0 * radius
        exact = True
        if gamma >= gmax:
            gamma = gmax
            exact = False
        placed = _try_merge(pa, pb, gamma, radius, rng, tries)
        while placed is None:
            # too close for a touching, non-overlapping placement: spread out
            if gamma >= gmax:
                raise RuntimeError(
                    f"CCA: no touching placement of clusters of {m1} and {m - m1} spheres even at the largest "
                    f"centre distance {gmax / radius:.3g} a (seed {seed}); try another seed"
                )
            exact = False
            gamma = min(gmax, 1.05 * gamma + 0.05 * radius)
            placed = _try_merge(pa, pb, gamma, radius, rng, tries)
        if not exact:
            clamped += 1
        merged = np.vstack([pa, placed])
        merged -= merged.mean(axis=0)
        clusters.append(np.arange(offset, offset + m))
        return merged

    positions = build(int(n), 0)
    return CCAResult(positions * 1.0, float(radius), float(df), float(kf), clusters, clamped, int(seed))


def write_agglomerate_data(
    positions: np.ndarray,
    radius: float,
    data: str | Path,
    density: float,
    box_half: float | None = None,
    n_types: int = 1,
) -> float:
    """Write equal spheres (centres ``positions``) as a LIGGGHTS data file, atomically.

    The box is a cube of half edge ``box_half`` (default 1.5 times the largest
    distance of a sphere surface from the origin).  Returns that distance.
    """
    p = np.asarray(positions, dtype=float)
    extent = float(np.max(np.linalg.norm(p, axis=1))) + radius
    half = box_half if box_half is not None else 1.5 * extent
    parts = pd.DataFrame({"x": p[:, 0], "y": p[:, 1], "z": p[:, 2], "d": 2.0 * radius})
    data = Path(data)
    tmp = data.with_name(data.name + ".tmp")
    write_data(tmp, parts, (-half, half, -half, half, -half, half), density, ntypes=n_types)
    tmp.replace(data)
    return extent


def write_cca(
    result: CCAResult,
    data: str | Path,
    table: str | Path,
    density: float,
    box_half: float | None = None,
    n_types: int = 1,
) -> dict[str, float]:
    """Write the agglomerate as a LIGGGHTS data file and its measured structure as a CSV table.

    Parameters
    ----------
    result : CCAResult
        The agglomerate.
    data : str or pathlib.Path
        LIGGGHTS ``read_data`` file (atom_style granular, type 1, centre of
        mass at the origin).
    table : str or pathlib.Path
        One-row CSV of :meth:`CCAResult.report`.
    density : float
        Particle density [kg/m^3].
    box_half : float, optional
        Half edge of the cubic box; default 1.5 times the largest distance
        of a sphere surface from the centre of mass.
    n_types : int
        Atom types of the simulation.

    Returns
    -------
    dict
        The report.
    """
    from ..workflow import atomic_write_csv

    a = result.radius
    extent = write_agglomerate_data(result.positions, a, data, density, box_half, n_types)
    report = result.report()
    report["extent_over_a"] = extent / a
    atomic_write_csv(table, pd.DataFrame([report]))
    return report
