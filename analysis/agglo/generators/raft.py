"""Initial state of the 2D raft scene (the rafts paper): bidisperse disks placed at random.

Units of the seed: lengths in D (mean diameter, ``D = R_< + R_>``), forces
in sigma D, times in T0 = mu D / sigma; the particles are spheres of mass
``4/3 pi rho R^3`` moving in the plane.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd


def bidisperse_radii(n: int, ratio: float = 1.05, diameter: float = 1.0) -> np.ndarray:
    """Radii of a 1:1 mixture with ``R_> / R_< = ratio`` and ``R_< + R_> = diameter``.

    The first ``ceil(n/2)`` are small, the rest large.
    """
    if n < 1:
        raise ValueError(f"n = {n!r} is not allowed: at least one particle")
    if not ratio >= 1.0:
        raise ValueError(f"ratio = {ratio!r} is not allowed: R_>/R_< must be >= 1")
    small = diameter / (1.0 + ratio)
    r = np.full(n, small)
    r[(n + 1) // 2 :] = small * ratio
    return r


def random_placement(
    radii: np.ndarray, area_fraction: float, seed: int = 1, max_tries: int = 20000
) -> tuple[np.ndarray, float]:
    """Random sequential placement of disks without overlap in a periodic square.

    Parameters
    ----------
    radii : numpy.ndarray
        Disk radii.
    area_fraction : float
        Covered area fraction, in (0, 0.5] (random sequential addition jams
        near 0.547 in 2D).
    seed : int
        Random seed.
    max_tries : int
        Attempts per disk before giving up.

    Returns
    -------
    positions : numpy.ndarray
        (n, 2) centres in ``[0, L)^2``.
    box : float
        Edge L of the square.

    Raises
    ------
    ValueError
        For an area fraction outside (0, 0.5], or when a disk cannot be placed.
    """
    if not 0.0 < area_fraction <= 0.5:
        raise ValueError(
            f"area_fraction = {area_fraction!r} is not allowed: random placement without overlap needs "
            "0 < area_fraction <= 0.5 (it jams near 0.547)"
        )
    r = np.asarray(radii, dtype=float)
    box = math.sqrt(float(np.sum(np.pi * r * r)) / area_fraction)
    rng = np.random.default_rng(seed)
    # cell list: cells of edge >= 2 r_max
    ncell = max(1, int(box // (2.0 * r.max())))
    cell = box / ncell
    grid: dict[tuple[int, int], list[int]] = {}
    pos = np.zeros((len(r), 2))
    order = np.argsort(-r, kind="stable")
    for k in order:
        for _ in range(max_tries):
            p = rng.uniform(0.0, box, 2)
            cx, cy = int(p[0] // cell) % ncell, int(p[1] // cell) % ncell
            ok = True
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for j in grid.get(((cx + dx) % ncell, (cy + dy) % ncell), ()):
                        d = pos[j] - p
                        d -= box * np.rint(d / box)
                        if d[0] * d[0] + d[1] * d[1] < (r[j] + r[k]) ** 2:
                            ok = False
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                pos[k] = p
                grid.setdefault((cx, cy), []).append(int(k))
                break
        else:
            raise ValueError(
                f"area_fraction = {area_fraction} is not allowed here: disk {k} could not be placed after "
                f"{max_tries} tries; lower the area fraction"
            )
    return pos, box


def write_raft_data(path: str | Path, positions: np.ndarray, radii: np.ndarray, box: float) -> None:
    """Write the disks as a 2D LIGGGHTS data file (triclinic box, tilt 0; types 1 small, 2 large).

    The density column is a placeholder: the deck sets the mass of each type
    with ``set type N density`` so that ``m = 4/3 pi rho R^3``.
    """
    from ..io import write_data

    r = np.asarray(radii, dtype=float)
    disks = pd.DataFrame(
        {
            "x": positions[:, 0],
            "y": positions[:, 1],
            "z": 0.0,
            "d": 2 * r,
            "type": np.where(r > r.min() * (1 + 1e-9), 2, 1),
        }
    )
    write_data(
        path,
        disks,
        (0.0, box, 0.0, box, -0.5, 0.5),
        1.0,
        ntypes=2,
        tilt=(0.0, 0.0, 0.0),
        title="LIGGGHTS data file written by agglo.generators.raft (2D raft, rafts paper)",
    )


def initial_state(n: int, area_fraction: float, ratio: float = 1.05, seed: int = 1) -> pd.DataFrame:
    """Bidisperse disks placed at random: columns ``id type radius x y`` and the box in ``attrs['box']``."""
    r = bidisperse_radii(n, ratio)
    pos, box = random_placement(r, area_fraction, seed)
    table = pd.DataFrame(
        {
            "id": np.arange(1, n + 1),
            "type": np.where(r > r.min() * (1 + 1e-9), 2, 1),
            "radius": r,
            "x": pos[:, 0],
            "y": pos[:, 1],
        }
    )
    table.attrs["box"] = box
    return table


def write_initial_csv(path: str | Path, state: pd.DataFrame) -> None:
    """The initial state for the YADE script: a line ``# box L``, then ``id,type,radius,x,y``."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    text = f"# box {state.attrs['box']!r}\n" + state[["id", "type", "radius", "x", "y"]].to_csv(index=False)
    tmp.write_text(text)
    tmp.replace(path)
