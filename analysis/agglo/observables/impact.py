"""Observables of the impact scene (the impact paper).

Inputs are the tables the impact deck writes, read with :func:`read_timeseries`
and :func:`read_pairs`, or any DataFrames with the same columns.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .dimensionless import capillary_number, capillary_stokes_number, cohesive_stress, stokes_number

TIMESERIES_COLUMNS = [
    "t",
    "vz_cm",
    "z_cm",
    "z_low",
    "z_top",
    "bonds",
    "lost",
    "v_mean",
    "W_zz",
    "W_zz_bonds",
    "N_b",
    "vx_cm",
    "vy_cm",
    "ke",
    "ke_rot",
    "vn_bonds",
    "vn_all",
    "W_zz_liquid",
    "W_zz_compressive",
]
# sigma_zz_series readings -> the time-series column they divide by V_a
STRESS_COLUMNS = {
    "bonds": "W_zz_bonds",
    "all": "W_zz",
    "liquid": "W_zz_liquid",
    "compressive": "W_zz_compressive",
}
STRESS_PAIRS = tuple(STRESS_COLUMNS)
PEAK_READINGS = ("largest", "around_peak")
PAIR_COLUMNS = ["z_i", "z_j", "id_i", "id_j", "fz"]


def read_timeseries(path: str | Path) -> pd.DataFrame:
    """Time series of the impact deck (``fix print`` file ``timeseries.txt``, columns from its
    title line: ``TIMESERIES_COLUMNS``; files written before ``W_zz`` existed lack it)."""
    from ..io import read_fix_print

    return read_fix_print(path)


def sigma_zz_series(series: pd.DataFrame, volume: float, pairs: str = "bonds") -> pd.DataFrame:
    """Vertical stress of the pair network (the impact paper Eq. 11) from the integrated forces.

    ``sigma_zz = W_zz / V_a`` with ``W_zz = sum_k l_z^k f_z^k`` tallied by
    LIGGGHTS in the force pass that moves the particles (``compute
    contact/forces`` of the impact deck); positive in compression.

    Parameters
    ----------
    series : pandas.DataFrame
        The deck's time series: ``t`` and the column of the reading
        (``STRESS_COLUMNS``: ``W_zz_bonds``, ``W_zz``, ``W_zz_liquid``,
        ``W_zz_compressive``).
    volume : float
        Agglomerate volume V_a [m^3].
    pairs : {"bonds", "all", "liquid", "compressive"}
        ``bonds``: the pairs that carry a capillary bridge at the step (the
        paper's N_b capillary bonds), their whole force; ``all``: every
        interacting pair (bridges and contacts without a bridge);
        ``liquid``: the bonds, each with its bridge's own force (capillary
        and lubrication, no contact force); ``compressive``: the bonds whose
        force is repulsive.

    Returns
    -------
    pandas.DataFrame
        Columns ``t sigma_zz``.
    """
    if volume <= 0:
        raise ValueError(f"volume = {volume!r} m^3 is not allowed: it must be > 0")
    if pairs not in STRESS_PAIRS:
        raise ValueError(f"pairs = {pairs!r} is not allowed: one of {STRESS_PAIRS}")
    column = STRESS_COLUMNS[pairs]
    if column not in series:
        raise ValueError(
            f"the time series has no {column} column (written by an impact deck before it existed)"
        )
    return pd.DataFrame({"t": series["t"], "sigma_zz": series[column] / volume})


def read_pairs(path: str | Path) -> pd.DataFrame:
    """Pair table of the impact deck (``dump local`` of ``compute pair/gran/local``).

    Returns
    -------
    pandas.DataFrame
        Columns ``step z_i z_j id_i id_j fz``: ``fz`` is the z force on i
        from j; a pair listed twice (ghost pairs under MPI) is kept once.
    """
    rows = []
    lines = Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            for line in lines[k + 9 : k + 9 + n]:
                w = line.split()
                rows.append((step, float(w[0]), float(w[1]), int(float(w[2])), int(float(w[3])), float(w[4])))
            k += 9 + n
        else:
            k += 1
    table = pd.DataFrame(rows, columns=["step", *PAIR_COLUMNS])
    key_lo = np.minimum(table["id_i"], table["id_j"])
    key_hi = np.maximum(table["id_i"], table["id_j"])
    return table.loc[~pd.DataFrame({"s": table["step"], "a": key_lo, "b": key_hi}).duplicated()].reset_index(
        drop=True
    )


def sigma_zz(pairs: pd.DataFrame, volume: float) -> pd.DataFrame:
    """Vertical stress of the pair network (the impact paper Eq. 11).

    ``sigma_zz = (1/V_a) sum_k f_z^k l_z^k`` with ``l_z = z_i - z_j`` the
    branch vector from j to i and ``f_z`` the force on i; positive in
    compression.

    Parameters
    ----------
    pairs : pandas.DataFrame
        Columns ``step z_i z_j fz`` (one row per interacting pair and step).
    volume : float
        Agglomerate volume V_a [m^3].

    Returns
    -------
    pandas.DataFrame
        Columns ``step sigma_zz n_pairs``.
    """
    if volume <= 0:
        raise ValueError(f"volume = {volume!r} m^3 is not allowed: it must be > 0")
    work = pairs.assign(fl=pairs["fz"] * (pairs["z_i"] - pairs["z_j"]))
    grouped = work.groupby("step")
    return pd.DataFrame({"sigma_zz": grouped["fl"].sum() / volume, "n_pairs": grouped.size()}).reset_index()


def largest_cluster(ids: np.ndarray, pairs: pd.DataFrame) -> np.ndarray:
    """Atom ids of the largest connected cluster of a pair network.

    Parameters
    ----------
    ids : numpy.ndarray
        All atom ids.
    pairs : pandas.DataFrame
        Columns ``id_i id_j`` of the interacting pairs (contacts and bridges).
    """
    from .neighbours import component_labels

    index = {int(a): k for k, a in enumerate(ids)}
    edges = [
        (index[int(a)], index[int(b)])
        for a, b in zip(pairs["id_i"], pairs["id_j"])
        if int(a) in index and int(b) in index
    ]
    labels = component_labels(len(ids), np.array(edges, dtype=int).reshape(-1, 2))
    biggest = np.bincount(labels).argmax()
    return np.asarray(ids)[labels == biggest]


def proximity_pairs(snapshot: pd.DataFrame, reach: float) -> pd.DataFrame:
    """Pairs of particles closer than ``reach`` surface to surface (touching or within a bridge's range).

    Parameters
    ----------
    snapshot : pandas.DataFrame
        Columns ``id x y z radius``.
    reach : float
        Largest surface gap that joins two particles [m] (>= 0; the rupture
        distance joins the particles a bridge could hold).

    Returns
    -------
    pandas.DataFrame
        Columns ``id_i id_j``.
    """
    from .neighbours import surface_gap_pairs

    if not reach >= 0:
        raise ValueError(f"reach = {reach!r} m is not allowed: it must be >= 0")
    ids = snapshot["id"].to_numpy()
    keep, _ = surface_gap_pairs(
        snapshot[["x", "y", "z"]].to_numpy(), snapshot["radius"].to_numpy(), reach, strict=True
    )
    if len(keep) == 0:
        return pd.DataFrame({"id_i": [], "id_j": []})
    return pd.DataFrame({"id_i": ids[keep[:, 0]], "id_j": ids[keep[:, 1]]})


def deposit_members(snapshot: pd.DataFrame, pairs: pd.DataFrame | None = None) -> pd.DataFrame:
    """The rows of a per-atom snapshot that make the deposit (:func:`deposit_height`'s selection):
    the largest cluster of ``pairs`` or, without pairs, the particles that still hold a bridge."""
    if pairs is not None and len(pairs):
        members = largest_cluster(snapshot["id"].to_numpy(), pairs)
        return snapshot[snapshot["id"].isin(members)]
    return snapshot[snapshot["c_br[1]"] >= 1]


def deposit_height(snapshot: pd.DataFrame, pairs: pd.DataFrame | None = None) -> float:
    """Height D of the agglomerate in a per-atom snapshot.

    From the lowest particle bottom to the highest particle top, over the
    largest cluster of the pair network (``pairs`` of the same step) or,
    without pairs, over the particles that still hold a bridge: detached,
    eroded or rebounding particles and fragments do not count.

    Parameters
    ----------
    snapshot : pandas.DataFrame
        Columns ``id z radius`` and ``c_br[1]`` (active bridges).
    pairs : pandas.DataFrame, optional
        Columns ``id_i id_j`` of the interacting pairs at the snapshot's step.
    """
    held = deposit_members(snapshot, pairs)
    if held.empty:
        return float("nan")
    return float((held["z"] + held["radius"]).max() - (held["z"] - held["radius"]).min())


def peak_strength(stress: pd.DataFrame, npoints: int = 5, reading: str = "largest") -> tuple[float, float]:
    """Peak strength sigma_p, the impact paper's "average value of five data points closest to the peak value".

    Parameters
    ----------
    stress : pandas.DataFrame
        Column ``sigma_zz``, in time order.
    npoints : int
        Points averaged (5 in the paper).
    reading : {"largest", "around_peak"}
        ``largest``: the ``npoints`` largest samples (closest in value to the
        peak); ``around_peak``: the ``npoints`` consecutive samples centred on
        the largest one (closest in time; shifted inward at the ends).

    Returns
    -------
    mean, std : float
        Their mean and sample standard deviation.
    """
    if npoints < 1:
        raise ValueError(f"npoints = {npoints!r} is not allowed: it must be >= 1")
    if reading not in PEAK_READINGS:
        raise ValueError(f"reading = {reading!r} is not allowed: one of {PEAK_READINGS}")
    values = stress["sigma_zz"].to_numpy()
    if reading == "largest":
        top = np.sort(values)[-npoints:]
    else:
        k = int(np.argmax(values))
        lo = min(max(k - npoints // 2, 0), max(len(values) - npoints, 0))
        top = values[lo : lo + npoints]
    return float(top.mean()), float(top.std(ddof=1)) if len(top) > 1 else 0.0


def impact_velocity(series: pd.DataFrame, g: float, rtol: float = 1e-6) -> tuple[float, float]:
    """Speed and time of impact.

    Before contact the centre of mass falls freely, ``v_z(t) = v_z(0) - g t``
    exactly; the first sample that departs from it (by more than ``rtol``),
    or whose lowest point touches the plane, follows the first contact.  The last free sample is
    carried to contact with the exact free-fall relation:
    ``v_i = sqrt(v^2 + 2 g z_low)``.

    Returns
    -------
    v_i : float
        Impact speed [m/s] (positive).
    t_i : float
        Impact time [s].
    """
    t = series["t"].to_numpy()
    vz = series["vz_cm"].to_numpy()
    free = vz[0] - g * (t - t[0])
    # touching (z_low <= 0) or decelerated: the contact has begun
    departed = (np.abs(vz - free) > rtol * np.maximum(np.abs(free), 1e-12)) | (
        series["z_low"].to_numpy() <= 0
    )
    if not departed.any() or departed[0]:
        raise ValueError("the time series has no free-fall sample before the agglomerate touches the plane")
    last = series.iloc[int(np.argmax(departed)) - 1]
    v = abs(last["vz_cm"])
    v_i = float(np.sqrt(v**2 + 2.0 * g * last["z_low"]))
    t_i = float(last["t"] + (v_i - v) / g)
    return v_i, t_i


def summarize(
    series: pd.DataFrame,
    pairs: pd.DataFrame | None,
    release: pd.DataFrame,
    final: pd.DataFrame,
    *,
    volume: float,
    n_particles: int,
    d_mean: float,
    rho: float,
    gamma: float,
    eta: float,
    g: float,
    reach: float | None = None,
) -> pd.DataFrame:
    """One-row summary of an impact run.

    Columns: ``v_i t_i D0 D_stop_over_D0 D_stop_all_over_D0 deposit_fraction Z_lost sigma_p sigma_p_std sigma_c
    sigma_p_over_sigma_c N_b_peak sigma_p_all_pairs sigma_p_around_peak sigma_p_liquid
    sigma_p_compressive height_at_peak_over_H0 gdot
    Ca St I_CS``.  ``Z_lost`` counts the bridges lost since the drop
    started, per particle (each lost bridge counts for both particles, as a
    lost coordination); ``gdot = v_i / D0``.  ``sigma_p`` is the impact paper's
    reading: Eq. 11 over the capillary bonds present at each sample (``W_zz_bonds``),
    the mean of the five largest samples; ``N_b_peak`` the bonds at the
    largest; ``sigma_p_all_pairs`` the same over every interacting pair and
    ``sigma_p_around_peak`` the five samples around the largest in time;
    ``sigma_p_liquid`` over the bonds with their bridges' own forces,
    ``sigma_p_compressive`` over the bonds in compression only, and
    ``height_at_peak_over_H0`` the agglomerate's height at the largest sample
    over that at release.  Series written before ``W_zz_bonds`` existed use every pair (``W_zz``),
    or ``pairs`` (an end-of-step pair pass) before ``W_zz`` existed.

    With ``reach`` (the rupture distance), D_0 and D_stop are the heights of
    the largest cluster of particles closer than ``reach`` in the ``release``
    and ``final`` snapshots (:func:`deposit_height`): particles and fragments
    that rebound or fly off do not count; ``D_stop_all_over_D0`` keeps the
    height of all particles (the series' lowest and highest point), and
    ``deposit_fraction`` is the share of the particles in that final cluster
    (small: the agglomerate shattered, and D_stop is the height of its
    largest piece).  Without ``reach`` both heights come from the series
    (and ``deposit_fraction`` is NaN).
    """
    v_i, t_i = impact_velocity(series, g)
    d0_all = float(series["z_top"].iloc[0] - series["z_low"].iloc[0])
    d_stop_all = float(series["z_top"].iloc[-1] - series["z_low"].iloc[-1])
    if reach is not None:
        d0 = deposit_height(release, proximity_pairs(release, reach))
        final_pairs = proximity_pairs(final, reach)
        d_stop = deposit_height(final, final_pairs)
        fraction = len(deposit_members(final, final_pairs)) / n_particles
    else:
        d0, d_stop = d0_all, d_stop_all
        fraction = float("nan")
    z_lost = float((series["lost"].iloc[-1] - series["lost"].iloc[0]) / n_particles)
    if "W_zz_bonds" in series:
        stress = sigma_zz_series(series, volume, "bonds")
        stress_all = sigma_zz_series(series, volume, "all")
    else:
        stress = sigma_zz_series(series, volume, "all") if "W_zz" in series else sigma_zz(pairs, volume)
        stress_all = stress
    s_p, s_p_std = peak_strength(stress)
    s_p_all, _ = peak_strength(stress_all)
    s_p_around, _ = peak_strength(stress, reading="around_peak")
    k_peak = int(np.argmax(stress["sigma_zz"].to_numpy()))
    n_b_peak = float(series["N_b"].iloc[k_peak]) if "N_b" in series else float("nan")
    # other readings of Eq. 11 (NaN for series written before their columns existed)
    extra = {
        f"sigma_p_{name}": (
            peak_strength(sigma_zz_series(series, volume, name))[0]
            if STRESS_COLUMNS[name] in series
            else float("nan")
        )
        for name in ("liquid", "compressive")
    }
    # the agglomerate's height at the peak sample over its height at release (V_a is the
    # initial volume; the height bounds how much a current volume could differ)
    height = (series["z_top"] - series["z_low"]).to_numpy()
    extra["height_at_peak_over_H0"] = float(height[k_peak] / height[0])
    s_c = float(cohesive_stress(gamma, d_mean))
    gdot = v_i / d0
    ca = float(capillary_number(eta, gdot, d_mean, gamma))
    st = float(stokes_number(rho, gdot, d_mean, eta))
    return pd.DataFrame(
        [
            {
                "v_i": v_i,
                "t_i": t_i,
                "D0": d0,
                "D_stop_over_D0": d_stop / d0,
                "D_stop_all_over_D0": d_stop_all / d0_all,
                "deposit_fraction": fraction,
                "Z_lost": z_lost,
                "sigma_p": s_p,
                "sigma_p_std": s_p_std,
                "sigma_c": s_c,
                "sigma_p_over_sigma_c": s_p / s_c,
                "N_b_peak": n_b_peak,
                "sigma_p_all_pairs": s_p_all,
                "sigma_p_around_peak": s_p_around,
                **extra,
                "gdot": gdot,
                "Ca": ca,
                "St": st,
                "I_CS": float(capillary_stokes_number(ca, st)),
            }
        ]
    )


LADDER_OBSERVABLES = ("sigma_p_over_sigma_c", "D_stop_over_D0", "Z_lost")


# how each observable is carried in N: "surface" y = y_inf + b N^(-1/3) (a finite-size term
# ~ d/D_0, the surface's share; D_stop/D_0 and Z_lost), "power" y = a N^b (a positive quantity
# that scales with D_0 ~ N^(1/3): the strength, which follows I_CS ~ 1/D_0)
LADDER_LAWS = {"sigma_p_over_sigma_c": "power", "D_stop_over_D0": "surface", "Z_lost": "surface"}


def size_ladder_extrapolation(
    ladder: pd.DataFrame,
    target_n: float,
    observables: tuple[str, ...] = LADDER_OBSERVABLES,
    point: tuple[str, ...] = ("gamma", "eta", "v0"),
    laws: dict[str, str] | None = None,
) -> pd.DataFrame:
    """Each observable of a size ladder carried to ``target_n`` particles, point by point.

    At fixed (gamma_s, eta, v0) an observable y is fitted by least squares
    over the ladder's sizes with its law (``LADDER_LAWS``, or ``laws``):
    ``surface``: ``y = y_inf + b N^(-1/3)`` (a finite-size term that scales
    as d/D_0, the surface's share of the agglomerate; D_0 grows as N^(1/3));
    ``power``: ``ln y = ln a + b ln N`` (y > 0).  Each is evaluated at
    ``target_n`` with the standard error of that prediction (for ``power``
    the error of ln y times y).  I_CS is carried as ``I_CS ~ 1/D_0``:
    ``I_CS(target) = I_CS(N) (N/target)^(1/3)`` averaged over the sizes.

    Parameters
    ----------
    ladder : pandas.DataFrame
        One row per run: ``n``, the ``point`` columns, ``I_CS`` and the ``observables``.
    target_n : float
        Particles of the agglomerate to carry the values to (the impact paper: 31,470).
    observables : tuple of str
        Columns to carry.
    point : tuple of str
        Columns that identify a point.

    Returns
    -------
    pandas.DataFrame
        One row per point and observable: the point, ``observable``, ``sizes``
        (runs used), ``largest_n``, ``at_largest`` (the value of the largest
        run), ``slope`` (b), ``extrapolated``, ``stderr`` (NaN with two
        sizes: no residual left), ``I_CS_target``.
    """
    if target_n <= 0:
        raise ValueError(f"target_n = {target_n!r} is not allowed: it must be > 0")
    rows = []
    for key, runs in ladder.groupby(list(point), sort=False):
        runs = runs.sort_values("n")
        x = runs["n"].to_numpy(dtype=float) ** (-1.0 / 3.0)
        i_cs = float(
            np.mean(runs["I_CS"].to_numpy() * (runs["n"].to_numpy(dtype=float) / target_n) ** (1.0 / 3.0))
        )
        n_all = runs["n"].to_numpy(dtype=float)
        for name in observables:
            law = (laws or LADDER_LAWS).get(name, "surface")
            if law not in ("surface", "power"):
                raise ValueError(f"law = {law!r} for {name} is not allowed: 'surface' or 'power'")
            y = runs[name].to_numpy(dtype=float)
            ok = np.isfinite(y) & (y > 0 if law == "power" else True)
            row = {
                **dict(zip(point, key)),
                "observable": name,
                "law": law,
                "sizes": int(ok.sum()),
                "I_CS_target": i_cs,
            }
            row["largest_n"] = float(n_all[ok][-1]) if ok.any() else float("nan")
            row["at_largest"] = float(y[ok][-1]) if ok.any() else float("nan")
            if law == "surface":
                xs, ys, x0 = x[ok], y[ok], target_n ** (-1.0 / 3.0)
            else:
                xs, ys, x0 = np.log(n_all[ok]), np.log(y[ok]), np.log(target_n)
            if ok.sum() >= 2:
                design = np.column_stack([np.ones_like(xs), xs])
                coef, *_ = np.linalg.lstsq(design, ys, rcond=None)
                at = np.array([1.0, x0])
                dof = len(xs) - 2
                if dof > 0:
                    resid = ys - design @ coef
                    cov = float(resid @ resid) / dof * np.linalg.inv(design.T @ design)
                    err = float(np.sqrt(at @ cov @ at))
                else:
                    err = float("nan")
                value = float(at @ coef)
                if law == "power":
                    value = float(np.exp(value))
                    err = err * value
                row.update(slope=float(coef[1]), extrapolated=value, stderr=err)
            else:
                row.update(slope=float("nan"), extrapolated=float("nan"), stderr=float("nan"))
            rows.append(row)
    return pd.DataFrame(rows)
