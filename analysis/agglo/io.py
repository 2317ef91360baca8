"""LIGGGHTS files: readers that turn its output into tidy pandas tables, and the data-file
writer every generator uses."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd


def read_dump(path: str | Path) -> pd.DataFrame:
    """Read a text ``dump custom`` file into one long table.

    Parameters
    ----------
    path : str or pathlib.Path
        Dump file with one or more ``ITEM: TIMESTEP`` blocks.

    Returns
    -------
    pandas.DataFrame
        One row per atom and snapshot: a ``step`` column plus the dump's
        columns (``c_br[1]`` etc. keep their names), numeric dtypes.
    """
    frames: list[pd.DataFrame] = []
    lines = Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        if not lines[k].startswith("ITEM: TIMESTEP"):
            k += 1
            continue
        step = int(lines[k + 1])
        natoms = int(lines[k + 3])
        header = lines[k + 8]
        if not header.startswith("ITEM: ATOMS"):
            raise ValueError(f"{path}: unexpected dump layout at line {k + 9}: {header!r}")
        columns = header.split()[2:]
        rows = lines[k + 9 : k + 9 + natoms]
        data = np.array([r.split() for r in rows], dtype=float).reshape(natoms, len(columns))
        frame = pd.DataFrame(data, columns=columns)
        frame.insert(0, "step", step)
        frames.append(frame)
        k += 9 + natoms
    if not frames:
        return pd.DataFrame(columns=["step"])
    table = pd.concat(frames, ignore_index=True)
    if "id" in table:
        table["id"] = table["id"].astype(int)
    return table


def read_fix_print(path: str | Path) -> pd.DataFrame:
    """A ``fix print ... file F title "a b c"`` table: columns from its title line, floats."""
    with open(path) as handle:
        names = handle.readline().lstrip("#").split()
    return pd.read_csv(path, sep=r"\s+", comment="#", names=names, skiprows=1).astype(float)


def read_thermo(log_text: str) -> pd.DataFrame:
    """Extract the thermo tables of a LIGGGHTS log into one table.

    Parameters
    ----------
    log_text : str
        The log or screen output.

    Returns
    -------
    pandas.DataFrame
        Rows of every thermo block (columns of the first block).
    """
    rows: list[list[float]] = []
    columns: list[str] | None = None
    current: list[str] | None = None
    for line in log_text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            current = words
            columns = columns or words
            continue
        if current and words and len(words) == len(current):
            try:
                rows.append([float(w) for w in words])
            except ValueError:
                current = None
        elif current and words[:1] == ["Loop"]:
            current = None
    return pd.DataFrame(rows, columns=columns or [])


def write_data(
    path: str | Path,
    particles: pd.DataFrame,
    box: tuple[float, float, float, float, float, float],
    density: float | np.ndarray,
    atom_type: int = 1,
    ntypes: int = 1,
    tilt: tuple[float, float, float] | None = None,
    title: str = "LIGGGHTS data file written by agglo",
) -> None:
    """Write particles as a LIGGGHTS ``read_data`` file (atom_style granular), atomically.

    Parameters
    ----------
    path : str or pathlib.Path
        Output file.
    particles : pandas.DataFrame
        Columns ``x y z d``, and optionally ``type`` (else ``atom_type``).
    box : tuple of float
        ``(xlo, xhi, ylo, yhi, zlo, zhi)``.
    density : float or numpy.ndarray
        Particle density [kg/m^3], one for all or one per particle.
    atom_type : int
        Type of every particle without a ``type`` column.
    ntypes : int
        Number of atom types of the simulation.
    tilt : tuple of float, optional
        ``(xy, xz, yz)`` of a triclinic box (a sheared cell); absent: orthogonal.
    title : str
        The file's first line.
    """
    types = (
        particles["type"].to_numpy(dtype=int) if "type" in particles else np.full(len(particles), atom_type)
    )
    dens = np.broadcast_to(np.asarray(density, dtype=float), (len(particles),))
    lines = [
        title,
        "",
        f"{len(particles)} atoms",
        f"{ntypes} atom types",
        "",
        f"{box[0]:.17g} {box[1]:.17g} xlo xhi",
        f"{box[2]:.17g} {box[3]:.17g} ylo yhi",
        f"{box[4]:.17g} {box[5]:.17g} zlo zhi",
        *([f"{tilt[0]:.17g} {tilt[1]:.17g} {tilt[2]:.17g} xy xz yz"] if tilt is not None else []),
        "",
        "Atoms",
        "",
    ]
    for k, row in enumerate(particles.itertuples(index=False), start=1):
        lines.append(
            f"{k} {types[k - 1]} {row.d:.17g} {dens[k - 1]:.17g} {row.x:.17g} {row.y:.17g} {row.z:.17g}"
        )
    from .workflow import atomic_write_text

    atomic_write_text(path, "\n".join(lines) + "\n")
