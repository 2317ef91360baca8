"""Shear-fragmentation scene (the shear-fragmentation paper): a CCA agglomerate in simple shear.

The same run/observe/summarise shape as the other scenes:
:func:`generate_agglomerate` (the CCA cluster in units of the sphere
radius), :func:`run_point` (one LIGGGHTS run of
``workflows/decks/shear_fragmentation.in`` and its tidy outputs) and
:func:`master_curves` (power laws of the fragmentation number).
"""

from __future__ import annotations

import json
import math
import shutil
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..generators import cca
from ..observables import fragments as frag
from ..io import read_dump
from ..liggghts import run_with_engine
from ..paths import repo_root
from . import require_positive
from ..workflow import atomic_write_csv, atomic_write_json, point_label, scene_defaults

DECK = "workflows/decks/shear_fragmentation.in"

# defaults: workflows/config/schema.yaml (scenes.shear_fragmentation.agglomerate), the one place they are written
AGGLOMERATE_DEFAULTS: dict[str, Any] = scene_defaults("shear_fragmentation", "agglomerate")

# defaults: workflows/config/schema.yaml (scenes.shear_fragmentation.fixed), the one place they are written
FIXED_DEFAULTS: dict[str, Any] = scene_defaults("shear_fragmentation", "fixed")

# other fragment criteria whose steady observables every run reports beside the scene's:
# suffix -> gap as a function of (a, hc)
ALTERNATIVE_CRITERIA: dict[str, Any] = {
    "_contact": lambda a, hc: 0.02 * a,  # touching (the contacts' overlap is ~2 % of a under F_max)
    "_hc": lambda a, hc: hc,  # within the van der Waals cut-off (the criterion before, ~h0-dependent)
}

OBSERVABLES = ["n_fragments", "rg_over_a", "packing_density", "coordination"]


def generate_agglomerate(cfg: Mapping[str, Any], table: str | Path, info: str | Path) -> dict[str, float]:
    """Build the CCA agglomerate in units of the sphere radius.

    Parameters
    ----------
    cfg : mapping
        ``n``, ``df``, ``kf``, ``seed`` (defaults in ``AGGLOMERATE_DEFAULTS``).
    table : str or pathlib.Path
        CSV of the centres ``x y z`` in units of ``a`` (centre of mass at 0).
    info : str or pathlib.Path
        JSON of the measured structure (:meth:`agglo.generators.cca.CCAResult.report`).

    Returns
    -------
    dict
        The report.
    """
    c = {**AGGLOMERATE_DEFAULTS, **cfg}
    start = time.time()
    res = cca.make_cca(int(c["n"]), float(c["df"]), float(c["kf"]), 1.0, seed=int(c["seed"]))
    report = res.report()
    report["generator_seconds"] = time.time() - start
    p = res.positions
    atomic_write_csv(table, pd.DataFrame({"x": p[:, 0], "y": p[:, 1], "z": p[:, 2]}))
    atomic_write_json(info, report)
    print(
        f"CCA agglomerate: {res.n} spheres, D_f {report['df_fit']:.3f} (tree fit), "
        f"{report['correlation_dimension']:.3f} (pair correlation), k_f {report['kf_fit']:.3f}, "
        f"R_g/a {report['rg_over_a']:.2f}, coordination {report['coordination']:.2f}, "
        f"in {report['generator_seconds']:.2f} s"
    )
    return report


def resolved_parameters(point: Mapping[str, float], fixed: Mapping[str, float]) -> dict[str, float]:
    """Defaults, then the scene's fixed parameters, then the swept point."""
    params = {**FIXED_DEFAULTS, **dict(fixed), **{k: float(v) for k, v in point.items()}}
    if "gdot" not in params and "Fa" not in params:
        raise ValueError("shear fragmentation run: neither gdot nor Fa is fixed or swept")
    if "Fa" in params and "gdot" not in params:
        a, fmax = params["radius"], float(
            frag.max_vdw_force(params["hamaker"], params["radius"], params["h0"])
        )
        params["gdot"] = params["Fa"] * fmax / (6.0 * math.pi * params["eta"] * a * a)
    require_positive(
        "shear fragmentation",
        params,
        ("radius", "density", "hamaker", "h0", "eta", "gdot", "fragment_gap_over_a"),
    )
    if not params["hc_over_h0"] > 1:
        raise ValueError(f"shear fragmentation run: hc_over_h0 = {params['hc_over_h0']!r} must be > 1")
    return params


def time_step(params: Mapping[str, float]) -> dict[str, float]:
    """Limits of every mechanism present and the chosen time step.

    - contact: Hertz stiffness ``k_c = 1.5 F_max / delta`` at the overlap
      ``delta`` that F_max produces;
    - van der Waals near contact: ``k_vdw = dF/dh (h0) = 2 F_max / h0``;
    - drag: integrated exactly (fix stokes/flow integrate exact), no limit of
      its own; it makes the motion of a pair overdamped, and the relative
      coordinate of two spheres with drag ``c = 6 pi eta a`` and a spring k
      is stable for ``dt < c/k`` (explicit Euler of ``(c/2) x' = -k x``);
    - inertia: an underdamped pair (``c^2 < 4 m* k``) needs ``dt < 2 sqrt(m*/k)``.

    ``dt = dt_safety * max(c/k, 2 sqrt(m*/k))`` with ``k = max(k_c, k_vdw)``.

    Returns
    -------
    dict
        ``F_max, youngs_modulus, k_contact, k_vdw, drag, tau_drag, dt_overdamped,
        dt_inertial, dt, limiting`` (the stiffer of contact and vdW).
    """
    a, rho = params["radius"], params["density"]
    fmax = float(frag.max_vdw_force(params["hamaker"], a, params["h0"]))
    nu = params["poisson"]
    if "youngs_modulus" in params:
        e_mod = params["youngs_modulus"]
        e_star = e_mod / (2.0 * (1.0 - nu * nu))
        delta = (0.75 * fmax / (e_star * math.sqrt(0.5 * a))) ** (2.0 / 3.0)
    else:
        delta = params["overlap_at_fmax"] * a
        e_star = 0.75 * fmax / (math.sqrt(0.5 * a) * delta**1.5)
        e_mod = 2.0 * (1.0 - nu * nu) * e_star
    k_c = 1.5 * fmax / delta
    k_v = 2.0 * fmax / params["h0"]
    k = max(k_c, k_v)
    c = 6.0 * math.pi * params["eta"] * a
    m = rho * 4.0 / 3.0 * math.pi * a**3
    dt_od = c / k
    dt_in = 2.0 * math.sqrt(0.5 * m / k)
    dt = params["dt_safety"] * max(dt_od, dt_in)
    return {
        "F_max": fmax,
        "youngs_modulus": e_mod,
        "overlap_at_fmax": delta / a,
        "k_contact": k_c,
        "k_vdw": k_v,
        "drag": c,
        "tau_drag": m / c,
        "dt_overdamped": dt_od,
        "dt_inertial": dt_in,
        "dt": dt,
        "limiting": "contact" if k_c >= k_v else "van der Waals",
    }


def deck_variables(params: Mapping[str, float], limits: Mapping[str, float], data: str) -> dict[str, object]:
    """LIGGGHTS variables of shear_fragmentation.in."""
    a, dt, gdot = params["radius"], float(limits["dt"]), params["gdot"]
    chunk = max(1, int(round(params["check_strain"] / (gdot * dt))))
    per_check = chunk * dt * gdot
    hc = params["hc_over_h0"] * params["h0"]
    return {
        "data": data,
        "A": params["hamaker"],
        "h0": params["h0"],
        "hc": hc,
        "eta": params["eta"],
        "gdot": gdot,
        "E": float(limits["youngs_modulus"]),
        "nu": params["poisson"],
        "e": params["restitution"],
        "mu": params["friction"],
        "dt": dt,
        "chunk": chunk,
        "minchecks": max(1, int(math.ceil(params["min_strain"] / per_check))),
        "window": int(params["window"]),
        "maxchecks": max(1, int(math.ceil(params["max_strain"] / per_check))),
        "ztol": params["ztol"],
        # the deck's on-line fragment count (its steady-state check) joins spheres within the
        # fragment gap, but LIGGGHTS' cluster/atom cannot reach past the pair cutoff 2a + h_c:
        # where the gap exceeds h_c (h0 < a/120 at hc = 12 h0) the check joins within h_c
        "clcut": 2.0 * a + min(params["fragment_gap_over_a"] * a, hc),
        "skin": params["skin_over_a"] * a,
    }


def write_scaled_data(table: str | Path, radius: float, density: float, path: str | Path) -> None:
    """Write the unit-radius CCA table as a LIGGGHTS data file of spheres of ``radius``."""
    units = pd.read_csv(table)
    cca.write_agglomerate_data(units[["x", "y", "z"]].to_numpy() * radius, radius, path, density)


def pictures(out_dir: Path, frames: pd.DataFrame, threshold: float, point: Mapping[str, float]) -> Path:
    """``particles.png`` (the agglomerate at the start and its fragments at the end, x-y view of
    the shear plane, one colour per fragment) and VTK files with the fragment labels."""
    from .. import pictures as pic

    steps = sorted(frames["step"].unique())
    shown = []
    for step in (steps[0], steps[-1]):
        f = frames[frames["step"] == step].reset_index(drop=True).copy()
        f["fragment"] = frag.label_fragments(f, threshold).astype(float)
        shown.append(f)
    for name, f in zip(("start", "end"), shown):
        pic.write_vtk(f, out_dir / f"particles_{name}.vtk", scalars=("fragment",))
    label = point_label(point)
    # the flow carries the fragments far apart: drawn side by side (largest first), each in its
    # own shape and orientation
    gallery = fragment_gallery(shown[1])
    return pic.before_after(
        [shown[0], gallery],
        ["start", f"end: the {int(shown[1]['fragment'].nunique())} fragments side by side, largest first"],
        out_dir / "particles.png",
        color="fragment",
        views=[pic.TOP, pic.View(direction=pic.TOP.direction, up=pic.TOP.up, scale="gallery")],
        categorical=True,
        suptitle=f"shear fragmentation {label}: shear plane, colour = fragment",
    )


def fragment_gallery(frame: pd.DataFrame) -> pd.DataFrame:
    """The fragments of ``frame`` (column ``fragment``) moved onto a square grid in the x-y
    plane, largest first, each translated rigidly (its shape and orientation kept)."""
    f = frame.copy()
    sizes = f["fragment"].value_counts()
    order = list(sizes.index)
    centres = f.groupby("fragment")[["x", "y", "z"]].mean()
    extent = max(
        float(np.max(np.hypot(g["x"] - centres.loc[k, "x"], g["y"] - centres.loc[k, "y"]) + g["radius"]))
        for k, g in f.groupby("fragment")
    )
    spacing = 2.4 * extent
    columns = int(np.ceil(np.sqrt(len(order))))
    for rank, k in enumerate(order):
        rows = f["fragment"] == k
        target = np.array([(rank % columns) * spacing, -(rank // columns) * spacing, 0.0])
        f.loc[rows, ["x", "y", "z"]] = (
            f.loc[rows, ["x", "y", "z"]].to_numpy() - centres.loc[k].to_numpy() + target
        )
    return f


def read_checks(path: str | Path) -> tuple[pd.DataFrame, bool]:
    """The deck's checks.txt: ``step n_fragments_deck coordination_deck`` and the steady flag."""
    rows, steady = [], False
    for line in Path(path).read_text().splitlines():
        words = line.split()
        if words[:1] == ["steady"]:
            steady = words[1] == "1"
        elif len(words) == 3:
            rows.append([int(float(words[0])), float(words[1]), float(words[2])])
    return pd.DataFrame(rows, columns=["step", "n_fragments_deck", "coordination_deck"]), steady


def run_point(
    point: Mapping[str, float],
    fixed: Mapping[str, float],
    engine: Mapping[str, Any],
    agglomerate: str | Path,
    info: str | Path,
    outputs: Mapping[str, str],
) -> pd.DataFrame:
    """Run one parameter point until quasi-stationary and write its tidy outputs (atomically).

    Parameters
    ----------
    point : mapping
        The swept parameters of this run (any of ``gdot``, ``Fa``, ``eta``,
        ``hamaker``, ``h0``, ``radius`` ...).
    fixed : mapping
        The scene's fixed parameters (the point overrides them).
    engine : mapping
        ``liggghts`` (launcher), ``mpi_ranks``, ``timeout_s``.
    agglomerate, info : str or pathlib.Path
        The unit-radius CCA table and its report.
    outputs : mapping
        Paths ``summary``, ``series``, ``params``.

    Returns
    -------
    pandas.DataFrame
        The one-row summary (parameters, Fa and the steady observables).
    """
    params = resolved_parameters(point, fixed)
    limits = time_step(params)
    agg = json.loads(Path(info).read_text())
    out_dir = Path(outputs["summary"]).parent
    work = out_dir / ".liggghts"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    data = work / "agglomerate.data"
    write_scaled_data(agglomerate, params["radius"], params["density"], data)
    variables = deck_variables(params, limits, str(data.resolve()))
    atomic_write_json(
        outputs["params"],
        {"parameters": params, "time_step": limits, "deck_variables": variables, "agglomerate": agg},
    )
    start = time.time()
    run_with_engine(
        repo_root() / DECK,
        work,
        variables,
        engine,
        # an upper bound: the run stops at a steady state, at maxchecks at the latest
        total_steps=int(variables["maxchecks"]) * int(variables["chunk"]),
        label="shear-fragmentation run " + point_label(point),
    )
    wall = time.time() - start
    frames = read_dump(work / "frames.dump")
    frames["radius"] = params["radius"]
    gap = params["fragment_gap_over_a"] * params["radius"]
    pictures(out_dir, frames, gap, point)
    series = frag.snapshot_summary(frames, threshold=gap, contact_gap=0.0)
    series.insert(1, "strain", series["step"] * float(variables["dt"]) * params["gdot"])
    checks, steady = read_checks(work / "checks.txt")
    series = series.merge(checks, on="step", how="left")
    summary = frag.steady_state(series, int(params["window"]))
    for suffix, rule in ALTERNATIVE_CRITERIA.items():
        other = frag.snapshot_summary(frames, threshold=rule(params["radius"], float(variables["hc"])))
        steady_other = frag.steady_state(other, int(params["window"]))
        for col in steady_other.columns:
            summary[f"{col}{suffix}"] = steady_other[col].iloc[0]
    fa = float(
        frag.fragmentation_number(
            params["eta"], params["gdot"], params["radius"], params["hamaker"], params["h0"]
        )
    )
    for key in ("radius", "hamaker", "h0", "eta", "gdot"):
        summary.insert(0, key, params[key])
    summary.insert(0, "Fa", fa)
    for key, value in point.items():
        if key not in summary:
            summary.insert(0, key, float(value))
    summary["steady"] = steady
    summary["strain"] = float(series["strain"].iloc[-1])
    summary["n_particles"] = int(agg["n"])
    summary["dt"] = float(variables["dt"])
    summary["steps"] = int(series["step"].iloc[-1])
    summary["wall_seconds"] = wall
    atomic_write_csv(outputs["series"], series)
    atomic_write_csv(outputs["summary"], summary)
    shutil.rmtree(work, ignore_errors=True)
    row = summary.iloc[0]
    label = point_label(point)
    print(
        f"shear fragmentation run {label}: Fa = {fa:.3g}, {'steady' if steady else 'NOT steady'} at strain "
        f"{row['strain']:.1f} ({row['steps']} steps, {wall:.1f} s): {row['n_fragments']:.1f} fragments, "
        f"R_g/a {row['rg_over_a']:.2f}, phi {row['packing_density']:.3f}, Z {row['coordination']:.2f}"
    )
    return summary


def context_label(table: pd.DataFrame) -> pd.Series:
    """A label per run naming its particle size and chemical context (a, A, h0)."""
    return table.apply(
        lambda r: f"a={r['radius'] * 1e6:g}um A={r['hamaker']:.2g} h0={r['h0'] * 1e9:g}nm", axis=1
    )


def master_curves(summary: str | Path, figure: str | Path, fit: str | Path) -> pd.DataFrame:
    """Steady R_g/a, fragment count, packing density and coordination against Fa.

    Power laws ``y = C Fa^alpha`` are fitted to all runs and to each context
    (a, A, h0) separately; the fit table has one row per quantity and group.

    Parameters
    ----------
    summary : str or pathlib.Path
        The collected run table.
    figure, fit : str or pathlib.Path
        PNG to draw and CSV of the fitted exponents.

    Returns
    -------
    pandas.DataFrame
        The fit table.
    """
    from ..observables.figures import new_figure

    table = pd.read_csv(summary)
    table["context"] = context_label(table)
    fits = frag.exponent_table(
        table, OBSERVABLES, group="context", realization="seed" if "seed" in table else None
    )
    atomic_write_csv(fit, fits)
    labels = {
        "n_fragments": "fragments",
        "rg_over_a": r"$R_g/a$ (mass-weighted)",
        "packing_density": r"packing density $\phi$",
        "coordination": "coordination $Z$",
    }
    fig, axes = new_figure(4, width=3.8)
    for ax, q in zip(axes, OBSERVABLES):
        for k, (ctx, part) in enumerate(table.groupby("context")):
            part = part.sort_values("Fa")
            f = fits[(fits["quantity"] == q) & (fits["group"] == ctx)].iloc[0]
            lab = ctx if not np.isfinite(f["alpha"]) else f"{ctx}: α={f['alpha']:.2f}±{f['alpha_stderr']:.2f}"
            ax.errorbar(
                part["Fa"], part[q], yerr=part[f"{q}_std"], fmt="o", ms=4, capsize=2, color=f"C{k}", label=lab
            )
        f = fits[(fits["quantity"] == q) & (fits["group"] == "all")].iloc[0]
        if np.isfinite(f["alpha"]):
            grid = np.geomspace(table["Fa"].min() / 1.3, table["Fa"].max() * 1.3, 100)
            ax.plot(
                grid,
                f["prefactor"] * grid ** f["alpha"],
                "k--",
                lw=1,
                label=f"all: α={f['alpha']:.2f}±{f['alpha_stderr']:.2f}",
            )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$Fa = 6\pi\eta a^2\dot\gamma/F_{max}$")
        ax.set_ylabel(labels[q])
        ax.legend(fontsize=6)
    steady = int(table["steady"].sum())
    fig.suptitle(
        f"fragmentation in simple shear (shear-fragmentation paper): {len(table)} runs, {steady} quasi-stationary, "
        f"{int(table['n_particles'].iloc[0])} spheres"
    )
    fig.tight_layout()
    Path(figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure)
    print(f"master curves: {figure}")
    return fits


# ----------------------------------------------------------------- the registry's interface
# (agglo.scenes.registry: what the CLI, the Snakemake rules and validation call)


def make_input(cfg: Mapping[str, Any], out: Path) -> dict[str, float]:
    """``out`` .csv: the unit-radius table (what the rule makes); ``out`` .data: also the
    LIGGGHTS data file of spheres of the default sweep's radius and density (``fixed.radius``,
    ``fixed.density``); the report ``out`` .json."""
    from ..commands import load_config

    out = Path(out)
    table = out if out.suffix == ".csv" else out.with_suffix(".csv")
    report = generate_agglomerate(cfg, table=table, info=out.with_suffix(".json"))
    if out.suffix == ".data":
        section = load_config(None)["scenes"]["shear_fragmentation"].get("fixed") or {}
        fixed = {**FIXED_DEFAULTS, **section}
        write_scaled_data(table, float(fixed["radius"]), float(fixed["density"]), out)
    return report
