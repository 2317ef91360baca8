"""Seed 002 (2D rafts): the models in LIGGGHTS and YADE, the cluster analysis, the scene.

Expected numbers: the seed's laws (F = 3A/2 sqrt(delta), F = 2 pi sigma
sqrt(Ri Rj) up to s*), the exact relaxation of a sphere in a shear flow,
exact N and R_g of constructed clusters, the Boolean-model Euler
characteristic of random disks, a known N_c of synthetic data.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.generators import raft
from agglo.observables import clusters2d as c2
from agglo.io import read_dump
from agglo.liggghts import run_deck
from agglo.scenes import raft as scene
from agglo.yade import run_script
from conftest import DECKS, ROOT, liggghts_error, snakemake

R1, R2 = 1.0 / 2.05, 1.05 / 2.05  # the seed's radii: R_>/R_< = 1.05, R_< + R_> = D = 1
F0 = 2 * math.pi * math.sqrt(R1 * R2)


# ---------------------------------------------------------------- LIGGGHTS models


def raft_pair(tmp: Path, gaps: list[float], check: bool = True, **overrides: object):
    variables = {
        "d1": 2 * R1,
        "d2": 2 * R2,
        "A": 100.0,
        "sigma": 1.0,
        "sstar": 0.1,
        "cohesion": 1,
        **overrides,
    }
    for k, g in enumerate(gaps, start=1):
        variables[f"g{k}"] = g
    work = tmp / "pair"
    result = run_deck(DECKS / "raft_pair.in", work, variables, timeout=60, check=check)
    if not check:
        return result
    forces, actual = [], []
    for k in range(1, 6):
        t = read_dump(work / f"phase{k}.txt")
        a1, a2 = t[t["id"] == 1].iloc[0], t[t["id"] == 2].iloc[0]
        forces.append(float(a1["fx"]))
        actual.append(float(a2["x"] - a1["x"]) - R1 - R2)
    return np.array(forces), np.array(actual)


def test_softcore_repulsion_matches_the_law(tmp_path: Path) -> None:
    gaps = [-1e-4, -1e-3, -4.4e-4, -1e-2, 0.05]
    f, actual = raft_pair(tmp_path, gaps, cohesion=0)
    for force, gap in zip(f, actual):
        expected = -1.5 * 100.0 * math.sqrt(-gap) if gap < 0 else 0.0  # atom 1 (left) pushed to -x
        assert force == pytest.approx(expected, rel=1e-9, abs=1e-300)


def test_constant_bridge_forms_on_contact_and_breaks_beyond_sstar(tmp_path: Path) -> None:
    # far (no bridge) -> touch (bridge) -> 0.05 D (bridged) -> 0.11 D (broken) -> 0.05 D (no bridge)
    f, actual = raft_pair(tmp_path, [0.05, -1e-4, 0.05, 0.11, 0.05])
    assert f[0] == 0.0
    assert f[1] == pytest.approx(F0 - 1.5 * 100.0 * math.sqrt(-actual[1]), rel=1e-9)
    assert f[2] == pytest.approx(F0, rel=1e-12)
    assert f[3] == 0.0
    assert f[4] == 0.0  # within s* again, but it has not touched: no bridge
    f, actual = raft_pair(tmp_path, [-1e-4, 0.0999, 0.1001, -2e-4, 0.02])
    assert f[1] == pytest.approx(F0, rel=1e-12)
    assert f[2] == 0.0
    assert f[4] == pytest.approx(F0, rel=1e-12)  # re-formed at the second contact


@pytest.mark.parametrize(
    "overrides, words",
    [
        ({"A": 0.0}, ["softcorePrefactor = 0", "> 0"]),
        ({"sstar": 0.0}, ["bridgeRuptureDistance = 0", "> 0"]),
        ({"sigma": -1.0}, ["surfaceTension = -1", "in [0, 1e3]"]),
    ],
    ids=["A=0", "sstar=0", "sigma<0"],
)
def test_raft_models_bad_input(tmp_path: Path, overrides: dict, words: list[str]) -> None:
    res = raft_pair(tmp_path, [0.05] * 5, check=False, **overrides)
    msg = liggghts_error(res)
    for w in words:
        assert w in msg, msg


def test_liggghts_2d_sphere_relaxes_with_half_immersed_drag_across_lees_edwards(tmp_path: Path) -> None:
    """k = 3 drag in the 2D Lees-Edwards box of the raft deck: tau = m/(3 pi mu R) with the
    sphere mass 4/3 pi rho R^3 that the deck gives a disc (rho_t = 4/3 R rho)."""
    rho, R, gdot, L, vy0 = 0.2, R1, 0.5, 10.0, 2.0
    m = rho * 4 / 3 * math.pi * R**3
    tau = m / (3 * math.pi * 1.0 * R)
    ya = L - 0.5 * vy0 * tau
    dt = tau / 2000
    variables = {
        "d": 2 * R,
        "eta": 1.0,
        "gdot": gdot,
        "k": 3,
        "integrate": "exact",
        "nve": 0,
        "torque": "no",
        "dt": dt,
        "nsteps": int(15 * tau / dt),
        "every": 500,
        "out": "s.txt",
        "L": L,
        "le": 1,
        "y0": 0.0,
        "xa": 5.0,
        "ya": ya,
        "vxa": gdot * ya,
        "vya": vy0,
        "wza": 0.0,
        "xb": 2.0,
        "yb": 2.0,
        "vxb": gdot * 2.0,
        "vyb": 0.0,
        "dim": 2,
        "fz": 0.0,
    }
    deck = tmp_path / "relax.in"
    # the 2D disc mass pi R^2 rho_t equals the sphere mass for rho_t = 4/3 R rho
    deck.write_text(
        (DECKS / "stokes_particles.in").read_text().replace("density 2650", f"density {4 / 3 * R * rho!r}")
    )
    run_deck(deck, tmp_path / "r", variables, timeout=120)
    t = read_dump(tmp_path / "r" / "s.txt")
    a = t[t["id"] == 1].sort_values("step")
    s = a["step"].to_numpy() * dt / tau
    b = vy0 * tau
    vx = gdot * (ya + b) - gdot * b * s * np.exp(-s) - gdot * b * np.exp(-s)
    wrapped = a["y"].to_numpy() < ya - 1e-12
    assert wrapped.any()
    assert np.max(np.abs(a["vy"].to_numpy() / vy0 - np.exp(-s))) < 1e-3
    assert np.max(np.abs(a["vx"].to_numpy() - (vx - gdot * L * wrapped))) < 1e-3 * gdot * b


# ---------------------------------------------------------------- YADE mapping


def yade_check(tmp: Path, *args: object) -> dict:
    res = run_script(ROOT / "yade_scripts" / "raft_checks.py", tmp, list(args), timeout=300)
    line = [x for x in res.output.splitlines() if x.startswith("AGGLO_RAFT_CHECK ")][-1]
    return json.loads(line.split(" ", 1)[1])


def test_yade_bridge_force_constant_and_formed_only_on_contact(tmp_path: Path) -> None:
    d = yade_check(tmp_path, "pair")
    rows = d["rows"]
    # no bridge before the first contact
    assert rows[0]["fx"] == 0.0
    # in contact: the linear repulsion kn * overlap, the bridge force switched off (documented)
    assert rows[1]["fx"] == pytest.approx(-d["kn"] * 1e-4, rel=1e-9)
    # bridged, 0 < s < s*: within 0.1 % of 2 pi sigma sqrt(Ri Rj)
    for r in rows[2:6]:
        assert r["fx"] == pytest.approx(F0, rel=1e-3)
    # beyond s*: gone, and not back at 0.05 D without contact
    assert rows[6]["fx"] == 0.0 and rows[7]["fx"] == 0.0
    # re-formed by the next contact
    assert rows[9]["fx"] == pytest.approx(F0, rel=1e-3)


def test_yade_sphere_relaxes_to_the_flow_across_the_boundary(tmp_path: Path) -> None:
    d = yade_check(tmp_path, "relax", 2e-5)
    t = np.array([r["t"] for r in d["rows"]])
    y = np.array([r["y"] for r in d["rows"]])
    vx = np.array([r["vx"] for r in d["rows"]])
    vy = np.array([r["vy"] for r in d["rows"]])
    tau, g, y0, vy0 = d["tau"], d["gdot"], d["y0"], d["vy0"]
    s, b = t / tau, vy0 * tau
    assert y.max() > d["box"]  # crossed the gradient boundary (YADE keeps positions unwrapped)
    assert np.max(np.abs(vy / vy0 - np.exp(-s))) < 1e-3
    exact_vx = g * (y0 + b) - g * b * s * np.exp(-s) - g * b * np.exp(-s)
    assert np.max(np.abs(vx - exact_vx)) < 1e-3 * g * b
    assert abs(vx[-1] - g * y[-1]) < 1e-5 * g * d["box"]


# ---------------------------------------------------------------- cluster analysis


def _hex_patch(rings: int, spacing: float = 1.0) -> np.ndarray:
    pts = []
    for i in range(-rings, rings + 1):
        for j in range(-rings, rings + 1):
            k = -i - j
            if abs(k) <= rings:
                pts.append((spacing * (i + 0.5 * j), spacing * j * math.sqrt(3) / 2))
    return np.array(pts)


def test_chain_and_hexagonal_patch_exact_size_and_rg() -> None:
    L = 80.0
    chain = np.array([(10.0 + k, 10.0) for k in range(6)])
    hexa = _hex_patch(2) + 40.0  # 19 disks
    pos = np.vstack([chain, hexa])
    bonds = c2.contact_pairs(pos, 1.0001, L)
    table = c2.cluster_table(pos, bonds, L).sort_values("n").reset_index(drop=True)
    assert list(table["n"]) == [6, 19]
    # chain of 6 at unit spacing: R_g^2 = (6^2 - 1)/12
    assert table["rg"][0] == pytest.approx(math.sqrt(35 / 12), rel=1e-12)
    assert table["anisotropy"][0] == math.inf
    # hexagon of 19: 6 at distance 1, 6 at sqrt(3), 6 at 2: R_g^2 = (6 + 18 + 24)/19
    assert table["rg"][1] == pytest.approx(math.sqrt(48 / 19), rel=1e-12)
    assert table["anisotropy"][1] == pytest.approx(1.0, rel=1e-9)


@pytest.mark.parametrize("shift", [0.0, 13.7])
def test_cluster_wrapped_across_the_sheared_boundary(shift: float) -> None:
    L = 20.0
    # a vertical chain crossing y = L: its upper part appears at the bottom, moved by -shift in x
    true = np.array([(5.0, 17.0 + k) for k in range(6)])  # y = 17 .. 22
    stored = c2.wrap_into_box(true, L, shift)
    assert stored[:, 1].max() < L and stored[-1, 0] == pytest.approx((5.0 - shift) % L)
    bonds = c2.contact_pairs(stored, 1.0001, L, shift)
    table = c2.cluster_table(stored, bonds, L, shift)
    assert list(table["n"]) == [6] and not table["wraps"][0]
    assert table["rg"][0] == pytest.approx(math.sqrt(35 / 12), rel=1e-12)
    # a chain that closes on itself around the box percolates: flagged, no R_g
    ring = np.array([(3.0, float(k)) for k in range(20)])
    t2 = c2.cluster_table(ring, c2.contact_pairs(ring, 1.0001, L, 0.0), L, 0.0)
    assert bool(t2["wraps"][0]) and np.isnan(t2["rg"][0])


def test_tail_fit_recovers_known_nc() -> None:
    rng = np.random.default_rng(5)
    sizes = 1 + np.floor(rng.exponential(7.0, 200000)).astype(int)
    fit = c2.tail_fit(c2.cumulative_distribution(sizes))
    # P(N >= n) = exp(-(n - 1)/7): the tail's decay length is 7 exactly
    assert fit["N_c"] == pytest.approx(7.0, rel=0.02)
    assert fit["N_c_stderr"] < 0.1


def synthetic_realizations(
    rng: np.random.Generator,
    beta: float,
    scatter: float,
    realizations: int = 5,
    gdots: tuple[float, ...] = (0.1, 0.2, 0.5, 1.0, 2.0),
    clusters: int = 4000,
    delta: float = 1.56,
) -> pd.DataFrame:
    """Cluster tables of runs whose N_c = 3 gdot^-beta exp(eps), eps ~ N(0, scatter) per run:
    sizes with P(N >= n) = exp(-(n - 1)/N_c) exactly, R_g = N^(1/delta) with 5 % noise."""
    parts = []
    for r in range(1, realizations + 1):
        for g in gdots:
            nc = 3.0 * g**-beta * math.exp(rng.normal(0.0, scatter))
            n = 1 + np.floor(rng.exponential(nc, clusters)).astype(int)
            rg = n ** (1.0 / delta) * np.exp(rng.normal(0.0, 0.05, clusters))
            parts.append(
                pd.DataFrame(
                    {"engine": "liggghts", "gdot": g, "realization": r, "method": "bridges", "n": n, "rg": rg}
                )
            )
    return pd.concat(parts, ignore_index=True)


def test_beta_error_is_the_realizations_scatter() -> None:
    """The fit's error of beta from the realizations (jackknife), against the true spread of
    the estimate over independent constructed sweeps with a known beta and a known run-to-run
    scatter of N_c; identical realizations carry no scatter; one realization falls back to
    the fit's own error."""
    rng = np.random.default_rng(7)
    draws: dict[str, list[tuple[float, float, float]]] = {"beta": [], "N_c": []}
    for _ in range(30):
        fit = scene.pooled_fits(synthetic_realizations(rng, beta=0.68, scatter=0.15))
        b = fit[fit["quantity"] == "beta"].iloc[0]
        assert b["errors_from"] == "realizations" and b["realizations"] == 5
        nc = fit[(fit["quantity"] == "N_c") & (fit["gdot"] == 0.5)].iloc[0]
        for name, row in (("beta", b), ("N_c", nc)):
            draws[name].append((row["value"], row["stderr"], row["stderr_samples"]))
    for name, rows in draws.items():
        value, err, err_samples = np.array(rows).T
        spread = float(np.std(value, ddof=1))
        # the jackknife error is the spread it claims (within the sampling of 30 sweeps)
        assert 0.6 < float(np.mean(err)) / spread < 1.6, name
        if name == "beta":
            assert abs(np.mean(value) - 0.68) < 3 * spread / math.sqrt(len(value)) + 0.01
        else:  # N_c's tail-fit error sees the pooled samples only, not the run-to-run scatter
            assert float(np.mean(err_samples)) < 0.5 * spread
    # five copies of one realization: no scatter between realizations
    one = synthetic_realizations(rng, beta=0.68, scatter=0.15, realizations=1)
    copies = pd.concat([one.assign(realization=r) for r in range(1, 6)], ignore_index=True)
    fit = scene.pooled_fits(copies)
    assert (fit["stderr"] < 1e-9).all() and (fit["errors_from"] == "realizations").all()
    single = scene.pooled_fits(one)
    assert (single["errors_from"] == "samples").all()
    assert np.allclose(single["stderr"], single["stderr_samples"])
    per = scene.realization_fits(synthetic_realizations(rng, beta=0.68, scatter=0.15))
    betas = per[per["quantity"] == "beta"]["value"]
    assert len(betas) == 5 and abs(betas.mean() - 0.68) < 0.15
    deltas = per[per["quantity"] == "delta"]["value"]
    assert np.allclose(deltas, 1.56, atol=0.05)


def test_fractal_dimension_of_triangular_lattice_patches_is_two() -> None:
    rows = []
    for rings in range(2, 12):
        p = _hex_patch(rings)
        rows.append({"n": len(p), "rg": c2.radius_of_gyration_2d(p)})
    d = c2.fractal_dimension(pd.DataFrame(rows), n_min=5)
    assert d["delta"] == pytest.approx(2.0, abs=0.05)


def test_euler_characteristic_of_random_disks_is_the_boolean_model() -> None:
    rng = np.random.default_rng(1)
    L, n = 80.0, 1304
    eps = np.array([0.5, 1.0, 1.5, 2.0, 3.0])
    chi = np.mean(
        [
            c2.euler_characteristic(rng.uniform(0, L, (n, 2)), eps, L, shift=17.3)["chi_per_particle"]
            for _ in range(4)
        ],
        axis=0,
    )
    a = math.pi * eps**2 / 4 * n / L**2
    assert np.allclose(chi, (1 - a) * np.exp(-a), atol=0.015)


def test_euler_characteristic_counts_the_holes_of_a_hexagonal_patch() -> None:
    p = _hex_patch(3) + 40.0  # 37 disks, 54 unit triangles
    e = c2.euler_characteristic(p, [0.9, 1.05, 1.2], 80.0)
    assert list(e["chi"]) == [37, 1 - 54, 1]


# ---------------------------------------------------------------- scene


def test_initial_state_and_bad_input() -> None:
    st = raft.initial_state(1304, 0.16, seed=3)
    assert st.attrs["box"] == pytest.approx(80.0, rel=0.01)  # the seed's L = 80 D
    r = np.sort(st["radius"].unique())
    assert r[1] / r[0] == pytest.approx(1.05) and r[0] + r[1] == pytest.approx(1.0)
    pos = st[["x", "y"]].to_numpy()
    pairs = c2.contact_pairs(pos, 2 * r[1], st.attrs["box"])
    rad = st["radius"].to_numpy()
    sep = np.linalg.norm(c2.minimum_image(pos[pairs[:, 1]] - pos[pairs[:, 0]], st.attrs["box"]), axis=1)
    assert np.all(sep >= rad[pairs[:, 0]] + rad[pairs[:, 1]])
    with pytest.raises(ValueError, match="area_fraction = 0.7"):
        raft.initial_state(100, 0.7)
    with pytest.raises(ValueError, match="gdot = -1.0"):
        scene.resolved_parameters({"gdot": -1.0}, {})
    with pytest.raises(ValueError, match="sstar = 0.0"):
        scene.resolved_parameters({"gdot": 1.0, "sstar": 0.0}, {})
    with pytest.raises(ValueError, match="engine 'lammps'"):
        scene.run_point({"gdot": 1.0}, {}, {}, "lammps", {})


def test_yade_script_rejects_unsupported_sstar(tmp_path: Path) -> None:
    res = run_script(ROOT / "yade_scripts" / "raft2d.py", tmp_path, ["sstar=0.2"], timeout=60, check=False)
    assert res.returncode != 0 and "sstar = 0.2 is not allowed" in res.output


def test_yade_script_progress_for_a_person_and_for_the_runner(tmp_path: Path) -> None:
    """By hand (no AGGLO_PROGRESS in the environment) the script prints no machine lines, only
    a progress line with steps/s and the time left (to a pipe: one per tenth of the run); run
    by agglo's runner (total_steps given) it prints the machine lines the runner reads."""
    args = ["n=60", "gdot=1", "strain_skip=1", "strain_sample=1", "samples=2", "out=o"]
    script = ROOT / "yade_scripts" / "raft2d.py"
    by_hand = run_script(script, tmp_path / "hand", args, timeout=120)
    assert "AGGLO_PROGRESS" not in by_hand.output
    lines = [ln for ln in by_hand.output.splitlines() if "steps/s" in ln and "s left" in ln]
    assert 5 <= len(lines) <= 11 and "(100 %)" in lines[-1], by_hand.output[-2000:]
    runner = run_script(script, tmp_path / "runner", args, timeout=120, total_steps=2000)
    assert runner.output.count("AGGLO_PROGRESS step=") >= 100


def test_raft_sweep_in_both_engines_draws_the_figures(tmp_path: Path) -> None:
    """A tiny sweep through Snakemake: both engines, two shear rates, pooled fits and the figure."""
    config = {
        "results": str(tmp_path / "res"),
        "engine": {"mpi_ranks": 1, "timeout_s": 300},
        "scenes": {
            "raft": {
                "engines": ["liggghts", "yade"],
                "fixed": {"n": 300, "strain_skip": 2.0, "strain_sample": 2.0, "samples": 2},
                "sweep": {"gdot": [1.0, 3.0], "realization": [1]},
            }
        },
    }
    proc = snakemake(config, tmp_path, "--cores", "2")
    assert proc.returncode == 0, proc.stdout[-3000:]
    res = tmp_path / "res"
    assert (res / "figures" / "raft_cluster_statistics.png").stat().st_size > 10_000
    # pictures of the particles of both engines' runs, and the report's figure of them
    from agglo.pictures import is_blank

    box = float(raft.initial_state(300, 0.16, 1.05, 1).attrs["box"])  # the tiny raft's cell
    for eng in ("liggghts", "yade"):
        run = res / "raft" / eng / "runs" / "gdot~1.0_realization~1.0"
        assert not is_blank(run / "particles.png") and (run / "particles_last.vtk").stat().st_size > 1000
        # every engine's frames are drawn inside the sheared cell, every particle once
        text = (run / "particles_last.vtk").read_text().splitlines()
        n = int(next(line for line in text if line.startswith("POINTS")).split()[1])
        start = next(k for k, line in enumerate(text) if line.startswith("POINTS")) + 1
        xy = np.array([[float(v) for v in line.split()[:2]] for line in text[start : start + n]])
        assert n == 300 and xy.min() >= 0.0 and xy.max() < box * (1 + 1e-9), (eng, xy.min(), xy.max(), box)
    assert not is_blank(res / "figures" / "raft_particles.png")
    # both engines' runs report their progress in the log, with the closing line
    for eng, name in (("liggghts", "raft run gdot=1"), ("yade", "raft run (yade) gdot=1")):
        log = (res / "logs" / "raft_run" / eng / "gdot~1.0_realization~1.0.log").read_text()
        assert f"progress: {name}: " in log and " steps in " in log, log[-2000:]
    runs = pd.read_csv(res / "raft" / "summary.csv")
    assert sorted(runs["engine"]) == ["liggghts", "liggghts", "yade", "yade"]
    assert (runs["samples"] == 3).all()  # start and end of the window and one between
    fit = pd.read_csv(res / "raft" / "fit.csv")
    assert {"N_c", "delta", "beta"} <= set(fit["quantity"])


def test_raft_models_restart_and_np2_continue_the_same_run(tmp_path: Path, mpi: None) -> None:
    """Bridges (history of constant/capillary), the Lees-Edwards box and the exact
    drag: one run that writes a restart file at step 1500 against the continuation from
    that file. 100 steps on: the same state to round-off. 1500 steps on: the same
    bridges, positions within the gap that fix deform's per-run tilt round-off grows to
    in the sheared raft (docs/restart.md). np 2 equals serial to round-off."""
    st = raft.initial_state(300, 0.16, seed=2)
    raft.write_raft_data(
        tmp_path / "raft.data", st[["x", "y"]].to_numpy(), st["radius"].to_numpy(), st.attrs["box"]
    )
    rho = 0.2
    base = {
        "data": str(tmp_path / "raft.data"),
        "n1": 1500,
        "n2": 1500,
        "rho1": 4 / 3 * R1 * rho,
        "rho2": 4 / 3 * R2 * rho,
        "gdot": 1.0,
    }
    work = tmp_path / "w"
    run_deck(DECKS / "raft_restart.in", work, {**base, "restart": 0, "out": "straight.txt"}, timeout=120)
    run_deck(DECKS / "raft_restart.in", work, {**base, "restart": 1, "out": "restarted.txt"}, timeout=120)
    short = tmp_path / "s"
    for r, out in ((0, "straight.txt"), (1, "restarted.txt")):
        run_deck(DECKS / "raft_restart.in", short, {**base, "n2": 100, "restart": r, "out": out}, timeout=120)
    par = tmp_path / "p"
    run_deck(DECKS / "raft_restart.in", par, {**base, "restart": 0, "out": "np2.txt"}, nprocs=2, timeout=120)
    a = read_dump(work / "straight.txt")
    b = read_dump(work / "restarted.txt")
    c = read_dump(par / "np2.txt")
    assert a["c_br[1]"].sum() > 150  # bridges exist and carry over
    assert np.array_equal(a["c_br[1]"].to_numpy(), b["c_br[1]"].to_numpy())
    assert np.array_equal(a["c_br[1]"].to_numpy(), c["c_br[1]"].to_numpy())
    for col in ("x", "y", "vx", "vy"):
        assert np.allclose(a[col], c[col], rtol=0, atol=1e-9), col  # np 2: round-off
    # 100 steps after the restart: round-off (measured 1.5e-13 D, 6e-12 D/T0)
    a100 = read_dump(short / "straight.txt")
    b100 = read_dump(short / "restarted.txt")
    for col, tol in (("x", 1e-11), ("y", 1e-11), ("vx", 1e-10), ("vy", 1e-10)):
        assert np.allclose(a100[col], b100[col], rtol=0, atol=tol), col
    # 1500 steps after it: the tilt's last-digit difference (fix deform counts its ramp
    # from each run's start) amplified by the sheared raft (measured 2e-7 D, 1.4e-4 D/T0)
    for col, tol in (("x", 2e-6), ("y", 2e-6), ("vx", 1.5e-3), ("vy", 1.5e-3)):
        assert np.allclose(a[col], b[col], rtol=0, atol=tol), col
