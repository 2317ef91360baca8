"""Dense wet agglomerates the way seeds 001 and 003 build them.

1. diameters in ``[d_min, 2 d_min]`` in three size classes of equal total
   volume (:func:`size_classes`);
2. a loose random packing in a periodic cube (:func:`loose_packing`);
3. isotropic compaction with LIGGGHTS (``workflows/decks/compact.in``,
   :func:`compact`);
4. a spherical probe grown from a centre until it holds exactly N particles
   (:func:`probe`); those become the agglomerate, written as a LIGGGHTS data
   file (:func:`agglo.io.write_data`) whose bridges are activated by the scene deck
   (``bridge_formation initial``), which relaxes it again.

All lengths in metres.  Functions take and return numpy arrays or pandas
DataFrames with columns ``x y z d``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

CLASS_EDGES = (1.0, 4.0 / 3.0, 5.0 / 3.0, 2.0)  # in units of d_min


def size_classes(d_min: float, n_total: int) -> pd.DataFrame:
    """Diameters of three size classes of equal total volume.

    Class k spans ``[e_k, e_{k+1}] d_min`` with edges 1, 4/3, 5/3, 2; inside a
    class the diameters are evenly spread, and the class counts are chosen so
    that the three class volumes are equal (to within one particle).

    Parameters
    ----------
    d_min : float
        Smallest diameter [m], > 0.
    n_total : int
        Approximate total number of particles, >= 30.

    Returns
    -------
    pandas.DataFrame
        Columns ``d`` (diameter) and ``size_class`` (0, 1, 2), one row per
        particle, shuffled deterministically.
    """
    if d_min <= 0:
        raise ValueError(f"d_min = {d_min!r} m is not allowed: it must be > 0")
    if n_total < 30:
        raise ValueError(f"n_total = {n_total!r} is not allowed: need >= 30 particles for three classes")
    mean_volume = []
    for lo, hi in zip(CLASS_EDGES[:-1], CLASS_EDGES[1:]):
        # mean of d^3 for d uniform in [lo, hi]
        mean_volume.append((hi**4 - lo**4) / (4.0 * (hi - lo)))
    weights = np.array([1.0 / v for v in mean_volume])
    counts = np.maximum(np.rint(n_total * weights / weights.sum()).astype(int), 1)
    rows = []
    for k, (lo, hi) in enumerate(zip(CLASS_EDGES[:-1], CLASS_EDGES[1:])):
        n = counts[k]
        d = d_min * (lo + (hi - lo) * (np.arange(n) + 0.5) / n)
        rows.append(pd.DataFrame({"d": d, "size_class": k}))
    table = pd.concat(rows, ignore_index=True)
    return table.sample(frac=1.0, random_state=12345).reset_index(drop=True)


def class_volumes(table: pd.DataFrame) -> pd.Series:
    """Total particle volume per size class (index: class)."""
    return (np.pi / 6.0 * table["d"] ** 3).groupby(table["size_class"]).sum()


class PlacementCells:
    """Placed particles binned in cells at least d_max wide, for random sequential placement.

    A placed particle that overlaps a trial lies in one of the 27 cells around it, so
    :meth:`overlaps` against those is the test against every placed particle: the same trials
    are accepted in the same order, in time ~ N instead of N^2.

    Parameters
    ----------
    lo, size : sequence of float
        The box's lower corner and edges (3 each) [m].
    width : float
        The smallest cell edge (the largest diameter) [m].
    periodic : sequence of bool
        The axes that wrap (minimum image in the overlap test).
    """

    def __init__(self, lo: Sequence[float], size: Sequence[float], width: float, periodic: Sequence[bool]):
        edges = np.asarray(size, dtype=float)
        wrap = np.asarray(periodic, dtype=bool)
        m = np.maximum(1, (edges // width).astype(int))
        self.cells: dict[tuple[int, ...], list[int]] = {}
        # plain lists for the per-trial arithmetic, arrays for the overlap test
        self._lo, self._mi = np.asarray(lo, dtype=float).tolist(), m.tolist()
        self._f, self._wrap = (m / edges).tolist(), wrap.tolist()
        self._period = np.where(wrap, edges, 0.0)
        self._period_div = np.where(wrap, edges, np.inf)

    _SHIFTS = list(itertools.product((-1, 0, 1), repeat=3))

    def _key(self, p: np.ndarray) -> tuple[int, int, int]:
        # plain Python: three numbers a call, a million calls a large packing
        lo, f, m = self._lo, self._f, self._mi
        return tuple(min(max(int((float(p[i]) - lo[i]) * f[i]), 0), m[i] - 1) for i in range(3))  # type: ignore[return-value]

    def near(self, p: np.ndarray) -> list[int]:
        """The placed particles of the 27 cells around ``p`` (each once)."""
        c, m, wrap = self._key(p), self._mi, self._wrap
        keys = {
            tuple((c[i] + s[i]) % m[i] if wrap[i] else c[i] + s[i] for i in range(3)) for s in self._SHIFTS
        }
        cells = self.cells
        return [j for key in keys for j in cells.get(key, ())]

    def overlaps(self, pos: np.ndarray, d: np.ndarray, trial: np.ndarray, d_trial: float) -> bool:
        """Whether a sphere of diameter ``d_trial`` at ``trial`` overlaps a placed one (``pos``,
        ``d``: every particle's centre and diameter, the placed ones among them)."""
        near = self.near(trial)
        if not near:
            return False
        delta = pos[near] - trial
        # minimum image on the periodic axes (the others: 0 * rint(delta / inf) = 0)
        delta -= self._period * np.rint(delta / self._period_div)
        return bool(np.any(np.sqrt((delta**2).sum(axis=1)) < 0.5 * (d[near] + d_trial)))

    def add(self, idx: int, p: np.ndarray) -> None:
        """Place particle ``idx`` at ``p``."""
        self.cells.setdefault(self._key(p), []).append(idx)

    def place(
        self, d: np.ndarray, draw: Callable[[int], np.ndarray], max_tries: int, failure: Callable[[int], str]
    ) -> np.ndarray:
        """Random sequential placement of spheres of diameters ``d``, the largest first: each takes
        the first of up to ``max_tries`` trial centres ``draw(idx)`` that overlaps no placed one.

        Returns
        -------
        numpy.ndarray
            (N, 3) centres, in the order of ``d``.

        Raises
        ------
        RuntimeError
            ``failure(idx)`` for the first sphere that found no place.
        """
        pos = np.zeros((len(d), 3))
        for idx in np.argsort(-d):
            for _ in range(max_tries):
                trial = draw(idx)
                if self.overlaps(pos, d, trial, d[idx]):
                    continue
                pos[idx] = trial
                self.add(idx, trial)
                break
            else:
                raise RuntimeError(failure(idx))
        return pos


def loose_packing(
    diameters: np.ndarray, phi: float, seed: int = 1, max_tries: int = 2000
) -> tuple[np.ndarray, float]:
    """Random sequential placement without overlap in a periodic cube.

    Parameters
    ----------
    diameters : numpy.ndarray
        Particle diameters [m] (largest first is placed first).
    phi : float
        Target solid fraction, in (0, 0.35] (random sequential addition jams
        near 0.38).
    seed : int
        Random seed.
    max_tries : int
        Attempts per particle before giving up.

    Returns
    -------
    positions : numpy.ndarray
        (N, 3) centres, in the order of ``diameters``.
    box : float
        Edge of the periodic cube [m].
    """
    if not 0.0 < phi <= 0.35:
        raise ValueError(f"phi = {phi!r} is not allowed: random placement needs 0 < phi <= 0.35")
    d = np.asarray(diameters, dtype=float)
    box = (np.sum(np.pi / 6.0 * d**3) / phi) ** (1.0 / 3.0)
    rng = np.random.default_rng(seed)
    # fewer than 3 cells an edge: the 27 around a trial would be the box's few twice over, so
    # one cell (every placed particle) holds them
    width = d.max() if len(d) and box // d.max() >= 3 else box
    cells = PlacementCells((0.0, 0.0, 0.0), (box, box, box), width, (True, True, True))
    pos = cells.place(
        d,
        lambda idx: rng.uniform(0.0, box, 3),
        max_tries,
        lambda idx: f"could not place particle {idx} at phi = {phi}: lower phi",
    )
    return pos, box


@dataclass
class Agglomerate:
    """A probe-selected agglomerate.

    Attributes
    ----------
    particles : pandas.DataFrame
        Columns ``x y z d size_class``, centred on the probe centre.
    probe_radius : float
        Radius of the smallest probe sphere that holds all N particles [m].
    """

    particles: pd.DataFrame
    probe_radius: float

    def packing_fraction(self) -> float:
        """Solid fraction of the core, away from the probe's surface layer.

        Particles whose centres lie within ``R_probe - d_max`` of the centre,
        over that sphere's volume (the outer layer is depleted by the
        fully-inside rule of the probe).
        """
        d = self.particles["d"].to_numpy()
        r = np.sqrt((self.particles[["x", "y", "z"]].to_numpy() ** 2).sum(axis=1))
        core = self.probe_radius - d.max()
        if core <= 0:
            return float("nan")
        inside = r < core
        return float(np.sum(np.pi / 6.0 * d[inside] ** 3) / (4.0 / 3.0 * np.pi * core**3))

    def volume(self) -> float:
        """Agglomerate volume: solid volume over the core packing fraction [m^3]."""
        return float(np.sum(np.pi / 6.0 * self.particles["d"] ** 3) / self.packing_fraction())

    def _gaps(self, reach: float) -> np.ndarray:
        """Surface gaps of every pair whose centres are closer than d_max + ``reach`` (each pair
        once; a k-d tree, so memory grows with the pairs, not with N^2)."""
        from scipy.spatial import cKDTree

        xyz = self.particles[["x", "y", "z"]].to_numpy()
        d = self.particles["d"].to_numpy()
        pairs = cKDTree(xyz).query_pairs(float(d.max()) + max(reach, 0.0), output_type="ndarray")
        if len(pairs) == 0:
            return np.zeros(0)
        i, j = pairs[:, 0], pairs[:, 1]
        return np.sqrt(((xyz[i] - xyz[j]) ** 2).sum(axis=1)) - 0.5 * (d[i] + d[j])

    def coordination(self, tolerance: float) -> float:
        """Mean number of neighbours whose surface gap is below ``tolerance``."""
        return float(2 * (self._gaps(tolerance) < tolerance).sum() / len(self.particles))

    def max_overlap(self) -> float:
        """Largest overlap between two particles, relative to d_min."""
        gaps = self._gaps(0.0)
        smallest = float(gaps.min()) if len(gaps) else 0.0
        return float(max(0.0, -smallest) / self.particles["d"].min())

    def report(self, bond_gap: float) -> dict[str, object]:
        """Packing fraction, coordination (gap < bond_gap), counts per class, size histogram."""
        out: dict[str, object] = {
            "n": float(len(self.particles)),
            "probe_radius": self.probe_radius,
            "packing_fraction": self.packing_fraction(),
            "volume": self.volume(),
            "coordination": self.coordination(bond_gap),
            "max_overlap_over_dmin": self.max_overlap(),
        }
        vols = class_volumes(self.particles)
        d_min = float(self.particles["d"].min())
        edges = np.linspace(1.0, 2.0, 11)
        counts, _ = np.histogram(self.particles["d"] / d_min, bins=edges)
        out["size_histogram_edges_over_dmin"] = [float(e) for e in edges]  # type: ignore[assignment]
        out["size_histogram_counts"] = [int(c) for c in counts]  # type: ignore[assignment]
        for k in range(3):
            out[f"count_class{k}"] = float((self.particles["size_class"] == k).sum())
            out[f"volume_fraction_class{k}"] = float(vols.get(k, 0.0) / vols.sum())
        return out


def probe(packing: pd.DataFrame, box: float, n: int, centre: np.ndarray | None = None) -> Agglomerate:
    """Grow a spherical probe from ``centre`` until it holds exactly ``n`` particles.

    A particle is inside when its whole sphere is (distance + radius below the
    probe radius); periodic images are taken into account.

    Parameters
    ----------
    packing : pandas.DataFrame
        Columns ``x y z d`` (and ``size_class``) of a periodic packing.
    box : float
        Edge of the periodic cube [m].
    n : int
        Number of particles wanted.
    centre : numpy.ndarray, optional
        Probe centre (default: the middle of the box).

    Returns
    -------
    Agglomerate
        The n particles, centred on the probe centre.
    """
    if n < 1 or n > len(packing):
        raise ValueError(f"n = {n!r} is not allowed: the packing holds {len(packing)} particles")
    c = np.full(3, 0.5 * box) if centre is None else np.asarray(centre, dtype=float)
    delta = packing[["x", "y", "z"]].to_numpy() - c
    delta -= box * np.rint(delta / box)
    reach = np.sqrt((delta**2).sum(axis=1)) + 0.5 * packing["d"].to_numpy()
    order = np.argsort(reach, kind="stable")[:n]
    radius = float(reach[order[-1]])
    if radius > 0.5 * box:
        raise ValueError(
            f"the probe (radius {radius:.3g}) outgrows the periodic box ({box:.3g}): use a larger packing"
        )
    chosen = packing.iloc[order].copy()
    chosen[["x", "y", "z"]] = delta[order]
    return Agglomerate(chosen.reset_index(drop=True), radius)


def read_positions(dump: str | Path, diameters: pd.DataFrame) -> pd.DataFrame:
    """Final positions of a compaction dump, joined with the size classes."""
    from ..io import read_dump

    table = read_dump(dump)
    last = table[table["step"] == table["step"].max()].sort_values("id")
    out = diameters.copy().reset_index(drop=True)
    out[["x", "y", "z"]] = last[["x", "y", "z"]].to_numpy()
    out["d"] = 2.0 * last["radius"].to_numpy()
    return out


def compaction_box(box: float, phi_loose: float, phi_target: float) -> float:
    """Edge of the cube after isotropic compaction from phi_loose to phi_target."""
    return box * (phi_loose / phi_target) ** (1.0 / 3.0)


def dmin_from(table: pd.DataFrame) -> float:
    """Smallest diameter of a table."""
    return float(table["d"].min())


def sphere_volume(d: float) -> float:
    """Volume of a sphere of diameter d."""
    return math.pi / 6.0 * d**3


def compact(
    packing: pd.DataFrame,
    box: float,
    phi_target: float,
    workdir: str | Path,
    density: float = 2600.0,
    nsteps: int = 20000,
    nrelax: int = 5000,
    timeout: float = 1800.0,
) -> tuple[pd.DataFrame, float]:
    """Compact a loose periodic packing isotropically with LIGGGHTS.

    Frictionless soft Hertz spheres with viscous damping; the cube shrinks
    (``fix deform ... final``) to ``phi_target``, then the packing relaxes.

    Parameters
    ----------
    packing : pandas.DataFrame
        Columns ``x y z d size_class`` in ``[0, box)^3``.
    box : float
        Edge of the periodic cube [m].
    phi_target : float
        Solid fraction after compaction, in (0, 0.66).
    workdir : str or pathlib.Path
        Folder for the LIGGGHTS files.
    density : float
        Particle density [kg/m^3].
    nsteps, nrelax : int
        Steps of compaction and of relaxation.
    timeout : float
        Limit of the LIGGGHTS run [s].

    Returns
    -------
    packing : pandas.DataFrame
        The compacted packing (same rows).
    box : float
        The new cube edge [m].
    """
    from ..io import write_data
    from ..liggghts import run_deck
    from ..paths import repo_root

    if not 0.0 < phi_target < 0.66:
        raise ValueError(f"phi_target = {phi_target!r} is not allowed: it must be in (0, 0.66)")
    work = Path(workdir)
    work.mkdir(parents=True, exist_ok=True)
    write_data(work / "loose.data", packing, (0.0, box, 0.0, box, 0.0, box), density)
    phi_loose = float(np.sum(np.pi / 6.0 * packing["d"] ** 3)) / box**3
    new_box = compaction_box(box, phi_loose, phi_target)
    d_min = dmin_from(packing)
    mass_min = density * sphere_volume(d_min)
    # Rayleigh time of the soft spheres (E = 1e7 Pa, nu = 0.3): dt = 5 % of it
    shear = 1e7 / 2.6
    t_rayleigh = math.pi * 0.5 * d_min * math.sqrt(density / shear) / (0.1631 * 0.3 + 0.8766)
    dt = 0.05 * t_rayleigh
    damp = 0.5 * mass_min / (200 * dt)  # relaxation over ~200 steps of the smallest sphere
    run_deck(
        repo_root() / "workflows" / "decks" / "compact.in",
        work,
        {
            "data": "loose.data",
            "L1": new_box,
            "dt": dt,
            "nsteps": nsteps,
            "nrelax": nrelax,
            "out": "compact.dump",
            "skin": 0.2 * d_min,
            "damp": damp,
        },
        timeout=timeout,
    )
    table = read_positions(work / "compact.dump", packing)
    table[["x", "y", "z"]] = np.mod(table[["x", "y", "z"]].to_numpy(), new_box)
    return table, new_box


def make_agglomerate(
    n: int,
    d_min: float,
    workdir: str | Path,
    density: float = 2600.0,
    phi_target: float = 0.62,
    seed: int = 1,
    nsteps: int = 20000,
    nrelax: int = 5000,
) -> Agglomerate:
    """The whole generator: classes, loose packing, compaction, probe.

    Parameters
    ----------
    n : int
        Particles of the agglomerate (exactly).
    d_min : float
        Smallest diameter [m]; diameters span [d_min, 2 d_min].
    workdir : str or pathlib.Path
        Folder for the compaction run.
    density : float
        Particle density [kg/m^3].
    phi_target : float
        Solid fraction of the compacted packing.
    seed : int
        Seed of the loose packing.
    nsteps, nrelax : int
        Compaction and relaxation steps.

    Returns
    -------
    Agglomerate
        The n particles around the centre of the compacted packing.
    """
    # the probe must fit into half the periodic cube with room to spare
    classes = size_classes(d_min, max(30, int(math.ceil(4.0 * n))))
    positions, box = loose_packing(classes["d"].to_numpy(), 0.3, seed=seed)
    loose = classes.copy()
    loose[["x", "y", "z"]] = positions
    dense, new_box = compact(loose, box, phi_target, workdir, density, nsteps, nrelax)
    return probe(dense, new_box, n)
