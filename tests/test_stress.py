"""Stresses from the forces the integrator applied (compute stress/atom, keyword virial).

Independent identity: for an isolated system (no walls, no gravity) the
pair virial equals ``sum_i x_i (x) f_i`` over the atoms' total forces, which
LIGGGHTS dumps after the force pass that moves them.  LAMMPS' per-atom
stress is minus the virial.  Heavy damping (restitution 0.06, bond damping
0.5) makes an end-of-step pass (compute pair/gran/local) differ.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS

DECK = DECKS / "stress_identity.in"
DT_BRIDGED = 2e-7  # the time step of contact_forces_bridged.in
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


@pytest.mark.parametrize("ranks", [1, 2])
def test_contact_forces_are_the_pair_forces_of_the_force_pass(
    tmp_path: Path, agglo_launcher: Path, mpi: None, ranks: int
) -> None:
    """compute contact/forces on the damped wet cluster (bridges at a distance, contacts
    forming): with `contacts all` its sum of f_n l equals sum x . f of the forces the
    integrator applied (the trace of the pair virial, an isolated system); its touching
    pairs are those that overlap in the dumped positions (count and mean distance)."""
    run_deck(DECK, tmp_path, {"bonded": 0, "n": 3000, "every": 250}, nprocs=ranks, timeout=120)
    table = pd.read_csv(tmp_path / "contact_forces.txt", sep=r"\s+")
    frames = {int(s): f for s, f in read_dump(tmp_path / "forces.dump").groupby("step")}
    touching_seen = 0
    for row in table.itertuples():
        frame = frames[int(row.step)]
        xf = float(np.sum(frame[["x", "y", "z"]].to_numpy() * frame[["fx", "fy", "fz"]].to_numpy()))
        assert row.fnl_all == pytest.approx(xf, rel=1e-9, abs=1e-12 * abs(xf)), row.step
        x = frame[["x", "y", "z"]].to_numpy()
        r = frame["radius"].to_numpy()
        i, j = np.triu_indices(len(x), 1)
        dist = np.linalg.norm(x[i] - x[j], axis=1)
        overlap = dist < r[i] + r[j]
        assert row.n == overlap.sum(), row.step
        if overlap.any():
            touching_seen += 1
            assert row.l == pytest.approx(dist[overlap].mean(), rel=1e-12)
            assert row.fn > 0 and row.ft > 0
    assert touching_seen >= 2  # the dry sphere reached the cluster
    assert table["n_all"].min() > 100  # the bridges at a distance


def test_contact_forces_of_a_sliding_pair(tmp_path: Path, agglo_launcher: Path) -> None:
    """Two unequal spheres (d 1 and 1.4 mm, densities 2600 and 1200) overlapping by 10 um,
    one moving tangentially at 1 m/s (Hooke, no normal damping): f_n = k_n (R1 + R2 - l)
    at the dumped positions, (f_n, |f_t|) the normal and tangential parts of the force on
    the moving sphere (its only contact), |f_t| = mu f_n once it slides; a third sphere
    touches nothing and a group without the pair counts none."""
    kn, kt, mu, d1, d2, vt, dt = 100.0, 80.0, 0.5, 1e-3, 1.4e-3, 1.0, 1e-6
    variables = {
        "kn": kn,
        "kt": kt,
        "gt": 0.0,
        "mu": mu,
        "d1": d1,
        "d2": d2,
        "overlap": 1e-5,
        "vt": vt,
        "n": 30,
    }
    out = run_deck(DECKS / "contact_forces_pair.in", tmp_path, variables, timeout=60)
    rows = {}
    for line in out.output.splitlines():
        parts = line.split()
        if len(parts) == 7 and parts[0].isdigit():
            rows[int(parts[0])] = [float(p) for p in parts[1:]]
    assert sorted(rows) == list(range(31))
    frames = {int(s): f.set_index("id") for s, f in read_dump(tmp_path / "pos.dump").groupby("step")}
    slid = 0
    for step, (n, fn, ft, l, fnl, n_other) in rows.items():
        pos = frames[step]
        branch = pos.loc[2, ["x", "y", "z"]].to_numpy() - pos.loc[1, ["x", "y", "z"]].to_numpy()
        dist = float(np.linalg.norm(branch))
        f2 = pos.loc[2, ["fx", "fy", "fz"]].to_numpy()
        assert fn == pytest.approx(float(f2 @ branch) / dist, rel=1e-12)
        assert math.hypot(fn, ft) == pytest.approx(float(np.linalg.norm(f2)), rel=1e-12)
        assert n == 1 and n_other == 0
        assert l == pytest.approx(dist, rel=1e-14)
        assert fn == pytest.approx(kn * (0.5 * (d1 + d2) - dist), rel=1e-9)
        assert fnl == pytest.approx(fn * dist, rel=1e-12)
        if step == 1:
            assert ft == pytest.approx(kt * vt * dt, rel=1e-4)  # one step of the tangential spring
        if ft == pytest.approx(mu * fn, rel=1e-12):
            slid += 1
        assert ft <= mu * fn * (1 + 1e-12)
    assert slid >= 20  # sliding from about step 7 (k_t v dt k > mu f_n) to the end


@pytest.mark.parametrize("ranks", [1, 2])
def test_contact_forces_of_the_bridged_pairs_and_their_tensor(
    tmp_path: Path, agglo_launcher: Path, mpi: None, ranks: int
) -> None:
    """`contacts bridged` and W_ab = sum l_a f_b (seed 003 Eq. 11 over the capillary bonds):
    wet spheres A, B (d 1 and 1.4 mm, unequal densities) held by a bridge with lubrication,
    a dry sphere C touching A.  B and C interact with A only, so the bridge's force is the
    force on B and the contact's the force on C: at every step W_bridged = (x_B - x_A) (x)
    f_B and W_all = W_bridged + (x_C - x_A) (x) f_C, to 1e-9 of their size; the bridged
    count is 1 while f_B is not zero, the touching count 1 while C overlaps A.  np 2 puts B
    on the other rank (a ghost pair counted half on each).  The mean relative normal speed
    <|v_n|> is that of the pairs counted, from the half-step velocities."""
    out = run_deck(DECKS / "contact_forces_bridged.in", tmp_path, {"n": 1200}, nprocs=ranks, timeout=60)
    rows = {}
    for line in out.output.splitlines():
        parts = line.split()
        if len(parts) == 19 and parts[0].isdigit():
            rows[int(parts[0])] = np.array([float(p) for p in parts[1:]])
    assert sorted(rows) == list(range(1201))
    frames = {int(s): f.set_index("id") for s, f in read_dump(tmp_path / "pos.dump").groupby("step")}

    def tensor(branch: np.ndarray, force: np.ndarray) -> np.ndarray:
        return np.array([branch[a] * force[b] for a, b in COMPONENTS])

    phases = {"bridge and contact": 0, "one of them": 0, "nothing": 0}
    for step, row in rows.items():
        n_all, n_touch, n_br = row[0:3]
        w_all, w_br, fnl_br = row[3:9], row[9:15], row[15]
        pos = frames[step]
        x = {k: pos.loc[k, ["x", "y", "z"]].to_numpy() for k in (1, 2, 3)}
        f = {k: pos.loc[k, ["fx", "fy", "fz"]].to_numpy() for k in (1, 2, 3)}
        bridge = tensor(x[2] - x[1], f[2])
        contact = tensor(x[3] - x[1], f[3])
        touching = np.linalg.norm(x[3] - x[1]) < pos.loc[1, "radius"] + pos.loc[3, "radius"]
        held = bool(np.any(f[2] != 0))
        scale = max(np.abs(bridge).max(), np.abs(contact).max(), 1e-300)
        np.testing.assert_allclose(w_br, bridge, rtol=0, atol=1e-9 * scale, err_msg=f"step {step}")
        np.testing.assert_allclose(w_all, bridge + contact, rtol=0, atol=1e-9 * scale, err_msg=f"step {step}")
        assert fnl_br == pytest.approx(float(bridge[:3].sum()), rel=1e-9, abs=1e-300)  # f.l, the trace
        # <|v_n|>: a step's force pass sees velocity Verlet's half-step velocities, v - dt/2 f/m
        # of the dumped end-of-step ones; the setup pass (step 0) the dumped ones
        half = 0.5 * DT_BRIDGED if step > 0 else 0.0
        v = {
            k: pos.loc[k, ["vx", "vy", "vz"]].to_numpy() - half * f[k] / pos.loc[k, "mass"] for k in (1, 2, 3)
        }

        vn = {k: abs(float(np.dot(v[k] - v[1], (x[k] - x[1]) / np.linalg.norm(x[k] - x[1])))) for k in (2, 3)}
        speeds = [vn[2]] * int(held) + [vn[3]] * int(touching)
        assert row[16] == pytest.approx(np.mean(speeds) if speeds else 0.0, rel=1e-9, abs=1e-15), step
        assert row[17] == pytest.approx(vn[2] if held else 0.0, rel=1e-9, abs=1e-15), step
        assert n_br == int(held) and n_touch == int(touching) and n_all == int(held) + int(touching), step
        if held and touching:
            phases["bridge and contact"] += 1
        elif held or touching:
            phases["one of them"] += 1
        else:
            phases["nothing"] += 1
    # the run goes through the phases: both, the bridge broken (C still on A), neither
    assert min(phases.values()) >= 20, phases


@pytest.mark.parametrize("ranks", [1, 2])
def test_contact_forces_count_the_raft_bridges_and_forget_them_after_clear(
    tmp_path: Path, agglo_launcher: Path, mpi: None, ranks: int
) -> None:
    """`contacts bridged` counts the rafts' bridges (constant/capillary) as it counts the wet
    model's: four unit spheres, 1-2 and 2-3 touching (two bridges), then 2-3 pulled to a gap of
    s*/2 (bridge kept) and 3-4 brought to s*/2 without a contact (no bridge: bridges form on
    touching).  The bridged pairs are the pairs compute bridges/atom counts, and `force liquid`
    gives each the rafts' law f = -2 pi sigma sqrt(R_i R_j).  After `clear`, a dry pair style:
    the compute warns that no bridge model is active (the first deck's model is gone).  np 2
    splits the chain between the ranks (ghost pairs counted half on each)."""
    out = run_deck(DECKS / "contact_forces_raft_bridges.in", tmp_path, {}, nprocs=ranks, timeout=60)
    rows = []
    for line in out.output.splitlines():
        parts = line.split()
        if len(parts) == 7 and parts[0].isdigit():
            rows.append([float(p) for p in parts])
    # step 0 and 1 of each run: the pass after each placement (the run's last step)
    first, second = rows[1], rows[3]
    f_cap = -2 * math.pi * 0.5 * math.sqrt(0.5 * 0.5)
    # all, touching, bridged, bridged (liquid), mean liquid f_n, bridges/atom total (2 per bridge)
    assert first[1:4] == [2, 2, 2] and first[4] == 2 and first[6] == 4
    assert second[1:4] == [2, 1, 2] and second[6] == 4  # 3-4 at s*/2: no force, no bridge
    assert first[5] == pytest.approx(f_cap, rel=1e-12) and second[5] == pytest.approx(f_cap, rel=1e-12)
    wet, dry = out.output.split("AGGLO_DRY_PART\n", 1)
    assert "no bridge model is active" not in wet and "no bridge model is active" in dry


@pytest.mark.parametrize("ranks", [1, 2])
def test_contact_forces_liquid_part_and_sign_selection(
    tmp_path: Path, agglo_launcher: Path, mpi: None, ranks: int
) -> None:
    """`force liquid` and `part compressive|tensile` of compute contact/forces (the readings of
    seed 003's Eq. 11 in docs/validation/impact.md): wet A, B (d 1 and 1.4 mm) touching with a
    bridge and no viscosity, dry C touching A.  While A and B overlap the bridge's own force is
    the closed form f_c = -kappa sqrt(R_A R_B), kappa = 2 pi gamma_s (theta = 0), along the line
    of centres whatever the Hertz force: W_liquid = f_c l (x) l / |l|.  The total pair forces
    are the forces on B and on C (each touches A only); `part compressive` counts the pairs
    with f.n > 0 and sums their f_n l, `tensile` those with f.n < 0.  np 2 puts B on the other
    rank (a ghost pair counted half on each)."""
    out = run_deck(DECKS / "contact_forces_liquid.in", tmp_path, {"n": 1500}, nprocs=ranks, timeout=60)
    rows = {}
    for line in out.output.splitlines():
        parts = line.split()
        if len(parts) == 15 and parts[0].isdigit():
            rows[int(parts[0])] = np.array([float(p) for p in parts[1:]])
    assert sorted(rows) == list(range(1501))
    frames = {int(s): f.set_index("id") for s, f in read_dump(tmp_path / "pos.dump").groupby("step")}
    kappa_r = 2 * math.pi * 0.072 * math.sqrt(0.5e-3 * 0.7e-3)
    touching_steps, signs = 0, set()
    for step, row in rows.items():
        pos = frames[step]
        x = {k: pos.loc[k, ["x", "y", "z"]].to_numpy() for k in (1, 2, 3)}
        f = {k: pos.loc[k, ["fx", "fy", "fz"]].to_numpy() for k in (1, 2, 3)}
        l_ab = x[2] - x[1]
        r_ab = float(np.linalg.norm(l_ab))
        if r_ab < 0.5e-3 + 0.7e-3:
            touching_steps += 1
            w_liquid = np.array([-kappa_r * l_ab[a] * l_ab[b] / r_ab for a, b in COMPONENTS])
            assert row[0] == 1, step
            assert row[1] == pytest.approx(-kappa_r * r_ab, rel=1e-9), step
            np.testing.assert_allclose(
                row[2:8], w_liquid, rtol=0, atol=1e-9 * kappa_r * r_ab, err_msg=f"{step}"
            )
        pairs = []  # (f_n, l) of A-B and A-C from the forces on B and on C
        for k in (2, 3):
            branch = x[k] - x[1]
            length = float(np.linalg.norm(branch))
            fn = float(np.dot(f[k], branch / length))
            if abs(fn) > 1e-9 * kappa_r:  # a pair with a force (C leaves A at the end)
                pairs.append((fn, length))
        comp = [fn * length for fn, length in pairs if fn > 0]
        tens = [fn * length for fn, length in pairs if fn < 0]
        signs.update("+" if fn > 0 else "-" for fn, _ in pairs)
        assert row[8] == len(comp) and row[10] == len(tens), step
        assert row[9] == pytest.approx(sum(comp), rel=1e-9, abs=1e-12 * kappa_r * r_ab), step
        assert row[11] == pytest.approx(sum(tens), rel=1e-9, abs=1e-12 * kappa_r * r_ab), step
    # the liquid closed form is checked on most steps, and both signs occur
    assert touching_steps >= 1000 and signs == {"+", "-"}, (touching_steps, signs)
