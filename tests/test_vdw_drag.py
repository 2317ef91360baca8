"""Seed 000 models in LIGGGHTS: cohesion hamaker and fix stokes/flow.

Expected numbers: the two-sphere Hamaker closed form
F = A R1 R2 / (6 (R1 + R2) max(d, h0)^2), and the exact solutions of
m dv/dt = k pi eta R (u - v), I dw/dt = 8 pi eta R^3 (Omega - w).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS, liggghts_error

RHO = 2650.0
A, H0, HC = 1.0e-20, 4.0e-10, 4.8e-9
D1, D2 = 2.0e-6, 3.4e-6


def hamaker_force(gap: float, r1: float, r2: float, a: float = A, h0: float = H0, hc: float = HC) -> float:
    if gap > hc:
        return 0.0
    h = max(gap, h0)
    return a * r1 * r2 / (6.0 * (r1 + r2) * h * h)


def vdw_pair(tmp: Path, name: str, check: bool = True, **overrides: object):
    variables = {
        "gap": 1e-9,
        "d1": D1,
        "d2": D2,
        "type2": 1,
        "cohesion": 1,
        "A": A,
        "h0": H0,
        "hc": HC,
        "pairform": 0,
        "Aoff": 0.0,
        "out": "d.txt",
        **overrides,
    }
    work = tmp / name
    result = run_deck(DECKS / "vdw_pair.in", work, variables, timeout=60, check=check)
    if not check:
        return result
    table = read_dump(work / "d.txt")
    a1 = table[table["id"] == 1].iloc[0]
    a2 = table[table["id"] == 2].iloc[0]
    return a1, a2, result


# ---------------------------------------------------------------- hamaker


@pytest.mark.parametrize(
    "gap",
    [-3.0e-9, 0.0, 2.0e-10, 4.0e-10, 1.0e-9, 3.0e-9, HC * (1 - 1e-6), HC * (1 + 1e-6), 2.0e-8],
    ids=["overlap", "touch", "below_h0", "h0", "1nm", "3nm", "below_hc", "above_hc", "far"],
)
def test_vdw_force_matches_closed_form_unequal_radii(tmp_path: Path, gap: float) -> None:
    a1, a2, _ = vdw_pair(tmp_path, "vdw", gap=gap)
    d1, _, _ = vdw_pair(tmp_path, "dry", gap=gap, cohesion=0)
    actual_gap = float(a2["x"] - a1["x"]) - 0.5 * (D1 + D2)
    expected = hamaker_force(actual_gap, D1 / 2, D2 / 2)
    vdw = a1["fx"] - d1["fx"]  # atom 1 is pulled towards +x
    if actual_gap > HC:
        assert vdw == 0.0
    else:
        assert expected > 0
        assert vdw == pytest.approx(expected, rel=1e-9)
    # Newton's third law
    assert a1["fx"] == pytest.approx(-a2["fx"], rel=1e-12)


def test_vdw_force_is_fmax_while_touching(tmp_path: Path) -> None:
    fmax = A * (D1 / 2) * (D2 / 2) / (6 * (D1 / 2 + D2 / 2) * H0**2)
    for gap in (-1e-8, -1e-10, 1e-10):
        a1, _, _ = vdw_pair(tmp_path, f"t{gap}", gap=gap)
        d1, _, _ = vdw_pair(tmp_path, f"d{gap}", gap=gap, cohesion=0)
        assert a1["fx"] - d1["fx"] == pytest.approx(fmax, rel=1e-9)


def test_vdw_per_type_pair_constant(tmp_path: Path) -> None:
    # types 1-2 attract with A, 2-2 would not: the pair (1, 2) feels A
    a1, _, _ = vdw_pair(tmp_path, "tp", gap=1e-9, type2=2, pairform=1, Aoff=0.0)
    d1, _, _ = vdw_pair(tmp_path, "tpdry", gap=1e-9, type2=2, cohesion=0)
    assert a1["fx"] - d1["fx"] == pytest.approx(hamaker_force(1e-9, D1 / 2, D2 / 2), rel=1e-6)
    # A = 0 for every pair: no attraction at all
    z1, _, res = vdw_pair(tmp_path, "zero", gap=1e-9, type2=2, pairform=1, A=0.0, Aoff=0.0)
    assert z1["fx"] == 0.0
    assert "hamakerConstant is 0 for every pair" in res.output


def test_vdw_truncation_reported_and_warned(tmp_path: Path) -> None:
    _, _, res = vdw_pair(tmp_path, "ok", gap=1e-9)
    assert f"truncation F(h_c)/F_max = {(H0 / HC) ** 2:.3g}" in res.output
    assert "cut off at" not in res.output
    _, _, res = vdw_pair(tmp_path, "short", gap=1e-9, hc=5 * H0)
    assert "truncation F(h_c)/F_max = 0.04" in res.output
    assert "WARNING" in res.output and "vdwCutoffSeparation to >= 10 h0" in res.output


@pytest.mark.parametrize(
    "overrides, words",
    [
        ({"A": -1e-20}, ["hamakerConstant = -1e-20", "must be in (0, 1e-16] J"]),
        ({"A": 0.0}, ["hamakerConstant = 0", "must be in (0, 1e-16] J"]),
        ({"h0": 0.0}, ["vdwMinSeparation = 0", "> 0"]),
        ({"hc": 3e-10}, ["vdwCutoffSeparation = 3e-10", "must be > vdwMinSeparation"]),
        (
            {"pairform": 1, "type2": 2, "Aoff": -1e-21},
            ["hamakerConstant = -1e-21 for atom types 2 2", "in [0, 1e-16] J"],
        ),
    ],
    ids=["A<0", "A=0", "h0=0", "hc<h0", "pair<0"],
)
def test_vdw_bad_input_names_the_parameter(tmp_path: Path, overrides: dict, words: list[str]) -> None:
    res = vdw_pair(tmp_path, "bad", check=False, **overrides)
    message = liggghts_error(res)
    for w in words:
        assert w in message, message


# ---------------------------------------------------------------- stokes/flow


D = 1.0e-4
MASS = RHO * math.pi / 6.0 * D**3
ETA = 1.0e-3
TAU = MASS / (6.0 * math.pi * ETA * D / 2)
TAU_R = 0.4 * MASS * (D / 2) ** 2 / (8.0 * math.pi * ETA * (D / 2) ** 3)


def stokes_vars(integrate: str, dt: float, nsteps: int) -> dict[str, object]:
    """Variables of tests/decks/stokes_particles.in: two spheres in a fixed box, gdot = 100/s."""
    return {
        "d": D,
        "eta": ETA,
        "gdot": 100.0,
        "k": 6,
        "integrate": integrate,
        "nve": int(integrate == "explicit"),
        "torque": "yes",
        "dt": dt,
        "nsteps": nsteps,
        "every": 1,
        "out": "s.txt",
        "L": 0.01,
        "le": 0,
        "y0": 0.0,
        "xa": 0.005,
        "ya": 0.003,
        "vxa": 0.0,
        "vya": 0.0,
        "wza": 0.0,
        "xb": 0.004,
        "yb": 0.007,
        "vxb": 0.0,
        "vyb": 0.0,
        "dim": 3,
        "fz": 0.0,
    }


def stokes_run(
    tmp: Path,
    name: str,
    integrate: str,
    dt: float,
    nsteps: int,
    nprocs: int = 1,
    check: bool = True,
    **overrides: object,
):
    variables = {**stokes_vars(integrate, dt, nsteps), **overrides}
    work = tmp / name
    result = run_deck(DECKS / "stokes_particles.in", work, variables, nprocs=nprocs, timeout=120, check=check)
    if not check:
        return result
    return read_dump(work / "s.txt")


def atom(table: pd.DataFrame, k: int) -> pd.DataFrame:
    return table[table["id"] == k].sort_values("step")


@pytest.mark.parametrize(
    "integrate, dt, nsteps, every",
    [("explicit", 1e-4 * TAU, 40000, 2000), ("exact", 10 * TAU, 6, 1), ("exact", 37 * TAU, 3, 1)],
    ids=["explicit_small_dt", "exact_dt_10tau", "exact_dt_37tau"],
)
def test_free_sphere_relaxes_to_local_flow(
    tmp_path: Path, integrate: str, dt: float, nsteps: int, every: int
) -> None:
    gdot, v0, w0 = 0.5, 0.02, 30.0  # small shear: the sphere stays in the box
    t = stokes_run(tmp_path, "r", integrate, dt, nsteps, every=every, gdot=gdot, vxa=v0, wza=w0, torque="yes")
    a = atom(t, 1)
    u = gdot * 0.003
    time_ = a["step"].to_numpy() * dt
    rel = (a["vx"].to_numpy() - u) / (v0 - u)
    assert np.max(np.abs(rel - np.exp(-time_ / TAU))) < 1e-4
    spin = -0.5 * gdot
    rel_w = (a["omegaz"].to_numpy() - spin) / (w0 - spin)
    assert np.max(np.abs(rel_w - np.exp(-time_ / TAU_R))) < 1e-4
    # the sphere of the other size is at rest in the flow at its own height
    b = atom(t, 2)
    assert np.all(
        np.abs(b["vx"].to_numpy() - gdot * 0.007 * (1 - np.exp(-b["step"].to_numpy() * dt / (TAU * 2.25))))
        < 1e-4 * gdot * 0.007
    )


def test_exact_integrator_terminal_velocity_under_constant_force(tmp_path: Path) -> None:
    """Overdamped limit: with dt = 20 tau a pushed sphere moves at f/c from the first step on."""
    f = 1e-9
    dt = 20 * TAU
    t = stokes_run(tmp_path, "push", "exact", dt, 4, gdot=0.0, fz=f, torque="no")
    for k, r in ((1, D / 2), (2, 0.75 * D)):
        vz = atom(t, k)["vz"].to_numpy()[1:]
        c = 6.0 * math.pi * ETA * r
        tau_k = TAU * (r / (D / 2)) ** 2
        assert np.allclose(vz, f / c * (1 - np.exp(-np.arange(1, 5) * dt / tau_k)), rtol=1e-12, atol=0)


def _shear_ode(t_end: np.ndarray, gdot: float, tau: float, s0: list[float], a: tuple[float, float]):
    """x, y, v_x, v_y of m dv/dt = c (u - v) + m a with u = gdot y e_x, integrated numerically."""
    from scipy.integrate import solve_ivp

    def rhs(_t: float, s: np.ndarray) -> list[float]:
        x, y, vx, vy = s
        return [vx, vy, (gdot * y - vx) / tau + a[0], -vy / tau + a[1]]

    sol = solve_ivp(rhs, (0.0, float(t_end.max())), s0, t_eval=t_end, rtol=1e-13, atol=1e-20, method="DOP853")
    return sol.y


@pytest.mark.parametrize("fx, fy", [(0.0, 0.0), (3e-10, -2e-10)], ids=["free", "constant_force"])
def test_exact_integrator_trajectory_at_dt_10_tau(tmp_path: Path, fx: float, fy: float) -> None:
    """A sphere launched with a slip across the streamlines at dt = 10 tau: positions and
    velocities on the coupled solution (its motion in y changes the flow it sees) to 1e-6 of
    the slip length |v - u| tau, free and under a constant force (numerical ODE solution)."""
    dt, gdot, vx0, vy0 = 10 * TAU, 20.0, 0.02, -0.01
    # sphere 1 at (2, 3) mm; sphere 2 low in the box, so that the flow keeps both inside
    place = {"gdot": gdot, "vxa": vx0, "vya": vy0, "torque": "no", "xa": 0.002, "xb": 0.001, "yb": 0.001}
    deck = (DECKS / "stokes_particles.in").read_text()
    if fx or fy:  # the same force on both spheres
        deck = deck.replace(
            'if "${fz} != 0" then "fix push all addforce 0 0 ${fz}"', f"fix push all addforce {fx} {fy} 0"
        )
    (tmp_path / "slip.in").write_text(deck)
    run_deck(tmp_path / "slip.in", tmp_path / "slip", {**stokes_vars("exact", dt, 6), **place}, timeout=120)
    a = atom(read_dump(tmp_path / "slip" / "s.txt"), 1)
    time_ = a["step"].to_numpy() * dt
    x, y, vx, vy = _shear_ode(time_, gdot, TAU, [0.002, 0.003, vx0, vy0], (fx / MASS, fy / MASS))
    slip = math.hypot(vx0 - gdot * 0.003, vy0)
    assert np.max(np.abs(a["x"].to_numpy() - x)) < 1e-6 * slip * TAU
    assert np.max(np.abs(a["y"].to_numpy() - y)) < 1e-6 * slip * TAU
    assert np.max(np.abs(a["vx"].to_numpy() - vx)) < 1e-6 * slip
    assert np.max(np.abs(a["vy"].to_numpy() - vy)) < 1e-6 * slip
    # the sphere crossed streamlines: the flow it ends in is not the one it started in
    assert abs(a["y"].to_numpy()[-1] - 0.003) > 0.5 * abs(vy0) * TAU


def test_half_immersed_prefactor_doubles_tau(tmp_path: Path) -> None:
    dt = 5 * TAU
    t = stokes_run(tmp_path, "k3", "exact", dt, 4, gdot=0.0, vxa=0.01, k=3, torque="no", wza=5.0)
    a = atom(t, 1)
    time_ = a["step"].to_numpy() * dt
    assert np.allclose(a["vx"].to_numpy() / 0.01, np.exp(-time_ / (2 * TAU)), rtol=0, atol=1e-12)
    # torque no: the spin is untouched
    assert np.allclose(a["omegaz"].to_numpy(), 5.0, rtol=1e-14)


def _lees_edwards_exact(
    step: np.ndarray, dt: float, ya: float, vy0: float, gdot: float
) -> tuple[np.ndarray, np.ndarray]:
    """Unwrapped y(t) and v_x(t) of a sphere launched with v_y = vy0 at rest in x (exact)."""
    s = step * dt / TAU
    b = vy0 * TAU
    y = ya + b * (1 - np.exp(-s))
    vx = gdot * (ya + b) - gdot * b * s * np.exp(-s) - gdot * (ya + b) * np.exp(-s)
    return y, vx


@pytest.mark.parametrize("integrate", ["explicit", "exact"])
def test_relaxation_across_lees_edwards_boundary_and_np2(tmp_path: Path, mpi: None, integrate: str) -> None:
    gdot, L, vy0 = 20.0, 0.01, 1.0
    ya = L - 0.3 * vy0 * TAU  # crosses y = L after a short time
    dt = TAU / 200
    common = dict(le=1, L=L, gdot=gdot, ya=ya, vya=vy0, xa=0.005, every=100, xb=0.004, yb=0.002)
    serial = stokes_run(tmp_path, "s", integrate, dt, 3000, **common)
    a = atom(serial, 1)
    y, vx = _lees_edwards_exact(a["step"].to_numpy(), dt, ya, vy0, gdot)
    wrapped = a["y"].to_numpy() < ya - 1e-12
    assert wrapped.sum() > 10 and not wrapped[0]
    # remap v: past the boundary the box holds y - L and v_x - gdot L
    tol = 1e-3 if integrate == "explicit" else 1e-6
    assert np.max(np.abs(a["vx"].to_numpy() - (vx - gdot * L * wrapped))) < tol * gdot * L
    # at the end it moves with the local flow at the position the box holds
    last = a.iloc[-1]
    assert abs(last["vx"] - gdot * last["y"]) < 1e-5 * gdot * L
    par = stokes_run(tmp_path, "p", integrate, dt, 3000, nprocs=2, **common)
    assert np.allclose(par["vx"].to_numpy(), serial["vx"].to_numpy(), rtol=0, atol=1e-14 * gdot * L)
    assert np.allclose(par["x"].to_numpy(), serial["x"].to_numpy(), rtol=0, atol=1e-14 * L)


def test_two_dimensional_drag(tmp_path: Path) -> None:
    # in 2D `set density` gives the mass pi R^2 rho of a disc
    tau2 = RHO * math.pi * (D / 2) ** 2 / (6.0 * math.pi * ETA * D / 2)
    dt = 5 * tau2
    t = stokes_run(tmp_path, "2d", "exact", dt, 5, dim=2, gdot=1e-4, vxa=0.0, L=0.01)
    a = atom(t, 1)
    time_ = a["step"].to_numpy() * dt
    u = 1e-4 * 0.003
    assert np.allclose((a["vx"].to_numpy() - u) / (-u), np.exp(-time_ / tau2), rtol=0, atol=1e-10)
    assert np.all(a["vy"].to_numpy() == 0.0)


@pytest.mark.parametrize(
    "overrides, words",
    [
        ({"eta": -1e-3}, ["eta = v_etav = -0.001", "must be >= 0"]),
        ({"k": 0}, ["k = 0", "> 0"]),
        ({"integrate": "implicit"}, ["integrate = implicit", "explicit or exact"]),
    ],
    ids=["eta<0", "k=0", "bad-integrate"],
)
def test_drag_bad_input_names_the_parameter(tmp_path: Path, overrides: dict, words: list[str]) -> None:
    integrate = str(overrides.pop("integrate", "explicit"))
    res = stokes_run(tmp_path, "bad", integrate, 1e-4 * TAU, 1, check=False, **overrides)
    message = liggghts_error(res)
    for w in words:
        assert w in message, message


def test_drag_unknown_axis_and_double_integration_rejected(tmp_path: Path) -> None:
    deck = tmp_path / "axis.in"
    text = (DECKS / "stokes_particles.in").read_text()
    deck.write_text(text.replace("origin ${y0}", "origin ${y0} flow w"))
    res = run_deck(
        deck, tmp_path / "a", {**stokes_vars("explicit", 1e-4 * TAU, 1), "gdot": 1.0}, timeout=60, check=False
    )
    assert "flow axis 'w' is not allowed (x, y or z)" in liggghts_error(res)
    # exact integration and fix nve/sphere on the same atoms
    res = stokes_run(tmp_path, "twice", "exact", TAU, 1, check=False, nve=1)
    assert "integrates its atoms itself, but fix nve/sphere" in liggghts_error(res)
    # explicit drag above its stability limit
    res = stokes_run(tmp_path, "unstable", "explicit", 2.5 * TAU, 1, check=False)
    assert "explicit drag is unstable" in liggghts_error(res)
