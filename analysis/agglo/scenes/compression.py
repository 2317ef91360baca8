"""Compression of a bonded agglomerate between two plates (seed 004), LIGGGHTS.

The run/observe/summarise shape of the other scenes: :func:`generate_agglomerate`
(:mod:`agglo.bpm`), :func:`run_point` (one run of
``workflows/decks/compression.in``, its force-displacement curve and bond
table, summarised by :mod:`agglo.analysis.breakage`).  The YADE script, the
sweep rules and the figures of the seed-004 issue are still open.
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

from .. import bpm
from ..analysis import breakage
from ..liggghts import run_with_engine
from ..paths import repo_root
from ..workflow import atomic_write_csv, atomic_write_json

DECK = "workflows/decks/compression.in"

AGGLOMERATE_DEFAULTS: dict[str, Any] = {
    "shape": "sphere",  # or "cylinder"
    "radius": 2.0e-3,
    "height": 4.0e-3,  # cylinder only
    "eta": 0.58,
    "r1": 0.5e-3,
    "r2": 0.25e-3,
    "mixing": 0.5,
    "binder_fraction": 0.05,
    "kb": 0.4,
    "material_fraction": 0.0,
    "density": 2500.0,
    "seed": 1,
}

FIXED_DEFAULTS: dict[str, float] = {
    "Ep1": 2.5e8,
    "Ep2": 2.5e8,
    "nup": 0.25,
    "e": 0.5,
    "mu": 0.3,
    "Eb1": 4.0e7,
    "Eb2": 1.0e7,
    "nub1": 0.3,
    "nub2": 0.3,
    "smax1": 1.0e6,
    "smax2": 1.0e6,
    "tmax1": 1.0e6,
    "tmax2": 1.0e6,
    "beta": 0.1,
    "speed": 0.02,
    "strain": 0.15,
    "dt_safety": 0.2,
    "samples": 300,
}


def generate_agglomerate(cfg: Mapping[str, Any], prefix: str | Path) -> dict[str, float]:
    """Packing, bonds and the inputs of both engines (``<prefix>.data``, ``_bonds.txt``, CSVs, ``.json``)."""
    c = {**AGGLOMERATE_DEFAULTS, **cfg}
    start = time.time()
    rng = np.random.default_rng(int(c["seed"]))
    cont = bpm.Container(float(c["radius"]), float(c["height"]) if c["shape"] == "cylinder" else None)
    radii = bpm.bidisperse_radii(
        cont.volume, float(c["eta"]), float(c["r1"]), float(c["r2"]), float(c["mixing"]), rng
    )
    packing = bpm.force_biased_packing(radii, cont, seed=int(c["seed"]))
    net = bpm.bond_network(
        packing,
        float(c["binder_fraction"]),
        float(c["kb"]),
        float(c["material_fraction"]),
        seed=int(c["seed"]),
    )
    report = bpm.write_bpm(packing, net, prefix, float(c["density"]))
    report.update(
        {
            "generator_seconds": time.time() - start,
            "mass": float(np.sum(4 / 3 * math.pi * packing.r**3) * float(c["density"])),
            "height": float(2 * np.max(np.abs(packing.x[:, 2]) + packing.r)),
            "z_min": float(np.min(packing.x[:, 2] - packing.r)),
            "z_max": float(np.max(packing.x[:, 2] + packing.r)),
            "r_max": float(packing.r.max()),
            "longest_bond": float(net.length.max()),
            "extent": float(cont.radius),
        }
    )
    atomic_write_json(Path(str(prefix) + ".json"), report)
    print(
        f"bonded agglomerate: {int(report['particles'])} particles, {int(report['bonds'])} bonds, "
        f"Z = {report['coordination_mean']:.2f} +- {report['coordination_sd']:.2f}, b = {report['binder_fraction']:.4f}, "
        f"in {report['generator_seconds']:.1f} s"
    )
    return report


def _plate(path: Path, z: float, half: float) -> None:
    v = [(-half, -half, z), (half, -half, z), (half, half, z), (-half, half, z)]
    lines = ["solid plate"]
    for tri in ((0, 1, 2), (0, 2, 3)):
        lines += ["facet normal 0 0 1", "outer loop"] + [
            f"vertex {v[k][0]!r} {v[k][1]!r} {v[k][2]!r}" for k in tri
        ]
        lines += ["endloop", "endfacet"]
    path.write_text("\n".join(lines + ["endsolid plate"]) + "\n")


def time_step(p: Mapping[str, float], agg: Mapping[str, float]) -> float:
    """``dt_safety`` times the smallest of the bond axial period 2 pi (m/k)^1/2 and the Rayleigh time."""
    rmin = float(agg["mean_radius"]) * 0.5 if "mean_radius" in agg else 1e-4
    rho = float(agg.get("density", 2500.0))
    m = rho * 4 / 3 * math.pi * rmin**3
    rb = 0.4 * rmin
    k_bond = max(p["Eb1"], p["Eb2"]) * math.pi * rb * rb / (2 * rmin)
    t_bond = 2 * math.pi * math.sqrt(m / k_bond)
    g = max(p["Ep1"], p["Ep2"]) / (2 * (1 + p["nup"]))
    t_rayleigh = math.pi * rmin * math.sqrt(rho / g) / (0.1631 * p["nup"] + 0.8766)
    return p["dt_safety"] * min(t_bond, t_rayleigh)


def _yade(
    p: Mapping[str, float], prefix: Path, work: Path, dt: float, engine: Mapping[str, Any]
) -> pd.DataFrame:
    from ..yade import run_script

    args = [
        f"particles={Path(str(prefix) + '_particles.csv').resolve()}",
        f"bonds={Path(str(prefix) + '_bonds.csv').resolve()}",
        f"out={work.resolve()}",
        f"dt={dt!r}",
        f"Ep={max(p['Ep1'], p['Ep2'])!r}",
        *[
            f"{k}={p[k]!r}"
            for k in (
                "speed",
                "strain",
                "nup",
                "mu",
                "Eb1",
                "Eb2",
                "nub1",
                "nub2",
                "smax1",
                "smax2",
                "tmax1",
                "tmax2",
            )
        ],
        f"samples={int(p['samples'])}",
    ]
    timeout = float(engine.get("timeout_s", 1800))
    run_script(repo_root() / "yade_scripts" / "compression.py", work, args, timeout=timeout)
    return pd.read_csv(work / "curve.csv")


def run_point(
    point: Mapping[str, float],
    fixed: Mapping[str, float],
    engine: Mapping[str, Any],
    prefix: str | Path,
    outputs: Mapping[str, str],
    which: str = "liggghts",
    labels: Mapping[str, float] | None = None,
) -> pd.DataFrame:
    """One compression run (LIGGGHTS or YADE): force-displacement curve and the breakage summary.

    ``labels``: more parameter columns for the summary (a sweep point's
    generator keys, which the run itself does not use).

    Both engines write the same curve table (``t displacement force F_bottom
    intact broken``) and summary; LIGGGHTS also the bond table
    (``outputs['bonds']``; YADE writes an empty one: it reports counts only).
    """
    if which not in ("liggghts", "yade"):
        raise ValueError(f"compression run: engine {which!r} is not allowed (liggghts or yade)")
    p = {**FIXED_DEFAULTS, **dict(fixed), **{k: float(v) for k, v in point.items()}}
    for key in ("speed", "strain", "Ep1", "Ep2", "Eb1", "Eb2"):
        if not p[key] > 0:
            raise ValueError(f"compression run: {key} = {p[key]!r} is not allowed (must be > 0)")
    prefix = Path(prefix)
    agg = json.loads(Path(str(prefix) + ".json").read_text())
    agg["density"] = agg.get("density", 2500.0)
    out_dir = Path(outputs["summary"]).parent
    work = out_dir / ".liggghts"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    h0 = float(agg["z_max"]) - float(agg["z_min"])
    half = 1.3 * float(agg["extent"])
    _plate(work / "bottom.stl", float(agg["z_min"]), half)
    _plate(work / "top.stl", float(agg["z_max"]), half)
    dt = time_step(p, agg)
    travel = p["strain"] * h0
    nsteps = int(math.ceil(travel / (p["speed"] * dt)))
    variables = {
        "data": str(prefix.with_suffix(".data").resolve()),
        "bonds": str(Path(str(prefix) + "_bonds.txt").resolve()),
        **{
            k: p[k]
            for k in (
                "Ep1",
                "Ep2",
                "nup",
                "e",
                "mu",
                "Eb1",
                "Eb2",
                "nub1",
                "nub2",
                "smax1",
                "smax2",
                "tmax1",
                "tmax2",
                "beta",
                "speed",
            )
        },
        "dt": dt,
        "nsteps": nsteps,
        "every": max(1, nsteps // int(p["samples"])),
        "cutoff": 1.2 * float(agg["longest_bond"]) + 2 * float(agg["r_max"]),
        "skin": 0.2 * float(agg["r_max"]),
    }
    atomic_write_json(
        outputs["params"], {"parameters": p, "deck_variables": variables, "agglomerate": agg, "engine": which}
    )
    start = time.time()
    if which == "yade":
        curve = _yade(p, prefix, work, dt, engine)
        bonds = None  # YADE reports bond counts only
    else:
        run_with_engine(repo_root() / DECK, work, variables, engine)
        curve = pd.read_csv(
            work / "curve.txt", sep=r"\s+", skiprows=1, names=["t", "F_top", "F_bottom", "intact", "broken"]
        )
        curve["displacement"] = p["speed"] * curve["t"]
        curve["force"] = curve["F_top"].abs()
        bonds = pd.read_csv(work / "bonds_final.txt", sep=r"\s+", comment="#")
    wall = time.time() - start
    summary = breakage.summarize(curve, height=h0, mass=float(agg["mass"]), bonds_total=int(agg["bonds"]))
    if bonds is not None:
        parts = pd.read_csv(Path(str(prefix) + "_particles.csv"))
        intact = bonds[bonds["broken_step"] < 0]
        frag = breakage.fragments(
            len(parts), intact[["id1", "id2"]].to_numpy() - 1, (parts["radius"] ** 3).to_numpy()
        )
        summary["largest_fragment"] = frag["weight"].iloc[0] / frag["weight"].sum()
        summary["second_fragment"] = frag["weight"].iloc[1] / frag["weight"].sum() if len(frag) > 1 else 0.0
        summary["broken_fraction_final"] = float((bonds["broken_step"] >= 0).mean())
    else:
        summary["broken_fraction_final"] = float(curve["broken"].iloc[-1]) / int(agg["bonds"])
    for key, value in {**dict(labels or {}), **dict(point)}.items():
        summary.insert(0, key, float(value))
    summary.insert(0, "engine", which)
    summary["wall_seconds"] = wall
    summary["dt"] = dt
    summary["steps"] = nsteps
    atomic_write_csv(outputs["curve"], curve[["t", "displacement", "force", "F_bottom", "intact", "broken"]])
    if "bonds" in outputs:
        empty = pd.DataFrame(columns=["id1", "id2", "broken_step"])
        atomic_write_csv(outputs["bonds"], bonds if bonds is not None else empty)
    atomic_write_csv(outputs["summary"], summary)
    shutil.rmtree(work, ignore_errors=True)
    r = summary.iloc[0]
    print(
        f"compression run ({which}): F_b = {r['breakage_force']:.3g} N at strain {r['breakage_strain']:.3g}, "
        f"K = {r['stiffness']:.3g} N/m, E_b = {r['breakage_energy']:.3g} J, {nsteps} steps in {wall:.1f} s"
    )
    return summary


GENERATOR_KEYS = ("mixing", "material_fraction", "binder_fraction", "kb", "eta", "seed")


def sweep_point(
    point: Mapping[str, float],
    agglomerate: Mapping[str, Any],
    fixed: Mapping[str, float],
    engine: Mapping[str, Any],
    which: str,
    outputs: Mapping[str, str],
) -> pd.DataFrame:
    """A sweep point: build its agglomerate (generator keys of the point override ``agglomerate``)
    next to the outputs, then run it in ``which``.

    ``Eb_ratio`` in the point sets ``Eb2 = Eb_ratio * Eb1`` (seed Table 1: E_D/E_C).
    """
    gen = {**dict(agglomerate), **{k: v for k, v in point.items() if k in GENERATOR_KEYS}}
    run = {k: v for k, v in point.items() if k not in GENERATOR_KEYS}
    fixed = dict(fixed)
    if "Eb_ratio" in run:
        fixed["Eb2"] = float(run.pop("Eb_ratio")) * float({**FIXED_DEFAULTS, **fixed}["Eb1"])
    out_dir = Path(outputs["summary"]).parent
    prefix = out_dir / ".agglomerate" / "agg"
    prefix.parent.mkdir(parents=True, exist_ok=True)
    generate_agglomerate(gen, prefix)
    outs = dict(outputs)
    outs.setdefault("bonds", str(out_dir / "bonds.csv"))
    labels = {k: v for k, v in point.items() if k not in run}
    summary = run_point(run, fixed, engine, prefix, outs, which=which, labels=labels)
    shutil.rmtree(prefix.parent, ignore_errors=True)
    return summary


def figures(summary: str | Path, curves: list[str], figure: str | Path) -> None:
    """Force-displacement curves of every run and the breakage quantities against the first sweep axis."""
    from ..analysis.figures import new_figure

    table = pd.read_csv(summary)
    axes_names = [
        c
        for c in table.columns
        if c not in ("engine",)
        and c
        not in (
            "breakage_force",
            "breakage_displacement",
            "breakage_energy",
            "breakage_energy_per_mass",
            "stiffness",
            "breakage_strain",
            "broken_fraction_at_breakage",
            "largest_fragment",
            "second_fragment",
            "broken_fraction_final",
            "wall_seconds",
            "dt",
            "steps",
        )
    ]
    xname = axes_names[0] if axes_names else None
    fig, axes = new_figure(4, width=3.9)
    for f in curves:
        c = pd.read_csv(f)
        s = pd.read_csv(Path(f).with_name("summary.csv")).iloc[0]
        style = "-" if s["engine"] == "liggghts" else "--"
        label = f"{s['engine']}" + (f" {xname}={s[xname]:g}" if xname else "")
        axes[0].plot(c["displacement"] * 1e3, c["force"], style, lw=1, label=label)
    axes[0].set_xlabel("plate displacement [mm]")
    axes[0].set_ylabel("force [N]")
    axes[0].legend(fontsize=6)
    for ax, q, lab in zip(
        axes[1:],
        ("breakage_force", "stiffness", "breakage_energy_per_mass"),
        ("breakage force [N]", "stiffness [N/m]", "breakage energy per mass [J/kg]"),
    ):
        for eng, part in table.groupby("engine"):
            part = part.sort_values(xname) if xname else part
            ax.plot(
                part[xname] if xname else np.arange(len(part)),
                part[q],
                "o-" if eng == "liggghts" else "s--",
                label=eng,
            )
        ax.set_xlabel(xname or "run")
        ax.set_ylabel(lab)
        ax.legend(fontsize=6)
    if xname == "Eb_ratio":
        axes[2].text(
            0.02,
            0.95,
            "seed 004 (7200-sphere cylinder): K = 15.721 E_D^0.729",
            transform=axes[2].transAxes,
            fontsize=6,
            va="top",
        )
    axes[1].text(
        0.02,
        0.95,
        "seed 004 (7200-sphere cylinder): ~215 N",
        transform=axes[1].transAxes,
        fontsize=6,
        va="top",
    )
    fig.suptitle(f"compression of bonded agglomerates (seed 004): {len(table)} runs")
    fig.tight_layout()
    Path(figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure)
    print(f"compression figures: {figure}")
