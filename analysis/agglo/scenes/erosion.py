"""Erosion scene (the erosion paper): sheared dry bed with embedded wet agglomerates."""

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

from .. import capillary as cap
from ..generators import packing as gen
from ..observables import erosion as obs
from ..observables import fitting
from ..io import read_dump, write_data
from ..liggghts import run_deck, run_with_engine
from ..paths import repo_root
from . import require_positive
from ..workflow import atomic_write_csv, atomic_write_json, point_label, scene_defaults

WALL_RATIO = 2.23  # wall sphere diameter / d_min (the erosion paper)
TYPE_DRY, TYPE_A, TYPE_B, TYPE_WALL = 1, 2, 3, 4
# defaults: workflows/config/schema.yaml (scenes.erosion.bed), the one place they are written
BED_DEFAULTS: dict[str, Any] = scene_defaults("erosion", "bed")
# defaults: workflows/config/schema.yaml (scenes.erosion.fixed), the one place they are written
FIXED_DEFAULTS: dict[str, Any] = scene_defaults("erosion", "fixed")


def _slab_packing(d: np.ndarray, lx: float, zlo: float, zhi: float, seed: int) -> np.ndarray:
    """Random sequential placement, periodic in x and y, between zlo and zhi
    (:class:`agglo.generators.packing.PlacementCells`)."""
    rng = np.random.default_rng(seed)
    width = d.max() if len(d) else lx
    cells = gen.PlacementCells((0.0, 0.0, zlo), (lx, lx, zhi - zlo), width, (True, True, False))

    def draw(idx: int) -> np.ndarray:
        r = 0.5 * d[idx]
        return np.array([rng.uniform(0, lx), rng.uniform(0, lx), rng.uniform(zlo + r, zhi - r)])

    pos = cells.place(d, draw, 5000, lambda idx: "could not place the loose bed: increase height_over_dmin")
    return pos


def build_bed(cfg: Mapping[str, Any], data: str | Path, info: str | Path) -> dict[str, Any]:
    """Prepare the bed, compact it under sigma_p and carve the wet agglomerates.

    Parameters
    ----------
    cfg : mapping
        ``d_min`` and optionally the keys of ``BED_DEFAULTS``: cell and loose
        height in units of d_min, normal stress, contact stiffness and damping
        of the preparation, agglomerate heights (fractions of the bed) and
        ``n_wet`` particles per agglomerate.
    data, info : str or pathlib.Path
        LIGGGHTS data file of the bed (types 1 dry, 2 and 3 wet, 4 wall) and
        a JSON report.

    Returns
    -------
    dict
        The report.
    """
    c = {**BED_DEFAULTS, **cfg}
    d_min = float(c["d_min"])
    d_wall = WALL_RATIO * d_min
    n_cell = max(3, int(round(float(c["cell_over_dmin"]) / WALL_RATIO)))
    lx = n_cell * d_wall
    z_top = float(c["height_over_dmin"]) * d_min + d_wall
    # each wall: a square layer of glued spheres facing the bed, and a second
    # layer behind it, shifted by half a spacing, that closes the holes of the
    # first (a bed sphere cannot be squeezed into the wall)
    grid = (np.arange(n_cell) + 0.5) * d_wall
    gx, gy = np.meshgrid(grid, grid)
    hx, hy = np.meshgrid(grid - 0.5 * d_wall, grid - 0.5 * d_wall)
    behind = 0.71 * d_wall  # just touching the facing layer
    walls = []
    for z, back in ((0.0, -behind), (z_top, z_top + behind)):
        walls.append(
            pd.concat(
                [
                    pd.DataFrame({"x": gx.ravel(), "y": gy.ravel(), "z": z, "d": d_wall, "type": TYPE_WALL}),
                    pd.DataFrame(
                        {
                            "x": np.mod(hx.ravel(), lx),
                            "y": np.mod(hy.ravel(), lx),
                            "z": back,
                            "d": d_wall,
                            "type": TYPE_WALL,
                        }
                    ),
                ],
                ignore_index=True,
            )
        )
    gap_volume = lx * lx * (z_top - d_wall)
    classes = gen.size_classes(d_min, 60)
    mean_v = float(np.mean(np.pi / 6 * classes["d"] ** 3))
    n_bed = int(0.32 * gap_volume / mean_v)
    bed = gen.size_classes(d_min, n_bed)
    bed[["x", "y", "z"]] = _slab_packing(
        bed["d"].to_numpy(), lx, 0.5 * d_wall, z_top - 0.5 * d_wall, int(c["seed"])
    )
    bed["type"] = TYPE_DRY
    table = pd.concat([walls[0], bed, walls[1]], ignore_index=True)
    data = Path(data)
    work = data.parent / ".work"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    box = (0.0, lx, 0.0, lx, -1.5 * d_wall, z_top + 1.5 * d_wall)
    write_data(work / "loose.data", table, box, float(c["density"]), ntypes=4)
    mass = float(c["density"]) * math.pi / 6 * d_min**3
    kn, gn = float(c["kn"]), float(c["gn"])
    dt = 0.05 * 2 * math.pi * math.sqrt(mass / kn)
    start = time.time()
    n_top = 2 * n_cell * n_cell
    prepared = run_deck(
        repo_root() / "workflows" / "decks" / "erosion_prepare.in",
        work,
        {
            "data": "loose.data",
            "sigmap": float(c["sigma_p"]),
            "ntop": n_top,
            "kn": kn,
            "gn": gn,
            "dt": dt,
            "nsteps": int(c["prepare_steps"]),
            "damp": mass / (PREPARE_DRAG_STEPS * dt),
            "skin": 0.3 * d_min,
            "out": "dense.dump",
        },
        timeout=3600,
    )
    dense = read_dump(work / "dense.dump").sort_values("id").reset_index(drop=True)
    table = table.reset_index(drop=True)
    table[["x", "y", "z"]] = dense[["x", "y", "z"]].to_numpy()
    bed_rows = table["type"] == TYPE_DRY
    z_bot_face = 0.5 * d_wall
    walls_now = table[table["type"] == TYPE_WALL]
    z_top_face = float(walls_now.loc[walls_now["z"] > 0.5 * z_top, "z"].min()) - 0.5 * d_wall
    height = z_top_face - z_bot_face
    chosen: set[int] = set()
    wet_counts = {}
    for name, frac, wet_type in zip(("A", "B"), c["heights"], (TYPE_A, TYPE_B)):
        centre = np.array([0.5 * lx, 0.5 * lx, z_bot_face + float(frac) * height])
        candidates = table[bed_rows & ~table.index.isin(chosen)]
        delta = candidates[["x", "y", "z"]].to_numpy() - centre
        delta[:, :2] -= lx * np.rint(delta[:, :2] / lx)
        reach = np.sqrt((delta**2).sum(axis=1)) + 0.5 * candidates["d"].to_numpy()
        pick = candidates.index[np.argsort(reach, kind="stable")[: int(c["n_wet"])]]
        table.loc[pick, "type"] = wet_type
        chosen.update(pick)
        wet_counts[name] = len(pick)
    tmp = data.with_name(data.name + ".tmp")
    # headroom above the top plate: a compacted bed dilates when the shear starts (Reynolds) and
    # lifts the pressure-controlled plate; a fixed z boundary would lose it
    top = float(table["z"].max()) + 2 * d_wall + 0.5 * height
    write_data(tmp, table, (0.0, lx, 0.0, lx, -1.5 * d_wall, top), float(c["density"]), ntypes=4)
    tmp.replace(data)
    beds = table[table["type"] != TYPE_WALL]
    report = {
        "d_min": d_min,
        "d_mean": float(beds["d"].mean()),
        "density": float(c["density"]),
        "cell": lx,
        "area": lx * lx,
        "wall_diameter": d_wall,
        "n_top": n_top,
        "z_bottom": 0.0,
        "gap": height,
        "n_bed": len(beds),
        "n_wet": wet_counts,
        "sigma_p": float(c["sigma_p"]),
        "packing_fraction": float(np.sum(np.pi / 6 * beds["d"] ** 3) / (lx * lx * height)),
        "compaction_drift": compaction_drift(prepared.output),
        "prepare_seconds": time.time() - start,
    }
    atomic_write_json(info, report)
    shutil.rmtree(work, ignore_errors=True)
    drift = report["compaction_drift"]
    still = (
        f"; still compacting: the gap shrank by {100 * drift:.1f} % over the last half of the "
        f"{int(c['prepare_steps'])} preparation steps (give more prepare_steps for a compacted bed)"
        if drift > COMPACTED_DRIFT
        else ""
    )
    print(
        f"erosion bed: {report['n_bed']} particles, gap {height / d_min:.1f} d_min, packing fraction "
        f"{report['packing_fraction']:.3f}, agglomerates {wet_counts}{still}"
    )
    return report


# the preparation's global drag: a d_min sphere's velocity relaxes over this many steps.  The
# frictionless bed then compacts at the speed its plate's travel allows (steps ~ height), not
# at a drag-limited speed (steps ~ height^2): the default bed reaches a packing fraction of 0.669
# in 20,000 steps (200 steps of drag needed 80,000), a bed twice as tall 0.660 in 40,000 (320,000)
PREPARE_DRAG_STEPS = 2000

# a bed whose gap shrinks by less than this over the last half of its preparation counts as
# compacted (the default bed: 0.6 % after 20,000 steps at a packing fraction of 0.669)
COMPACTED_DRIFT = 0.01


def compaction_drift(output: str) -> float:
    """Relative shrinkage of the top plate's height over the last half of the preparation.

    Parameters
    ----------
    output : str
        Screen output of ``erosion_prepare.in`` (thermo columns step, atoms, ke, top plate z).

    Returns
    -------
    float
        ``(z(half) - z(end)) / z(end)`` of the top plate (the bottom face is at 0); NaN when
        the output has fewer than two thermo lines.
    """
    rows = []
    for line in output.splitlines():
        words = line.split()
        if len(words) == 4:
            try:
                rows.append((int(words[0]), float(words[3])))
            except ValueError:
                continue
    if len(rows) < 2:
        return float("nan")
    last_step, z_end = rows[-1]
    z_half = next(z for step, z in rows if step >= 0.5 * last_step)
    return (z_half - z_end) / z_end


def deck_variables(params: Mapping[str, float], info: Mapping[str, Any], data: str) -> dict[str, object]:
    """LIGGGHTS variables of erosion.in."""
    d_min = float(info["d_min"])
    return {
        "data": data,
        "sigmap": float(info["sigma_p"]),
        "ntop": int(info["n_top"]),
        "vshear": float(params["shear_velocity"]),
        "gamma": float(params["gamma"]),
        "eta": float(params["eta"]),
        "vb": cap.bridge_volume_from_rupture(float(params["drupt_over_dmin"]) * d_min, 0.0),
        "delta0": float(params["delta0_over_dmin"]) * d_min,
        "kn": float(params["kn"]),
        "kt": float(params["kt_over_kn"]) * float(params["kn"]),
        "gn": float(params["gn"]),
        "gt": float(params["gt_over_gn"]) * float(params["gn"]),
        "mu": float(params["mu"]),
        "dt": float(params["dt"]),
        "nrelax": int(params["relax_steps"]),
        "nsteps": int(round(float(params["shear_time"]) / float(params["dt"]))),
        "every": int(params["every"]),
        "snapevery": int(params["snap_every"]),
        "skin": float(params["skin_over_dmin"]) * d_min,
    }


def _with_density_ratio(data: Path, ratio: float, out: Path) -> None:
    """Copy a bed data file with the wet particles' density divided by ``ratio`` (alpha_r = rho_dry/rho_wet)."""
    lines = data.read_text().splitlines()
    start = lines.index("Atoms") + 2
    body = []
    for line in lines[start:]:
        w = line.split()
        if len(w) == 7 and int(w[1]) in (TYPE_A, TYPE_B):
            w[3] = f"{float(w[3]) / ratio:.17g}"
        body.append(" ".join(w))
    out.write_text("\n".join(lines[:start] + body) + "\n")


def run_point(
    point: Mapping[str, float],
    fixed: Mapping[str, float],
    engine: Mapping[str, Any],
    data: str | Path,
    info: str | Path,
    outputs: Mapping[str, str],
) -> pd.DataFrame:
    """Run one erosion point and write its tidy outputs (atomically)."""
    params = {**FIXED_DEFAULTS, **dict(fixed), **{k: float(v) for k, v in point.items()}}
    missing = [
        k
        for k in ("gamma", "eta", "shear_velocity", "drupt_over_dmin", "shear_time", "kn", "gn", "dt")
        if k not in params
    ]
    if missing:
        raise ValueError(f"erosion run: parameters {missing} are neither fixed nor swept")
    require_positive("erosion", params, ("skin_over_dmin",))
    bed = json.loads(Path(info).read_text())
    out_dir = Path(outputs["summary"]).parent
    work = out_dir / ".liggghts"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    data_file = Path(data).resolve()
    if float(params["density_ratio"]) != 1.0:
        _with_density_ratio(data_file, float(params["density_ratio"]), work / "bed.data")
        data_file = work / "bed.data"
    variables = deck_variables(params, bed, str(data_file))
    atomic_write_json(outputs["params"], {"parameters": params, "deck_variables": variables, "bed": bed})
    start = time.time()
    run_with_engine(
        repo_root() / "workflows" / "decks" / "erosion.in",
        work,
        variables,
        engine,
        total_steps=int(variables["nrelax"]) + int(variables["nsteps"]),
        label="erosion run " + point_label(point),
    )
    series = obs.read_timeseries(work / "timeseries.txt")
    snaps = read_dump(work / "snapshots.dump")
    pictures(out_dir, snaps, point)
    summary = obs.summarize(
        series,
        snaps,
        n_wet=bed["n_wet"],
        area=bed["area"],
        sigma_p=bed["sigma_p"],
        d_mean=bed["d_mean"],
        rho=bed["density"],
        gamma=params["gamma"],
        eta=params["eta"],
        z_bottom=bed["z_bottom"],
        wall_diameter=bed["wall_diameter"],
    )
    for key, value in point.items():
        summary.insert(0, key, float(value))
    summary["wall_seconds"] = time.time() - start
    erosion = obs.cumulative_erosion(snaps, {"A": TYPE_A, "B": TYPE_B})
    erosion.insert(1, "t", erosion["step"] * params["dt"])
    atomic_write_csv(outputs["series"], series)
    atomic_write_csv(outputs["erosion"], erosion)
    if "profile" in outputs:
        # the plate's inner face at each snapshot, as summarize reads it from the series
        plate = series.set_index(np.rint(series["t"] / params["dt"]).astype(int))["z_top"]
        bottom, face = obs.plate_faces(plate, bed["z_bottom"], bed["wall_diameter"])
        steps = np.unique(snaps["step"])
        z_top = pd.Series(np.interp(steps, face.index, face.to_numpy()), index=steps)
        profile = obs.velocity_profile(snaps, bottom, z_top, float(series["v_top"].iloc[-1]))
        profile.insert(1, "t", profile["step"] * params["dt"])
        atomic_write_csv(outputs["profile"], profile)
    atomic_write_csv(outputs["summary"], summary)
    shutil.rmtree(work, ignore_errors=True)
    row = summary.iloc[0]
    label = point_label(point)
    print(
        f"erosion run {label}: done in {row['wall_seconds']:.1f} s (K_e = {row['K_e']:.3g} 1/s, "
        f"I = {row['I']:.3g}, xi = {row['xi']:.3g}, St = {row['St']:.3g})"
    )
    return summary


def pictures(out_dir: Path, snaps: pd.DataFrame, point: Mapping[str, float]) -> Path | None:
    """``particles.png`` (a slab cut through the bed's middle, where the agglomerates sit, at the
    start and the end of the shear: each wet particle coloured by the bridges it still holds, the
    dry bed and the walls grey) and VTK files of the whole bed (type, bridges, eroded)."""
    from .. import pictures as pic

    if "radius" not in snaps:
        return None  # snapshots written before the deck dumped radii
    steps = sorted(snaps["step"].unique())
    frames = []
    for step in (steps[0], steps[-1]):
        f = snaps[snaps["step"] == step].copy()
        f["eroded"] = obs.eroded(f["c_br[1]"], f["c_br[2]"]).astype(float)
        wet = f["type"].isin([TYPE_A, TYPE_B])
        f["bridges"] = np.where(wet, f["c_br[1]"].to_numpy(float), np.nan)
        frames.append(f)
    for name, f in zip(("start", "end"), frames):
        pic.write_vtk(f, out_dir / f"particles_{name}.vtk", scalars=("type", "bridges", "eroded"))
    label = point_label(point)
    eroded = [int(f["eroded"].sum()) for f in frames]
    return pic.before_after(
        frames,
        ["start of the shear", f"end of the shear ({eroded[1]} wet particles eroded)"],
        out_dir / "particles.png",
        color="bridges",
        view=pic.View(cut=("y", 1.5)),
        suptitle=f"erosion {label}: cut through the bed (1.5 d each side of the middle); "
        "wet particles by their bridges, dry grey",
    )


def master_curve(summary: str | Path, figure: str | Path, fit: str | Path) -> pd.DataFrame:
    """The I_m collapse of the erosion paper: K_e/gdot against I_m, with the fitted and the published curve."""
    from ..observables.dimensionless import modified_inertial_number
    from ..observables.figures import master_curve_panel, new_figure

    table = pd.read_csv(summary)
    pub = fitting.PUBLISHED["erosion"]
    y = table["K_e_over_gdot"]
    # beta only matters where St is of order beta; otherwise keep it at the
    # published value and fit A, I_0, alpha_e
    fixed_beta = pub["beta"] if float(table["St"].min()) > 50 * pub["beta"] else None
    if fixed_beta is not None:
        print(f"all runs have St >> beta (min St = {table['St'].min():.3g}): beta fixed at {fixed_beta}")
    try:
        res = fitting.fit_im_collapse(
            table["I"],
            table["St"],
            table["xi"],
            y,
            p0=(pub["beta"], pub["a"], pub["x0"], pub["alpha"]),
            beta=fixed_beta,
        )
    except (ValueError, RuntimeError) as exc:
        print(f"fit of the I_m collapse failed: {exc}")
        res = pd.DataFrame(
            {
                "parameter": ["beta", "a", "x0", "alpha"],
                "value": np.nan,
                "stderr": np.nan,
                "reduced_chi2": np.nan,
            }
        )
    res.insert(0, "quantity", "K_e_over_gdot")
    res["published"] = [pub[p] for p in res["parameter"]]
    atomic_write_csv(fit, res)
    par = dict(zip(res["parameter"], res["value"]))
    beta = par["beta"] if np.isfinite(par["beta"]) else pub["beta"]
    table["I_m"] = modified_inertial_number(table["I"], table["St"], table["xi"], beta)
    contacts = "fn_dry_star" in table and bool(np.isfinite(table["fn_dry_star"]).any())
    fig, axes = new_figure(4 if contacts else 2)
    ok = all(np.isfinite(v) for v in par.values())
    master_curve_panel(
        axes[0],
        table,
        "I_m",
        "K_e_over_gdot",
        group="gamma" if "gamma" in table else None,
        fit=(lambda x: fitting.cutoff_power_law(x, par["a"], par["x0"], par["alpha"])) if ok else None,
        fit_label=(
            f"fit β={par['beta']:.3g}, A={par['a']:.3g}, I0={par['x0']:.3g}, α={par['alpha']:.3g}"
            if ok
            else "fit"
        ),
        published=lambda x: fitting.cutoff_power_law(x, pub["a"], pub["x0"], pub["alpha"]),
        published_label="erosion paper: 0.045 (I_m^1.45 - 0.05^1.45)",
        xlabel=r"$I_m = I^{1/4}/((1+\beta/St)\,\xi)$",
        ylabel=r"$K_e/\dot\gamma$",
    )
    master_curve_panel(
        axes[1],
        table,
        "I",
        "K_e",
        group="gamma" if "gamma" in table else None,
        xlabel=r"$I$",
        ylabel=r"$K_e$ [1/s]",
    )
    if contacts:
        # the erosion paper Fig. 3: the dry bed's mean contact forces over <d>^2 sigma_p against I,
        # one line per cohesion index
        table["ξ"] = table["xi"].round(2)
        for ax, col, label in (
            (axes[2], "fn_dry_star", r"$\langle f_n\rangle/(\langle d\rangle^2\sigma_p)$"),
            (axes[3], "ft_dry_star", r"$\langle f_t\rangle/(\langle d\rangle^2\sigma_p)$"),
        ):
            master_curve_panel(ax, table, "I", col, group="ξ", xlabel=r"$I$", ylabel=label)
            ax.set_title("dry bed contacts (erosion paper, Fig. 3)", fontsize="small")
    fig.suptitle(f"erosion of wet agglomerates: {len(table)} runs")
    fig.tight_layout()
    Path(figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure)
    print(f"master curve: {figure}")
    return res
