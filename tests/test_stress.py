"""Stresses from the forces the integrator applied (compute stress/atom, keyword virial).

Independent identity: for an isolated system (no walls, no gravity) the
pair virial equals ``sum_i x_i (x) f_i`` over the atoms' total forces, which
LIGGGHTS dumps after the force pass that moves them.  LAMMPS' per-atom
stress is minus the virial.  Heavy damping (restitution 0.06, bond damping
0.5) makes an end-of-step pass (compute pair/gran/local) differ.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS

DECK = DECKS / "stress_identity.in"
COMPONENTS = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]  # xx yy zz xy xz yz


def _virial_thermo(output: str) -> dict[int, np.ndarray]:
    rows = {}
    for line in output.splitlines():
        m = re.match(r"^\s*(\d+)\s+\d+((?:\s+\S+){6})\s*$", line)
        if m:
            try:
                rows[int(m.group(1))] = np.array([float(v) for v in m.group(2).split()])
            except ValueError:
                continue
    return rows


def _xf(frame: pd.DataFrame) -> np.ndarray:
    x = frame[["x", "y", "z"]].to_numpy()
    f = frame[["fx", "fy", "fz"]].to_numpy()
    return np.array([np.sum(x[:, a] * f[:, b]) for a, b in COMPONENTS])


def _pair_virial(path: Path, step: int) -> np.ndarray:
    """sum over the pairs of compute pair/gran/local (x_i - x_j) (x) f_i at one step."""
    text = path.read_text().split("ITEM: TIMESTEP\n")
    for block in text[1:]:
        lines = block.splitlines()
        if int(lines[0]) != step:
            continue
        start = next(k for k, ln in enumerate(lines) if ln.startswith("ITEM: ENTRIES")) + 1
        data = np.array([[float(v) for v in ln.split()] for ln in lines[start:] if ln.strip()])
        if data.size == 0:
            return np.zeros(6)
        xi, xj, f = data[:, 0:3], data[:, 3:6], data[:, 6:9]
        r = xi - xj
        return np.array([np.sum(r[:, a] * f[:, b]) for a, b in COMPONENTS])
    raise AssertionError(f"step {step} not in {path}")


@pytest.mark.parametrize("mode, ranks", [("wet", 1), ("wet", 2), ("bonded", 1), ("bonded", 2)])
def test_stress_atom_sums_the_integrated_forces(
    tmp_path: Path, agglo_launcher: Path, mpi: None, bonded_cluster: Path, mode: str, ranks: int
) -> None:
    """Contacts with heavy damping, bridges with lubrication, bonds: minus the summed per-atom
    stress equals sum x (x) f of the applied forces to 1e-9 of its size at every output."""
    variables = {"bonded": int(mode == "bonded"), "n": 3000, "every": 250}
    if mode == "bonded":
        variables.update(data=str(bonded_cluster / "agg.data"), bonds=str(bonded_cluster / "agg_bonds.txt"))
    out = run_deck(DECK, tmp_path, variables, nprocs=ranks, timeout=120)
    virial = _virial_thermo(out.output)
    frames = read_dump(tmp_path / "forces.dump")
    checked = 0
    worst_pass = 0.0
    for step, frame in frames.groupby("step"):
        if step == 0 or step not in virial:
            continue
        expected = _xf(frame)
        scale = np.abs(expected).max()
        if scale == 0:
            continue
        assert np.allclose(-virial[step], expected, rtol=0, atol=1e-9 * scale), step
        if mode == "wet" and ranks == 1:
            worst_pass = max(
                worst_pass, np.abs(_pair_virial(tmp_path / "pairs.dump", step) - expected).max() / scale
            )
        checked += 1
    assert checked >= 8
    if mode == "wet" and ranks == 1:
        # the end-of-step pass of compute pair/gran/local is not what moved the particles
        print(f"pair/gran/local deviation: {worst_pass:.3g}")
        assert worst_pass > 1e-3
