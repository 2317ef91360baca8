"""Seed 000 generator and analysis: CCA agglomerates, fragments, Fa, fits, the scene's sweep."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.generators import cca
from agglo.observables import fragments as frag
from agglo.scenes import shear_fragmentation as scene
from conftest import snakemake
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

# ---------------------------------------------------------------- CCA


@pytest.mark.parametrize("df", [1.8, 2.1])
def test_cca_fractal_dimension_from_pair_correlation(df: float) -> None:
    """The internal estimator (slope of the pair-distance count C(r) over
    4a <= r <= R_g), averaged over 5 seeds, is within 0.1 of the target; the
    radius of gyration of the whole agglomerate obeys N = k_f (R_g/a)^D_f."""
    estimates = []
    for seed in range(1, 6):
        res = cca.make_cca(256, df, 1.3, radius=1.0, seed=seed)
        estimates.append(cca.correlation_dimension(res.positions, 1.0))
        rg = cca.radius_of_gyration(res.positions)
        assert 256 * (1.0 / rg) ** df == pytest.approx(1.3, rel=0.05)
    assert abs(np.mean(estimates) - df) < 0.1, estimates


def test_cca_tree_fit_and_report() -> None:
    res = cca.make_cca(512, 2.1, 1.3, radius=2e-6, seed=4)
    rep = res.report()
    assert rep["df_fit"] == pytest.approx(2.1, abs=0.1)
    assert rep["kf_fit"] == pytest.approx(1.3, rel=0.2)
    assert rep["n"] == 512 and rep["radius"] == 2e-6
    # a tree of N - 1 contacts at least
    assert rep["coordination"] >= 2 * 511 / 512 - 1e-12


@pytest.mark.parametrize("n, df", [(300, 1.8), (97, 2.1), (2, 1.8)])
def test_cca_touching_without_overlap_and_connected(n: int, df: float) -> None:
    a = 1.5e-6
    res = cca.make_cca(n, df, 1.3, radius=a, seed=7)
    p = res.positions
    assert p.shape == (n, 3)
    assert np.allclose(p.mean(axis=0), 0.0, atol=1e-9 * a)
    tree = cKDTree(p)
    dist, _ = tree.query(p, k=2)
    assert dist[:, 1].min() >= 2 * a * (1 - 1e-8)
    pairs = tree.query_pairs(2 * a * (1 + 1e-6), output_type="ndarray")
    from scipy.sparse import coo_matrix

    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    assert connected_components(graph, directed=False)[0] == 1


def test_cca_same_seed_same_agglomerate() -> None:
    a = cca.make_cca(200, 1.8, 1.3, seed=11).positions
    b = cca.make_cca(200, 1.8, 1.3, seed=11).positions
    c = cca.make_cca(200, 1.8, 1.3, seed=12).positions
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


@pytest.mark.parametrize(
    "kwargs, word",
    [
        ({"n": 1, "df": 1.8, "kf": 1.3}, "n = 1"),
        ({"n": 100, "df": 1.0, "kf": 1.3}, "df = 1.0"),
        ({"n": 100, "df": 3.2, "kf": 1.3}, "df = 3.2"),
        ({"n": 100, "df": 1.8, "kf": 0.0}, "kf = 0.0"),
        ({"n": 100, "df": 1.8, "kf": 1.3, "radius": -1.0}, "radius = -1.0"),
    ],
)
def test_cca_bad_targets_name_the_parameter(kwargs: dict, word: str) -> None:
    with pytest.raises(ValueError, match=word.replace(".", r"\.")):
        cca.make_cca(**kwargs)


def test_cca_writes_data_file_and_table(tmp_path: Path) -> None:
    res = cca.make_cca(64, 1.8, 1.3, radius=1e-6, seed=2)
    rep = cca.write_cca(res, tmp_path / "a.data", tmp_path / "a.csv", 2650.0)
    text = (tmp_path / "a.data").read_text()
    assert "64 atoms" in text
    table = pd.read_csv(tmp_path / "a.csv")
    assert table["df_fit"].iloc[0] == pytest.approx(rep["df_fit"])
    atoms = [line.split() for line in text.split("Atoms")[1].strip().splitlines()]
    assert len(atoms) == 64 and float(atoms[0][2]) == pytest.approx(2e-6)


# ---------------------------------------------------------------- analysis


def test_fragmentation_number_definition() -> None:
    # a = 1 um, water, gdot = 100/s, A = 1e-20 J, h0 = 0.4 nm:
    # F_max = 1e-20 * 1e-6 / (12 * 1.6e-19) = 5.2083e-9 N
    # Fa = 6 pi 1e-3 1e-12 100 / F_max = 1.88496e-12 / 5.2083e-9 = 3.6191e-4
    fa = frag.fragmentation_number(1e-3, 100.0, 1e-6, 1e-20, 4e-10)
    assert float(fa) == pytest.approx(3.61911e-4, rel=1e-5)
    assert float(frag.max_vdw_force(1e-20, 1e-6, 4e-10)) == pytest.approx(5.208333e-9, rel=1e-6)


def _spheres(points: list[tuple[float, float, float]], a: float) -> pd.DataFrame:
    p = np.array(points, dtype=float) * a
    return pd.DataFrame({"x": p[:, 0], "y": p[:, 1], "z": p[:, 2], "radius": a})


def test_fragment_counter_on_constructed_configuration() -> None:
    a = 1e-6
    thr = 0.05 * a
    pts = [(0, 0, 0), (2, 0, 0), (4, 0, 0), (6, 0, 0)]  # chain of 4, touching
    pts += [(0, 10, 0), (2, 10, 0), (1, 10 + math.sqrt(3), 0)]  # triangle
    pts += [(20, 0, 0)]  # monomer
    pts += [(0, 0, 20), (2.04, 0, 20)]  # dimer joined by a gap of 0.04 a < thr
    pts += [(0, 20, 20), (2.06, 20, 20)]  # two monomers: gap 0.06 a > thr
    table = frag.fragment_table(_spheres(pts, a), thr, contact_gap=1e-9 * a)
    assert sorted(table["n"]) == [1, 1, 1, 2, 3, 4]
    chain = table[table["n"] == 4].iloc[0]
    # R_g^2 = mean |x - xc|^2 + 3/5 a^2 = 5 a^2 + 0.6 a^2 for centres 0, 2, 4, 6 a
    assert chain["rg_over_a"] == pytest.approx(math.sqrt(5.6), rel=1e-12)
    assert chain["coordination"] == pytest.approx(1.5)
    tri = table[table["n"] == 3].iloc[0]
    assert tri["coordination"] == pytest.approx(2.0)
    mono = table[table["n"] == 1].iloc[0]
    assert mono["packing_density"] == pytest.approx(1.0) and mono["rg_over_a"] == pytest.approx(
        math.sqrt(0.6)
    )
    dimer = table[table["n"] == 2].iloc[0]
    rg2 = 1.02**2 + 0.6  # in a^2
    assert dimer["packing_density"] == pytest.approx(2.0 / (5.0 / 3.0 * rg2) ** 1.5, rel=1e-12)
    assert dimer["coordination"] == 0.0  # a gap, no contact


def test_snapshot_summary_and_steady_state() -> None:
    a = 1e-6
    snap0 = _spheres([(0, 0, 0), (2, 0, 0), (4, 0, 0), (6, 0, 0)], a).assign(step=0)
    snap1 = _spheres([(0, 0, 0), (2, 0, 0), (14, 0, 0), (16, 0, 0)], a).assign(step=10)
    series = frag.snapshot_summary(pd.concat([snap0, snap1]), 0.01 * a, contact_gap=1e-9 * a)
    assert list(series["n_fragments"]) == [1, 2]
    assert list(series["largest"]) == [4, 2]
    st = frag.steady_state(series, window=1)
    assert st["n_fragments"].iloc[0] == 1.5 and st["n_fragments_std"].iloc[0] == 0.5


def test_exponent_fit_recovers_known_power_law() -> None:
    rng = np.random.default_rng(3)
    fa = np.geomspace(0.01, 1.0, 12)
    table = pd.DataFrame(
        {
            "Fa": fa,
            "rg_over_a": 2.0 * fa**-0.3 * np.exp(rng.normal(0, 0.01, fa.size)),
            "ctx": np.where(np.arange(fa.size) % 2, "a", "b"),
        }
    )
    fits = frag.exponent_table(table, ["rg_over_a"], group="ctx")
    for _, row in fits.iterrows():
        assert row["alpha"] == pytest.approx(-0.3, abs=4 * row["alpha_stderr"] + 1e-3)
        assert row["alpha_stderr"] < 0.02
    assert set(fits["group"]) == {"all", "a", "b"}


def realization_table(rng: np.random.Generator, scatter: float, seeds: int = 4) -> pd.DataFrame:
    """Runs of two contexts at 5 Fa, each realization with its own exponent -0.3 + eps_r,
    eps_r ~ N(0, scatter), and 1 % noise per run."""
    fa = np.geomspace(0.05, 1.0, 5)
    rows = []
    for ctx in ("a", "b"):
        for s in range(1, seeds + 1):
            alpha = -0.3 + rng.normal(0.0, scatter)
            for f in fa:
                rows.append(
                    {
                        "Fa": f,
                        "ctx": ctx,
                        "seed": s,
                        "rg_over_a": 2.0 * f**alpha * math.exp(rng.normal(0, 0.01)),
                    }
                )
    return pd.DataFrame(rows)


def test_exponent_errors_from_realizations() -> None:
    """The exponent's error from the realizations (jackknife over seeds) is the spread of the
    estimate over independent constructed sweeps with a known run-to-run scatter of the
    exponent; the fit's own error misses it; copies of one realization carry none; contexts
    with one exponent agree (chi^2), contexts with exponents 0.1 apart do not."""
    rng = np.random.default_rng(11)
    alphas, errors, fit_errors = [], [], []
    for _ in range(40):
        fits = frag.exponent_table(
            realization_table(rng, 0.05), ["rg_over_a"], group="ctx", realization="seed"
        )
        row = fits[fits["group"] == "a"].iloc[0]
        assert row["errors_from"] == "realizations" and row["realizations"] == 4
        alphas.append(row["alpha"])
        errors.append(row["alpha_stderr"])
        fit_errors.append(row["alpha_stderr_fit"])
    spread = float(np.std(alphas, ddof=1))  # expected 0.05 / sqrt(4) = 0.025
    assert 0.6 < float(np.mean(errors)) / spread < 1.6
    assert float(np.mean(fit_errors)) < 0.8 * spread  # the pooled fit sees part of it only
    assert abs(np.mean(alphas) + 0.3) < 3 * spread / math.sqrt(len(alphas))
    one = realization_table(rng, 0.05, seeds=1)
    copies = pd.concat([one.assign(seed=s) for s in range(1, 4)], ignore_index=True)
    fits = frag.exponent_table(copies, ["rg_over_a"], group="ctx", realization="seed")
    assert (fits["alpha_stderr"] < 1e-9).all()
    fits = frag.exponent_table(one, ["rg_over_a"], group="ctx", realization="seed")
    assert (fits["errors_from"] == "fit").all()
    # agreement between contexts
    same = frag.exponent_agreement(
        frag.exponent_table(
            realization_table(rng, 0.05, seeds=5), ["rg_over_a"], group="ctx", realization="seed"
        )
    ).iloc[0]
    assert same["contexts"] == 2 and same["dof"] == 1
    shifted = realization_table(rng, 0.02, seeds=5)
    b = shifted["ctx"] == "b"
    shifted.loc[b, "rg_over_a"] *= shifted.loc[b, "Fa"] ** 0.1
    apart = frag.exponent_agreement(
        frag.exponent_table(shifted, ["rg_over_a"], group="ctx", realization="seed")
    )
    assert apart.iloc[0]["max_pair_sigma"] > 3 and apart.iloc[0]["p"] < 0.01
    assert same["p"] > apart.iloc[0]["p"]


@pytest.mark.parametrize("hamaker", [1.0e-20, 4.0e-20])
def test_fixed_modulus_overlap_at_fmax_is_hertz(tmp_path: Path, hamaker: float) -> None:
    """At a fixed Young's modulus two Hamaker constants at the same Fa are no rescaling of each
    other: a pair held together by F_max = A a/(12 h0^2) comes to rest (LIGGGHTS, Hertz,
    damped by the liquid) at the Hertz overlap (3 F_max / (4 E* sqrt(a/2)))^(2/3),
    E* = E/(2(1 - nu^2)): 4^(2/3) = 2.52 times deeper for 4 A; the scene's time-step helper
    reports that overlap."""
    from agglo.io import read_dump
    from agglo.liggghts import run_deck
    from conftest import DECKS

    a, e_mod, nu, h0 = 1.0e-6, 355.47, 0.3, 4.0e-8
    fmax = hamaker * a / (12 * h0**2)
    e_star = e_mod / (2 * (1 - nu**2))
    delta = (3 * fmax / (4 * e_star * math.sqrt(a / 2))) ** (2 / 3)
    p = scene.resolved_parameters({"hamaker": hamaker, "Fa": 0.2}, {"youngs_modulus": e_mod, "h0": h0})
    lim = scene.time_step(p)
    assert lim["overlap_at_fmax"] == pytest.approx(delta / a, rel=1e-12)
    variables = {"a": a, "E": e_mod, "nu": nu, "A": hamaker, "h0": h0, "hc": 12 * h0, "eta": 1e-3}
    run_deck(
        DECKS / "vdw_rest.in",
        tmp_path,
        {**variables, "dt": lim["dt"], "nsteps": 4000, "out": "d.txt"},
        timeout=120,
    )
    x = read_dump(tmp_path / "d.txt").sort_values("id")["x"].to_numpy()
    overlap = 2 * a - (x[1] - x[0])
    assert overlap == pytest.approx(delta, rel=1e-6)
    if hamaker > 1e-20:
        assert delta / (3 * 1e-20 * a / (12 * h0**2) / (4 * e_star * math.sqrt(a / 2))) ** (
            2 / 3
        ) == pytest.approx(4 ** (2 / 3))


# ---------------------------------------------------------------- scene


def test_time_step_names_the_stiffest_mechanism() -> None:
    base = scene.resolved_parameters({"gdot": 5.0}, {})
    lim = scene.time_step(base)
    # default: contact k = 1.5 F_max / (0.02 a) = 75 F_max/a > k_vdw = 2 F_max/h0 = 50 F_max/a
    assert lim["limiting"] == "contact"
    assert lim["k_contact"] == pytest.approx(75 * lim["F_max"] / base["radius"])
    stiff_vdw = scene.time_step(scene.resolved_parameters({"gdot": 5.0}, {"h0": 1e-8}))
    assert stiff_vdw["limiting"] == "van der Waals"
    assert stiff_vdw["dt"] == pytest.approx(0.2 * stiff_vdw["drag"] / stiff_vdw["k_vdw"])
    with pytest.raises(ValueError, match="eta"):
        scene.resolved_parameters({"gdot": 5.0, "eta": -1.0}, {})


def test_time_step_rule_marks_the_stability_limit(tmp_path: Path) -> None:
    """Below the stated limit (dt_safety 0.2) the agglomerate breaks into a few
    fragments; at twice the limit c/k the stiff contacts explode it."""
    scene.generate_agglomerate({"n": 64, "seed": 3}, tmp_path / "a.csv", tmp_path / "a.json")
    counts = {}
    for safety in (0.2, 2.0):
        out = {f: str(tmp_path / f"s{safety}" / f"{f}.csv") for f in ("summary", "series")}
        out["params"] = str(tmp_path / f"s{safety}" / "params.json")
        s = scene.run_point(
            {"gdot": 6.0},
            {"dt_safety": safety, "max_strain": 6.0, "min_strain": 6.0},
            {"timeout_s": 120},
            tmp_path / "a.csv",
            tmp_path / "a.json",
            out,
        )
        counts[safety] = float(s["n_fragments"].iloc[0])
        from agglo.pictures import is_blank

        assert not is_blank(tmp_path / f"s{safety}" / "particles.png")
    assert counts[0.2] <= 10
    assert counts[2.0] >= 40


def test_deck_fragment_check_stays_within_the_pair_cutoff() -> None:
    """The deck's on-line fragment count joins spheres within 0.1 a; where h_c = 12 h0 is shorter
    (h0 = 4 nm at a = 1 um: h_c = 0.048 a) it joins within h_c, since LIGGGHTS' cluster/atom
    stops a run whose cutoff exceeds the pair cutoff 2a + h_c."""
    for h0, gap in ((4e-8, 0.1e-6), (4e-9, 48e-9)):
        p = scene.resolved_parameters({"Fa": 0.2, "h0": h0}, {})
        v = scene.deck_variables(p, scene.time_step(p), "agglomerate.data")
        assert v["clcut"] == pytest.approx(2 * p["radius"] + gap, rel=1e-12)
        assert v["clcut"] <= 2 * p["radius"] + v["hc"] * (1 + 1e-12)


def test_fa_axis_sets_the_shear_rate() -> None:
    p = scene.resolved_parameters({"Fa": 0.1}, {"radius": 2e-6})
    fa = frag.fragmentation_number(p["eta"], p["gdot"], p["radius"], p["hamaker"], p["h0"])
    assert float(fa) == pytest.approx(0.1, rel=1e-12)


def test_scene_sweep_ends_in_master_curves(tmp_path: Path) -> None:
    """A tiny sweep of the scene through Snakemake: runs to a steady state
    (or its maximum), collects, fits and draws."""
    config = {
        "results": str(tmp_path / "res"),
        "engine": {"mpi_ranks": 1, "timeout_s": 300},
        "scenes": {
            "shear_fragmentation": {
                "agglomerate": {"n": 48},
                "fixed": {"min_strain": 3.0, "window": 2, "max_strain": 8.0, "h0": 4e-8},
                "sweep": {"gdot": [3.0, 10.0, 30.0], "seed": [2, 3]},
            }
        },
    }
    proc = snakemake(config, tmp_path, "--cores", "2")
    assert proc.returncode == 0, proc.stdout[-3000:]
    res = tmp_path / "res"
    assert (res / "figures" / "shear_fragmentation_master_curves.png").stat().st_size > 10_000
    table = pd.read_csv(res / "shear_fragmentation" / "summary.csv")
    assert len(table) == 6 and sorted(table["seed"].unique()) == [2, 3]
    # the seed axis: one CCA agglomerate per seed, each the generator's for that seed
    for s in (2, 3):
        units = pd.read_csv(
            res / "shear_fragmentation" / "agglomerate" / f"seed~{float(s)}" / "cca_unit_radius.csv"
        )
        expected = cca.make_cca(48, 1.8, 1.3, 1.0, seed=s).positions
        assert np.allclose(units[["x", "y", "z"]].to_numpy(), expected, atol=1e-9)
    # Fa from each run's parameters, by its definition
    fa = frag.fragmentation_number(
        table["eta"], table["gdot"], table["radius"], table["hamaker"], table["h0"]
    )
    assert np.allclose(table["Fa"], fa, rtol=1e-12)
    # stronger shear, more fragments
    t = table.sort_values("Fa")
    assert t["n_fragments"].iloc[-1] > t["n_fragments"].iloc[0]
    series = pd.read_csv(next((res / "shear_fragmentation" / "runs").rglob("timeseries.csv")))
    # the deck's own fragment count (cluster/atom) equals the analysis' count
    assert np.array_equal(series["n_fragments"].to_numpy(), series["n_fragments_deck"].to_numpy())
    fit = pd.read_csv(res / "shear_fragmentation" / "fit.csv")
    assert set(fit["quantity"]) == set(scene.OBSERVABLES)
    assert (fit["errors_from"] == "realizations").any()
    # the criteria beside the scene's: touching spheres make at least as many fragments
    assert (table["n_fragments_contact"] >= table["n_fragments"]).all()
    assert (table["n_fragments_hc"] <= table["n_fragments"]).all()


def test_scene_np2_equals_serial(tmp_path: Path) -> None:
    """hamaker + Hertz-Mindlin history + exact drag in the open box: mpirun -np 2 gives the serial run."""
    from agglo.io import read_dump
    from agglo.liggghts import run_deck
    from agglo.paths import repo_root

    scene.generate_agglomerate({"n": 64, "seed": 5}, tmp_path / "a.csv", tmp_path / "a.json")
    params = scene.resolved_parameters({"gdot": 6.0}, {"max_strain": 2.0, "min_strain": 2.0})
    limits = scene.time_step(params)
    data = tmp_path / "agg.data"
    scene.write_scaled_data(tmp_path / "a.csv", params["radius"], params["density"], data)
    variables = scene.deck_variables(params, limits, str(data))
    frames = {}
    for ranks in (1, 2):
        work = tmp_path / f"np{ranks}"
        run_deck(repo_root() / scene.DECK, work, variables, nprocs=ranks, timeout=120)
        frames[ranks] = read_dump(work / "frames.dump")
    a, b = frames[1], frames[2]
    assert len(a) == len(b) and a["step"].max() > 1000
    for col in ("x", "y", "z"):
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-9 * params["radius"]), col


def test_vdw_and_drag_continue_through_restart(tmp_path: Path) -> None:
    """One run of n1 + n2 steps that writes a restart file at n1 against n2 more from that file
    (properties given again, no pair_style): positions, velocities and spins to round-off."""
    from agglo.io import read_dump
    from agglo.liggghts import run_deck
    from conftest import DECKS

    scene.generate_agglomerate({"n": 64, "seed": 6}, tmp_path / "a.csv", tmp_path / "a.json")
    params = scene.resolved_parameters({"gdot": 6.0}, {})
    limits = scene.time_step(params)
    data = tmp_path / "agg.data"
    scene.write_scaled_data(tmp_path / "a.csv", params["radius"], params["density"], data)
    base = {
        "data": str(data),
        "n1": 2000,
        "n2": 2000,
        "E": limits["youngs_modulus"],
        "dt": limits["dt"],
        "gdot": 6.0,
    }
    work = tmp_path / "w"
    run_deck(DECKS / "vdw_restart.in", work, {**base, "restart": 0, "out": "straight.txt"}, timeout=120)
    run_deck(DECKS / "vdw_restart.in", work, {**base, "restart": 1, "out": "restarted.txt"}, timeout=120)
    a = read_dump(work / "straight.txt")
    b = read_dump(work / "restarted.txt")
    a_span = float(np.ptp(a["x"]))
    # round-off: the restart file is written during the run (`restart N`), whose contact
    # history LIGGGHTS 3.8 left stale (2.4e-6 in velocities) until the plugin refreshed it
    for col in ("x", "y", "z"):
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-12 * a_span), col
    for col in ("vx", "vy", "vz", "omegax", "omegay", "omegaz"):
        scale = float(np.abs(a[col]).max()) + 1e-300
        assert np.allclose(a[col], b[col], rtol=0, atol=1e-10 * scale), col
