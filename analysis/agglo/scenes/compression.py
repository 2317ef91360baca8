"""Compression of a bonded agglomerate between two plates (the BPM paper), LIGGGHTS.

The run/observe/summarise shape of the other scenes: :func:`generate_agglomerate`
(:mod:`agglo.generators.bpm`), :func:`run_point` (one run of
``workflows/decks/compression.in``, its force-displacement curve and bond
table, summarised by :mod:`agglo.observables.breakage`).  The YADE script, the
sweep rules and the figures of the seed-004 issue are still open.
"""

from __future__ import annotations

import glob
import json
import math
import shutil
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..generators import bpm
from ..io import read_dump
from ..observables import breakage
from ..liggghts import run_with_engine
from ..paths import repo_root
from . import require_positive
from .registry import RunRequest
from ..workflow import atomic_write_csv, atomic_write_json, point_label, scene_defaults

DECK = "workflows/decks/compression.in"

# defaults: workflows/config/schema.yaml (scenes.compression.agglomerate), the one place they are written
AGGLOMERATE_DEFAULTS: dict[str, Any] = scene_defaults("compression", "agglomerate")

# defaults: workflows/config/schema.yaml (scenes.compression.fixed), the one place they are written
FIXED_DEFAULTS: dict[str, Any] = scene_defaults("compression", "fixed")


def generate_agglomerate(cfg: Mapping[str, Any], prefix: str | Path) -> dict[str, float]:
    """Packing, bonds and the inputs of both engines (``<prefix>.data``, ``_bonds.txt``, CSVs, ``.json``)."""
    c = {**AGGLOMERATE_DEFAULTS, **cfg}
    start = time.time()
    rng = np.random.default_rng(int(c["seed"]))
    cont = bpm.Container(float(c["radius"]), float(c["height"]) if c["shape"] == "cylinder" else None)
    sizes = (float(c["eta"]), float(c["r1"]), float(c["r2"]), float(c["mixing"]))
    overlap = None if c.get("overlap") is None else float(c["overlap"])
    if c["packing"] == "cut":
        packing = bpm.cut_packing(cont, *sizes, seed=int(c["seed"]), overlap=overlap)
    elif c["packing"] == "walls":
        radii = bpm.bidisperse_radii(cont.volume, *sizes, rng)
        packing = bpm.force_biased_packing(radii, cont, seed=int(c["seed"]), overlap=overlap)
    else:
        raise ValueError(f"packing = {c['packing']!r} is not allowed: use 'walls' or 'cut'")
    if c["bonds"] == "binder":
        net = bpm.bond_network(
            packing,
            float(c["binder_fraction"]),
            float(c["kb"]),
            float(c["material_fraction"]),
            seed=int(c["seed"]),
        )
    elif c["bonds"] == "threshold":
        net = bpm.threshold_bond_network(
            packing,
            float(c["kb"]),
            bonds_per_particle=float(c["bonds_per_particle"]),
            material_fraction=float(c["material_fraction"]),
            seed=int(c["seed"]),
        )
    else:
        raise ValueError(f"bonds = {c['bonds']!r} is not allowed: use 'binder' or 'threshold'")
    report = bpm.write_bpm(packing, net, prefix, float(c["density"]))
    report.update(
        {
            "generator_seconds": time.time() - start,
            "mass": float(np.sum(4 / 3 * math.pi * packing.r**3) * float(c["density"])),
            "height": float(2 * np.max(np.abs(packing.x[:, 2]) + packing.r)),
            "z_min": float(np.min(packing.x[:, 2] - packing.r)),
            "z_max": float(np.max(packing.x[:, 2] + packing.r)),
            "r_max": float(packing.r.max()),
            "r_min": float(packing.r.min()),
            "density": float(c["density"]),
            "longest_bond": float(net.length.max()),
            "extent": float(cont.radius),
        }
    )
    atomic_write_json(Path(str(prefix) + ".json"), report)
    # the plates a hand run of the deck reads (the driver writes its own)
    half = 1.3 * float(report["extent"])
    _plate(Path(str(prefix) + "_bottom.stl"), report["z_min"], half)
    _plate(Path(str(prefix) + "_top.stl"), report["z_max"], half)
    print(
        f"bonded agglomerate: {int(report['particles'])} particles, {int(report['bonds'])} bonds "
        f"({report['bonds_per_particle']:.3f} per particle), "
        f"Z = {report['coordination_mean']:.2f} +- {report['coordination_sd']:.2f}, b = {report['binder_fraction']:.4f}, "
        f"overlap max {report['max_overlap']:.2e} mean {report['mean_overlap']:.2e} "
        f"({report['contacts_per_particle']:.2f} contacts per particle), in {report['generator_seconds']:.1f} s"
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


def bond_omega_squared(prefix: str | Path, p: Mapping[str, float], density: float) -> float:
    """Upper bound of the squared angular frequency of the agglomerate's bonds at the run's bond
    materials (:func:`agglo.generators.bpm.bond_omega_squared_bound` over the generator's tables)."""
    parts = pd.read_csv(Path(str(prefix) + "_particles.csv")).sort_values("id")
    bonds = pd.read_csv(Path(str(prefix) + "_bonds.csv"))
    radius = parts["radius"].to_numpy(float)
    mass = density * 4.0 / 3.0 * math.pi * radius**3
    i, j = bonds["id1"].to_numpy(int) - 1, bonds["id2"].to_numpy(int) - 1
    mat = bonds["material"].to_numpy(int)
    youngs = np.where(mat == 2, p["Eb2"], p["Eb1"])
    poisson = np.where(mat == 2, p["nub2"], p["nub1"])
    lam = bpm.bond_eigenvalues(
        mass[i], radius[i], mass[j], radius[j], bonds["radius"], bonds["length"], youngs, poisson
    )
    return bpm.bond_omega_squared_bound(len(radius), np.column_stack([i, j]), lam)


def time_step(p: Mapping[str, float], agg: Mapping[str, float], omega2: float) -> float:
    """``dt_safety`` times the smaller of the bond network's shortest period and the Rayleigh time.

    The period is ``2 pi / omega_max`` with ``omega2`` an upper bound of
    ``omega_max^2`` (:func:`bond_omega_squared`: axial, shear at the bond
    centre with its arm L0/2 on the spins, bending and torsion, conservative
    for every bond length and radius ratio); the Rayleigh time ``pi r_min
    (rho/G)^1/2 / (0.1631 nu + 0.8766)`` of the smallest sphere.
    """
    rho = float(agg.get("density", 2500.0))
    rmin = float(agg["r_min"])
    t_bond = 2 * math.pi / math.sqrt(omega2) if omega2 > 0 else math.inf
    g = max(p["Ep1"], p["Ep2"]) / (2 * (1 + p["nup"]))
    t_rayleigh = math.pi * rmin * math.sqrt(rho / g) / (0.1631 * p["nup"] + 0.8766)
    return p["dt_safety"] * min(t_bond, t_rayleigh)


def _yade(
    p: Mapping[str, float],
    prefix: Path,
    work: Path,
    dt: float,
    engine: Mapping[str, Any],
    nsteps: int | None = None,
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
    run_script(
        repo_root() / "yade_scripts" / "compression.py",
        work,
        args,
        timeout=timeout,
        total_steps=nsteps,
        label="compression run (yade)",
        progress_s=float(engine.get("progress_s", 30.0)),
    )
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
    require_positive("compression", p, ("speed", "strain", "Ep1", "Ep2", "Eb1", "Eb2", "skin_over_rmax"))
    criteria = ("sum", "separate", "difference")
    if p["criterion"] not in criteria:
        raise ValueError(f"compression: criterion = {p['criterion']!r} is not allowed (one of {criteria})")
    if which == "yade" and p["criterion"] != "sum":
        raise ValueError(
            f"compression: criterion = {p['criterion']!r} is LIGGGHTS' only (fix bond/bpm); "
            "the YADE script breaks bonds on its own law: use criterion sum there"
        )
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
    dt = time_step(p, agg, bond_omega_squared(prefix, p, float(agg["density"])))
    travel = p["strain"] * h0
    nsteps = int(math.ceil(travel / (p["speed"] * dt)))
    variables = {
        "data": str(prefix.with_suffix(".data").resolve()),
        "bottom": "bottom.stl",
        "top": "top.stl",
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
                "criterion",
                "speed",
            )
        },
        "dt": dt,
        "nsteps": nsteps,
        "every": max(1, nsteps // int(p["samples"])),
        "cutoff": 1.2 * float(agg["longest_bond"]) + 2 * float(agg["r_max"]),
        "skin": float(p["skin_over_rmax"]) * float(agg["r_max"]),
        "stop_drop": float(p["stop_drop"]),
        "stop_broken": int(float(p["stop_broken"]) * float(agg["bonds"])),
        "chunk": max(1, min(2000, nsteps // 50)),
    }
    atomic_write_json(
        outputs["params"], {"parameters": p, "deck_variables": variables, "agglomerate": agg, "engine": which}
    )
    start = time.time()
    if which == "yade":
        curve = _yade(p, prefix, work, dt, engine, nsteps)
        bonds = None  # YADE reports bond counts only
    else:
        run_with_engine(
            repo_root() / DECK,
            work,
            variables,
            engine,
            total_steps=nsteps,
            label="compression run " + point_label({**dict(labels or {}), **dict(point)}),
        )
        curve = pd.read_csv(
            work / "curve.txt", sep=r"\s+", skiprows=1, names=["t", "F_top", "F_bottom", "intact", "broken"]
        )
        curve["displacement"] = p["speed"] * curve["t"]
        curve["force"] = curve["F_top"].abs()
        bonds = pd.read_csv(work / "bonds_final.txt", sep=r"\s+", comment="#")
    wall = time.time() - start
    summary = breakage.summarize(curve, height=h0, mass=float(agg["mass"]), bonds_total=int(agg["bonds"]))
    if bonds is None and (work / "final.csv").exists():  # YADE: pictures from its end state
        ends = pd.read_csv(work / "bonds_final.csv")
        ends["broken_step"] = np.where(ends["intact"] > 0, -1, nsteps)
        pictures(
            out_dir,
            pd.read_csv(Path(str(prefix) + "_particles.csv")),
            pd.read_csv(work / "final.csv"),
            ends,
            {**dict(labels or {}), **dict(point)},
        )
    if bonds is not None:
        parts = pd.read_csv(Path(str(prefix) + "_particles.csv"))
        intact = bonds[bonds["broken_step"] < 0]
        frag = breakage.fragments(
            len(parts), intact[["id1", "id2"]].to_numpy() - 1, (parts["radius"] ** 3).to_numpy()
        )
        summary["largest_fragment"] = frag["weight"].iloc[0] / frag["weight"].sum()
        summary["second_fragment"] = frag["weight"].iloc[1] / frag["weight"].sum() if len(frag) > 1 else 0.0
        summary["broken_fraction_final"] = float((bonds["broken_step"] >= 0).mean())
        if (work / "final.dump").exists():
            pictures(
                out_dir, parts, read_dump(work / "final.dump"), bonds, {**dict(labels or {}), **dict(point)}
            )
    else:
        summary["broken_fraction_final"] = float(curve["broken"].iloc[-1]) / int(agg["bonds"])
    for key, value in {**dict(labels or {}), **dict(point)}.items():
        summary.insert(0, key, float(value))
    summary.insert(0, "engine", which)
    for key in ("particles", "bonds", "coordination_mean", "coordination_sd", "packing_density"):
        summary[key] = float(agg[key])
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


def resummarize(run_dir: str | Path) -> pd.DataFrame:
    """A finished run's summary with its breakage quantities computed again from its curve by the
    present :func:`agglo.observables.breakage.summarize` (the run's other columns kept).

    Parameters
    ----------
    run_dir : str or pathlib.Path
        A run folder with ``summary.csv``, ``curve.csv`` and ``params.json``.
    """
    run_dir = Path(run_dir)
    old = pd.read_csv(run_dir / "summary.csv")
    agg = json.loads((run_dir / "params.json").read_text())["agglomerate"]
    new = breakage.summarize(
        pd.read_csv(run_dir / "curve.csv"),
        height=float(agg["z_max"]) - float(agg["z_min"]),
        mass=float(agg["mass"]),
        bonds_total=int(agg["bonds"]),
    )
    for col in new.columns:
        old[col] = new[col].iloc[0]
    return old


def pictures(
    out_dir: Path, parts: pd.DataFrame, final: pd.DataFrame, bonds: pd.DataFrame, point: Mapping[str, float]
) -> Path:
    """``particles.png`` (a slab cut through the axis before and after the compression, coloured by the broken bonds
    of each particle) and VTK files with them and the fragment labels (connected components of
    the intact bonds at the end)."""
    from .. import pictures as pic
    from ..observables.neighbours import component_labels

    n = len(parts)
    intact = bonds[bonds["broken_step"] < 0]
    labels = component_labels(
        n, np.column_stack([intact["id1"].to_numpy() - 1, intact["id2"].to_numpy() - 1])
    )
    broken = bonds[bonds["broken_step"] >= 0]
    damage = np.bincount(broken["id1"].to_numpy() - 1, minlength=n) + np.bincount(
        broken["id2"].to_numpy() - 1, minlength=n
    )
    before = parts.sort_values("id").reset_index(drop=True).assign(fragment=labels.astype(float))
    after = final.sort_values("id").reset_index(drop=True).assign(fragment=labels.astype(float))
    before["broken_bonds"] = 0.0
    after["broken_bonds"] = damage.astype(float)
    for name, f in zip(("before", "after"), (before, after)):
        pic.write_vtk(f, out_dir / f"particles_{name}.vtk", scalars=("fragment", "broken_bonds"))
    label = point_label(point)
    nfrag = int(len(np.unique(labels)))
    return pic.before_after(
        [before, after],
        ["before", f"after: {len(broken)} bonds broken, {nfrag} fragment(s) of intact bonds"],
        out_dir / "particles.png",
        color="broken_bonds",
        view=pic.View(cut=("y", 1.0)),
        suptitle=f"compression {label}: cut through the axis (1 d each side), colour = broken bonds per particle",
    )


GENERATOR_KEYS = (
    "mixing",
    "material_fraction",
    "binder_fraction",
    "kb",
    "eta",
    "seed",
    "overlap",
    "bonds_per_particle",
)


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
    ratio = run.pop("Eb_ratio", fixed.pop("Eb_ratio", None))
    if ratio is not None:
        eb1 = float(run.get("Eb1", {**FIXED_DEFAULTS, **fixed}["Eb1"]))
        fixed["Eb2"] = float(ratio) * eb1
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


SWEEP_AXES = ("mixing", "material_fraction", "Eb_ratio", "Eb1", "Ep1", "speed", "seed")
"""Sweep axes of the schema, in the order their panels are drawn."""

AXIS_LABELS = {
    "mixing": "mixing ratio a (volume fraction of r1)",
    "material_fraction": "bond fraction of material 2, K_DC,N",
    "Eb_ratio": "bond modulus ratio E_D/E_C, K_DC,E",
    "Eb1": "bond Young's modulus E_D [Pa]",
    "Ep1": "particle Young's modulus E_A [Pa]",
    "speed": "plate speed [m/s]",
}

QUANTITIES = (
    ("breakage_force", "breakage force [N]"),
    ("stiffness", "stiffness [N/m]"),
    ("breakage_strain", "strain at breakage"),
    ("breakage_energy_per_mass", "breakage energy per mass [J/kg]"),
)


def seed_reference(axis: str, quantity: str) -> tuple[Any, str] | None:
    """The seed's published relation for a (sweep axis, quantity) panel, or None.

    The BPM paper §3 (cylinder of 10 mm x 20 mm, 7200 spheres of 0.5 mm):
    Eq. 13 ``K = 15.721 E_D^0.729`` and Eq. 14 ``eps = 2078.5 E_D^-0.789``
    (printed with exponent +0.789, which would make the strain grow with E_D
    against the text and Fig. 11; the sign is read as negative), both for E_D
    in Pa; the breakage force ~215 N for one bond material at any E_D and
    183 N at the minimum (K_DC,E = 4, K_DC,N = 0.5, §3.2).
    Returns ``(callable or constant, label)``.
    """
    if axis == "Eb1" and quantity == "stiffness":
        return (lambda e: 15.721 * np.asarray(e) ** 0.729), "seed Eq. 13: 15.721 E_D^0.729"
    if axis == "Eb1" and quantity == "breakage_strain":
        return (lambda e: 2078.5 * np.asarray(e) ** -0.789), "seed Eq. 14: 2078.5 E_D^-0.789"
    if axis in ("Eb_ratio", "material_fraction", "Eb1") and quantity == "breakage_force":
        return 215.0, "seed §3: ~215 N (one bond material)"
    return None


SEED_CYLINDER = {
    "particles": 7200.0,  # §3.1
    "bonds": 29000.0,  # §3.1 "almost 29000"
    "bonds_per_particle": 4.02,  # §3.3
    "breakage_force": 215.0,  # §3.1, §3.2 [N]
    "breakage_displacement_fig12": 450e-6,  # §3.3, Fig. 12, E_D = 20 MPa [m]
    "height": 20e-3,  # §3.1 [m]
}
"""Numbers of the BPM paper's cylinder that :func:`reproduction_table` compares with."""


def _log_power_fit(x: np.ndarray, y: np.ndarray, groups: np.ndarray) -> tuple[float, float, float]:
    """``y = c x^m`` through the per-group means of log y, weighted by their standard errors over
    realizations (equal weights where a group has one run).  Returns c, m and the standard error of m."""
    frame = pd.DataFrame({"g": groups, "lx": np.log(x), "ly": np.log(y)})
    per = frame.groupby("g").agg(lx=("lx", "mean"), ly=("ly", "mean"), sd=("ly", "std"), n=("ly", "size"))
    if len(per) < 2:
        return math.nan, math.nan, math.nan
    se = (per["sd"] / np.sqrt(per["n"])).to_numpy()
    se = np.where(np.isfinite(se) & (se > 0), se, np.nan)
    fill = np.nanmedian(se) if np.isfinite(se).any() else 1.0
    w = 1.0 / np.where(np.isfinite(se), se, fill)
    coef, cov = np.polyfit(per["lx"], per["ly"], 1, w=w, cov="unscaled" if len(per) == 2 else True)
    return float(math.exp(coef[1])), float(coef[0]), float(math.sqrt(cov[0, 0]))


def reproduction_table(table: pd.DataFrame, at: float = 2.0e7) -> pd.DataFrame:
    """The BPM paper §3.3 reproduced: the measured quantities next to the seed's, with their ratio.

    Parameters
    ----------
    table : pandas.DataFrame
        One row per run (the sweep's ``summary.csv``) with ``Eb1`` (E_D [Pa]),
        ``breakage_force``, ``stiffness``, ``breakage_strain``,
        ``breakage_displacement``, ``particles``, ``bonds`` and optionally
        ``broke`` (whether the force dropped; runs that did not are left out
        of the breakage quantities).
    at : float
        The E_D of the point quantities (the seed's 20 MPa).

    Returns
    -------
    pandas.DataFrame
        ``quantity condition measured sd n seed source ratio``: F_b, K, the
        secant stiffness F_b/s_b and the strain at breakage at ``at``; the
        exponents of K and of the strain over E_D (weighted fits of log means
        over realizations, ``sd`` their standard error); particles, bonds and
        bonds per particle.
    """
    t = table.copy()
    broke = t["broke"].astype(bool) if "broke" in t else pd.Series(True, index=t.index)
    point = t[np.isclose(t["Eb1"], at, rtol=1e-6)]
    pb = point[broke.loc[point.index]]
    rows: list[dict[str, Any]] = []

    def add(quantity: str, condition: str, values: pd.Series, seed: float, source: str) -> None:
        v = values.to_numpy(dtype=float)
        v = v[np.isfinite(v)]
        mean = float(v.mean()) if len(v) else math.nan
        rows.append(
            {
                "quantity": quantity,
                "condition": condition,
                "measured": mean,
                "sd": float(v.std(ddof=1)) if len(v) > 1 else math.nan,
                "n": len(v),
                "seed": seed,
                "source": source,
                "ratio": mean / seed if seed else math.nan,
            }
        )

    c = f"E_D = {at / 1e6:g} MPa"
    add(
        "breakage force F_b [N]", c, pb["breakage_force"], SEED_CYLINDER["breakage_force"], "§3.1-3.2: ~215 N"
    )
    add("stiffness K [N/m]", c, point["stiffness"], 15.721 * at**0.729, "Eq. 13: 15.721 E_D^0.729")
    secant = SEED_CYLINDER["breakage_force"] / SEED_CYLINDER["breakage_displacement_fig12"]
    add(
        "secant stiffness F_b/s_b [N/m]",
        c,
        pb["breakage_force"] / pb["breakage_displacement"],
        secant,
        "215 N over Fig. 12's 450 µm",
    )
    add("strain at breakage", c, pb["breakage_strain"], 2078.5 * at**-0.789, "Eq. 14: 2078.5 E_D^-0.789")
    add(
        "strain at breakage",
        c,
        pb["breakage_strain"],
        SEED_CYLINDER["breakage_displacement_fig12"] / SEED_CYLINDER["height"],
        "Fig. 12: 450 µm of 20 mm",
    )
    for q, m_seed, src in (("stiffness", 0.729, "Eq. 13"), ("breakage_strain", -0.789, "Eq. 14")):
        sel = t if q == "stiffness" else t[broke]
        sel = sel[(sel[q] > 0) & (sel["Eb1"] > 0)]
        _, m, m_se = (
            _log_power_fit(sel["Eb1"].to_numpy(float), sel[q].to_numpy(float), sel["Eb1"].to_numpy())
            if sel["Eb1"].nunique() >= 2
            else (math.nan, math.nan, math.nan)
        )
        span = f"E_D {sel['Eb1'].min() / 1e6:g}-{sel['Eb1'].max() / 1e6:g} MPa" if len(sel) else "none"
        rows.append(
            {
                "quantity": f"exponent of {'K' if q == 'stiffness' else 'the strain'} over E_D",
                "condition": span,
                "measured": m,
                "sd": m_se,
                "n": int(sel["Eb1"].nunique()),
                "seed": m_seed,
                "source": src,
                "ratio": m / m_seed,
            }
        )
    for q in ("particles", "bonds", "bonds_per_particle"):
        values = t["bonds"] / t["particles"] if q == "bonds_per_particle" else t[q]
        add(q.replace("_", " "), "all runs", values, SEED_CYLINDER[q], "§3.1, §3.3")
    return pd.DataFrame(rows)


def sweep_means(table: pd.DataFrame, axis: str) -> pd.DataFrame:
    """Mean and standard deviation of the breakage quantities over realizations (``seed``)
    for each engine, value of ``axis`` and combination of the other varying axes.

    Returns a DataFrame with the group columns, ``<q>`` and ``<q>_sd`` for
    each quantity, and ``n`` (runs in the group).
    """
    others = [
        a for a in SWEEP_AXES if a in table.columns and a not in (axis, "seed") and table[a].nunique() > 1
    ]
    keys = ["engine", *others, axis]
    rows = []
    for key, part in table.groupby(keys):
        row = dict(zip(keys, key if isinstance(key, tuple) else (key,)))
        for q, _ in QUANTITIES:
            if q in part:
                row[q] = float(part[q].mean())
                row[q + "_sd"] = float(part[q].std(ddof=1)) if len(part) > 1 else 0.0
        for q in ("coordination_mean", "coordination_sd"):
            if q in part:
                row[q] = float(part[q].mean())
        row["n"] = len(part)
        rows.append(row)
    return pd.DataFrame(rows)


def figures(summary: str | Path, curves: list[str], figure: str | Path) -> None:
    """Force-displacement curves, then one row per sweep axis: breakage force, stiffness,
    strain and energy per mass against it (means over realizations with their SD;
    one line per engine and value of the other axes), with the seed's relations
    (:func:`seed_reference`) where the seed gives them.
    """
    import matplotlib.pyplot as plt

    from ..observables.figures import STYLE

    plt.rcParams.update(STYLE)
    table = pd.read_csv(summary)
    axes_names = [a for a in SWEEP_AXES if a in table.columns and (table[a].nunique() > 1 or a == "seed")]
    rows = [a for a in axes_names if a != "seed" and table[a].nunique() > 1] or axes_names[:1]
    ncols = len(QUANTITIES)
    fig, grid = plt.subplots(
        1 + len(rows), ncols, figsize=(3.9 * ncols, 3.3 * (1 + len(rows))), squeeze=False
    )
    top = grid[0]
    label_axes = [a for a in axes_names if a != "seed"]
    for f in curves:
        c = pd.read_csv(f)
        srow = pd.read_csv(Path(f).with_name("summary.csv")).iloc[0]
        style = "-" if srow["engine"] == "liggghts" else "--"
        label = srow["engine"] + "".join(f" {a}={srow[a]:g}" for a in label_axes if a in srow)
        top[0].plot(c["displacement"] * 1e3, c["force"], style, lw=1, label=label)
    top[0].set_xlabel("plate displacement [mm]")
    top[0].set_ylabel("force [N]")
    if len(curves) <= 12:
        top[0].legend(fontsize=6)
    # the generator's coordination (seed Fig. 5) against the first axis
    if rows and "coordination_mean" in table:
        m = sweep_means(table[table["engine"] == table["engine"].iloc[0]], rows[0])
        if rows[0] in m:
            m = m.groupby(rows[0], as_index=False)[["coordination_mean", "coordination_sd"]].mean()
            top[1].plot(m[rows[0]], m["coordination_mean"], "o-", label="mean")
            top[1].plot(m[rows[0]], m["coordination_sd"], "s--", label="SD")
            top[1].set_xlabel(AXIS_LABELS.get(rows[0], rows[0]))
            top[1].set_ylabel("bonds at a particle (Z = 2 bonds / particles)")
            top[1].legend(fontsize=6)
    for ax in top[2:] if "coordination_mean" in table else top[1:]:
        ax.axis("off")
    for axis, panels in zip(rows, grid[1:]):
        means = sweep_means(table, axis)
        others = [c for c in means.columns if c in SWEEP_AXES and c != axis]
        logx = axis in ("Eb1", "Ep1", "Eb_ratio", "speed") and (means[axis] > 0).all()
        for ax, (q, qlabel) in zip(panels, QUANTITIES):
            for key, part in means.groupby(["engine", *others]):
                key = key if isinstance(key, tuple) else (key,)
                part = part.sort_values(axis)
                lab = key[0] + "".join(f" {o}={v:g}" for o, v in zip(others, key[1:]))
                ax.errorbar(
                    part[axis],
                    part[q],
                    yerr=part[q + "_sd"] if part["n"].max() > 1 else None,
                    fmt="o-" if key[0] == "liggghts" else "s--",
                    ms=4,
                    capsize=2,
                    lw=1,
                    label=lab,
                )
            ref = seed_reference(axis, q)
            if ref is not None:
                rel, rlab = ref
                lo, hi = float(means[axis].min()), float(means[axis].max())
                xs = np.geomspace(lo, hi, 50) if logx else np.linspace(lo, hi, 50)
                ys = rel(xs) if callable(rel) else np.full_like(xs, rel)
                data = means[q].to_numpy(dtype=float)
                data = data[np.isfinite(data) & (data > 0)]
                # the seed's numbers are for its 7200-sphere cylinder: drawn where they are
                # within a factor 10 of the data, else named
                if len(data) and ys.max() > data.min() / 10 and ys.min() < data.max() * 10:
                    ax.plot(xs, ys, "k:", lw=1.2, label=rlab)
                else:
                    ax.text(
                        0.02, 0.02, rlab + " (seed scale, off this axis)", transform=ax.transAxes, fontsize=5
                    )
            if logx:
                from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

                ax.set_xscale("log")
                ax.xaxis.set_minor_formatter(NullFormatter())
                values = np.unique(means[axis])
                if len(values) <= 8:
                    ax.xaxis.set_major_locator(FixedLocator(values))
                    ax.xaxis.set_minor_locator(FixedLocator([]))
                    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            if axis == "Eb1" and q in ("stiffness", "breakage_strain") and (means[q] > 0).all():
                ax.set_yscale("log")  # the seed's Eqs. 13-14 are power laws of E_D
            ax.tick_params(axis="x", labelrotation=30)
            ax.set_xlabel(AXIS_LABELS.get(axis, axis))
            ax.set_ylabel(qlabel)
            ax.legend(fontsize=5)
    fig.suptitle(
        f"compression of bonded agglomerates (BPM paper): {len(table)} runs, "
        f"{int(table['particles'].iloc[0]) if 'particles' in table else '?'} particles"
    )
    fig.tight_layout()
    Path(figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure)
    plt.close(fig)
    print(f"compression figures: {figure}")


# ----------------------------------------------------------------- the registry's interface
# (agglo.scenes.registry: what the CLI, the Snakemake rules and validation call)


def make_input(cfg: Mapping[str, Any], out: Path) -> dict[str, float]:
    """A bonded agglomerate with ``out`` as prefix (.data, _bonds.txt, _particles.csv, _bonds.csv,
    .json)."""
    return generate_agglomerate(cfg, Path(out).with_suffix(""))


def sweep_run(req: RunRequest) -> pd.DataFrame:
    """One sweep point in engine ``req.which``: its agglomerate built from ``req.inputs`` (the
    config's agglomerate section) beside the outputs."""
    return sweep_point(req.point, req.inputs, req.fixed, req.engine, req.which, req.outputs)


def draw_figures(scene_dir: Path, figures_dir: Path, runs: Sequence[Path] | None = None) -> list[Path]:
    """The breakage figure from ``scene_dir/summary.csv`` and the ``runs``' curves (default:
    every run under ``scene_dir``)."""
    from .registry import SCENES

    sc = SCENES["compression"]
    if runs is None:
        curves = sorted(glob.glob(sc.run_dir(Path(scene_dir).parent, "*", "*") + "/curve.csv"))
    else:
        curves = [str(Path(r) / "curve.csv") for r in runs]
    out = Path(figures_dir) / sc.figures[0]
    figures(Path(scene_dir) / "summary.csv", curves, out)
    return [out]
