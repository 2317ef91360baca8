"""richefeu/capillary/viscous against closed forms (seed 001 Eqs. 4-11).

Every expected number comes from agglo.capillary, an independent numpy
implementation of the law, or from an exact solution derived from it.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo import capillary as cap
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS, liggghts_error

RHO = 2600.0


def mass(d: float) -> float:
    return RHO * math.pi / 6.0 * d**3


def atoms(table: pd.DataFrame, step: int | None = None) -> tuple[pd.Series, pd.Series]:
    snap = table[table["step"] == (table["step"].max() if step is None else step)]
    return snap[snap["id"] == 1].iloc[0], snap[snap["id"] == 2].iloc[0]


def surface_gap(table: pd.DataFrame, d1: float, d2: float) -> pd.Series:
    wide = table.pivot(index="step", columns="id", values="x")
    return wide[2] - wide[1] - 0.5 * (d1 + d2)


# --------------------------------------------------------------------------
# force law


D1, D2, THETA, VB, GAMMA, C = 1.0e-3, 1.6e-3, 0.3, 2.0e-12, 0.05, 0.9
DRUPT = cap.rupture_distance(VB, THETA)


@pytest.mark.parametrize(
    "gap",
    [-2.0e-6, 0.0, 1.0e-7, 3.0e-6, 2.0e-5, 6.0e-5, DRUPT * (1 - 1e-6), DRUPT * (1 + 1e-6)],
    ids=["overlap", "zero", "1e-7", "3e-6", "2e-5", "6e-5", "below_rupture", "above_rupture"],
)
def test_force_versus_gap_matches_closed_form(two_particles, gap: float) -> None:
    common = dict(gap=gap, d1=D1, d2=D2, theta=THETA, vb=VB, gamma=GAMMA, nsteps=0)
    wet = two_particles(**common)
    dry = two_particles(cohesion=0, **common)
    w1, _ = atoms(wet)
    d1, _ = atoms(dry)
    actual_gap = float(surface_gap(wet, D1, D2).iloc[0])
    expected = -float(cap.capillary_force(actual_gap, D1 / 2, D2 / 2, GAMMA, THETA, VB, C))
    # atom 1 sits at x = 0, left of atom 2: an attractive bridge pulls it to +x
    bridge_force = w1["fx"] - d1["fx"]
    if gap > DRUPT:
        assert bridge_force == 0.0
    else:
        assert expected > 0
        assert bridge_force == pytest.approx(expected, rel=1e-9)


def test_decay_prefactor_property_changes_the_law(two_particles, tmp_path: Path) -> None:
    """capillaryDecayPrefactor (default 0.9) enters lambda."""
    deck = tmp_path / "in.c"
    deck.write_text(
        (DECKS / "two_particles.in")
        .read_text()
        .replace("fix c6 all", "fix c7 all property/global capillaryDecayPrefactor scalar 0.6\nfix c6 all")
    )
    from conftest import TWO_PARTICLE_DEFAULTS

    variables = {
        **TWO_PARTICLE_DEFAULTS,
        "gap": 2e-5,
        "d1": D1,
        "d2": D2,
        "theta": THETA,
        "vb": VB,
        "gamma": GAMMA,
    }
    run_deck(deck, tmp_path / "run", variables, timeout=60)
    table = read_dump(tmp_path / "run" / "dump.txt")
    gap = float(surface_gap(table, D1, D2).iloc[0])
    expected = -float(cap.capillary_force(gap, D1 / 2, D2 / 2, GAMMA, THETA, VB, 0.6))
    assert atoms(table)[0]["fx"] == pytest.approx(expected, rel=1e-9)


# --------------------------------------------------------------------------
# bridge life cycle (the spheres move at constant velocity: fix setforce 0)


def _cycle(
    two_particles, formation: str, gap0: float, vrel: float, n1: int, n2: int, n3: int
) -> pd.DataFrame:
    return two_particles(
        formation=formation,
        gap=gap0,
        frozen=1,
        dt=1e-7,
        every=1,
        v1=-vrel / 2,
        v2=vrel / 2,
        nsteps=n1,
        v1b=vrel / 2,
        v2b=-vrel / 2,
        nsteps2=n2,
        v1c=-vrel / 2,
        v2c=vrel / 2,
        nsteps3=n3,
    )


def _history(table: pd.DataFrame) -> pd.DataFrame:
    one = table[table["id"] == 1].drop_duplicates("step", keep="last").set_index("step")
    out = pd.DataFrame({"active": one["c_br[1]"], "lost": one["c_br[2]"]})
    out["gap"] = surface_gap(table.drop_duplicates(["step", "id"], keep="last"), 1e-3, 1e-3)
    return out


def test_initial_bridge_breaks_on_first_step_beyond_rupture_and_never_reforms(two_particles) -> None:
    vb, theta = 1e-12, 0.0
    drupt = cap.rupture_distance(vb, theta)
    vrel, dt = 5.0, 1e-7
    gap0 = drupt - 40.5 * vrel * dt  # passes d_rupt between steps 40 and 41
    table = _cycle(two_particles, "initial", gap0, vrel, 80, 300, 0)
    h = _history(table)
    beyond = h[h["gap"] > drupt]
    first = int(beyond.index.min())
    assert first == 41
    assert (h.loc[: first - 1, "active"] == 1).all()
    assert (h.loc[first:, "active"] == 0).all(), "a broken bridge must never re-form under `initial`"
    assert (h.loc[first:, "lost"] == 1).all() and (h.loc[: first - 1, "lost"] == 0).all()
    assert h["gap"].min() < 0, "the spheres were brought back into contact"


def test_contact_bridge_forms_on_touching_and_breaks_beyond_rupture(two_particles) -> None:
    drupt = cap.rupture_distance(1e-12, 0.0)
    vrel = 5.0
    # start apart (no bridge), come into contact, separate again beyond d_rupt
    table = _cycle(two_particles, "contact", 2.0e-5, -vrel, 100, 400, 0)
    h = _history(table)
    touching = h[h["gap"] <= 0]
    assert not touching.empty
    first_touch = int(touching.index.min())
    assert (h.loc[: first_touch - 1, "active"] == 0).all(), "no bridge before the first contact"
    after = h.loc[first_touch:]
    assert after["active"].iloc[0] == 1
    apart = after[after["gap"] > drupt]
    assert not apart.empty
    rupture = int(apart.index.min())
    assert (h.loc[first_touch : rupture - 1, "active"] == 1).all()
    assert (h.loc[rupture:, "active"] == 0).all() and (h.loc[rupture:, "lost"] == 1).all()


def test_contact_bridge_reforms_after_rupture(two_particles) -> None:
    drupt = cap.rupture_distance(1e-12, 0.0)
    vrel = 5.0
    # touching -> apart beyond rupture -> back into contact
    table = _cycle(two_particles, "contact", -1.2e-6, vrel, 300, 400, 0)
    h = _history(table)
    rupture = int(h[h["gap"] > drupt].index.min())
    back = h.loc[rupture:]
    retouch = int(back[back["gap"] <= 0].index.min())
    assert (h.loc[rupture : retouch - 1, "active"] == 0).all()
    assert h.loc[retouch, "active"] == 1
    assert h.loc[retouch, "lost"] == 1


# --------------------------------------------------------------------------
# lubrication alone (gamma_s = 0)

D, ETA, DELTA0 = 1.0e-3, 1.0, 1.0e-8
MEFF = mass(D) / 2
DT_LIMIT = cap.explicit_lubrication_dt_limit(MEFF, D / 2, D / 2, ETA, DELTA0)


def _approach(
    two_particles, lubrication: str, gap0: float, vrel: float, dt: float, nsteps: int
) -> pd.DataFrame:
    vb = cap.bridge_volume_from_rupture(1.2 * gap0, 0.0)  # the bridge spans the whole approach
    table = two_particles(
        gamma=0.0,
        eta=ETA,
        delta0=DELTA0,
        vb=vb,
        lubrication=lubrication,
        gap=gap0,
        v1=vrel / 2,
        v2=-vrel / 2,
        dt=dt,
        nsteps=nsteps,
        every=1,
        check=True,
    )
    return table


def _half_step_velocity(table: pd.DataFrame, dt: float) -> pd.DataFrame:
    """Closing speed v_{n+1/2} = (gap_n - gap_{n+1})/dt from the positions."""
    gap = surface_gap(table, D, D)
    v = (gap.shift(0) - gap.shift(-1)) / dt
    return pd.DataFrame({"gap": gap, "gap_next": gap.shift(-1), "v": v}).dropna()


def test_lubrication_explicit_matches_closed_form_at_small_dt(two_particles) -> None:
    dt = DT_LIMIT / 100
    gap0 = 1000 * DELTA0
    vrel = 2 * 1.5 * math.pi * (D / 2) ** 2 * ETA / MEFF * math.log(1001)  # about half is lost
    table = _approach(two_particles, "explicit", gap0, vrel, dt, 6000)
    h = _half_step_velocity(table, dt)
    h = h[h["gap_next"] > 0]
    assert len(h) > 1000
    ref = h.iloc[0]
    mid = 0.5 * (h["gap"] + h["gap_next"])
    expected = cap.lubrication_approach_velocity(
        mid, ref["v"], 0.5 * (ref["gap"] + ref["gap_next"]), D / 2, D / 2, ETA, DELTA0, MEFF
    )
    assert h["v"].iloc[-1] < 0.7 * ref["v"], "the lubrication force must have slowed the pair"
    rel = np.abs(h["v"] - expected) / ref["v"]
    assert rel.max() < 1e-3


def test_lubrication_stable_bounded_far_beyond_explicit_limit(two_particles) -> None:
    dt = 10 * DT_LIMIT
    # from 0.8 d (the bridge, 1.2 gap0, stays below the particles' diameter: the model's bound)
    gap0 = 0.8e5 * DELTA0
    cprime_over_m = 1.5 * math.pi * (D / 2) ** 2 * ETA / MEFF
    vrel = 2 * cprime_over_m * math.log(0.8e5)
    nsteps = 700
    stable = _approach(two_particles, "stable", gap0, vrel, dt, nsteps)
    h = _half_step_velocity(stable, dt)
    approach = h[h["gap_next"] > 0].iloc[1:]  # the first step has no previous gap
    assert len(approach) > 100
    # the impulse of step n covers the displacement up to gap_n and sets
    # v_{n+1/2}: compare v_{n+1/2} with the closed form at gap_n
    ref = approach.iloc[0]
    expected = cap.lubrication_approach_velocity(
        approach["gap"], ref["v"], ref["gap"], D / 2, D / 2, ETA, DELTA0, MEFF
    )
    assert np.max(np.abs(approach["v"] - expected) / ref["v"]) < 0.01
    # bounded: dissipative forces only, the kinetic energy never exceeds its start
    v1 = stable[stable["id"] == 1]["vx"].to_numpy()
    assert np.all(np.isfinite(v1)) and np.max(np.abs(v1)) <= vrel / 2 * (1 + 1e-9)

    explicit = _approach(two_particles, "explicit", gap0, vrel, dt, nsteps)
    v1e = explicit[explicit["id"] == 1]["vx"].to_numpy()
    # the explicit force at the same step overshoots once the gap is small:
    # the speed grows without bound (or the atoms leave the box)
    assert (not np.all(np.isfinite(v1e))) or np.max(np.abs(v1e)) > 10 * vrel or len(v1e) < len(v1)


R1_UNEQUAL, R2_UNEQUAL = 0.4e-3, 0.7e-3  # unequal radii and masses


@pytest.mark.parametrize(
    "formation, gap0_over_delta0, dt_over_limit",
    [
        ("initial", 50.0, 0.3),
        ("initial", 50.0, 3.0),
        ("initial", 5.0, 3.0),
        ("initial", 50.0, 30.0),
        ("contact", 0.5, 0.3),
        ("contact", 0.5, 3.0),
    ],
)
def test_lubrication_stable_is_the_exact_approach_at_any_dt(
    two_particles, formation: str, gap0_over_delta0: float, dt_over_limit: float
) -> None:
    """Unequal spheres (R 0.4 and 0.7 mm) under lubrication alone, stable scheme: the speed of
    every step (from the positions, the half-step speed) is the closed-form speed at the gap
    the step starts from (``v(d) = v_f - (c'/m*)(phi(d_f) - phi(d))``, regularised law below
    contact), and the pair comes to rest at the closed-form rest gap to 1e-6 delta0, at 0.3x
    to 30x the explicit limit 2 m*/c.  An `initial` bridge from the release state (gap0,
    v0); under `contact` from the bridge's first pass (it forms at contact and the pair goes
    on into overlap, Hertz made negligible)."""
    d1, d2 = 2 * R1_UNEQUAL, 2 * R2_UNEQUAL
    m1, m2 = mass(d1), mass(d2)
    meff = m1 * m2 / (m1 + m2)
    dt = dt_over_limit * cap.explicit_lubrication_dt_limit(meff, R1_UNEQUAL, R2_UNEQUAL, ETA, DELTA0)
    a = cap.lubrication_prefactor(R1_UNEQUAL, R2_UNEQUAL, ETA) / meff
    gap0 = gap0_over_delta0 * DELTA0
    if formation == "initial":
        # rest at about 0.5 delta0
        vrel = a * math.log((gap0 + DELTA0) / (1.5 * DELTA0))
        vb = cap.bridge_volume_from_rupture(1.2 * gap0, 0.0)
    else:
        # into overlap: rest at about -2 delta0 after contact
        vrel = 2.0 * a
        vb = 1e-12
    table = two_particles(
        gamma=0.0,
        eta=ETA,
        delta0=DELTA0,
        vb=vb,
        d1=d1,
        d2=d2,
        youngs=1e-12,  # Hertz and its damping below 1e-12 of the lubrication at these overlaps
        lubrication="stable",
        formation=formation,
        gap=gap0,
        v1=vrel * m2 / (m1 + m2),
        v2=-vrel * m1 / (m1 + m2),
        dt=dt,
        nsteps=300,
        every=1,
    )
    gap = surface_gap(table, d1, d2)
    bridged = table[table["id"] == 1].set_index("step")["c_br[1]"]
    speed = (gap - gap.shift(-1)) / dt  # speed of the step after each pass
    first = int(bridged[bridged > 0].index.min())
    if formation == "contact":
        assert gap.loc[first] <= 0 < gap.loc[first - 1], "the bridge forms at contact"
    if formation == "contact":
        # the bridge's first pass: the pair arrives at gap_f with the speed it had before any
        # lubrication
        start = first
        gap_f, v_f = float(gap.loc[start]), float(speed.loc[start - 1])
        assert v_f == pytest.approx(vrel, rel=1e-9), "no lubrication before the bridge"
    else:
        # an `initial` bridge acts from the release: the rest gap and every step's speed follow
        # from the release state (gap0, vrel); the first step moves at the release speed, or
        # lands on the rest gap where that speed would pass it
        assert first == 0
        start, gap_f, v_f = 0, float(gap.loc[0]), vrel
        assert gap_f == pytest.approx(gap0, rel=1e-9)
        assert float(speed.loc[0]) <= vrel * (1 + 1e-9)
    after = pd.DataFrame({"gap": gap, "v": speed}).loc[start:].dropna()
    rest = cap.lubrication_rest_gap(v_f, gap_f, R1_UNEQUAL, R2_UNEQUAL, ETA, DELTA0, meff)
    moving = after[after["v"].abs() > 1e-6 * vrel]
    expected = cap.lubrication_approach_velocity(
        moving["gap"], v_f, gap_f, R1_UNEQUAL, R2_UNEQUAL, ETA, DELTA0, meff
    )
    # every step on the closed-form curve but the one that lands on the rest gap
    off = np.abs(moving["v"] - expected) / vrel
    assert (off > 1e-7).sum() <= 1, off[off > 1e-7]
    assert (after["v"] >= -1e-9 * vrel).all(), "never reverses"
    assert float(gap.iloc[-1]) == pytest.approx(rest, rel=0, abs=1e-6 * DELTA0)
    if formation == "contact":
        assert rest < 0  # into overlap, on the regularised law


def test_lubrication_stable_timing_is_first_order(two_particles) -> None:
    """The stable scheme's positions against the closed-form g(t) of an `initial` bridge
    (unequal spheres, lubrication alone, from 50 delta0 to rest near 0.5 delta0): the largest
    error of g(t_n) over the approach falls in proportion to dt from 6x to 0.3x the explicit
    limit (first order: a step moves at the speed of the gap it starts from; measured 6.4,
    3.1, 2.2, 0.81, 0.40 delta0), and every run rests at the closed-form gap to 1e-3 delta0."""
    from scipy.integrate import solve_ivp

    d1, d2 = 2 * R1_UNEQUAL, 2 * R2_UNEQUAL
    m1, m2 = mass(d1), mass(d2)
    meff = m1 * m2 / (m1 + m2)
    limit = cap.explicit_lubrication_dt_limit(meff, R1_UNEQUAL, R2_UNEQUAL, ETA, DELTA0)
    a = cap.lubrication_prefactor(R1_UNEQUAL, R2_UNEQUAL, ETA) / meff
    gap0 = 50 * DELTA0
    vrel = a * math.log((gap0 + DELTA0) / (1.5 * DELTA0))
    rest = cap.lubrication_rest_gap(vrel, gap0, R1_UNEQUAL, R2_UNEQUAL, ETA, DELTA0, meff)

    def rate(_t: float, g: np.ndarray) -> list[float]:
        v = cap.lubrication_approach_velocity(g[0], vrel, gap0, R1_UNEQUAL, R2_UNEQUAL, ETA, DELTA0, meff)
        return [-max(float(v), 0.0)]

    errors = {}
    for ratio in (6.0, 3.0, 1.5, 0.6, 0.3):
        dt = ratio * limit
        n = int(60 * limit / dt) + 2
        table = two_particles(
            gamma=0.0,
            eta=ETA,
            delta0=DELTA0,
            vb=cap.bridge_volume_from_rupture(1.2 * gap0, 0.0),
            d1=d1,
            d2=d2,
            youngs=1e-12,
            lubrication="stable",
            formation="initial",
            gap=gap0,
            v1=vrel * m2 / (m1 + m2),
            v2=-vrel * m1 / (m1 + m2),
            dt=dt,
            nsteps=n,
            every=1,
        )
        gap = surface_gap(table, d1, d2)
        t = gap.index.to_numpy() * dt
        exact = solve_ivp(rate, (0, t.max()), [gap0], t_eval=t, rtol=1e-12, atol=1e-6 * DELTA0).y[0]
        errors[ratio] = float(np.max(np.abs(gap.to_numpy() - exact)))
        assert float(gap.iloc[-1]) == pytest.approx(rest, abs=1e-3 * DELTA0)
    ratios = np.array(sorted(errors))
    slope = np.polyfit(np.log(ratios), np.log([errors[r] for r in ratios]), 1)[0]
    assert 0.8 < slope < 1.2, errors


# --------------------------------------------------------------------------
# energy: capillary work from contact to rupture


def test_capillary_work_from_contact_to_rupture(two_particles) -> None:
    gamma, theta, vb = 0.072, 0.25, 1e-12
    drupt = cap.rupture_distance(vb, theta)
    gap0 = 1e-12
    vrel, dt = 0.5, 1e-8
    nsteps = int(1.3 * drupt / vrel / dt)
    table = two_particles(
        gamma=gamma,
        theta=theta,
        vb=vb,
        gap=gap0,
        v1=-vrel / 2,
        v2=vrel / 2,
        dt=dt,
        nsteps=nsteps,
        every=nsteps,
    )
    a, b = atoms(table)
    m = mass(1e-3)
    ke0 = 0.5 * m * 2 * (vrel / 2) ** 2
    ke1 = 0.5 * m * (a["vx"] ** 2 + b["vx"] ** 2)
    lam = float(cap.decay_length(5e-4, 5e-4, vb))
    kappa_r = 2 * math.pi * gamma * math.cos(theta) * 5e-4
    work = kappa_r * lam * (math.exp(-gap0 / lam) - math.exp(-drupt / lam))
    assert work == pytest.approx(cap.capillary_work(5e-4, 5e-4, gamma, theta, vb), rel=1e-6)
    assert float(surface_gap(table, 1e-3, 1e-3).iloc[-1]) > drupt
    assert ke0 - ke1 == pytest.approx(work, rel=1e-4)
    # momentum is conserved by the pair force
    assert abs(a["vx"] + b["vx"]) < 1e-12 * vrel


# --------------------------------------------------------------------------
# wet / dry


def test_dry_wet_pair_is_exactly_the_plain_contact(two_particles) -> None:
    common = dict(gap=2e-6, v1=0.05, v2=-0.05, nsteps=600, every=10, eta=0.5)
    wet_dry = two_particles(type2=2, wet2=0, **common)
    plain = two_particles(type2=2, wet2=0, cohesion=0, **common)
    assert (wet_dry["fx"].abs() > 0).any(), "the spheres collide"
    cols = ["x", "vx", "fx"]
    pd.testing.assert_frame_equal(wet_dry[cols], plain[cols], check_exact=True)
    assert (wet_dry["c_br[1]"] == 0).all()


def test_bridges_only_between_wet_types(two_particles) -> None:
    table = two_particles(type2=2, wet2=1, gap=1e-5, nsteps=3)
    assert (table[table["step"] > 0]["c_br[1]"] == 1).all()
    table = two_particles(type2=2, wet2=0, gap=1e-5, nsteps=3)
    assert (table["c_br[1]"] == 0).all() and (table["fx"] == 0).all()


# --------------------------------------------------------------------------
# MPI and restart


CLUSTER = {"gamma": 0.072, "eta": 0.01, "lubrication": "stable", "formation": "initial", "write_restart": 0}


def _last(path: Path) -> pd.DataFrame:
    table = read_dump(path)
    return table[table["step"] == table["step"].max()].set_index("id").sort_index()


def _bridge_series(output: str) -> list[tuple[int, ...]]:
    rows = []
    for line in output.splitlines():
        words = line.split()
        if len(words) == 4 and all(w.replace(".", "").isdigit() for w in words):
            rows.append(tuple(int(float(w)) for w in words))
    return rows


@pytest.mark.parametrize("lubrication", ["explicit", "stable"])
def test_bridge_counts_conserve_the_initial_bridges_and_do_not_depend_on_the_dump_steps(
    tmp_path: Path, agglo_launcher: Path, lubrication: str
) -> None:
    """The expanding cluster under `initial`: its 4x4x4 lattice (spacing 1.02 d, d_rupt 0.11
    d) starts with 3 x 4 x 4 x 3 = 144 bridges between nearest neighbours and forms none
    after, so at every thermo step (active + ruptured) / 2 = 144 (each count is per atom).
    `explicit` counts only at the steps its outputs announce: a run that dumps every step
    (every step counted) and one that dumps every 500 give the same thermo lines."""
    thermo = {}
    for every in (1, 500):
        out = run_deck(
            DECKS / "wet_cluster.in",
            tmp_path / f"every{every}",
            {**CLUSTER, "lubrication": lubrication, "nsteps": 3000, "dumpevery": every, "out": "d.txt"},
            timeout=120,
        )
        thermo[every] = _bridge_series(out.output)
    series = thermo[500]
    assert len(series) == 61 and series[-1][0] == 3000
    for step, _atoms, active, lost in series:
        assert (active + lost) / 2 == 144, step
    assert series[0][3] == 0 and series[-1][3] > 0, "bridges rupture during the run"
    assert thermo[1] == series


def test_mpi_two_ranks_equal_serial(tmp_path: Path, agglo_launcher: Path, mpi: None) -> None:
    results = {}
    for n in (1, 2):
        out = run_deck(
            DECKS / "wet_cluster.in",
            tmp_path / f"np{n}",
            {**CLUSTER, "nsteps": 3000, "dumpevery": 3000, "out": "d.txt"},
            nprocs=n,
            timeout=120,
        )
        results[n] = (_bridge_series(out.output), _last(tmp_path / f"np{n}" / "d.txt"))
    series1, series2 = results[1][0], results[2][0]
    assert series1 == series2
    assert series1[-1][3] > 0, "some bridges ruptured in the run"
    a, b = results[1][1], results[2][1]
    for col in ("x", "y", "z"):
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-13)
    for col in ("vx", "vy", "vz"):
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-9)
    assert (a["c_br[2]"] == b["c_br[2]"]).all()


def test_restart_continues_with_the_same_bridges(tmp_path: Path, agglo_launcher: Path) -> None:
    full = run_deck(
        DECKS / "wet_cluster.in",
        tmp_path / "full",
        {**CLUSTER, "nsteps": 3000, "dumpevery": 1000, "out": "d.txt"},
        timeout=120,
    )
    first = run_deck(
        DECKS / "wet_cluster.in",
        tmp_path / "part",
        {**CLUSTER, "nsteps": 2000, "dumpevery": 1000, "out": "d.txt", "write_restart": 1},
        timeout=120,
    )
    second = run_deck(
        DECKS / "wet_cluster_restart.in",
        tmp_path / "part",
        {**CLUSTER, "restart_in": "cluster.restart", "nsteps": 1000, "dumpevery": 1000, "out": "e.txt"},
        timeout=120,
    )
    s_full = [r for r in _bridge_series(full.output) if r[0] > 2000]
    s_rest = [r for r in _bridge_series(second.output) if r[0] > 2000]
    assert s_full and s_full == s_rest, "same bridges, same rupture steps after the restart"
    lost_before = [r for r in _bridge_series(first.output) if r[0] == 2000][-1][3]
    assert s_full[-1][3] > lost_before, "ruptures happen after the restart point"
    a, b = _last(tmp_path / "full" / "d.txt"), _last(tmp_path / "part" / "e.txt")
    assert (a["c_br[2]"] == b["c_br[2]"]).all() and (a["c_br[1]"] == b["c_br[1]"]).all()
    # the continuation is the uninterrupted run to round-off (docs/restart.md)
    for col in ("x", "y", "z"):
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-15)
    for col in ("vx", "vy", "vz"):
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-12 * float(np.abs(a[col]).max()))


# --------------------------------------------------------------------------
# bad parameters


@pytest.mark.parametrize(
    "override, words",
    [
        ({"gamma": -0.1}, ["surfaceTension", "-0.1", "in [0, 1e3]"]),
        ({"theta": 1.6}, ["bridgeContactAngle", "1.6", "[0, pi/2)"]),
        ({"theta": -0.1}, ["bridgeContactAngle", "-0.1"]),
        ({"theta": 30}, ["bridgeContactAngle", "30", "radians, not degrees"]),
        ({"vb": 0.0}, ["bridgeVolume", "0", "> 0"]),
        ({"vb": -1e-12}, ["bridgeVolume", "-1e-12"]),
        ({"eta": -1.0}, ["fluidViscosity", "-1", ">= 0"]),
        ({"delta0": 0.0}, ["lubricationRoughness", "0", "> 0"]),
        ({"wet2": 2}, ["wetTypes", "2", "type 2", "0 = dry or 1 = wet"]),
    ],
)
def test_bad_parameter_is_reported(two_particles, override: dict, words: list[str]) -> None:
    two_particles(check=False, **override)
    message = liggghts_error(two_particles.last)
    for word in words:
        assert word in message, message


def _deck_error(tmp_path: Path, old: str, new: str) -> str:
    from conftest import TWO_PARTICLE_DEFAULTS

    text = (DECKS / "two_particles.in").read_text()
    assert old in text
    deck = tmp_path / "in.bad"
    deck.write_text(text.replace(old, new))
    return liggghts_error(run_deck(deck, tmp_path / "run", TWO_PARTICLE_DEFAULTS, check=False, timeout=60))


def test_bad_decay_prefactor(tmp_path: Path, agglo_launcher: Path) -> None:
    message = _deck_error(
        tmp_path, "fix c6 all", "fix c7 all property/global capillaryDecayPrefactor scalar 0\nfix c6 all"
    )
    assert "capillaryDecayPrefactor" in message and "= 0" in message and "> 0" in message


def test_wet_types_of_wrong_length(tmp_path: Path, agglo_launcher: Path) -> None:
    message = _deck_error(tmp_path, "wetTypes peratomtype 1 ${wet2}", "wetTypes peratomtype 1")
    assert "wetTypes" in message and "1 values" in message and "2 atom types" in message


@pytest.mark.parametrize(
    "prop",
    [
        "surfaceTension",
        "bridgeContactAngle",
        "bridgeVolume",
        "fluidViscosity",
        "lubricationRoughness",
        "wetTypes",
    ],
)
def test_missing_property(tmp_path: Path, agglo_launcher: Path, prop: str) -> None:
    text = (DECKS / "two_particles.in").read_text()
    line = next(l for l in text.splitlines() if f"property/global {prop} " in l)
    message = _deck_error(tmp_path, line, "")
    assert prop in message and "no such fix is defined" in message


def test_pair_gran_local_reports_bridge_force_and_branch_vector(tmp_path: Path, agglo_launcher: Path) -> None:
    """Per-pair output for seed 003 Eq. 11: a bridge beyond touching is listed."""
    from conftest import TWO_PARTICLE_DEFAULTS

    text = (
        (DECKS / "two_particles.in")
        .read_text()
        .replace(
            "run             ${nsteps}\n",
            "compute pgl all pair/gran/local pos id force\n"
            "dump pl all local 1 pairs.txt c_pgl[1] c_pgl[4] c_pgl[7] c_pgl[8] c_pgl[10]\n"
            'dump_modify pl format "%.17g %.17g %g %g %.17g"\n'
            "run             ${nsteps}\n",
            1,
        )
    )
    deck = tmp_path / "in.pgl"
    deck.write_text(text)
    variables = {
        **TWO_PARTICLE_DEFAULTS,
        "gap": 3e-5,
        "d1": D1,
        "d2": D2,
        "theta": THETA,
        "vb": VB,
        "gamma": GAMMA,
    }
    run_deck(deck, tmp_path / "run", variables, timeout=60)
    lines = (tmp_path / "run" / "pairs.txt").read_text().splitlines()
    entry = lines[lines.index(next(l for l in lines if l.startswith("ITEM: ENTRIES"))) + 1].split()
    x1, x2, fx = float(entry[0]), float(entry[1]), float(entry[4])
    gap = x2 - x1 - 0.5 * (D1 + D2)
    assert gap == pytest.approx(3e-5, rel=1e-9)
    expected = -float(cap.capillary_force(gap, D1 / 2, D2 / 2, GAMMA, THETA, VB))
    assert fx == pytest.approx(expected, rel=1e-9)


def test_stiff_lubrication_in_a_packing_stable_bounded_explicit_not(
    tmp_path: Path, agglo_launcher: Path
) -> None:
    """Stress test: eta = 500 Pa s, delta0 = 4e-7 m, dt = 2e-7 s in a bridged cluster.

    At the lattice gaps (2e-5 m) ``2 m*/c = 5e-8 s < dt``: the explicit force is unstable; the
    stable scheme (impulses bounded with the bridge counts) keeps every
    particle's speed below its start.
    """
    speeds = {}
    for scheme in ("stable", "explicit"):
        out = run_deck(
            DECKS / "wet_cluster.in",
            tmp_path / scheme,
            {
                **CLUSTER,
                "eta": 500.0,
                "lubrication": scheme,
                "nsteps": 1500,
                "dumpevery": 100,
                "out": "d.txt",
            },
            timeout=120,
            check=False,
        )
        table = read_dump(tmp_path / scheme / "d.txt")
        speed = np.sqrt(table["vx"] ** 2 + table["vy"] ** 2 + table["vz"] ** 2)
        start = speed[table["step"] == 0].max()
        speeds[scheme] = (start, speed.max(), out)
    start, top, out = speeds["stable"]
    assert out.returncode == 0 and "Lost atoms" not in out.output
    assert np.isfinite(top) and top <= 1.01 * start
    start, top, out = speeds["explicit"]
    assert (not np.isfinite(top)) or top > 10 * start or out.returncode != 0


def test_erosion_counter_counts_the_last_bridge_only(tmp_path: Path, agglo_launcher: Path) -> None:
    """A wet particle is eroded once it has lost its last bridge, and only then."""
    from agglo.observables.erosion import eroded

    run_deck(
        DECKS / "three_particles.in",
        tmp_path,
        {"v": 5.0, "nsteps1": 400, "nsteps2": 400, "out": "d.txt"},
        timeout=60,
    )
    table = read_dump(tmp_path / "d.txt")
    flags = table.pivot(index="step", columns="id", values="v_er")
    # the Python definition (analysis) agrees with the deck's (erosion.in) everywhere
    assert (eroded(table["c_br[1]"], table["c_br[2]"]).astype(float) == table["v_er"]).all()
    start = flags.loc[0]
    assert (start == 0).all()
    phase1 = flags.loc[10:400]
    broken3 = phase1[phase1[3] == 1].index.min()
    assert broken3 is not None and broken3 < 400, "3 loses its only bridge"
    assert (phase1[[1, 2]] == 0).all().all(), "2 still holds its bridge to 1, so neither 1 nor 2 is eroded"
    phase2 = flags.loc[410:]
    both = phase2[(phase2[1] == 1) & (phase2[2] == 1)].index.min()
    assert both is not None
    assert (flags.loc[410 : both - 10, [1, 2]] == 0).all().all()
    assert (flags.loc[both:, [1, 2, 3]] == 1).all().all()


@pytest.mark.parametrize("gamma", [5.0, 50.0])
def test_strong_cohesion_stays_bounded(tmp_path: Path, agglo_launcher: Path, gamma: float) -> None:
    """Stress test: surface tension 70x and 700x water's in the bridged cluster.

    The capillary force (up to 0.16 N per bridge) pulls the cluster together
    and turns bridge energy into motion; the run stays bounded: no atom lost,
    and no particle faster than if all the capillary work the 144 bridges can
    do (closing the gap, plus a generous 0.1 d of overlap) went into it.
    """
    out = run_deck(
        DECKS / "wet_cluster.in",
        tmp_path,
        {**CLUSTER, "gamma": gamma, "nsteps": 3000, "dumpevery": 100, "out": "d.txt"},
        timeout=120,
    )
    assert "Lost atoms" not in out.output
    table = read_dump(tmp_path / "d.txt")
    speed = np.sqrt(table["vx"] ** 2 + table["vy"] ** 2 + table["vz"] ** 2)
    assert np.all(np.isfinite(speed))
    m = mass(1e-3)
    start = table[table["step"] == 0]
    # every sphere at the wet mass (the two dry ones are heavier: a tighter bound)
    ke0 = 0.5 * m * float((speed[table["step"] == 0] ** 2).sum())
    kappa_r = 2 * math.pi * gamma * 5e-4
    lam = float(cap.decay_length(5e-4, 5e-4, 1e-12))
    work = 144 * kappa_r * (lam + 1e-4)
    assert len(start) == 65
    assert speed.max() <= math.sqrt(2 * (ke0 + work) / m)
    # strong bridges hold: nothing is lost once the cluster has closed up
    wet = table[table["id"] <= 64]
    assert wet[wet["step"] == wet["step"].max()]["c_br[2]"].sum() <= 4
