"""The bond time-step bound against the eigenvalues of bonded spheres and real runs.

The stiffness matrix of a bonded assembly is built here from the bond's
kinematics (the law of docs/models/bond_bpm.md: axial E A/L0, shear G A/L0 of
the bond centre's displacement ``dx_t - (L0/2)(th_i + th_j) x n``, bending
E I/L0 and torsion G J/L0 of the relative rotation), independently of the
bound's per-bond formula; its largest eigenvalue over the masses and
inertias ``0.4 m r^2`` is the exact omega_max^2 of the linearised assembly.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from agglo.generators import bpm
from agglo.liggghts import run_deck
from agglo.timestep import parse_table

RHO = 2500.0


def stiffness(x: np.ndarray, pairs: np.ndarray, rb: np.ndarray, E: float, nu: float) -> np.ndarray:
    """6n x 6n stiffness of the bonds (translation then rotation per sphere)."""
    n = len(x)
    k = np.zeros((6 * n, 6 * n))
    G = E / (2 * (1 + nu))
    for (i, j), r_b in zip(pairs, rb):
        d = x[j] - x[i]
        L = float(np.linalg.norm(d))
        nv = d / L
        t1 = np.cross(nv, [1.0, 0.0, 0.0] if abs(nv[0]) < 0.9 else [0.0, 1.0, 0.0])
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(nv, t1)
        A, I2 = math.pi * r_b**2, math.pi * r_b**4 / 4
        modes = [(E * A / L, np.concatenate([-nv, 0 * nv, nv, 0 * nv]))]
        for t in (t1, t2):
            arm = 0.5 * L * np.cross(nv, t)  # (L/2)(th x n).t = th . (L/2)(n x t)
            modes.append((G * A / L, np.concatenate([-t, -arm, t, -arm])))
            modes.append((E * I2 / L, np.concatenate([0 * t, -t, 0 * t, t])))
        modes.append((G * 2 * I2 / L, np.concatenate([0 * nv, -nv, 0 * nv, nv])))
        idx = np.r_[6 * i : 6 * i + 6, 6 * j : 6 * j + 6]
        for kk, v in modes:
            k[np.ix_(idx, idx)] += kk * np.outer(v, v)
    return k


def omega2_exact(
    x: np.ndarray, r: np.ndarray, pairs: np.ndarray, rb: np.ndarray, E: float, nu: float
) -> float:
    m = RHO * 4 / 3 * math.pi * r**3
    diag = np.concatenate(
        [[mi, mi, mi, 0.4 * mi * ri**2, 0.4 * mi * ri**2, 0.4 * mi * ri**2] for mi, ri in zip(m, r)]
    )
    s = 1 / np.sqrt(diag)
    return float(np.linalg.eigvalsh(stiffness(x, pairs, rb, E, nu) * np.outer(s, s)).max())


def bound(x: np.ndarray, r: np.ndarray, pairs: np.ndarray, rb: np.ndarray, E: float, nu: float) -> float:
    m = RHO * 4 / 3 * math.pi * r**3
    i, j = pairs[:, 0], pairs[:, 1]
    L = np.linalg.norm(x[j] - x[i], axis=1)
    lam = bpm.bond_eigenvalues(m[i], r[i], m[j], r[j], rb, L, np.full(len(L), E), np.full(len(L), nu))
    return bpm.bond_omega_squared_bound(len(r), pairs, lam)


def chain(n: int, spacing: float, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x = np.zeros((n, 3))
    x[:, 0] = spacing * np.arange(n)
    return x, np.column_stack([np.arange(n - 1), np.arange(1, n)])


def test_chain_of_the_issue_has_the_published_eigenvalue() -> None:
    """21 spheres of r 0.5 mm, L0 1.1 mm, r_b 0.25 mm, E 1e7 Pa, nu 0.3: 2/omega = 2.514e-5 s
    (the fastest mode is the bonds' shear on the spins)."""
    r = np.full(21, 0.5e-3)
    x, pairs = chain(21, 1.1e-3, r)
    w2 = omega2_exact(x, r, pairs, np.full(20, 0.25e-3), 1e7, 0.3)
    assert 2 / math.sqrt(w2) == pytest.approx(2.514e-5, rel=1e-3)


@pytest.mark.parametrize("gap_over_r", [0.0, 0.1, 0.4, 1.0])
@pytest.mark.parametrize("unequal", [False, True])
def test_bound_covers_gapped_chains(gap_over_r: float, unequal: bool) -> None:
    """Chains with bonds across a gap (L0 = 2r to 3r), equal and alternating radii (0.5/0.3 mm):
    the bound is >= the exact omega^2 and within 2x of it."""
    r = np.where(np.arange(15) % 2 == 1, 0.3e-3, 0.5e-3) if unequal else np.full(15, 0.5e-3)
    spacing = 2 * 0.5e-3 + gap_over_r * 0.5e-3 if not unequal else 0.8e-3 + gap_over_r * 0.3e-3
    x, pairs = chain(15, spacing, r)
    rb = 0.5 * np.minimum(r[pairs[:, 0]], r[pairs[:, 1]])
    exact, b = omega2_exact(x, r, pairs, rb, 1e7, 0.3), bound(x, r, pairs, rb, 1e7, 0.3)
    assert exact <= b * (1 + 1e-12)
    assert b < 2.0 * exact


def test_bound_is_exact_for_an_isolated_unequal_dimer() -> None:
    r = np.array([0.5e-3, 0.2e-3])
    x = np.array([[0.0, 0.0, 0.0], [0.9e-3, 0.3e-3, -0.2e-3]])
    pairs = np.array([[0, 1]])
    rb = np.array([0.15e-3])
    assert bound(x, r, pairs, rb, 4e7, 0.25) == pytest.approx(
        omega2_exact(x, r, pairs, rb, 4e7, 0.25), rel=1e-9
    )


@pytest.mark.parametrize(
    "r1, r2, mixing, overlap", [(0.25e-3, 0.25e-3, 1.0, 5e-3), (0.3e-3, 0.15e-3, 0.5, None)]
)
def test_bound_covers_random_bonded_clusters(
    r1: float, r2: float, mixing: float, overlap: float | None
) -> None:
    """Small random agglomerates of the generator (3D bonds of every orientation, equal and
    unequal radii): the bound >= the exact omega^2 and within 4x of it."""
    c = bpm.Container(1.2e-3)
    radii = bpm.bidisperse_radii(c.volume, 0.55, r1, r2, mixing, np.random.default_rng(4))
    p = bpm.force_biased_packing(radii, c, seed=4, overlap=overlap)
    net = bpm.threshold_bond_network(p, kb=0.4, bonds_per_particle=3.0)
    exact = omega2_exact(p.x, p.r, net.pairs, net.radius, 2e7, 0.2)
    b = bound(p.x, p.r, net.pairs, net.radius, 2e7, 0.2)
    assert exact <= b * (1 + 1e-12)
    assert b < 4.0 * exact


def test_compression_scene_time_step_uses_the_bound(tmp_path: Path) -> None:
    """The scene's bond period comes from the bound of its generator's tables, per bond material."""
    from agglo.scenes import compression as sc

    c = bpm.Container(1.2e-3)
    radii = bpm.bidisperse_radii(c.volume, 0.55, 0.3e-3, 0.15e-3, 0.5, np.random.default_rng(4))
    p = bpm.force_biased_packing(radii, c, seed=4)
    net = bpm.threshold_bond_network(p, kb=0.4, bonds_per_particle=3.0, material_fraction=0.0)
    bpm.write_bpm(p, net, tmp_path / "agg", RHO)
    params = {"Eb1": 2e7, "Eb2": 5e7, "nub1": 0.2, "nub2": 0.3}
    w2 = sc.bond_omega_squared(tmp_path / "agg", params, RHO)
    assert w2 == pytest.approx(bound(p.x, p.r, net.pairs, net.radius, 2e7, 0.2), rel=1e-9)
    assert w2 >= omega2_exact(p.x, p.r, net.pairs, net.radius, 2e7, 0.2)
    agg = {"density": RHO, "r_min": float(p.r.min())}
    soft = {**params, "Ep1": 1e5, "Ep2": 1e5, "nup": 0.25, "dt_safety": 0.2}  # the bonds limit the step
    assert sc.time_step(soft, agg, w2) == pytest.approx(0.2 * 2 * math.pi / math.sqrt(w2), rel=1e-12)


CHAIN_DECK = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single cutoff 0.004 vel yes
units si
region box block -0.01 0.04 -0.02 0.02 -0.02 0.02 units box
create_box 1 box
neighbor 0.0005 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 1e8
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix b1 all property/global bondYoungsModulus vector 1e7
fix b2 all property/global bondPoissonsRatio vector 0.3
fix b3 all property/global bondTensileStrength vector 1e12
fix b4 all property/global bondShearStrength vector 1e12
pair_style gran model hertz tangential history
pair_coeff * *
lattice sc 0.0011
region line block -0.5 20.5 -0.5 0.5 -0.5 0.5 units lattice
create_atoms 1 region line
set group all diameter 0.001 density 2500
displace_atoms all random 1e-6 1e-6 1e-6 10007 units box
timestep ${dt}
fix bonds all bond/bpm file bonds.txt
fix integr all nve/sphere
fix dtcheck all check/timestep/agglo error no
compute ke all ke
thermo_style custom step c_ke
thermo_modify lost error
thermo 100000
run 600
write_dump all custom d.txt id x y z modify format "%d %.17g %.17g %.17g" sort id
"""


def chain_run(tmp: Path, dt: float) -> tuple[bool, str]:
    """The free 21-sphere chain of the issue with random 1 um displacements for 600 steps:
    (stayed bounded, screen output)."""
    tmp.mkdir(parents=True, exist_ok=True)
    (tmp / "bonds.txt").write_text("".join(f"{k} {k + 1} 2.5e-4 1 1.1e-3\n" for k in range(1, 21)))
    (tmp / "in.chain").write_text(CHAIN_DECK)
    res = run_deck(tmp / "in.chain", tmp, {"dt": dt}, timeout=120, check=False)
    if res.returncode != 0 or not (tmp / "d.txt").exists():
        return False, res.output
    from agglo.io import read_dump

    d = read_dump(tmp / "d.txt").sort_values("id")
    drift = np.abs(d["y"].to_numpy()).max() + np.abs(d["z"].to_numpy()).max()
    return bool(drift < 1e-4), res.output


def test_chain_blows_up_just_above_its_limit_and_holds_at_the_advisors(
    tmp_path: Path, agglo_launcher: Path
) -> None:
    """The exact limit 2/omega = 2.514e-5 s: 1.03x it diverges (lost atoms or metres of drift);
    the advisor's limit (the bound, below the exact one) holds; so does 0.97x the exact limit."""
    r = np.full(21, 0.5e-3)
    x, pairs = chain(21, 1.1e-3, r)
    exact = 2 / math.sqrt(omega2_exact(x, r, pairs, np.full(20, 0.25e-3), 1e7, 0.3))
    ok, out = chain_run(tmp_path / "probe", 0.5 * exact)
    assert ok, out
    table = parse_table(out)
    advised = float(table[table["mechanism"].str.startswith("bonds")].iloc[0]["limit_s"])
    assert advised <= exact
    assert advised == pytest.approx(
        2 / math.sqrt(bound(x, r, pairs, np.full(20, 0.25e-3), 1e7, 0.3)), rel=1e-3
    )
    assert chain_run(tmp_path / "advised", advised)[0]
    assert chain_run(tmp_path / "below", 0.97 * exact)[0]
    assert not chain_run(tmp_path / "above", 1.03 * exact)[0]
