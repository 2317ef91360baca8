"""Impact scene (the impact paper): agglomerate generation, one run, master curves."""

from __future__ import annotations

import math
import shutil
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .. import capillary as cap
from ..generators import packing as gen
from ..observables import fitting
from ..observables import impact as obs
from ..io import read_dump, write_data
from ..liggghts import run_with_engine
from ..paths import repo_root
from ..workflow import atomic_write_csv, atomic_write_json, point_label, scene_defaults

DECK = "workflows/decks/impact.in"
# defaults: workflows/config/schema.yaml (scenes.impact.fixed), the one place they are written
FIXED_DEFAULTS: dict[str, Any] = scene_defaults("impact", "fixed")
# at-rest criteria of the impact deck (rest_criterion): kinetic energy, or shape
REST_CRITERIA = ("energy", "shape")
# lubrication schemes of richefeu/capillary/viscous (lubrication): the first is the default
LUBRICATION_SCHEMES = ("stable", "explicit")
# defaults: workflows/config/schema.yaml (scenes.impact.agglomerate), the one place they are written
AGGLOMERATE_DEFAULTS: dict[str, Any] = scene_defaults("impact", "agglomerate")


def generate_agglomerate(cfg: Mapping[str, Any], data: str | Path, info: str | Path) -> dict[str, float]:
    """Build the agglomerate and write it as a LIGGGHTS data file.

    The particles are placed with their lowest point at half the agglomerate
    radius above the plane z = 0 (the impact paper) in a box wide enough for the
    deposit to spread.

    Parameters
    ----------
    cfg : mapping
        ``n``, ``d_min`` and optionally ``density``, ``phi``, ``seed``,
        ``compaction_steps``, ``compaction_relax_steps``.
    data, info : str or pathlib.Path
        The data file and a JSON file with the generator's report.

    Returns
    -------
    dict
        The report (packing fraction, coordination, class volumes, radius ...).
    """
    c = {**AGGLOMERATE_DEFAULTS, **cfg}
    data = Path(data)
    work = data.parent / ".work"
    shutil.rmtree(work, ignore_errors=True)
    start = time.time()
    agg = gen.make_agglomerate(
        int(c["n"]),
        float(c["d_min"]),
        work,
        density=float(c["density"]),
        phi_target=float(c["phi"]),
        seed=int(c["seed"]),
        nsteps=int(c["compaction_steps"]),
        nrelax=int(c["compaction_relax_steps"]),
    )
    parts = agg.particles.copy()
    radius = agg.probe_radius
    parts["z"] += -float((parts["z"] - 0.5 * parts["d"]).min()) + 0.5 * radius
    box = (-6 * radius, 6 * radius, -6 * radius, 6 * radius, -0.2 * radius, 3.5 * radius)
    tmp = data.with_name(data.name + ".tmp")
    write_data(tmp, parts, box, float(c["density"]))
    tmp.replace(data)
    report = agg.report(bond_gap=0.01 * float(c["d_min"]))
    report.update(
        {
            "d_min": float(c["d_min"]),
            "d_mean": float(parts["d"].mean()),
            "density": float(c["density"]),
            "radius": radius,
            "generator_seconds": time.time() - start,
        }
    )
    atomic_write_json(info, report)
    shutil.rmtree(work, ignore_errors=True)
    print(
        f"agglomerate: {int(report['n'])} particles, packing fraction {report['packing_fraction']:.3f}, "
        f"coordination {report['coordination']:.2f}, in {report['generator_seconds']:.1f} s"
    )
    return report


def deck_variables(params: Mapping[str, float], info: Mapping[str, float], data: str) -> dict[str, object]:
    """LIGGGHTS variables of impact.in from the run parameters and the agglomerate."""
    d_min = float(info["d_min"])
    m_min = float(info["density"]) * math.pi / 6 * d_min**3
    dt = float(params["dt"])
    scheme = str(params.get("lubrication", LUBRICATION_SCHEMES[0]))
    if scheme not in LUBRICATION_SCHEMES:
        raise ValueError(
            f"impact run: lubrication = {scheme!r} is not allowed (use one of {LUBRICATION_SCHEMES})"
        )
    skin = float(params.get("skin_over_dmin", FIXED_DEFAULTS["skin_over_dmin"]))
    if not skin > 0:
        raise ValueError(f"impact run: skin_over_dmin = {skin!r} is not allowed (must be > 0)")
    criterion = str(params.get("rest_criterion", REST_CRITERIA[0]))
    if criterion not in REST_CRITERIA:
        raise ValueError(
            f"impact run: rest_criterion = {criterion!r} is not allowed (use one of {REST_CRITERIA})"
        )
    chunk = int(params.get("rest_check_steps", FIXED_DEFAULTS["rest_check_steps"]))
    every = int(params["every"])
    if criterion == "shape" and chunk > 0 and chunk % every:
        raise ValueError(
            f"impact run: rest_check_steps = {chunk} is not a multiple of every = {every}, which "
            "rest_criterion 'shape' needs (the check reads the time series' force pass)"
        )
    return {
        "data": data,
        "gamma": float(params["gamma"]),
        "eta": float(params["eta"]),
        "vb": cap.bridge_volume_from_rupture(float(params["drupt_over_dmin"]) * d_min, 0.0),
        "delta0": float(params["delta0_over_dmin"]) * d_min,
        "v0": float(params["v0"]),
        "hdrop": float(params.get("release_gap_over_radius", FIXED_DEFAULTS["release_gap_over_radius"]))
        * float(info["radius"]),
        "kn": float(params["kn"]),
        "kt": float(params["kt"]),
        "gn": float(params["gn"]),
        "gt": float(params["gt"]),
        "mu": float(params["mu"]),
        "g": float(params["g"]),
        "dt": dt,
        "nrelax": int(params["relax_steps"]),
        "relaxdamp": m_min / (500 * dt),
        "nimpact": int(round(float(params["impact_time"]) / dt)),
        "every": every,
        "pairevery": int(params["pair_every"]),
        "skin": skin * d_min,
        "lubrication": scheme,
        "restchunk": chunk,
        "restwindow": int(params.get("rest_window", FIXED_DEFAULTS["rest_window"])),
        "ketol": float(params.get("rest_ke_tol", FIXED_DEFAULTS["rest_ke_tol"])),
        "ztol": float(params.get("rest_z_tol", FIXED_DEFAULTS["rest_z_tol"])),
        "restshape": int(criterion == "shape"),
        "vntol": float(params.get("rest_vn_tol", FIXED_DEFAULTS["rest_vn_tol"])),
    }


def run_point(
    point: Mapping[str, float],
    fixed: Mapping[str, float],
    engine: Mapping[str, Any],
    data: str | Path,
    info: str | Path,
    outputs: Mapping[str, str],
) -> pd.DataFrame:
    """Run one parameter point and write its tidy outputs (atomically).

    Parameters
    ----------
    point : mapping
        The swept parameters of this run.
    fixed : mapping
        The scene's fixed parameters (the point overrides them).
    engine : mapping
        ``liggghts`` (launcher), ``mpi_ranks``, ``timeout_s``.
    data, info : str or pathlib.Path
        The agglomerate (data file and generator report).
    outputs : mapping
        Paths ``summary``, ``series``, ``stress``, ``params``.

    Returns
    -------
    pandas.DataFrame
        The one-row summary (parameters and observables).
    """
    import json

    params = {**FIXED_DEFAULTS, **dict(fixed), **{k: float(v) for k, v in point.items()}}
    missing = [k for k in ("gamma", "eta", "v0", "drupt_over_dmin", "impact_time") if k not in params]
    if missing:
        raise ValueError(f"impact run: parameters {missing} are neither fixed nor swept")
    agg = json.loads(Path(info).read_text())
    out_dir = Path(outputs["summary"]).parent
    work = out_dir / ".liggghts"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    variables = deck_variables(params, agg, str(Path(data).resolve()))
    atomic_write_json(
        outputs["params"], {"parameters": params, "deck_variables": variables, "agglomerate": agg}
    )
    start = time.time()
    run_with_engine(
        repo_root() / DECK,
        work,
        variables,
        engine,
        total_steps=int(variables["nrelax"]) + int(variables["nimpact"]),
        label="impact run " + point_label(point),
    )
    series = obs.read_timeseries(work / "timeseries.txt")
    pairs = obs.read_pairs(work / "pairs.dump") if (work / "pairs.dump").exists() else None
    release = read_dump(work / "release.dump")
    final = read_dump(work / "final.dump")
    pictures(out_dir, release, final, point)
    summary = obs.summarize(
        series,
        pairs,
        release,
        final,
        volume=float(agg["volume"]),
        n_particles=int(agg["n"]),
        d_mean=float(agg["d_mean"]),
        rho=float(agg["density"]),
        gamma=params["gamma"],
        eta=params["eta"],
        g=params["g"],
        reach=float(params["drupt_over_dmin"]) * float(agg["d_min"]),
    )
    # the end of the run: at rest (rest_check_steps > 0, rest.txt) or the fixed impact_time
    rest_file = work / "rest.txt"
    if rest_file.exists():
        words = rest_file.read_text().split()
        summary["at_rest"] = float(words[1])
        summary["t_end"] = float(words[3]) * params["dt"]
    else:
        summary["at_rest"] = float("nan")
        summary["t_end"] = float(variables["nimpact"]) * params["dt"]
    for key, value in point.items():
        summary.insert(0, key, float(value))
    summary["wall_seconds"] = time.time() - start
    stress = obs.sigma_zz_series(series, float(agg["volume"]), "bonds")
    for name in ("all", "liquid", "compressive"):
        column = "sigma_zz_all_pairs" if name == "all" else f"sigma_zz_{name}"
        stress[column] = obs.sigma_zz_series(series, float(agg["volume"]), name)["sigma_zz"]
    stress.insert(0, "step", np.rint(stress["t"] / params["dt"]).astype(int))
    if pairs is not None:  # the end-of-step pass, for comparison
        from_pairs = obs.sigma_zz(pairs, float(agg["volume"])).rename(columns={"sigma_zz": "sigma_zz_pairs"})
        stress = pd.merge(stress, from_pairs, on="step", how="outer").sort_values("step")
        stress["t"] = stress["step"] * params["dt"]
    atomic_write_csv(outputs["series"], series)
    atomic_write_csv(outputs["stress"], stress)
    atomic_write_csv(outputs["summary"], summary)
    shutil.rmtree(work, ignore_errors=True)
    label = point_label(point)
    row = summary.iloc[0]
    print(
        f"impact run {label}: done in {row['wall_seconds']:.1f} s "
        f"(v_i = {row['v_i']:.3g} m/s, I_CS = {row['I_CS']:.3g}, sigma_p/sigma_c = {row['sigma_p_over_sigma_c']:.3g}, "
        f"D_stop/D0 = {row['D_stop_over_D0']:.3g})"
    )
    return summary


def pictures(out_dir: Path, release: pd.DataFrame, final: pd.DataFrame, point: Mapping[str, float]) -> Path:
    """``particles.png`` (side and top views at release and at rest, coloured by bridges per particle)
    and ``particles_release.vtk``, ``particles_final.vtk`` (ParaView) in the run's folder."""
    from .. import pictures as pic

    frames = [f.rename(columns={"c_br[1]": "bridges", "c_br[2]": "lost"}) for f in (release, final)]
    for name, f in zip(("release", "final"), frames):
        pic.write_vtk(f, out_dir / f"particles_{name}.vtk", scalars=("bridges", "lost"))
    label = point_label(point)
    return pic.before_after(
        [frames[0], frames[1], frames[0], frames[1]],
        ["at release, side", "at rest, side", "at release, from above", "at rest, from above"],
        out_dir / "particles.png",
        color="bridges",
        views=[pic.SIDE, pic.SIDE, pic.TOP, pic.TOP],
        suptitle=f"impact {label}: colour = bridges per particle",
    )


def fit_master_curves(table: pd.DataFrame) -> pd.DataFrame:
    """Fit the two I_CS master curves of the impact paper.

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity parameter value stderr reduced_chi2 published``;
        value NaN where a fit had too few points or did not converge.
    """
    rows = []
    pub_s = fitting.PUBLISHED["impact_strength"]
    pub_d = fitting.PUBLISHED["impact_deposit"]
    for quantity, func, y, pub in (
        ("sigma_p_over_sigma_c", fitting.fit_quadratic, "sigma_p_over_sigma_c", pub_s),
        ("D_stop_over_D0", fitting.fit_inverse_power, "D_stop_over_D0", pub_d),
    ):
        try:
            res = func(table["I_CS"], table[y])
        except (ValueError, RuntimeError) as exc:
            print(f"fit of {quantity} failed: {exc}")
            res = pd.DataFrame(
                {"parameter": list(pub), "value": np.nan, "stderr": np.nan, "reduced_chi2": np.nan}
            )
        res.insert(0, "quantity", quantity)
        res["published"] = [pub.get(p, np.nan) for p in res["parameter"]]
        rows.append(res)
    return pd.concat(rows, ignore_index=True)


def master_curves(summary: str | Path, figure: str | Path, fit: str | Path) -> pd.DataFrame:
    """Plot sigma_p/sigma_c, D_stop/D_0 and Z_lost against I_CS with fits.

    Parameters
    ----------
    summary : str or pathlib.Path
        The collected run table.
    figure, fit : str or pathlib.Path
        PNG to draw and CSV of the fitted parameters.

    Returns
    -------
    pandas.DataFrame
        The fit table.
    """
    from ..observables.figures import master_curve_panel, new_figure

    table = pd.read_csv(summary)
    fits = fit_master_curves(table)
    atomic_write_csv(fit, fits)
    par = {q: dict(zip(g["parameter"], g["value"])) for q, g in fits.groupby("quantity")}
    pub_s = fitting.PUBLISHED["impact_strength"]
    pub_d = fitting.PUBLISHED["impact_deposit"]
    fig, axes = new_figure(3)
    ps = par["sigma_p_over_sigma_c"]
    ok_s = all(np.isfinite(v) for v in ps.values())
    master_curve_panel(
        axes[0],
        table.assign(err=table["sigma_p_std"] / table["sigma_c"]),
        "I_CS",
        "sigma_p_over_sigma_c",
        yerr="err",
        group="eta" if "eta" in table else None,
        fit=(lambda x: fitting.quadratic(x, ps["a"], ps["b"], ps["c"])) if ok_s else None,
        fit_label=(f"fit {ps['a']:.3g} I² + {ps['b']:.3g} I + {ps['c']:.3g}" if ok_s else "fit"),
        published=lambda x: fitting.quadratic(x, pub_s["a"], pub_s["b"], pub_s["c"]),
        published_label="impact paper: 95.0 I² + 8.10 I + 0.17",
        xlabel=r"$I_{CS} = (Ca\,St)^{1/2}$",
        ylabel=r"$\sigma_p/\sigma_c$",
        logy=True,
    )
    pdp = par["D_stop_over_D0"]
    ok_d = all(np.isfinite(v) for v in pdp.values())
    master_curve_panel(
        axes[1],
        table,
        "I_CS",
        "D_stop_over_D0",
        group="eta" if "eta" in table else None,
        fit=(lambda x: fitting.inverse_power(x, pdp["d"], pdp["n"])) if ok_d else None,
        fit_label=(f"fit 1/(1 + {pdp['d']:.3g} I^{pdp['n']:.3g})" if ok_d else "fit"),
        published=lambda x: fitting.inverse_power(x, pub_d["d"], pub_d["n"]),
        published_label="impact paper: 1/(1 + 67.2 I^1.55)",
        xlabel=r"$I_{CS}$",
        ylabel=r"$D_{stop}/D_0$",
    )
    master_curve_panel(
        axes[2],
        table,
        "I_CS",
        "Z_lost",
        group="eta" if "eta" in table else None,
        xlabel=r"$I_{CS}$",
        ylabel=r"$Z_{lost}$",
    )
    fig.suptitle(f"impact of wet agglomerates: {len(table)} runs")
    fig.tight_layout()
    Path(figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure)
    print(f"master curves: {figure}")
    return fits
