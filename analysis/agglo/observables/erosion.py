"""Observables of the erosion scene (the erosion paper)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .dimensionless import cohesion_index, inertial_number, stokes_number

TIMESERIES_COLUMNS = [
    "t",
    "eroded_A",
    "eroded_B",
    "fx_bottom",
    "fz_bottom",
    "z_top",
    "v_top",
    "W_zz_bed",
    "W_xz_bed",
]


def read_timeseries(path: str | Path) -> pd.DataFrame:
    """Time series of the erosion deck (``fix print`` file ``timeseries.txt``; columns from its
    title line, ``TIMESERIES_COLUMNS``; files written before ``W_*_bed`` existed lack them)."""
    from ..io import read_fix_print

    return read_fix_print(path)


def eroded(active: np.ndarray | pd.Series, lost: np.ndarray | pd.Series) -> np.ndarray:
    """Whether each wet particle is eroded: it had bridges and has lost every one.

    Parameters
    ----------
    active : array_like
        Bridges each particle has now (``compute bridges/atom`` column 1).
    lost : array_like
        Bridges each particle has lost (column 2).

    Returns
    -------
    numpy.ndarray of bool
        True once the last bridge is gone; a particle that still holds one
        bridge, or never had any, is not eroded.
    """
    return (np.asarray(active) == 0) & (np.asarray(lost) > 0)


def cumulative_erosion(snapshots: pd.DataFrame, wet_types: dict[str, int]) -> pd.DataFrame:
    """C_e(t) = N_eroded / N_w per agglomerate (the erosion paper Eq. 14) from snapshots.

    Parameters
    ----------
    snapshots : pandas.DataFrame
        Columns ``step type c_br[1] c_br[2]`` (one row per atom and step).
    wet_types : dict
        Agglomerate name -> atom type.

    Returns
    -------
    pandas.DataFrame
        Columns ``step`` and ``C_e_<name>`` for each agglomerate.
    """
    out = {}
    for name, atom_type in wet_types.items():
        part = snapshots[snapshots["type"] == atom_type]
        flags = part.assign(e=eroded(part["c_br[1]"], part["c_br[2]"]))
        grouped = flags.groupby("step")
        out[f"C_e_{name}"] = grouped["e"].sum() / grouped.size()
    return pd.DataFrame(out).reset_index()


EROSION_READINGS = ("fit", "secant")


def _erosion_window(
    t: np.ndarray | pd.Series, c_e: np.ndarray | pd.Series, t_start: float, c_max: float
) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(t, dtype=float)
    c = np.asarray(c_e, dtype=float)
    use = (t >= t_start) & (c <= c_max)
    if use.sum() < 3:
        raise ValueError(f"need at least 3 samples after t_start = {t_start:g} s to fit the erosion rate")
    return t[use], c[use]


def erosion_rate(
    t: np.ndarray | pd.Series,
    c_e: np.ndarray | pd.Series,
    t_start: float,
    c_max: float = 1.0,
    reading: str = "fit",
) -> tuple[float, float]:
    """Erosion rate K_e = dC_e/dt (the erosion paper Eq. 15, "the average slope" of C_e(t)) after ``t_start``.

    Only samples with ``C_e <= c_max`` count, so that an agglomerate that is
    nearly used up does not flatten the slope.

    Parameters
    ----------
    t, c_e : array_like
        Times [s] and cumulative erosion.
    t_start : float
        Start of the steady flow [s].
    c_max : float
        Largest C_e used.
    reading : {"fit", "secant"}
        ``fit``: least-squares slope of the samples; ``secant``: Eq. 15's
        Delta C_e / Delta t between the first and the last sample used.

    Returns
    -------
    k_e, stderr : float
        Slope [1/s] and its standard error (NaN for ``secant``, or with 3 samples).
    """
    if reading not in EROSION_READINGS:
        raise ValueError(f"reading = {reading!r} is not allowed: one of {EROSION_READINGS}")
    tt, cc = _erosion_window(t, c_e, t_start, c_max)
    if reading == "secant":
        return float((cc[-1] - cc[0]) / (tt[-1] - tt[0])), float("nan")
    coef, cov = np.polyfit(tt, cc, 1, cov=True) if len(tt) > 3 else (np.polyfit(tt, cc, 1), None)
    err = float(np.sqrt(cov[0, 0])) if cov is not None else float("nan")
    return float(coef[0]), err


def erosion_window_start(
    t: np.ndarray, c_e: np.ndarray, t_start: float, steady_fraction: float, c_max: float = 1.0
) -> float:
    """Start of the window K_e is fitted over: ``t_start`` (the steady part of the run) when
    at least 5 samples after it have ``C_e <= c_max``; for an agglomerate eroded beyond
    ``c_max`` before that, the same fraction of the time it took to reach ``c_max`` (the
    steady part of its erosion), so that a fast erosion still has a rate.

    Raises
    ------
    ValueError
        When fewer than 3 samples have ``C_e <= c_max`` at all (eroded within the first samples).
    """
    t = np.asarray(t, dtype=float)
    c = np.asarray(c_e, dtype=float)
    if ((t >= t_start) & (c <= c_max)).sum() >= 5:
        return float(t_start)
    below = np.flatnonzero(c > c_max)
    t_cut = t[below[0]] if len(below) else t[-1]
    start = float(t[0] + steady_fraction * (t_cut - t[0]))
    if ((t >= start) & (c <= c_max)).sum() < 3:
        raise ValueError(
            f"the agglomerate's C_e exceeded {c_max:g} at t = {t_cut:g} s, within the first samples: "
            "no erosion rate (sample more often: `every`)"
        )
    return start


def erosion_steadiness(
    t: np.ndarray | pd.Series, c_e: np.ndarray | pd.Series, t_start: float, c_max: float = 1.0
) -> float:
    """Whether C_e(t) has a steady slope: the fitted slope of the second half of the samples
    after ``t_start`` over that of the first half (1 for a straight line; NaN when the first
    half does not erode)."""
    tt, cc = _erosion_window(t, c_e, t_start, c_max)
    half = len(tt) // 2
    if half < 2 or len(tt) - half < 2:
        return float("nan")
    k1 = np.polyfit(tt[:half], cc[:half], 1)[0]
    k2 = np.polyfit(tt[half:], cc[half:], 1)[0]
    return float(k2 / k1) if k1 > 0 else float("nan")


def shear_rate(
    snapshot: pd.DataFrame,
    z_bottom: float,
    z_top: float,
    bed_types: tuple[int, ...] = (1, 2, 3),
    margin: float = 0.2,
) -> float:
    """Measured shear rate: slope of v_x(z) of the bed, away from the walls.

    Parameters
    ----------
    snapshot : pandas.DataFrame
        Columns ``type z vx`` of one step.
    z_bottom, z_top : float
        Inner faces of the walls [m].
    bed_types : tuple of int
        Types of the bed particles.
    margin : float
        Fraction of the gap left out next to each wall.
    """
    h = z_top - z_bottom
    bed = snapshot[snapshot["type"].isin(bed_types)]
    mid = bed[(bed["z"] > z_bottom + margin * h) & (bed["z"] < z_top - margin * h)]
    if len(mid) < 5:
        return float("nan")
    return float(np.polyfit(mid["z"], mid["vx"], 1)[0])


def plate_faces(
    z_top: float | pd.Series, z_bottom: float, wall_diameter: float
) -> tuple[float, float | pd.Series]:
    """The inner faces of the bottom wall and of the top plate between which the bed flows.

    Parameters
    ----------
    z_top : float or pandas.Series
        The top plate's centre of mass (the series' ``z_top``): its two layers of wall spheres
        lie 0.71 wall diameters apart, so its face is 0.355 + 0.5 diameters below it.
    z_bottom : float
        Centre of the bottom wall's spheres [m].
    wall_diameter : float
        Diameter of the wall spheres [m].
    """
    return z_bottom + 0.5 * wall_diameter, z_top - 0.355 * wall_diameter - 0.5 * wall_diameter


def velocity_profile(
    snapshots: pd.DataFrame,
    z_bottom: float,
    z_top: float | pd.Series,
    v_top: float,
    n_bins: int = 10,
    bed_types: tuple[int, ...] = (1, 2, 3),
) -> pd.DataFrame:
    """The bed's v_x(z) profile of every snapshot, and its slope away from the walls.

    Shows whether the imposed shear has spread over the whole gap (a linear profile from 0 at
    the bottom to ``v_top`` at the top) or is still confined under the plate.

    Parameters
    ----------
    snapshots : pandas.DataFrame
        Columns ``step type z vx``.
    z_bottom : float
        Inner face of the bottom wall [m].
    z_top : float or pandas.Series
        Inner face of the top plate [m]; a Series indexed by step follows a plate that moves.
    v_top : float
        Speed of the top plate [m/s].
    n_bins : int
        Equal bins over the gap.
    bed_types : tuple of int
        Types of the bed particles.

    Returns
    -------
    pandas.DataFrame
        One row per snapshot and bin: ``step``, ``z_over_h`` (the bin's centre over the gap),
        ``vx_over_v`` (mean v_x of its particles over ``v_top``; NaN for an empty bin), ``n``
        (its particles), ``gdot_measured_over_nominal`` (the snapshot's :func:`shear_rate`
        over ``v_top / h``, the same on every row of the snapshot).
    """
    if n_bins < 1:
        raise ValueError(f"n_bins = {n_bins}: give at least one bin")
    if v_top == 0:
        raise ValueError("v_top = 0: the profile is given over the plate's speed")
    rows = []
    for step, snap in snapshots.groupby("step"):
        top = float(z_top.loc[step]) if isinstance(z_top, pd.Series) else float(z_top)
        h = top - z_bottom
        bed = snap[snap["type"].isin(bed_types)]
        s = ((bed["z"] - z_bottom) / h).to_numpy()
        k = np.clip((s * n_bins).astype(int), 0, n_bins - 1)
        vx = bed["vx"].to_numpy() / v_top
        inside = (s >= 0) & (s <= 1)
        counts = np.bincount(k[inside], minlength=n_bins)
        sums = np.bincount(k[inside], weights=vx[inside], minlength=n_bins)
        ratio = shear_rate(snap, z_bottom, top, bed_types) / (v_top / h)
        for b in range(n_bins):
            rows.append(
                {
                    "step": int(step),
                    "z_over_h": (b + 0.5) / n_bins,
                    "vx_over_v": sums[b] / counts[b] if counts[b] else float("nan"),
                    "n": int(counts[b]),
                    "gdot_measured_over_nominal": ratio,
                }
            )
    return pd.DataFrame(rows)


def summarize(
    series: pd.DataFrame,
    snapshots: pd.DataFrame,
    *,
    n_wet: dict[str, int],
    area: float,
    sigma_p: float,
    d_mean: float,
    rho: float,
    gamma: float,
    eta: float,
    z_bottom: float,
    wall_diameter: float,
    steady_fraction: float = 0.3,
    primary: str = "A",
) -> pd.DataFrame:
    """One-row summary of an erosion run.

    Columns: ``K_e`` (the erosion rate of agglomerate ``primary``, the erosion paper's
    "wet agglomerate A" of Eq. 17 and Figs. 7-13), ``K_e_<name>`` of each,
    ``K_e_mean`` (their mean) and ``K_e_over_gdot_<name>``;
    ``K_e_secant`` (Eq. 15's Delta C_e / Delta t over the same window) and
    ``K_e_steadiness`` (slope of the window's second half over its first:
    1 in steady erosion), each also per agglomerate;
    ``C_e_final``, ``gdot`` = ``gdot_nominal`` = v/h (the paper's imposed
    shear rate, "gdot = v/h ... where h is the height of the flow", used in
    ``I``, ``St`` and ``K_e_over_gdot``), ``gdot_measured`` (slope of the
    bed's v_x(z) profile at the end, a diagnostic), ``I``, ``St``, ``xi``, ``sigma_zz``, ``sigma_xz`` (on the bottom wall, time
    averaged over the steady part), ``mu_eff``; ``sigma_zz_bed``,
    ``sigma_xz_bed``, ``mu_bed``: the bed's contact stress from the
    integrated forces (``W_*_bed`` of the series, stress/atom virial) over
    the volume between the plates, time averaged over the steady part;
    ``fn_dry``, ``ft_dry``: the mean normal and tangential force of the dry
    bed's contacts (compute contact/forces, same force pass) and
    ``fn_dry_star``, ``ft_dry_star``: the same over ``d_mean**2 * sigma_p``
    (the erosion paper Fig. 3), and ``n_contacts_dry`` their number, time averaged
    over the steady part.  The steady flow is taken as
    the part after ``steady_fraction`` of the run; the erosion rate uses it
    up to ``C_e = 0.6`` (before the agglomerate is used up), or, for an
    agglomerate eroded beyond 0.6 before the steady part, the part after
    ``steady_fraction`` of the time it took (``K_e_t_start_<name>``, see
    :func:`erosion_window_start`).
    """
    t = series["t"].to_numpy()
    t_start = t[0] + steady_fraction * (t[-1] - t[0])
    steady = series[series["t"] >= t_start]
    row: dict[str, float] = {}
    rates = []
    for name, n in n_wet.items():
        c_e = series[f"eroded_{name}"] / n
        start = erosion_window_start(t, c_e.to_numpy(), t_start, steady_fraction, c_max=0.6)
        row[f"K_e_t_start_{name}"] = start
        k, err = erosion_rate(series["t"], c_e, start, c_max=0.6)
        row[f"K_e_{name}"] = k
        row[f"K_e_{name}_err"] = err
        row[f"K_e_secant_{name}"] = erosion_rate(series["t"], c_e, start, c_max=0.6, reading="secant")[0]
        row[f"K_e_steadiness_{name}"] = erosion_steadiness(series["t"], c_e, start, c_max=0.6)
        rates.append(k)
        row[f"C_e_final_{name}"] = float(series[f"eroded_{name}"].iloc[-1] / n)
    if primary not in n_wet:
        raise ValueError(f"primary = {primary!r} is not one of the agglomerates {sorted(n_wet)}")
    row["K_e"] = row[f"K_e_{primary}"]
    row["K_e_mean"] = float(np.mean(rates))
    row["K_e_secant"] = float(np.mean([row[f"K_e_secant_{name}"] for name in n_wet]))
    steady_ratios = [
        row[f"K_e_steadiness_{name}"] for name in n_wet if np.isfinite(row[f"K_e_steadiness_{name}"])
    ]
    row["K_e_steadiness"] = float(np.mean(steady_ratios)) if steady_ratios else float("nan")
    last = snapshots[snapshots["step"] == snapshots["step"].max()]
    z_bot_face, z_top_face = plate_faces(float(series["z_top"].iloc[-1]), z_bottom, wall_diameter)
    row["gdot_measured"] = shear_rate(last, z_bot_face, z_top_face)
    row["gdot_nominal"] = float(series["v_top"].iloc[-1]) / (z_top_face - z_bot_face)
    row["gdot"] = row["gdot_nominal"]
    row["sigma_zz"] = float(-steady["fz_bottom"].mean() / area)
    row["sigma_xz"] = float(steady["fx_bottom"].mean() / area)
    row["mu_eff"] = row["sigma_xz"] / row["sigma_zz"] if row["sigma_zz"] else float("nan")
    if "W_zz_bed" in steady:
        # the bed's contact stress from the integrated forces over the volume between the
        # plates' faces (it breathes with the pressure-controlled plate)
        volume = area * (plate_faces(steady["z_top"], z_bottom, wall_diameter)[1] - z_bot_face)
        row["sigma_zz_bed"] = float((steady["W_zz_bed"] / volume).mean())
        # sign of the wall's sigma_xz: the shear stress carried along the top plate's motion
        row["sigma_xz_bed"] = float(-(steady["W_xz_bed"] / volume).mean())
        row["mu_bed"] = row["sigma_xz_bed"] / row["sigma_zz_bed"] if row["sigma_zz_bed"] else float("nan")
    if "fn_dry" in steady:
        row["n_contacts_dry"] = float(steady["n_contacts_dry"].mean())
        row["fn_dry"] = float(steady["fn_dry"].mean())
        row["ft_dry"] = float(steady["ft_dry"].mean())
        row["fn_dry_star"] = row["fn_dry"] / (d_mean**2 * sigma_p)
        row["ft_dry_star"] = row["ft_dry"] / (d_mean**2 * sigma_p)
    gdot = row["gdot"]
    if not (np.isfinite(gdot) and gdot > 0):
        # a bed that did not shear (the plate never moved): report it, do not lose the run
        gdot = float("nan")
    row["I"] = float(inertial_number(gdot, d_mean, rho, sigma_p))
    row["St"] = float(stokes_number(rho, gdot, d_mean, eta)) if eta > 0 else float("inf")
    row["xi"] = float(cohesion_index(gamma, 0.0, sigma_p, d_mean))
    row["K_e_over_gdot"] = row["K_e"] / gdot
    for name in n_wet:
        row[f"K_e_over_gdot_{name}"] = row[f"K_e_{name}"] / gdot
    return pd.DataFrame([row])
