"""fix neighbor/affine: rebuilds decided in the deforming box's frame.

The reference is the same run with the lists rebuilt on every step (no pair
can be missed); a rule that never misses a pair gives that run to round-off.
Cases: the raft's Lees-Edwards shear (2D, bidisperse, serial and 2 ranks) and
a 3D gas of unequal spheres in a shrinking periodic box (remap x).  LAMMPS'
own distance check, as LIGGGHTS 3.8 runs it, misses pairs under the shear.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from agglo.generators import raft
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS, liggghts_error

R1, R2 = 1.0 / 2.05, 1.05 / 2.05
EVERY, STOCK, AFFINE = 0, 1, 2


def _builds(output: str) -> int:
    return int(re.findall(r"Neighbor list builds = (\d+)", output)[-1])


def _periodic_diff(a: np.ndarray, b: np.ndarray, length: float) -> float:
    d = np.abs(a - b)
    return float(np.minimum(d, length - d).max())


@pytest.fixture(scope="module")
def shear_runs(tmp_path_factory: pytest.TempPathFactory) -> dict:
    tmp = tmp_path_factory.mktemp("nbr_shear")
    st = raft.initial_state(300, 0.16, seed=3)
    box = float(st.attrs["box"])
    raft.write_raft_data(tmp / "raft.data", st[["x", "y"]].to_numpy(), st["radius"].to_numpy(), box)
    base = {"data": str(tmp / "raft.data"), "rho1": 4 / 3 * R1 * 0.2, "rho2": 4 / 3 * R2 * 0.2,
            "gdot": 1.0, "nsteps": 600}  # fmt: skip
    out = {"box": box}
    for name, rule, np_ in (
        ("every", EVERY, 1),
        ("stock", STOCK, 1),
        ("affine", AFFINE, 1),
        ("np2", AFFINE, 2),
    ):
        res = run_deck(DECKS / "neighbor_shear.in", tmp / name, {**base, "rule": rule, "out": "end.txt"},
                       nprocs=np_, timeout=120)  # fmt: skip
        out[name] = (read_dump(tmp / name / "end.txt"), _builds(res.output))
    return out


def test_lees_edwards_shear_exact_with_few_rebuilds(shear_runs: dict, mpi: None) -> None:
    """600 steps of the sheared raft (tilt 0.038 D per step against a skin of 0.1 D): the
    run with fix neighbor/affine is the every-step run to round-off (measured 3e-12 D), on
    1 and 2 ranks, with a rebuild on fewer than one step in ten."""
    ref, n_ref = shear_runs["every"]
    assert n_ref >= 600
    for name in ("affine", "np2"):
        got, n = shear_runs[name]
        for col in ("x", "y"):
            assert _periodic_diff(ref[col].to_numpy(), got[col].to_numpy(), shear_runs["box"]) < 1e-9, (
                name,
                col,
            )
        for col in ("vx", "vy"):
            assert np.allclose(ref[col], got[col], rtol=0, atol=1e-8), (name, col)
        assert n < 60, (name, n)


def test_stock_check_misses_pairs_under_lees_edwards(shear_runs: dict) -> None:
    """The upstream defect the fix replaces (docs/architecture.md): LIGGGHTS 3.8 squares
    a negative trigger distance once the box's corners have moved more than the skin, so
    it skips rebuilds that are needed and the run leaves the every-step run by far more
    than round-off (measured 0.03 D within 100 steps)."""
    ref, _ = shear_runs["every"]
    got, n = shear_runs["stock"]
    assert n < 600  # it did skip rebuilds
    assert _periodic_diff(ref["x"].to_numpy(), got["x"].to_numpy(), shear_runs["box"]) > 1e-4


def test_shrinking_box_exact_with_fewer_rebuilds_than_stock(tmp_path: Path) -> None:
    """A 3D gas of two sphere sizes and densities in a periodic box shrunk by 10 % with
    remap x: the affine rule's run is the every-step run bit for bit (no sphere has three
    simultaneous contacts whose sum order could change), with fewer rebuilds than LAMMPS'
    check (measured 24 against 74)."""
    args = {"nsteps": 3000, "dt": 1e-6, "vmax": 0.2, "L1": 0.0115, "out": "end.txt"}
    runs = {}
    for name, rule in (("every", EVERY), ("stock", STOCK), ("affine", AFFINE)):
        res = run_deck(DECKS / "neighbor_compress.in", tmp_path / name, {**args, "rule": rule}, timeout=120)
        runs[name] = (read_dump(tmp_path / name / "end.txt"), _builds(res.output))
    ref = runs["every"][0]
    for name in ("stock", "affine"):
        got = runs[name][0]
        for col in ("x", "y", "z"):
            assert _periodic_diff(ref[col].to_numpy(), got[col].to_numpy(), 0.0115) < 1e-12, (name, col)
        for col in ("vx", "vy", "vz"):
            assert np.allclose(ref[col], got[col], rtol=0, atol=1e-10), (name, col)
    assert runs["affine"][1] < 0.5 * runs["stock"][1]


@pytest.mark.parametrize(
    "neigh, words",
    [
        ("neigh_modify delay 0 once yes", ["once yes", "every 1000000"]),
        ("neighbor 0 bin", ["skin", "0"]),
    ],
)
def test_neighbor_affine_bad_settings(tmp_path: Path, neigh: str, words: list[str]) -> None:
    deck = (DECKS / "neighbor_compress.in").read_text()
    deck = deck.replace('if "${rule} == 2" then', f'if "${{rule}} == 2" then "{neigh}"', 1)
    path = tmp_path / "bad.in"
    path.write_text(deck)
    args = {"nsteps": 10, "dt": 1e-6, "vmax": 0.2, "L1": 0.0115, "out": "end.txt", "rule": AFFINE}
    res = run_deck(path, tmp_path / "run", args, timeout=60, check=False)
    msg = liggghts_error(res)
    assert "neighbor/affine" in msg and all(w in msg for w in words), msg
