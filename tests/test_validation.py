"""The validation sweeps' collection (agglo validate): readings of seed 003's sigma_p on a
constructed stress history with a known peak, and the files written from a finished sweep."""

from __future__ import annotations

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
    with pytest.raises(ValueError, match="raft"):
        collect("raft", results, tmp_path / "docs")
