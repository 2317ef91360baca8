"""The validation sweeps' collection (agglo validate): readings of seed 003's sigma_p on a
constructed stress history with a known peak, and the files written from a finished sweep."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.validation import collect, fit_markdown, impact_readings


def _triangle(peak: float, t0: float, width: float, dt: float, n: int) -> pd.DataFrame:
    t = np.arange(1, n + 1) * dt
    s = np.maximum(0.0, peak * (1 - np.abs(t - t0) / width))
    return pd.DataFrame({"t": t, "sigma_zz": s, "sigma_zz_all_pairs": 1.5 * s})


def test_impact_readings_of_a_triangular_peak() -> None:
    """sigma(t) = S (1 - |t - t0|/w) sampled every dt with the apex on a sample: the five
    largest are the apex and two samples on each side, mean S (1 - 6 dt/(5 w)); every pair
    1.5 S (...); a coarser sampling every k dt (k from t g/v0 = tau: k = tau v0/(g dt)) keeps
    the apex (at sample index 0 mod k) and its neighbours k dt apart: S (1 - 6 k dt/(5 w))."""
    dt, peak, width, g, v0 = 4e-6, 2.0e5, 2e-4, 9.81, 3.924  # tau = 1e-4 -> k = 10 samples
    t0 = 400 * dt  # sample 399, moved to index 300 (0 mod 10 and mod 100) by dropping 99
    stress = _triangle(peak, t0, width, dt, 800).iloc[99:].reset_index(drop=True)
    summary = pd.Series({"gamma": 1.0, "eta": 0.1, "v0": v0, "sigma_c": 1e3, "I_CS": 0.2})
    row = impact_readings([(summary, stress)], g=g).iloc[0]
    assert row["sigma_p_over_sigma_c"] == pytest.approx(peak * (1 - 1.2 * dt / width) / 1e3, rel=1e-9)
    assert row["sigma_p_all_pairs_over_sigma_c"] == pytest.approx(
        1.5 * row["sigma_p_over_sigma_c"], rel=1e-12
    )
    assert row["sigma_p_around_peak_over_sigma_c"] == pytest.approx(row["sigma_p_over_sigma_c"], rel=1e-12)
    k = 10
    expected = peak * (1 - 1.2 * k * dt / width) / 1e3
    assert row["sigma_p_tau1e-4_over_sigma_c"] == pytest.approx(expected, rel=1e-9)
    # tau = 1e-3: k = 100 > the peak's half width (50 samples): only the apex is non-zero
    assert row["sigma_p_tau1e-3_over_sigma_c"] == pytest.approx(peak / 5 / 1e3, rel=1e-9)


def test_collect_writes_the_sweep_results_and_the_fit_table(tmp_path: Path) -> None:
    results = tmp_path / "results"
    (results / "erosion").mkdir(parents=True)
    (results / "figures").mkdir()
    pd.DataFrame({"K_e": [1.0]}).to_csv(results / "erosion" / "summary.csv", index=False)
    fit = pd.DataFrame(
        {
            "parameter": ["a", "x0"],
            "value": [0.05, np.nan],
            "stderr": [0.01, np.nan],
            "published": [0.045, 0.05],
        }
    )
    fit.to_csv(results / "erosion" / "fit.csv", index=False)
    (results / "figures" / "erosion_master_curve.png").write_bytes(b"png")
    written = collect("erosion", results, tmp_path / "docs")
    assert sorted(p.name for p in written) == ["erosion_master_curve.png", "fit.csv", "fit.md", "summary.csv"]
    text = (tmp_path / "docs" / "fit.md").read_text()
    assert "| a | 0.05 ± 0.01 | 0.045 |" in text and "| x0 | not fitted | 0.05 |" in text
    assert fit_markdown(fit).count("\n") == 3
    with pytest.raises(FileNotFoundError, match="impact"):
        collect("impact", results, tmp_path / "docs")
    with pytest.raises(ValueError, match="granular_gas"):
        collect("granular_gas", results, tmp_path / "docs")


def test_validation_destinations() -> None:
    """A scene's main sweep writes docs/validation/<scene>, an arm <scene>_<arm> a folder below it."""
    from agglo.validation import OUTPUTS, destination

    assert destination("raft") == Path("docs/validation/raft")
    assert destination("raft_rho") == Path("docs/validation/raft/rho")
    assert destination("compression_stiffness") == Path("docs/validation/compression/stiffness")
    assert destination("shear_fragmentation_h0") == Path("docs/validation/shear_fragmentation/h0")
    assert all(destination(s).parts[:3] == ("docs", "validation", OUTPUTS[s][0]) for s in OUTPUTS)


def test_raft_collect_writes_the_reproduction_table(tmp_path: Path) -> None:
    """From constructed runs (exponential tails with N_c = 3 gdot^-0.7, three realizations, two
    rates) the raft collect recomputes the fits, with errors from the realizations, and writes the
    reproduction table against seed 002's beta and delta."""
    rng = np.random.default_rng(5)
    results = tmp_path / "results"
    rows = []
    for g in (0.5, 2.0):
        for r in (1, 2, 3):
            run = results / "raft" / "liggghts" / "runs" / f"gdot~{g}_realization~{r}.0"
            run.mkdir(parents=True)
            n = 1 + np.floor(rng.exponential(3.0 * g**-0.7, 3000)).astype(int)
            pd.DataFrame(
                {"step": 0, "method": "bridges", "cluster": np.arange(len(n)), "n": n, "rg": n ** (1 / 1.56)}
            ).to_csv(run / "clusters.csv", index=False)
            summary = pd.DataFrame([{"engine": "liggghts", "gdot": g, "realization": r}])
            summary.to_csv(run / "summary.csv", index=False)
            rows.append(summary)
    pd.concat(rows).to_csv(results / "raft" / "summary.csv", index=False)
    pd.DataFrame({"quantity": ["beta"], "value": [0.0]}).to_csv(results / "raft" / "fit.csv", index=False)
    (results / "figures").mkdir()
    (results / "figures" / "raft_cluster_statistics.png").write_bytes(b"png")
    written = {p.name for p in collect("raft", results, tmp_path / "docs")}
    assert {"reproduction.md", "reproduction.csv", "realizations.csv", "fit.csv"} <= written
    table = pd.read_csv(tmp_path / "docs" / "reproduction.csv")
    beta = table[table["quantity"] == "beta"].iloc[0]
    assert beta["errors_from"] == "realizations" and beta["realizations"] == 3
    assert abs(beta["measured"] - 0.7) < 4 * beta["error"] + 0.02 and beta["published"] == 0.68
    assert beta["ratio"] == pytest.approx(beta["measured"] / 0.68)
    assert "| liggghts | beta |" in (tmp_path / "docs" / "reproduction.md").read_text()
    # the figure was redrawn from the runs (not the placeholder copied)
    assert (tmp_path / "docs" / "raft_cluster_statistics.png").stat().st_size > 10_000


def test_shear_fragmentation_collect_tests_the_independence_claim(tmp_path: Path) -> None:
    """From constructed runs of two contexts (a = 1, 2 um) whose observables follow one power law
    of Fa with run-to-run noise, three CCA seeds each, the collect writes exponents with errors from
    the seeds and an agreement table that finds the contexts in agreement (a jackknife error from
    five seeds is itself uncertain: no single p-value is required to be large, their median is);
    means per context and Fa."""
    from agglo.scenes.shear_fragmentation import OBSERVABLES

    rng = np.random.default_rng(9)
    exponents = {"n_fragments": 0.7, "rg_over_a": -0.3, "packing_density": 0.12, "coordination": -0.2}
    rows = []
    for a in (1e-6, 2e-6):
        for seed in range(1, 6):
            for fa in np.geomspace(0.05, 1.0, 5):
                row = {"Fa": fa, "radius": a, "hamaker": 1e-20, "h0": 4e-8, "seed": seed, "steady": True}
                row.update(
                    {"n_particles": 256, "steps": 1000, "wall_seconds": 1.0, "dt": 1e-5, "strain": 20.0}
                )
                for q, alpha in exponents.items():
                    for suffix in ("", "_contact", "_hc"):
                        row[f"{q}{suffix}"] = 2.0 * fa**alpha * math.exp(rng.normal(0, 0.03))
                    row[f"{q}_std"] = 0.01
                rows.append(row)
    results = tmp_path / "results"
    (results / "shear_fragmentation").mkdir(parents=True)
    pd.DataFrame(rows).to_csv(results / "shear_fragmentation" / "summary.csv", index=False)
    pd.DataFrame({"quantity": ["x"]}).to_csv(results / "shear_fragmentation" / "fit.csv", index=False)
    (results / "figures").mkdir()
    (results / "figures" / "shear_fragmentation_master_curves.png").write_bytes(b"png")
    written = {p.name for p in collect("shear_fragmentation", results, tmp_path / "docs")}
    assert {"agreement.csv", "agreement.md", "means.csv", "fit.csv"} <= written
    fit = pd.read_csv(tmp_path / "docs" / "fit.csv")
    assert (fit["errors_from"] == "realizations").all()
    for q, alpha in exponents.items():
        row = fit[(fit["quantity"] == q) & (fit["group"] == "all")].iloc[0]
        assert abs(row["alpha"] - alpha) < 4 * row["alpha_stderr"] + 0.01
    agreement = pd.read_csv(tmp_path / "docs" / "agreement.csv")
    assert set(agreement["quantity"]) >= set(OBSERVABLES) and len(agreement) == 3 * len(OBSERVABLES)
    assert (agreement["contexts"] == 2).all() and agreement["p"].median() > 0.05
    means = pd.read_csv(tmp_path / "docs" / "means.csv")
    assert len(means) == 10 and (means["runs"] == 5).all()
