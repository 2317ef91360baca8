"""Analysis package: fits recover published parameters, observables by hand."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.observables import dimensionless as dl
from agglo.observables import fitting
from agglo.observables.impact import impact_velocity, peak_strength, sigma_zz
from agglo.workflow import expand_axis, sweep_table

RNG = np.random.default_rng(2026)


def within(fit: pd.DataFrame, truth: dict[str, float], nsigma: float = 3.0) -> None:
    for _, row in fit.iterrows():
        true = truth[row["parameter"]]
        assert np.isfinite(row["stderr"]) and row["stderr"] > 0
        assert abs(row["value"] - true) <= nsigma * row["stderr"], (
            row["parameter"],
            row["value"],
            true,
            row["stderr"],
        )


def test_im_collapse_recovers_seed001_parameters() -> None:
    pub = fitting.PUBLISHED["erosion"]
    n = 160
    inertial = 10 ** RNG.uniform(-3, -0.5, n)
    stokes = 10 ** RNG.uniform(-4, -1, n)
    xi = RNG.uniform(0.3, 1.2, n)
    truth = {"beta": pub["beta"], "a": pub["a"], "x0": pub["x0"], "alpha": pub["alpha"]}
    clean = fitting.im_collapse_model(np.vstack([inertial, stokes, xi]), *truth.values())
    keep = clean > 0.02 * clean.max()
    sigma = 0.03 * clean[keep]
    noisy = clean[keep] + RNG.normal(0, sigma)
    fit = fitting.fit_im_collapse(inertial[keep], stokes[keep], xi[keep], noisy, sigma=sigma)
    assert list(fit["parameter"]) == ["beta", "a", "x0", "alpha"]
    within(fit, truth)
    assert fit["reduced_chi2"].iloc[0] == pytest.approx(1.0, abs=0.4)


def test_ics_strength_and_deposit_fits_recover_seed003() -> None:
    x = np.geomspace(0.02, 1.0, 60)
    s = fitting.PUBLISHED["impact_strength"]
    y = fitting.quadratic(x, s["a"], s["b"], s["c"])
    sigma = 0.03 * y
    within(fitting.fit_quadratic(x, y + RNG.normal(0, sigma), sigma), {"a": s["a"], "b": s["b"], "c": s["c"]})
    d = fitting.PUBLISHED["impact_deposit"]
    y = fitting.inverse_power(x, d["d"], d["n"])
    sigma = 0.01 * y
    within(fitting.fit_inverse_power(x, y + RNG.normal(0, sigma), sigma), {"d": d["d"], "n": d["n"]})


def test_exponential_tail_and_power_law() -> None:
    n = np.arange(1, 80, dtype=float)
    p = fitting.exponential_tail(n, 0.3, 12.5)
    sigma = 0.02 * p
    within(fitting.fit_exponential_tail(n, p + RNG.normal(0, sigma), sigma), {"a": 0.3, "xc": 12.5})
    gdot = np.geomspace(0.01, 1, 20)
    nc = 4.0 * gdot**-0.68
    sigma = 0.02 * nc
    within(fitting.fit_power_law(gdot, nc + RNG.normal(0, sigma), sigma), {"a": 4.0, "alpha": -0.68})


def test_fit_needs_enough_points() -> None:
    with pytest.raises(ValueError, match="need more than 3 finite points"):
        fitting.fit_quadratic([0.1, 0.2, 0.3], [1.0, 2.0, 3.0])


def test_dimensionless_numbers() -> None:
    # hand values: gdot = 10 1/s, d = 1 mm, rho = 2600, sigma_p = 1 kPa
    assert dl.inertial_number(10, 1e-3, 2600, 1e3) == pytest.approx(10 * 1e-3 * np.sqrt(2.6))
    assert dl.stokes_number(2600, 10, 1e-3, 1e-3) == pytest.approx(26.0)
    assert dl.capillary_number(1e-3, 10, 1e-3, 0.072) == pytest.approx(1e-5 / 0.072)
    assert dl.cohesion_index(0.072, 0.0, 1e3, 1e-3) == pytest.approx(np.pi * 0.072)
    ca, st = 0.2, 5.0
    assert dl.capillary_stokes_number(ca, st) == pytest.approx(1.0)
    # I_CS does not depend on eta: Ca St = rho d^3 gdot^2 / gamma
    ics = dl.capillary_stokes_number(
        dl.capillary_number(3.0, 10, 1e-3, 1.0), dl.stokes_number(2600, 10, 1e-3, 3.0)
    )
    assert ics == pytest.approx(np.sqrt(2600 * 1e-9 * 100 / 1.0))
    assert dl.fragmentation_number(1e-3, 1e-6, 100.0, 1e-9) == pytest.approx(
        6 * np.pi * 1e-3 * 1e-12 * 100 / 1e-9
    )
    assert dl.modified_inertial_number(0.0625, 1.0, 2.0, 1.0) == pytest.approx(0.5 / (2 * 2))


def test_sigma_zz_of_two_bonds_by_hand() -> None:
    pairs = pd.DataFrame(
        {
            "step": [5, 5],
            "z_i": [1.0e-3, 0.5e-3],
            "z_j": [0.0, 1.5e-3],
            "id_i": [1, 3],
            "id_j": [2, 4],
            "fz": [2.0, -1.0],  # compressive: i pushed away from j in both bonds
        }
    )
    out = sigma_zz(pairs, volume=2.0e-9)
    # (2.0 * 1e-3 + (-1.0) * (-1e-3)) / 2e-9 = 1.5e6 Pa
    assert out["sigma_zz"].iloc[0] == pytest.approx(1.5e6)
    assert out["n_pairs"].iloc[0] == 2
    with pytest.raises(ValueError, match="volume"):
        sigma_zz(pairs, volume=0.0)


def test_peak_strength_uses_five_largest_points() -> None:
    s = pd.DataFrame({"sigma_zz": [0, 1, 9, 10, 11, 12, 13, 2, 0]})
    mean, std = peak_strength(s)
    assert mean == pytest.approx(11.0) and std == pytest.approx(np.std([9, 10, 11, 12, 13], ddof=1))


def test_impact_velocity_from_free_fall_series() -> None:
    g, v0, h, dt = 9.81, 2.0, 1.0e-3, 1e-5
    t = np.arange(0, 60) * dt
    z = h - v0 * t - 0.5 * g * t**2
    vz = -v0 - g * t
    hit = np.argmax(z <= 0)
    vz[hit:] *= 0.3  # the plane stops it
    z[hit:] = 0.0
    series = pd.DataFrame({"t": t, "vz_cm": vz, "z_low": z})
    v_i, t_i = impact_velocity(series, g)
    assert v_i == pytest.approx(np.sqrt(v0**2 + 2 * g * h), rel=1e-12)
    assert t_i == pytest.approx((v_i - v0) / g, rel=1e-9)


def test_sweep_axes() -> None:
    assert expand_axis([1, 2]) == [1.0, 2.0]
    assert expand_axis({"log": [0.001, 1.0, 4]}) == [0.001, 0.01, 0.1, 1.0]
    assert expand_axis({"lin": [1.0, 2.0, 3]}) == [1.0, 1.5, 2.0]
    table = sweep_table({"gamma": [1.0, 2.0], "eta": {"log": [0.01, 1.0, 3]}})
    assert list(table.columns) == ["gamma", "eta"] and len(table) == 6
    with pytest.raises(ValueError, match="sweep axis"):
        expand_axis({"geom": [1, 2, 3]})


@pytest.mark.parametrize(
    "axis, words",
    [
        ([1.0, float("nan")], "nan is not a finite number"),
        ([float("inf")], "inf is not a finite number"),
        ({"lin": [0.01, 1, 2.5]}, "n = 2.5 must be an integer >= 1"),
        ({"lin": [0.01, 1, 0]}, "n = 0 must be an integer >= 1"),
        ({"log": [0.0, 1, 3]}, "lo and hi must be > 0"),
        ({"log": [1e-3, float("inf"), 3]}, "lo and hi must be finite"),
    ],
)
def test_sweep_axes_refuse_what_they_cannot_run(axis: object, words: str) -> None:
    """A NaN or infinite value, or a count that is not a whole number, is named (``int(2.5)``
    ran 2 points before)."""
    with pytest.raises(ValueError, match=re.escape(words)):
        expand_axis(axis)


def test_deposit_height_ignores_detached_fragments() -> None:
    from agglo.observables.impact import deposit_height

    snap = pd.DataFrame(
        {
            "id": [1, 2, 3, 4, 5],
            "z": [1.0, 3.0, 5.0, 20.0, 22.0],
            "radius": [1.0] * 5,
            "c_br[1]": [1, 2, 1, 1, 1],
        }
    )
    pairs = pd.DataFrame({"id_i": [1, 2, 4], "id_j": [2, 3, 5]})
    # cluster {1,2,3} from z = 0 to 6; the rebounding pair {4,5} does not count
    assert deposit_height(snap, pairs) == pytest.approx(6.0)
    assert deposit_height(snap) == pytest.approx(23.0 - 0.0)


def test_erosion_rate_and_cumulative_erosion() -> None:
    from agglo.observables.erosion import cumulative_erosion, erosion_rate

    t = np.linspace(0.0, 1.0, 101)
    c_e = np.where(t < 0.3, 0.0, 0.5 * (t - 0.3))
    k, err = erosion_rate(t, c_e, t_start=0.3)
    assert k == pytest.approx(0.5, rel=1e-12) and err < 1e-12
    snaps = pd.DataFrame(
        {
            "step": [0, 0, 0, 0, 5, 5, 5, 5],
            "type": [2, 2, 3, 1, 2, 2, 3, 1],
            "c_br[1]": [2, 1, 1, 0, 0, 1, 0, 0],
            "c_br[2]": [0, 0, 0, 0, 2, 1, 1, 0],
        }
    )
    out = cumulative_erosion(snaps, {"A": 2, "B": 3}).set_index("step")
    assert out.loc[0, "C_e_A"] == 0.0 and out.loc[5, "C_e_A"] == 0.5 and out.loc[5, "C_e_B"] == 1.0


def test_erosion_rate_readings_and_steadiness_of_a_synthetic_erosion() -> None:
    """C_e(t) = a (1 - exp(-t/tau)) + k t: a transient on a steady slope k.  After the
    transient the fit and the secant (Eq. 15's Delta C_e / Delta t) both give k and the
    slope is steady (ratio 1); over the whole run the secant includes the transient; a
    slowing erosion C_e ~ sqrt(t) is not steady: over halves [a, b], [b, c] of the window
    the slopes are about 1/(sqrt a + sqrt b) and 1/(sqrt b + sqrt c)."""
    from agglo.observables.erosion import erosion_rate, erosion_steadiness

    a, tau, k = 0.2, 0.02, 0.8
    t = np.linspace(0.0, 0.5, 501)
    c_e = a * (1 - np.exp(-t / tau)) + k * t
    t_start = 0.3  # 15 tau: the transient is down to 3e-7
    fit, _ = erosion_rate(t, c_e, t_start)
    secant, _ = erosion_rate(t, c_e, t_start, reading="secant")
    assert fit == pytest.approx(k, rel=1e-5) and secant == pytest.approx(k, rel=1e-5)
    assert erosion_steadiness(t, c_e, t_start) == pytest.approx(1.0, abs=1e-4)
    whole, _ = erosion_rate(t, c_e, 0.0, reading="secant")
    assert whole == pytest.approx((c_e[-1] - c_e[0]) / 0.5, rel=1e-12) and whole > 1.4 * k
    slowing = np.sqrt(t / 0.5)
    expected = (np.sqrt(0.25) + np.sqrt(0.375)) / (np.sqrt(0.375) + np.sqrt(0.5))
    assert erosion_steadiness(t, slowing, 0.25) == pytest.approx(expected, rel=1e-2)
    with pytest.raises(ValueError, match="reading"):
        erosion_rate(t, c_e, t_start, reading="mean")


def test_erosion_summary_uses_agglomerate_a_and_the_imposed_shear_rate() -> None:
    """Seed 001's definitions on a constructed run: K_e is agglomerate A's slope of C_e(t)
    (B's reported beside it), the shear rate is the imposed v/h ("gdot = v/h ... h the height
    of the flow") in I = gdot d sqrt(rho/sigma_p), St = rho gdot d^2/eta and K_e/gdot; the
    bed's measured profile (here 0.6 v/h) is only a diagnostic."""
    from agglo.observables.erosion import summarize

    d_w, z_bottom, gap, v = 2e-3, 0.0, 20e-3, 0.3
    z_top = z_bottom + 0.5 * d_w + gap + 0.855 * d_w  # the plate's centre of mass: its face is gap above
    t = np.linspace(0.0, 1.0, 201)
    n_a, n_b, k_a, k_b = 150, 150, 0.4, 0.1
    series = pd.DataFrame(
        {
            "t": t,
            "eroded_A": np.round(n_a * k_a * t),
            "eroded_B": np.round(n_b * k_b * t),
            "fx_bottom": 40.0 * 1e-4,
            "fz_bottom": -100.0 * 1e-4,
            "z_top": z_top,
            "v_top": v,
        }
    )
    gdot = v / gap
    z = np.linspace(z_bottom + 0.5 * d_w, z_bottom + 0.5 * d_w + gap, 60)
    snaps = pd.DataFrame({"step": 1, "type": 1, "z": z, "vx": 0.6 * gdot * (z - z[0])})
    rho, sigma_p, d, eta = 2600.0, 100.0, 1.0e-3, 1.0e-3
    bed = dict(
        area=1e-4,
        sigma_p=sigma_p,
        d_mean=d,
        rho=rho,
        gamma=0.072,
        eta=eta,
        z_bottom=z_bottom,
        wall_diameter=d_w,
    )
    row = summarize(series, snaps, n_wet={"A": n_a, "B": n_b}, **bed).iloc[0]
    assert row["K_e"] == row["K_e_A"] == pytest.approx(k_a, rel=0.01)
    assert row["K_e_B"] == pytest.approx(k_b, rel=0.02) and row["K_e_mean"] == pytest.approx(
        (k_a + k_b) / 2, rel=0.02
    )
    assert row["gdot"] == pytest.approx(gdot, rel=1e-12)
    assert row["gdot_measured"] == pytest.approx(0.6 * gdot, rel=1e-9)
    assert row["I"] == pytest.approx(gdot * d * math.sqrt(rho / sigma_p), rel=1e-12)
    assert row["St"] == pytest.approx(rho * gdot * d**2 / eta, rel=1e-12)
    assert row["K_e_over_gdot"] == pytest.approx(row["K_e_A"] / gdot, rel=1e-12)
    assert row["K_e_over_gdot_B"] == pytest.approx(row["K_e_B"] / gdot, rel=1e-12)
    with pytest.raises(ValueError, match="primary"):
        summarize(series, snaps, n_wet={"B": n_b}, **bed)


def test_velocity_profile_tells_a_spread_shear_from_a_confined_one() -> None:
    """Two constructed snapshots of a bed between z_b and a plate that rises: the linear
    Couette profile v_x = v (z - z_b)/h gives each bin's centre and a measured slope of v/h;
    a profile confined under the plate (v_x = v above 0.85 h, 0 below) gives empty shear in the
    middle (slope 0) and the plate's speed in the top bin only.  Wall particles and particles
    outside the gap are not counted; a bin without particles is NaN, not zero."""
    from agglo.observables.erosion import velocity_profile

    z_b, v = 1e-3, 0.25
    tops = pd.Series({100: 21e-3, 200: 22e-3})
    frames = []
    for step, top in tops.items():
        h = top - z_b
        z = z_b + h * (np.arange(400) + 0.5) / 400
        z = z[(z - z_b < 0.3 * h) | (z - z_b > 0.4 * h)]  # bin 3 of 10 left empty
        vx = v * (z - z_b) / h if step == 100 else np.where(z - z_b > 0.85 * h, v, 0.0)
        bed = pd.DataFrame({"step": step, "type": 1 + np.arange(len(z)) % 3, "z": z, "vx": vx})
        wall = pd.DataFrame({"step": step, "type": 4, "z": [z_b, top, top + 1e-3], "vx": [0, v, v]})
        frames += [bed, wall]
    prof = velocity_profile(pd.concat(frames), z_b, tops, v, n_bins=10)
    lin, conf = prof[prof["step"] == 100], prof[prof["step"] == 200]
    assert list(lin["z_over_h"]) == pytest.approx([(b + 0.5) / 10 for b in range(10)])
    full = lin.dropna(subset=["vx_over_v"])
    assert np.allclose(full["vx_over_v"], full["z_over_h"], atol=1e-12)
    assert lin["vx_over_v"].isna().sum() == 1 and lin.loc[lin["n"] == 0, "z_over_h"].item() == 0.35
    assert lin["n"].sum() == 360  # the 40 of the empty bin gone, no wall particle counted
    assert lin["gdot_measured_over_nominal"].iloc[0] == pytest.approx(1.0, rel=1e-9)
    assert conf["gdot_measured_over_nominal"].iloc[0] == pytest.approx(0.0, abs=1e-12)
    assert conf["vx_over_v"].iloc[:8].dropna().abs().max() == 0.0
    assert 0.0 < conf["vx_over_v"].iloc[8] < conf["vx_over_v"].iloc[9] == 1.0
    with pytest.raises(ValueError, match="v_top"):
        velocity_profile(pd.concat(frames), z_b, tops, 0.0)


def test_confining_stress_from_the_cohesion_index() -> None:
    """Seed 001's gamma_s range 0.057-0.458 N/m spans its xi = 1-8 (Eq. 8, theta = 0) at one
    sigma_p: pi gamma / (xi <d>), 165 Pa for <d> = 1.085 mm; the round trip gives xi back."""
    d = 1.085e-3
    lo, hi = dl.confining_stress(1.0, 0.057, d), dl.confining_stress(8.0, 0.458, d)
    assert lo == pytest.approx(math.pi * 0.057 / d, rel=1e-12) == pytest.approx(165.0, rel=0.01)
    assert hi == pytest.approx(lo, rel=0.01)
    assert dl.cohesion_index(0.2, 0.0, dl.confining_stress(3.0, 0.2, d), d) == pytest.approx(3.0, rel=1e-12)


def test_im_collapse_with_fixed_beta() -> None:
    pub = fitting.PUBLISHED["erosion"]
    n = 60
    inertial = 10 ** RNG.uniform(-3, -0.5, n)
    stokes = np.full(n, 100.0)  # St >> beta: beta has no effect
    xi = RNG.uniform(0.3, 1.2, n)
    clean = fitting.im_collapse_model(
        np.vstack([inertial, stokes, xi]), pub["beta"], pub["a"], pub["x0"], pub["alpha"]
    )
    keep = clean > 0.02 * clean.max()
    sigma = 0.03 * clean[keep]
    fit = fitting.fit_im_collapse(
        inertial[keep],
        stokes[keep],
        xi[keep],
        clean[keep] + RNG.normal(0, sigma),
        sigma=sigma,
        beta=pub["beta"],
    )
    assert list(fit["parameter"]) == ["beta", "a", "x0", "alpha"] and np.isnan(fit["stderr"].iloc[0])
    within(fit.iloc[1:], {"a": pub["a"], "x0": pub["x0"], "alpha": pub["alpha"]})


def test_python_is_formatted_and_lint_clean() -> None:
    """black and ruff (settings in pyproject.toml) over the project's Python."""
    import subprocess
    import sys

    from conftest import ROOT

    paths = [str(ROOT / p) for p in ("analysis", "tests", "benchmarks", "workflows/scripts", "yade_scripts")]
    black = subprocess.run(
        [sys.executable, "-m", "black", "--check", "-q", *paths], capture_output=True, text=True
    )
    assert black.returncode == 0, black.stderr[-2000:]
    ruff = subprocess.run([sys.executable, "-m", "ruff", "check", *paths], capture_output=True, text=True)
    assert ruff.returncode == 0, ruff.stdout[-2000:]


def test_vtk_and_rendering_of_a_known_frame(tmp_path: Path) -> None:
    """Legacy VTK of three spheres read back value by value; a rendered frame is not blank, an
    empty canvas is."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from agglo import pictures

    frame = pd.DataFrame(
        {
            "x": [0.0, 1e-3, 2e-3],
            "y": [0.0, 0.0, 1e-3],
            "z": [0.0, 5e-4, 0.0],
            "radius": [5e-4, 4e-4, 3e-4],
            "bridges": [1, 2, 1],
        }
    )
    path = pictures.write_vtk(frame, tmp_path / "f.vtk", scalars=("bridges",))
    lines = path.read_text().splitlines()
    assert lines[4] == "POINTS 3 double"
    pts = np.array([[float(v) for v in ln.split()] for ln in lines[5:8]])
    assert np.array_equal(pts, frame[["x", "y", "z"]].to_numpy())
    k = lines.index("SCALARS bridges double 1")
    assert [float(v) for v in lines[k + 2 : k + 5]] == [1.0, 2.0, 1.0]
    img = pictures.before_after([frame, frame], ["a", "b"], tmp_path / "p.png", color="bridges")
    assert not pictures.is_blank(img)
    fig = plt.figure()
    fig.savefig(tmp_path / "blank.png")
    assert pictures.is_blank(tmp_path / "blank.png")


def test_peak_strength_readings_differ_where_the_peak_is_a_spike() -> None:
    """Seed 003's "five data points closest to the peak value": the five largest values, or
    the five samples around the largest in time (shifted inward at the series' ends)."""
    s = pd.DataFrame({"sigma_zz": [0.0, 1.0, 20.0, 2.0, 3.0, 15.0, 14.0, 13.0, 12.0, 0.0]})
    assert peak_strength(s)[0] == pytest.approx((20 + 15 + 14 + 13 + 12) / 5)
    assert peak_strength(s, reading="around_peak")[0] == pytest.approx((0 + 1 + 20 + 2 + 3) / 5)
    edge = pd.DataFrame({"sigma_zz": [9.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]})
    assert peak_strength(edge, reading="around_peak")[0] == pytest.approx((9 + 1 + 2 + 3 + 4) / 5)
    assert peak_strength(edge, npoints=3, reading="around_peak")[0] == pytest.approx(4.0)
    with pytest.raises(ValueError, match="reading"):
        peak_strength(s, reading="first")


def test_proximity_pairs_join_particles_within_reach() -> None:
    """Unequal spheres: 1-2 touch (overlap), 2-3 at a gap of 0.05 (within reach 0.1), 3-4 at
    0.2 (beyond); the deposit is the cluster {1, 2, 3}, from the bottom of 1 to the top of 3."""
    from agglo.observables.impact import deposit_height, deposit_members, proximity_pairs

    snap = pd.DataFrame(
        {
            "id": [1, 2, 3, 4],
            "x": [0.0, 0.0, 0.0, 0.0],
            "y": [0.0, 0.0, 0.0, 0.0],
            "z": [1.0, 2.9, 4.45, 6.65],  # radii 1, 1, 0.5, 1.5
            "radius": [1.0, 1.0, 0.5, 1.5],
            "c_br[1]": [1, 1, 1, 1],
        }
    )
    pairs = proximity_pairs(snap, reach=0.1)
    assert sorted(map(tuple, pairs[["id_i", "id_j"]].to_numpy().tolist())) == [(1, 2), (2, 3)]
    assert deposit_height(snap, pairs) == pytest.approx(4.95 - 0.0)
    assert list(deposit_members(snap, pairs)["id"]) == [1, 2, 3]
    assert len(proximity_pairs(snap, reach=0.25)) == 3
    with pytest.raises(ValueError, match="reach"):
        proximity_pairs(snap, reach=-1.0)


def test_erosion_window_of_a_fast_erosion() -> None:
    """An agglomerate eroded beyond C_e = 0.6 before the run's steady part (C_e = 2 t on
    t in [0, 1], steady part from 0.3, C_e > 0.6 from t = 0.305): the window starts at 0.3 x 0.305 and
    the rate is the slope 2; a slow one keeps the run's steady part."""
    from agglo.observables.erosion import erosion_rate, erosion_window_start

    t = np.linspace(0.0, 1.0, 201)
    fast = 2.0 * t
    start = erosion_window_start(t, fast, 0.3, 0.3, c_max=0.6)
    assert start == pytest.approx(0.3 * t[np.argmax(fast > 0.6)], abs=1e-12)  # first sample beyond 0.6
    assert erosion_rate(t, fast, start, c_max=0.6)[0] == pytest.approx(2.0, rel=1e-9)
    assert erosion_window_start(t, 0.5 * t, 0.3, 0.3, c_max=0.6) == 0.3
    with pytest.raises(ValueError, match="first samples"):
        erosion_window_start(t, np.where(t > 0.005, 1.0, 0.0), 0.3, 0.3, c_max=0.6)


def test_size_ladder_extrapolation_recovers_a_finite_size_law() -> None:
    """y = y_inf + b N^(-1/3) on four sizes (two points, unequal laws): the fit returns b and
    y at 31,470 exactly; with a perturbation the prediction's error is the textbook
    sqrt(x0^T cov x0) of the straight-line fit; I_CS ~ 1/D_0 ~ N^(-1/3) is carried exactly."""
    from agglo.observables.impact import size_ladder_extrapolation

    n = np.array([1000.0, 2000.0, 4000.0, 8000.0])
    rows = []
    for gamma, y_inf, b in ((1.0, 0.3, 4.0), (14.4, 0.9, -1.5)):
        y = y_inf + b * n ** (-1.0 / 3.0)
        for k in range(4):
            rows.append(
                {
                    "n": n[k],
                    "gamma": gamma,
                    "eta": 0.01,
                    "v0": 3.0,
                    "I_CS": 0.2 * (1000 / n[k]) ** (1 / 3),
                    "sigma_p_over_sigma_c": y[k],
                    "D_stop_over_D0": y[k] + (0.01 if k == 1 else 0.0),
                    "Z_lost": np.nan,
                }
            )
    laws = {"sigma_p_over_sigma_c": "surface", "D_stop_over_D0": "surface", "Z_lost": "surface"}
    out = size_ladder_extrapolation(pd.DataFrame(rows), 31470.0, laws=laws)
    exact = out[out["observable"] == "sigma_p_over_sigma_c"].set_index("gamma")
    for gamma, y_inf, b in ((1.0, 0.3, 4.0), (14.4, 0.9, -1.5)):
        assert exact.loc[gamma, "slope"] == pytest.approx(b, rel=1e-10)
        assert exact.loc[gamma, "extrapolated"] == pytest.approx(y_inf + b * 31470 ** (-1 / 3), rel=1e-10)
        assert exact.loc[gamma, "stderr"] == pytest.approx(0.0, abs=1e-10)
        assert exact.loc[gamma, "I_CS_target"] == pytest.approx(0.2 * (1000 / 31470) ** (1 / 3), rel=1e-12)
    noisy = out[out["observable"] == "D_stop_over_D0"].iloc[0]
    x = n ** (-1.0 / 3.0)
    y = 0.3 + 4.0 * x + np.array([0.0, 0.01, 0.0, 0.0])
    a_mat = np.column_stack([np.ones(4), x])
    coef = np.linalg.lstsq(a_mat, y, rcond=None)[0]
    s2 = float(np.sum((y - a_mat @ coef) ** 2)) / 2
    x0 = np.array([1.0, 31470 ** (-1 / 3)])
    assert noisy["stderr"] == pytest.approx(np.sqrt(s2 * x0 @ np.linalg.inv(a_mat.T @ a_mat) @ x0), rel=1e-10)
    assert out[out["observable"] == "Z_lost"]["extrapolated"].isna().all()  # no finite value, none
    with pytest.raises(ValueError, match="target_n"):
        size_ladder_extrapolation(pd.DataFrame(rows), 0.0)
    # the power law (the strength's default): y = 3 N^-0.2 exactly, and its error propagated
    table = pd.DataFrame(rows).assign(sigma_p_over_sigma_c=lambda t: 3.0 * t["n"] ** -0.2)
    power = (
        size_ladder_extrapolation(table, 31470.0).set_index("observable").loc["sigma_p_over_sigma_c"].iloc[0]
    )
    assert power["law"] == "power" and power["slope"] == pytest.approx(-0.2, rel=1e-10)
    assert power["extrapolated"] == pytest.approx(3.0 * 31470**-0.2, rel=1e-10)
