"""fix bond/bpm (seed 004 Eqs. 3-6) against the closed forms of one elastic bond.

Two spheres (r = 0.5 mm) 1.1 mm apart, bonded by a cylinder of r_b = 0.25 mm
(not touching: the pair style contributes nothing).  Without an integrator
the positions stay; velocities and spins set on the atoms are the relative
motion the bond integrates, so after N steps of dt its displacement is
exactly v N dt: the shear, torsion and bending responses are k v N dt with
k = G A/L, G J/L, E I/L; the axial force comes from the positions.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import liggghts_error

RB, L0, DT = 0.25e-3, 1.1e-3, 1e-7
E1, NU1, E2, NU2 = 4e7, 0.3, 1e7, 0.25
A, I, J = math.pi * RB**2, math.pi * RB**4 / 4, math.pi * RB**4 / 2
G1 = E1 / (2 * (1 + NU1))

BASE = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single cutoff 0.005 vel yes
units si
processors * 1 1
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 1e8
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix b1 all property/global bondYoungsModulus vector {E1} {E2}
fix b2 all property/global bondPoissonsRatio vector {NU1} {NU2}
fix b3 all property/global bondTensileStrength vector {smax} 1e6
fix b4 all property/global bondShearStrength vector {tmax} 1e6
pair_style gran model hertz tangential history
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {L0} 0 0 units box
set group all diameter 0.001 density 2500
timestep {DT}
fix bonds all bond/bpm file bonds.txt out bonds_out.txt
thermo_style custom step f_bonds[1] f_bonds[2]
thermo 1
"""

DUMP = 'write_dump all custom d.txt id x y z fx fy fz tqx tqy tqz modify format "%d' + " %.17g" * 9 + '"\n'


def bond_run(
    tmp: Path, body: str, check: bool = True, bonds: str = f"1 2 {RB} 1\n", fix_args: str = "", **kw: float
):
    params = {"E1": E1, "E2": E2, "NU1": NU1, "NU2": NU2, "smax": 1e6, "tmax": 1e6, "L0": L0, "DT": DT, **kw}
    tmp.mkdir(parents=True, exist_ok=True)
    (tmp / "bonds.txt").write_text(bonds)
    deck = tmp / "in.bond"
    text = BASE.format(**params)
    if fix_args:
        text = text.replace("out bonds_out.txt\n", f"out bonds_out.txt {fix_args}\n")
        assert fix_args in text
    deck.write_text(text + body)
    res = run_deck(deck, tmp, {}, timeout=60, check=check)
    if not check:
        return res
    d = read_dump(tmp / "d.txt") if (tmp / "d.txt").exists() else pd.DataFrame()
    table = pd.read_csv(tmp / "bonds_out.txt", sep=r"\s+", comment="#")
    return d, table, res


def atom(d: pd.DataFrame, k: int) -> pd.Series:
    return d[d["id"] == k].iloc[0]


def test_shear_stiffness_is_GA_over_L(tmp_path: Path) -> None:
    d, t, _ = bond_run(tmp_path, "set atom 2 vy 0.01\nrun 100\n" + DUMP)
    ft = A * G1 / L0 * 0.01 * 100 * DT
    assert atom(d, 1)["fy"] == pytest.approx(ft, rel=1e-9)
    assert atom(d, 2)["fy"] == pytest.approx(-ft, rel=1e-9)
    # the shear force acts at the bond centre: a torque L/2 F_t on each sphere
    assert atom(d, 1)["tqz"] == pytest.approx(0.5 * L0 * ft, rel=1e-9)
    assert t["F_t"][0] == pytest.approx(ft, rel=1e-9)


def test_axial_stiffness_is_EA_over_L_and_material_two(tmp_path: Path) -> None:
    dl = 1e-7
    d, t, _ = bond_run(tmp_path, f"run 0\nset atom 2 x {L0 + dl!r}\nrun 0\n" + DUMP)
    assert atom(d, 1)["fx"] == pytest.approx(E1 * A * dl / L0, rel=1e-9)
    d2, _, _ = bond_run(
        tmp_path / "m2", f"run 0\nset atom 2 x {L0 + dl!r}\nrun 0\n" + DUMP, bonds=f"1 2 {RB} 2\n"
    )
    assert atom(d2, 1)["fx"] == pytest.approx(E2 * A * dl / L0, rel=1e-9)


def test_torsion_stiffness_is_GJ_over_L(tmp_path: Path) -> None:
    d, t, _ = bond_run(tmp_path, "set atom 2 omegax 2.0\nrun 100\n" + DUMP)
    mn = J * G1 / L0 * 2.0 * 100 * DT
    assert atom(d, 1)["tqx"] == pytest.approx(mn, rel=1e-9)
    assert atom(d, 2)["tqx"] == pytest.approx(-mn, rel=1e-9)
    assert abs(atom(d, 1)["fy"]) < 1e-12 * mn / L0 and abs(atom(d, 1)["fz"]) < 1e-12 * mn / L0


def test_bending_stiffness_is_EI_over_L(tmp_path: Path) -> None:
    d, t, _ = bond_run(tmp_path, "set atom 2 omegay 2.0\nrun 100\n" + DUMP)
    mt = I * E1 / L0 * 2.0 * 100 * DT
    # sphere 2 spinning about y moves the bond centre by w L/2 along z: a shear force too
    ft = A * G1 / L0 * (2.0 * 0.5 * L0) * 100 * DT
    assert t["M_t"][0] == pytest.approx(mt, rel=1e-9)
    assert atom(d, 1)["fz"] == pytest.approx(ft, rel=1e-9)
    # torque on sphere 1: M_t e_y plus (L/2 e_x) x (F_t e_z) = -L/2 F_t e_y
    assert atom(d, 1)["tqy"] == pytest.approx(mt - 0.5 * L0 * ft, rel=1e-9)


def test_rigid_rotation_creates_no_force_and_carries_the_preload(tmp_path: Path) -> None:
    body = (
        "set atom 2 vy 0.01\nrun 100\nset atom 2 vy 0\n"
        f"fix rot all move rotate {0.5 * L0!r} 0 0 0 0 1 {2 * math.pi / 200.0!r}\nrun 2000\n" + DUMP
    )
    d, t, _ = bond_run(tmp_path, body)
    ft = A * G1 / L0 * 0.01 * 100 * DT
    angle = 200.0 * 2000 * DT
    assert t["F_t"][0] == pytest.approx(ft, rel=1e-10)  # magnitude kept
    assert abs(t["F_n"][0]) < 1e-10 * ft and t["M_n"][0] < 1e-10 * ft * L0 and t["M_t"][0] < 1e-10 * ft * L0
    # the preload turned with the pair
    f1 = atom(d, 1)
    assert f1["fx"] == pytest.approx(-ft * math.sin(angle), rel=1e-8)
    assert f1["fy"] == pytest.approx(ft * math.cos(angle), rel=1e-8)
    # from an unloaded bond a rigid rotation gives nothing
    d0, t0, _ = bond_run(
        tmp_path / "free", f"fix rot all move rotate {0.5 * L0!r} 0 0 0.3 0.2 1 0.01\nrun 2000\n" + DUMP
    )
    typical = E1 * A * 1e-3  # the force of a 0.1 % strain
    assert np.all(np.abs(d0[["fx", "fy", "fz"]].to_numpy()) < 1e-10 * typical)


def test_tensile_breakage_to_the_step_and_none_in_compression(tmp_path: Path) -> None:
    smax = 5e4
    dl_break = smax * L0 / E1  # F_n/A = sigma_max
    step = dl_break / 10.37
    lines = []
    for k in range(1, 16):
        lines.append(f"set atom 2 x {L0 + k * step!r}\nrun 1\n")
    with_l0 = f"1 2 {RB} 1 {L0!r}\n"  # L0 given: not taken from the first (stretched) position
    d, t, _ = bond_run(tmp_path, "".join(lines), smax=smax, bonds=with_l0)
    k_expected = math.ceil(10.37)  # the first k with k step > dl_break
    assert t["broken_step"][0] == k_expected  # one step per stretch increment
    # after breakage the bond is gone for good: no force although it is stretched back
    d2, t2, _ = bond_run(
        tmp_path / "c", "".join(lines) + f"set atom 2 x {L0!r}\nrun 1\n" + DUMP, smax=smax, bonds=with_l0
    )
    assert t2["broken_step"][0] >= 0
    assert atom(d2, 1)["fx"] == 0.0
    # compression far beyond the tensile strain: no breakage
    comp = "".join(f"set atom 2 x {L0 - k * step!r}\nrun 1\n" for k in range(1, 16))
    _, t3, _ = bond_run(tmp_path / "p", comp, smax=smax, bonds=with_l0)
    assert t3["broken_step"][0] == -1


# tension at 0.4 of the strength, then bending growing by DS a step: the step that breaks the
# bond under each criterion (sum: axial + bending > smax; separate: bending > smax alone;
# difference: bending - axial > smax)
@pytest.mark.parametrize("criterion, threshold", [("sum", 0.6), ("separate", 1.0), ("difference", 1.4)])
def test_breakage_criterion_under_tension_and_bending(
    tmp_path: Path, criterion: str, threshold: float
) -> None:
    smax = 5e4
    dl = 0.4 * smax * L0 / E1  # F_n/A = 0.4 sigma_max
    w = smax / 10.37 / (E1 * RB * DT / L0)  # bending stress M_t r_b / I grows by smax/10.37 a step
    body = f"set atom 2 x {L0 + dl!r}\nset atom 2 omegay {w!r}\nrun 20\n"
    _, t, _ = bond_run(
        tmp_path, body, smax=smax, tmax=1e12, bonds=f"1 2 {RB} 1 {L0!r}\n", fix_args=f"criterion {criterion}"
    )
    assert t["broken_step"][0] == math.ceil(threshold * 10.37)


# shear growing at a rate, torsion at half of it: sum at 1.5, separate at 1, difference at 0.5
@pytest.mark.parametrize("criterion, rate", [("sum", 1.5), ("separate", 1.0), ("difference", 0.5)])
def test_breakage_criterion_under_shear_and_torsion(tmp_path: Path, criterion: str, rate: float) -> None:
    tmax = 5e4
    step = tmax / 13.7  # the shear stress F_t / A of one step
    vy = step / (G1 * DT / L0)
    wx = 0.5 * step / (G1 * RB * DT / L0)  # torsion M_n r_b / J grows by step/2
    body = f"set atom 2 vy {vy!r}\nset atom 2 omegax {wx!r}\nrun 40\n"
    _, t, _ = bond_run(tmp_path, body, tmax=tmax, smax=1e12, fix_args=f"criterion {criterion}")
    assert t["broken_step"][0] == math.ceil(13.7 / rate)


def test_unknown_criterion_is_an_error(tmp_path: Path) -> None:
    res = bond_run(tmp_path, "run 0\n", check=False, fix_args="criterion max")
    msg = liggghts_error(res)
    assert "criterion = max" in msg and "sum, separate or difference" in msg


@pytest.mark.parametrize(
    "bonds, kw, words",
    [
        ("1 7 0.00025 1\n", {}, ["atom id 7 of bond 1-7 does not exist"]),
        ("1 2 -0.00025 1\n", {}, ["r_b = -0.00025", "r_b > 0"]),
        ("1 2 0.00025 3\n", {}, ["material 3", "define 2"]),
        ("1 2 0.00025 1\n", {"E1": 0.0}, ["bondYoungsModulus = 0", "E must be in (0, 1e13] Pa"]),
        ("1 2 0.00025 1\n", {"NU1": 0.5}, ["bondPoissonsRatio = 0.5", "(-1, 0.5)"]),
        ("1 2 0.00025 1\n", {"smax": -1.0}, ["bondTensileStrength = -1", ">= 0"]),
        ("1 2 0.00025 1\n1 2 0.00025 1\n", {}, ["listed twice"]),
        ("x 2 2.5e-4 1\n", {}, ["line 1", "id1 = 'x'", "a finite number"]),
        ("1 2 2.5e-4 1 nan\n", {}, ["line 1", "L0 = 'nan'", "a finite number"]),
        ("1 2 2.5e-4 1 abc\n", {}, ["L0 = 'abc'"]),
        ("1 2 2.5e-4 1 0\n", {}, ["L0 = 0 is not allowed", "> 0"]),
        ("1 2 2.5e-4 1 -1e-3\n", {}, ["L0 = -1e-3 is not allowed"]),
        ("1 2 2.5e-4 1 1.1e-3 7\n", {}, ["line 1", "4 or 5 columns", "got 6"]),
        ("1 2 2.5e-4\n", {}, ["4 or 5 columns", "got 3"]),
        ("1 2 2.5e-4x 1\n", {}, ["r_b = '2.5e-4x'"]),
        ("1.5 2 2.5e-4 1\n", {}, ["ids integers"]),
    ],
    ids=[
        "missing-id", "rb<0", "material", "E=0", "nu=0.5", "strength<0", "twice", "word-id", "L0-nan",
        "L0-word", "L0-zero", "L0-negative", "extra-column", "short-row", "trailing", "fractional-id",
    ],  # fmt: skip
)
def test_bad_bond_input_names_the_item(tmp_path: Path, bonds: str, kw: dict, words: list[str]) -> None:
    res = bond_run(tmp_path, "run 0\n", check=False, bonds=bonds, **kw)
    msg = liggghts_error(res)
    for w in words:
        assert w in msg, msg


def test_bond_beyond_the_ghost_cutoff_is_an_error(tmp_path: Path, mpi: None) -> None:
    """Two ranks split the box at x = 0; a bond across it longer than the ghost cutoff cannot be computed."""
    body = "run 0\n"
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "bonds.txt").write_text(f"1 2 {RB} 1\n")
    deck = tmp_path / "in.bond"
    text = BASE.format(E1=E1, E2=E2, NU1=NU1, NU2=NU2, smax=1e6, tmax=1e6, L0=0.008, DT=DT)
    text = text.replace("cutoff 0.005", "cutoff 0.002").replace(
        "create_atoms 1 single 0 0 0", "create_atoms 1 single -0.004 0 0"
    )
    deck.write_text(text + body)
    res = run_deck(deck, tmp_path, {}, nprocs=2, timeout=60, check=False)
    assert "beyond the ghost cutoff" in res.output and "communicate single cutoff" in res.output


def test_bonds_break_alike_under_np2_and_through_a_restart(
    bonded_cluster: Path, tmp_path: Path, mpi: None
) -> None:
    """131 bonded spheres shaken by a velocity field: about a third of the 339 bonds break,
    many across the rank boundary.  2000 + 2000 steps serial, the same with a restart after
    2000, and np 2: the same bonds break at the same steps; positions to round-off."""
    deck = Path(__file__).resolve().parent / "decks" / "bpm_cluster.in"
    base = {
        "data": str(bonded_cluster / "agg.data"),
        "bonds": str(bonded_cluster / "agg_bonds.txt"),
        "n1": 2000,
        "n2": 2000,
        "amp": 0.5,
    }
    w = tmp_path / "w"
    run_deck(deck, w, {**base, "restart": 0, "out": "a.txt", "table": "ta.txt"}, timeout=120)
    run_deck(deck, w, {**base, "restart": 1, "out": "b.txt", "table": "tb.txt"}, timeout=120)
    run_deck(
        deck, tmp_path / "p", {**base, "restart": 0, "out": "c.txt", "table": "tc.txt"}, nprocs=2, timeout=120
    )
    tables = [
        pd.read_csv(f, sep=r"\s+", comment="#")
        for f in (w / "ta.txt", w / "tb.txt", tmp_path / "p" / "tc.txt")
    ]
    a, b, c = tables
    broken = a["broken_step"] >= 0
    assert 50 < broken.sum() < 300
    assert (a["broken_step"] > 2000).sum() > 10  # bonds also break after the restart point
    for other in (b, c):
        assert np.array_equal(a[["id1", "id2"]].to_numpy(), other[["id1", "id2"]].to_numpy())
        assert np.array_equal(a["broken_step"].to_numpy(), other["broken_step"].to_numpy())
        intact = ~broken.to_numpy()
        assert np.allclose(
            a["F_n"][intact], other["F_n"][intact], rtol=1e-6, atol=1e-9 * a["F_n"].abs().max()
        )
    da, db, dc = (read_dump(x) for x in (w / "a.txt", w / "b.txt", tmp_path / "p" / "c.txt"))
    for col in ("x", "y", "z"):
        assert np.allclose(da[col], db[col], rtol=0, atol=1e-12)
        assert np.allclose(da[col], dc[col], rtol=0, atol=1e-12)
    # bonds across the x = 0 rank boundary of the np 2 run
    parts = pd.read_csv(bonded_cluster / "agg_particles.csv").set_index("id")
    across = np.sign(parts.loc[a["id1"], "x"].to_numpy()) != np.sign(parts.loc[a["id2"], "x"].to_numpy())
    assert (across & broken.to_numpy()).sum() > 5


def test_bonded_chain_deflects_as_a_cantilever(tmp_path: Path) -> None:
    """Tip deflection of a clamped chain of 10 bonds under an end load at rest:
    Euler-Bernoulli F l^3/(3 E I) (plus the Timoshenko shear term F l/(k G A)), within 2 %."""
    deck = Path(__file__).resolve().parent / "decks" / "bpm_cantilever.in"
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "bonds.txt").write_text("".join(f"{k} {k + 1} {RB} 1 {L0!r}\n" for k in range(1, 11)))
    force = 3e-6
    run_deck(deck, tmp_path, {"F": force, "c": 5e-4, "beta": 0.2, "n": 150000}, timeout=120)
    d = read_dump(tmp_path / "d.txt")
    tip = d[d["id"] == 11].iloc[0]
    ell = 10 * L0
    bending = force * ell**3 / (3 * E1 * I)
    shear = force * ell / (0.9 * G1 * A)
    assert tip["y"] == pytest.approx(bending + shear, rel=0.02)
    assert tip["y"] == pytest.approx(bending, rel=0.02)


def test_compression_scene_quasistatic_and_breaks(tmp_path: Path) -> None:
    """A 144-sphere bonded agglomerate between plates: before breakage the plates carry equal
    and opposite forces (quasi-static, within 3 %), the curve rises linearly, a primary
    breakage is found and the bond table accounts for every bond."""
    from agglo.scenes import compression as sc

    sc.generate_agglomerate(
        {"radius": 1.6e-3, "r1": 0.25e-3, "r2": 0.25e-3, "mixing": 1.0, "eta": 0.55}, tmp_path / "agg"
    )
    out = {k: str(tmp_path / "r" / f"{k}.csv") for k in ("summary", "curve", "bonds")}
    out["params"] = str(tmp_path / "r" / "params.json")
    s = sc.run_point({}, {"strain": 0.12}, {"timeout_s": 300}, tmp_path / "agg", out).iloc[0]
    curve = pd.read_csv(out["curve"])
    pre = curve[
        (curve["displacement"] < 0.8 * s["breakage_displacement"])
        & (curve["force"] > 0.2 * s["breakage_force"])
    ]
    assert len(pre) > 10
    assert np.allclose(pre["force"], -pre["F_bottom"], rtol=0.03)
    assert s["breakage_force"] > 0 and 0 < s["breakage_strain"] < 0.12
    assert s["stiffness"] == pytest.approx(s["breakage_force"] / s["breakage_displacement"], rel=0.5)
    from agglo.pictures import is_blank

    assert not is_blank(tmp_path / "r" / "particles.png")
    vtk = (tmp_path / "r" / "particles_after.vtk").read_text().splitlines()
    assert vtk[0].startswith("# vtk DataFile") and "POINTS 144 double" in vtk
    bonds = pd.read_csv(out["bonds"])
    assert len(bonds) == 475 and s["broken_fraction_final"] == pytest.approx(
        float((bonds["broken_step"] >= 0).mean())
    )
    assert 0 < s["second_fragment"] <= s["largest_fragment"] <= 1


def test_yade_compression_of_the_same_agglomerate(tmp_path: Path) -> None:
    """YADE's CohFrict bonds on the generator's agglomerate: quasi-static plates, a primary
    breakage, and an initial stiffness within 35 % of LIGGGHTS' (22 % lower measured: the
    difference is written down in docs/scenes/compression.md)."""
    from agglo.scenes import compression as sc

    sc.generate_agglomerate(
        {"radius": 1.6e-3, "r1": 0.25e-3, "r2": 0.25e-3, "mixing": 1.0, "eta": 0.55}, tmp_path / "agg"
    )
    res = {}
    for eng in ("liggghts", "yade"):
        out = {k: str(tmp_path / eng / f"{k}.csv") for k in ("summary", "curve", "bonds")}
        out["params"] = str(tmp_path / eng / "params.json")
        res[eng] = sc.run_point(
            {}, {"strain": 0.1}, {"timeout_s": 300}, tmp_path / "agg", out, which=eng
        ).iloc[0]
        curve = pd.read_csv(out["curve"])
        pre = curve[
            (curve["displacement"] < 0.8 * res[eng]["breakage_displacement"])
            & (curve["force"] > 0.2 * res[eng]["breakage_force"])
        ]
        assert len(pre) > 10
        # quasi-static: the plates carry the same force (median over the loading, and at most 10 %)
        rel = np.abs(pre["force"] + pre["F_bottom"]) / pre["force"]
        assert float(np.median(rel)) < 0.01 and float(rel.max()) < 0.1
        from agglo.pictures import is_blank

        assert not is_blank(tmp_path / eng / "particles.png")  # both engines draw their end state
    ratio = res["yade"]["stiffness"] / res["liggghts"]["stiffness"]
    assert 0.65 < ratio < 1.35, ratio
    assert res["yade"]["breakage_force"] == pytest.approx(res["liggghts"]["breakage_force"], rel=0.5)


def test_initial_stiffness_of_both_engines_agrees(tmp_path: Path) -> None:
    """Unbreakable bonds, the first 15-45 um of plate travel: the elastic slope of the same
    agglomerate in LIGGGHTS (bond/bpm, Hertz) and YADE (CohFrict, linear) within 10 %
    (2 % measured); the 22 % of the 10-50 % F_b stiffness comes later in the loading."""
    from agglo.scenes import compression as sc

    sc.generate_agglomerate(
        {"radius": 1.6e-3, "r1": 0.25e-3, "r2": 0.25e-3, "mixing": 1.0, "eta": 0.55}, tmp_path / "agg"
    )
    strong = {"smax1": 1e12, "smax2": 1e12, "tmax1": 1e12, "tmax2": 1e12, "strain": 0.03}
    slope = {}
    for eng in ("liggghts", "yade"):
        out = {k: str(tmp_path / eng / f"{k}.csv") for k in ("summary", "curve", "bonds")}
        out["params"] = str(tmp_path / eng / "params.json")
        sc.run_point({}, strong, {"timeout_s": 300}, tmp_path / "agg", out, which=eng)
        c = pd.read_csv(out["curve"])
        sel = (c["displacement"] > 1.5e-5) & (c["displacement"] < 4.5e-5)
        slope[eng] = float(np.polyfit(c["displacement"][sel], c["force"][sel], 1)[0])
    assert slope["yade"] == pytest.approx(slope["liggghts"], rel=0.1)


def test_compression_criterion_is_liggghts_only(tmp_path: Path) -> None:
    """The YADE script breaks bonds on its own law: another criterion is refused before any
    agglomerate is read, naming the parameter."""
    from agglo.scenes import compression

    out = {"summary": str(tmp_path / "summary.csv")}
    with pytest.raises(ValueError, match="criterion = 'difference' is LIGGGHTS' only"):
        compression.run_point({}, {"criterion": "difference"}, {}, tmp_path / "none", out, which="yade")
    with pytest.raises(ValueError, match=r"criterion = 'max' is not allowed"):
        compression.run_point({}, {"criterion": "max"}, {}, tmp_path / "none", out)
