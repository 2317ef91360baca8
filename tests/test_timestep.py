"""fix check/timestep/agglo and ``agglo dt``: the time-step limits of the mechanisms in a deck.

Independent checks: the explicit lubrication limit is where the explicit force of a real
pair turns unstable (run just below and just above it); the limits equal the closed forms
of the Python package (lubrication 2 m*/c, Rayleigh time, drag 2 m/(k pi eta R)) and a
Gershgorin bound of the bond network computed here from the bond table.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo import capillary as cap
from agglo.io import read_dump
from agglo.liggghts import LiggghtsError, run_deck
from agglo.timestep import advise, parse_table, wrap_deck
from conftest import DECKS, TWO_PARTICLE_DEFAULTS

R1, R2, ETA, DELTA0, RHO = 0.4e-3, 0.7e-3, 1.0, 1e-8, 2600.0


def _m(r: float) -> float:
    return RHO * 4 / 3 * math.pi * r**3


def _pair_vars(**kw: object) -> dict[str, object]:
    return {
        **TWO_PARTICLE_DEFAULTS,
        "d1": 2 * R1,
        "d2": 2 * R2,
        "type2": 2,
        "wet2": 1,
        "gamma": 0.0,
        "eta": ETA,
        "delta0": DELTA0,
        "lubrication": "explicit",
        **kw,
    }


def _row(table: pd.DataFrame, mechanism: str, where: str) -> pd.Series:
    rows = table[table["mechanism"].str.startswith(mechanism) & (table["where"] == where)]
    assert len(rows) == 1, table
    return rows.iloc[0]


def test_explicit_lubrication_limit_is_where_the_explicit_force_turns_unstable(
    tmp_path: Path, agglo_launcher: Path
) -> None:
    """Unequal spheres (types 1 and 2, R 0.4 and 0.7 mm) overlapping by 20 delta0, where the
    regularised law is c = c'/delta0: the advisor's limit for types 1-2 is 2 m*/c, and the
    explicit force relaxes the closing speed at 0.95 of it and amplifies it at 1.05."""
    meff = _m(R1) * _m(R2) / (_m(R1) + _m(R2))
    table, text = advise(DECKS / "two_particles.in", _pair_vars(gap=-20 * DELTA0, v1=0.0, v2=0.0))
    row = _row(table, "lubrication explicit", "types 1-2")
    limit = cap.explicit_lubrication_dt_limit(meff, R1, R2, ETA, DELTA0)
    assert row["limit_s"] == pytest.approx(limit, rel=1e-3)  # 4 digits printed
    assert "limiting" in text
    speeds = {}
    for factor in (0.95, 1.05):
        dt = factor * limit
        variables = _pair_vars(gap=-20 * DELTA0, v1=0.005, v2=-0.005, dt=dt, nsteps=60, every=5, youngs=1e-12)
        run_deck(DECKS / "two_particles.in", tmp_path / f"f{factor}", variables)
        frame = read_dump(tmp_path / f"f{factor}" / str(variables["out"]))
        vx = frame.pivot(index="step", columns="id", values="vx")
        rel = (vx[1] - vx[2]).abs()
        speeds[factor] = float(rel.loc[60] / rel.loc[5])  # growth over 55 steps
    assert speeds[0.95] < 0.01  # relaxed: |1 - c dt/m*| = 0.9 per step, 0.9^55 = 3e-3
    assert speeds[1.05] > 50  # amplified: 1.1 per step, 1.1^55 = 190


def test_tangential_limit_is_where_a_sticking_contact_turns_unstable(
    tmp_path: Path, agglo_launcher: Path
) -> None:
    """A sticking hooke/stiffness contact of unequal spheres (R 0.4 and 0.7 mm): the advisor's
    tangential limit is the damped-oscillator bound on the contact points' mass m*/3.5 (both
    spheres roll), here below the normal one; the tangential motion relaxes at 0.95 of it and
    is amplified at 1.05 (the seed-003 impact deck's 2e-7 s was above such a limit)."""
    kt, gt = 8e5, 0.5
    base = {"kt": kt, "gt": gt, "vt": 1e-3, "every": 1}
    table, text = advise(DECKS / "tangential_pair.in", {**base, "dt": 1e-9, "nsteps": 10})
    m1, m2 = _m(0.4e-3), _m(0.7e-3)
    mt = m1 * m2 / (m1 + m2) / 3.5
    zeta = gt / (2 * math.sqrt(kt * mt))
    limit = 2 * math.sqrt(mt / kt) * (math.sqrt(1 + zeta**2) - zeta)
    row = _row(table, "contact hooke/stiffness tangential", "types 1-2")
    assert row["limit_s"] == pytest.approx(limit, rel=1e-3)
    # (the limiting one is the tangential limit of two type-1 spheres, which the deck could hold)
    assert table.loc[table["limiting"], "mechanism"].iloc[0] == "contact hooke/stiffness tangential"
    normal = table[(table["mechanism"] == "contact hooke/stiffness") & (table["where"] == "types 1-2")]
    assert float(normal["limit_s"].iloc[0]) > 10 * limit
    growth = {}
    for factor in (0.95, 1.05):
        run = tmp_path / f"f{factor}"
        run_deck(DECKS / "tangential_pair.in", run, {**base, "dt": factor * limit, "nsteps": 60})
        frame = read_dump(run / "pos.dump")
        vy = frame.pivot(index="step", columns="id", values="vy")
        wz = frame.pivot(index="step", columns="id", values="omegaz")
        # the step-to-step change of the contact points' slip along y (n = +x from 1 to 2):
        # the explicit mode alternates in sign from step to step
        slip = vy[2] - 0.7e-3 * wz[2] - vy[1] - 0.4e-3 * wz[1]
        jump = slip.diff().abs()
        growth[factor] = float(jump.loc[50:60].max() / jump.loc[5:10].max())
    assert growth[0.95] < 1e-2, growth  # measured 1e-3
    assert growth[1.05] > 50, growth  # measured 500


def test_rayleigh_hertz_and_recommendation(tmp_path: Path, agglo_launcher: Path) -> None:
    """Rayleigh time pi R sqrt(rho/G)/(0.1631 nu + 0.8766) per type; the Hertz limit at the
    impact speed; the recommended dt is the fraction times the smallest limit."""
    table, text = advise(DECKS / "two_particles.in", _pair_vars(eta=0.0), vmax=2.0, fraction=0.1)
    E, nu = 1e7, 0.3
    G = E / (2 * (1 + nu))
    for t, r in ((1, R1), (2, R2)):
        t_r = math.pi * r * math.sqrt(RHO / G) / (0.1631 * nu + 0.8766)
        assert _row(table, "Rayleigh", f"type {t}")["limit_s"] == pytest.approx(t_r, rel=1e-3)
    # Hertz at 2 m/s for types 1-2: k = 2 E* sqrt(R* d), d the maximum overlap of the impact
    es = 1 / (2 * (1 - nu**2) / E)
    rs = R1 * R2 / (R1 + R2)
    ms = _m(R1) * _m(R2) / (_m(R1) + _m(R2))
    dmax = (15 * ms * 4.0 / (16 * es * math.sqrt(rs))) ** 0.4
    k = 2 * es * math.sqrt(rs * dmax)
    e = 0.5
    zeta = math.sqrt(5 / 6) * abs(math.log(e)) / math.sqrt(math.log(e) ** 2 + math.pi**2)
    expected = 2 * math.sqrt(ms / k) * (math.sqrt(1 + zeta**2) - zeta)
    assert _row(table, "contact hertz (", "types 1-2")["limit_s"] == pytest.approx(expected, rel=1e-3)
    # tangential: S_t = 8 G* sqrt(R* d) on the contact points' mass m*/3.5, gamma_t with sqrt(5/6) beta
    gs = 1 / (2 * 2 * (2 - nu) * (1 + nu) / E)
    st = 8 * gs * math.sqrt(rs * dmax)
    mt = ms / 3.5
    zt = 2 * zeta * math.sqrt(st * ms) / (2 * math.sqrt(st * mt))
    expected_t = 2 * math.sqrt(mt / st) * (math.sqrt(1 + zt**2) - zt)
    assert _row(table, "contact hertz tangential", "types 1-2")["limit_s"] == pytest.approx(
        expected_t, rel=1e-3
    )
    assert table["limiting"].sum() == 1
    smallest = table["limit_s"].min()
    assert table.loc[table["limiting"], "limit_s"].iloc[0] == smallest
    assert f"recommended dt <= 0.1 x limit = {0.1 * smallest:.4g} s" in text


def test_drag_limit_of_explicit_stokes_flow(tmp_path: Path, agglo_launcher: Path) -> None:
    """fix stokes/flow explicit: 2 m/(k pi eta R) of the smaller sphere; exact integration: none."""
    from test_vdw_drag import stokes_vars

    d, eta, k = 1e-4, 0.5, 6
    variables = {**stokes_vars("explicit", 1e-9, 10), "d": d, "eta": eta}
    table, _ = advise(DECKS / "stokes_particles.in", variables)
    m = 2650 * math.pi / 6 * d**3
    row = table[table["mechanism"].str.startswith("drag explicit")].iloc[0]
    assert row["limit_s"] == pytest.approx(2 * m / (k * math.pi * eta * d / 2), rel=1e-3)
    table, _ = advise(DECKS / "stokes_particles.in", {**variables, "integrate": "exact", "nve": 0})
    assert not table["mechanism"].str.startswith("drag").any()


def cluster_vars(cluster: Path) -> dict[str, object]:
    """Variables of tests/decks/bpm_cluster.in for one setup pass of the bonded cluster."""
    return {
        "data": cluster / "agg.data",
        "bonds": cluster / "agg_bonds.txt",
        "restart": 0,
        "n1": 1,
        "n2": 1,
        "out": "x",
        "table": "t.csv",
        "amp": 0.0,
    }


def test_bond_limit_is_the_bound_of_the_bond_table(
    tmp_path: Path, agglo_launcher: Path, bonded_cluster: Path
) -> None:
    """fix bond/bpm: 2/omega with omega^2 = max_i sum_{bonds at i} lambda_b (agglo.generators.bpm's bound of
    the bond table, itself tested against the eigenvalues of bonded spheres in test_bond_timestep)."""
    from agglo.generators import bpm

    text = (DECKS / "bpm_cluster.in").read_text()
    deck = tmp_path / "bpm_dt.in"
    deck.write_text(text[: text.index("thermo_style")] + "fix dt all check/timestep/agglo\nrun 0\n")
    out = run_deck(deck, tmp_path, cluster_vars(bonded_cluster))
    table = parse_table(out.output)
    row = table[table["mechanism"].str.startswith("bonds")].iloc[0]
    parts = pd.read_csv(bonded_cluster / "agg_particles.csv").sort_values("id")
    bonds = pd.read_csv(bonded_cluster / "agg_bonds.csv")
    r = parts["radius"].to_numpy()
    m = 2500.0 * 4 / 3 * math.pi * r**3
    i, j = bonds["id1"].to_numpy() - 1, bonds["id2"].to_numpy() - 1
    nb = len(bonds)
    lam = bpm.bond_eigenvalues(
        m[i], r[i], m[j], r[j], bonds["radius"], bonds["length"], np.full(nb, 4e7), np.full(nb, 0.3)
    )
    w2 = bpm.bond_omega_squared_bound(len(r), np.column_stack([i, j]), lam)
    assert row["limit_s"] == pytest.approx(2 / math.sqrt(w2), rel=1e-3)


def test_dt_above_the_limit_stops_the_run_naming_the_mechanism(tmp_path: Path, agglo_launcher: Path) -> None:
    """Without `error no` a time step above the limiting mechanism's limit stops the run."""
    text = wrap_deck((DECKS / "two_particles.in").read_text()).replace(" error no", "")
    deck = tmp_path / "dt.in"
    deck.write_text(text)
    with pytest.raises(LiggghtsError) as err:
        run_deck(deck, tmp_path, _pair_vars(dt=1e-7))
    assert "above the stability limit of lubrication explicit (contact) (types" in str(err.value)
    # below the limit but above the fraction: a warning, the run goes on
    out = run_deck(deck, tmp_path, _pair_vars(dt=3e-9))
    assert "WARNING: fix check/timestep/agglo: dt = 3e-09 s is" in out.output


def test_error_mode_stops_above_any_stability_limit(
    tmp_path: Path, agglo_launcher: Path, bonded_cluster: Path
) -> None:
    """The smallest row is a resolution row (the Rayleigh time of stiff particles, soft bonds)
    and dt is 10x the bond limit: the run stops naming a stability mechanism (it went through
    before, and died two steps later with lost atoms)."""
    text = (DECKS / "bpm_cluster.in").read_text()
    text = text.replace("youngsModulus peratomtype 1e8 1e8", "youngsModulus peratomtype 1e9 1e9").replace(
        "neighbor ", "hard_particles yes\nneighbor ", 1
    )
    variables = {**cluster_vars(bonded_cluster), "Eb": 1e5}
    probe = tmp_path / "probe.in"
    probe.write_text(text[: text.index("thermo_style")] + "fix dt all check/timestep/agglo error no\nrun 0\n")
    table = parse_table(run_deck(probe, tmp_path / "p", variables).output)
    bond = float(table[table["mechanism"].str.startswith("bonds")].iloc[0]["limit_s"])
    smallest = table.sort_values("limit_s").iloc[0]
    assert smallest["mechanism"].startswith("Rayleigh time (resolution)")
    deck = tmp_path / "strict.in"
    deck.write_text(text[: text.index("thermo_style")] + "fix dt all check/timestep/agglo\nrun 10\n")
    with pytest.raises(LiggghtsError) as err:
        run_deck(deck, tmp_path / "s", {**variables, "dt": 10 * bond})
    msg = str(err.value)
    assert "is above the stability limit of" in msg and "(resolution)" not in msg.split("limit of")[1][:60]
    assert "Lost atoms" not in msg


def test_wrap_deck_runs_up_to_the_checked_run() -> None:
    deck = "units si\nrun 100\nvariable a equal 1\nrun 200 &\n  post no\nprint hi\n"
    text = wrap_deck(deck, run_index=2, fraction=0.3)
    assert text.splitlines() == [
        "units si",
        "run 0",
        "variable a equal 1",
        "fix agglo_dt all check/timestep/agglo fraction 0.3 error no",
        "run 0",
    ]
    with pytest.raises(ValueError, match="has 2 run command"):
        wrap_deck(deck, run_index=3)
    with pytest.raises(ValueError, match="inside an if"):
        wrap_deck('if "1 == 1" then "run 5"\n')


def test_agglo_dt_command(tmp_path: Path, agglo_launcher: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from agglo.cli import main

    args = ["dt", str(DECKS / "two_particles.in")]
    for k, v in _pair_vars().items():
        args += ["--var", k, str(v)]
    assert main(args) == 0
    shown = capsys.readouterr().out
    assert "limiting: lubrication explicit (contact) (types 1-2)" in shown
    assert np.isfinite(float(shown.split("= ")[-1].split()[0]))
