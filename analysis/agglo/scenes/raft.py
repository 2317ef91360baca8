"""2D raft scene (the rafts paper) in LIGGGHTS and YADE: one run, its clusters, the N_c law.

The same run/observe/summarise shape as the other scenes: :func:`run_point`
runs one engine at one parameter point from the same initial state
(:mod:`agglo.generators.raft`), turns the engine's samples into one tidy format
(frames, bridge pairs, Lees-Edwards offset) and analyses them with
:mod:`agglo.observables.clusters2d`; :func:`master_curves` pools the runs.
"""

from __future__ import annotations

import json
import math
import shutil
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..generators import raft
from ..observables import clusters2d as c2
from ..observables.fitting import jackknife_stderr
from ..liggghts import run_with_engine
from ..paths import repo_root
from . import require_positive
from .registry import RunRequest
from ..workflow import atomic_write_csv, atomic_write_json, scene_defaults

DECK = "workflows/decks/raft2d.in"
YADE_SCRIPT = "yade_scripts/raft2d.py"
ENGINES = ("liggghts", "yade")
PUBLISHED = {"beta": 0.68, "beta_err": 0.02, "delta": 1.56, "delta_err": 0.03}

# defaults: workflows/config/schema.yaml (scenes.raft.fixed), the one place they are written
FIXED_DEFAULTS: dict[str, Any] = scene_defaults("raft", "fixed")


def resolved_parameters(point: Mapping[str, float], fixed: Mapping[str, float]) -> dict[str, float]:
    """Defaults, fixed, then the point; checks the values the scene needs."""
    p = {**FIXED_DEFAULTS, **dict(fixed), **{k: float(v) for k, v in point.items()}}
    if "gdot" not in p:
        raise ValueError("raft run: gdot is neither fixed nor swept")
    if not p["gdot"] > 0:
        raise ValueError(f"raft run: gdot = {p['gdot']!r} is not allowed (the shear rate must be > 0)")
    if not p["sstar"] > 0:
        raise ValueError(f"raft run: sstar = {p['sstar']!r} is not allowed (the rupture gap s* must be > 0)")
    require_positive("raft", p, ("A", "mu", "rho", "dt", "strain_sample", "skin"))
    return p


def relaxation_time(p: Mapping[str, float]) -> float:
    """``tau = m/(3 pi mu R)`` of the small spheres (mass ``4/3 pi rho R^3``)."""
    r = 1.0 / (1.0 + p["ratio"])
    m = p["rho"] * 4.0 / 3.0 * math.pi * r**3
    return m / (3.0 * math.pi * p["mu"] * r)


def sampling_steps(p: Mapping[str, float]) -> tuple[int, int, int]:
    """Steps skipped, sampled and between samples: ``samples + 1`` samples at window offsets
    ``0, every, ..., samples * every``; the skip is a multiple of ``every`` so that both
    engines (which sample at multiples of their step counter) sample at the same steps.
    yade_scripts/raft2d.py uses the same rule."""
    steps_per_strain = 1.0 / (p["gdot"] * p["dt"])
    every = max(1, int(round(p["strain_sample"] * steps_per_strain / int(p["samples"]))))
    nskip = every * int(round(p["strain_skip"] * steps_per_strain / every))
    return nskip, every * int(p["samples"]), every


Samples = tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame, float]  # frames, pairs, boxes, steps/s


def _liggghts(p: Mapping[str, float], state: pd.DataFrame, work: Path, engine: Mapping[str, Any]) -> Samples:
    box = float(state.attrs["box"])
    raft.write_raft_data(work / "raft.data", state[["x", "y"]].to_numpy(), state["radius"].to_numpy(), box)
    radii = np.sort(state["radius"].unique())
    r1, r2 = float(radii[0]), float(radii[-1])
    nskip, nsample, every = sampling_steps(p)
    variables = {
        "data": str((work / "raft.data").resolve()),
        "gdot": p["gdot"],
        "sigma": p["sigma"],
        "sstar": p["sstar"],
        "A": p["A"],
        "mu": p["mu"],
        # 2D LIGGGHTS gives a disc the mass pi R^2 rho_t: rho_t = 4/3 R rho for the sphere mass
        "rho1": 4.0 / 3.0 * r1 * p["rho"],
        "rho2": 4.0 / 3.0 * r2 * p["rho"],
        "dt": p["dt"],
        "skin": p["skin"],
        "nskip": nskip,
        "nsample": nsample,
        "every": every,
    }
    start = time.time()
    run_with_engine(
        repo_root() / DECK,
        work,
        variables,
        engine,
        total_steps=nskip + nsample,
        label=f"raft run gdot={float(p['gdot']):g}",
    )
    wall = time.time() - start
    frames = read_frames_dump(work / "frames.dump")
    pairs = read_local_pairs(work / "pairs.dump")
    boxes = read_dump_tilts(work / "frames.dump")
    boxes["L"] = box
    for t in (frames, pairs, boxes):
        t["step"] -= nskip
    return frames, pairs, boxes[["step", "L", "shift"]], (nskip + nsample) / wall


def _yade(p: Mapping[str, float], state: pd.DataFrame, work: Path, engine: Mapping[str, Any]) -> Samples:
    from ..yade import run_script

    raft.write_initial_csv(work / "initial.csv", state)
    args = [
        f"gdot={p['gdot']!r}",
        f"sstar={p['sstar']!r}",
        f"sigma={p['sigma']!r}",
        f"mu={p['mu']!r}",
        f"rho={p['rho']!r}",
        f"dt={p['dt']!r}",
        f"kn={p['kn_yade']!r}",
        f"strain_skip={p['strain_skip']!r}",
        f"strain_sample={p['strain_sample']!r}",
        f"samples={int(p['samples'])}",
        f"time_scale={p['time_scale']!r}",
        f"initial={(work / 'initial.csv').resolve()}",
        f"out={work.resolve()}",
    ]
    nskip, nsample, _ = sampling_steps(p)
    run_script(
        repo_root() / YADE_SCRIPT,
        work,
        args,
        timeout=float(engine.get("timeout_s", 1800)),
        total_steps=nskip + nsample,
        label=f"raft run (yade) gdot={float(p['gdot']):g}",
        progress_s=float(engine.get("progress_s", 30.0)),
    )
    info = json.loads((work / "run.json").read_text())
    tables = [pd.read_csv(work / f) for f in ("frames.csv", "pairs.csv", "box.csv")]
    return tables[0], tables[1], tables[2], float(info["steps_per_second"])


def pictures(
    out_dir: Path,
    frames: pd.DataFrame,
    pairs: pd.DataFrame,
    which: str,
    p: Mapping[str, float],
    boxes: pd.DataFrame | None = None,
) -> Path:
    """``particles.png`` (the raft at the first and the last sample, coloured by bridge cluster,
    positions wrapped into the sheared periodic cell of ``boxes``: ``step L shift``; YADE
    reports unwrapped positions) and VTK files with the cluster labels."""
    from .. import pictures as pic

    steps = sorted(frames["step"].unique())
    shown = []
    for step in (steps[0], steps[-1]):
        f = frames[frames["step"] == step].sort_values("id").reset_index(drop=True).copy()
        if boxes is not None and (boxes["step"] == step).any():
            b = boxes[boxes["step"] == step].iloc[0]
            f[["x", "y"]] = c2.wrap_into_box(f[["x", "y"]].to_numpy(), float(b["L"]), float(b["shift"]))
        index = {int(a): k for k, a in enumerate(f["id"])}
        bonds = pairs[pairs["step"] == step]
        edges = np.array(
            [
                (index[int(a)], index[int(b)])
                for a, b in zip(bonds["id1"], bonds["id2"])
                if int(a) in index and int(b) in index
            ],
            dtype=int,
        ).reshape(-1, 2)
        f["cluster"] = c2.label_clusters(len(f), edges).astype(float)
        shown.append(f)
    for name, f in zip(("first", "last"), shown):
        pic.write_vtk(f, out_dir / f"particles_{name}.vtk", scalars=("cluster",))
    return pic.before_after(
        shown,
        ["first sample", "last sample"],
        out_dir / "particles.png",
        color="cluster",
        plane=("x", "y"),
        categorical=True,
        suptitle=f"raft ({which}) gdot={float(p['gdot']):g}: colour = bridge cluster",
    )


def read_frames_dump(path: str | Path) -> pd.DataFrame:
    """``dump custom ... id type x y radius`` of LIGGGHTS (triclinic header) as ``step id type x y radius``."""
    from ..io import read_dump

    t = read_dump(path)
    return t[["step", "id", "type", "x", "y", "radius"]].astype({"type": int})


def read_dump_tilts(path: str | Path) -> pd.DataFrame:
    """``step shift`` from the triclinic headers of a dump (the xy tilt, 3rd value of the x bounds)."""
    rows = []
    lines = Path(path).read_text().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            if not lines[k + 4].startswith("ITEM: BOX BOUNDS xy"):
                raise ValueError(f"{path}: not a triclinic dump (line {k + 5}: {lines[k + 4]!r})")
            rows.append((step, float(lines[k + 5].split()[2])))
    return pd.DataFrame(rows, columns=["step", "shift"])


def read_local_pairs(path: str | Path) -> pd.DataFrame:
    """A LIGGGHTS ``dump local`` of two id columns as ``step id1 id2``."""
    rows: list[tuple[int, int, int]] = []
    lines = Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            count = int(lines[k + 3])
            start = k + 9
            for line in lines[start : start + count]:
                a, b = line.split()[:2]
                rows.append((step, int(float(a)), int(float(b))))
            k = start + count
        else:
            k += 1
    return pd.DataFrame(rows, columns=["step", "id1", "id2"])


def analyse_samples(
    frames: pd.DataFrame, pairs: pd.DataFrame, boxes: pd.DataFrame, disk_eps: float
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Clusters of every sample, by bridges and by disks of diameter ``disk_eps``.

    Returns
    -------
    clusters : pandas.DataFrame
        ``step method cluster n rg anisotropy wraps`` (method ``bridges`` or ``disks``).
    euler : pandas.DataFrame
        ``eps chi_per_particle`` averaged over the samples.
    """
    out, chis = [], []
    eps_grid = np.round(np.arange(0.8, 3.01, 0.05), 3)
    for step, snap in frames.groupby("step", sort=True):
        snap = snap.sort_values("id")
        ids = snap["id"].to_numpy()
        index = {int(i): k for k, i in enumerate(ids)}
        b = boxes[boxes["step"] == step].iloc[0]
        L, shift = float(b["L"]), float(b["shift"])
        pos = c2.wrap_into_box(snap[["x", "y"]].to_numpy(), L, shift)
        pp = pairs[pairs["step"] == step]
        bonds = np.array([(index[int(a)], index[int(c)]) for a, c in zip(pp["id1"], pp["id2"])], dtype=int)
        for method, edges in (("bridges", bonds), ("disks", c2.contact_pairs(pos, disk_eps, L, shift))):
            t = c2.cluster_table(pos, edges, L, shift)
            t.insert(0, "method", method)
            t.insert(0, "step", int(step))
            out.append(t)
        chis.append(c2.euler_characteristic(pos, eps_grid, L, shift)["chi_per_particle"].to_numpy())
    euler = pd.DataFrame({"eps": eps_grid, "chi_per_particle": np.mean(chis, axis=0)})
    return pd.concat(out, ignore_index=True), euler


def run_point(
    point: Mapping[str, float],
    fixed: Mapping[str, float],
    engine: Mapping[str, Any],
    which: str,
    outputs: Mapping[str, str],
) -> pd.DataFrame:
    """One run of one engine at one point (``gdot``, ``realization``); tidy outputs, atomically.

    Parameters
    ----------
    point, fixed : mapping
        Swept and fixed parameters.
    engine : mapping
        The config's engine section (``liggghts``, ``mpi_ranks``, ``timeout_s``).
    which : str
        ``liggghts`` or ``yade``.
    outputs : mapping
        Paths ``summary``, ``clusters``, ``euler``, ``params``.

    Returns
    -------
    pandas.DataFrame
        The one-row summary.
    """
    if which not in ENGINES:
        raise ValueError(f"raft run: engine {which!r} is not allowed (one of {', '.join(ENGINES)})")
    p = resolved_parameters(point, fixed)
    seed = int(p.get("realization", 1))
    state = raft.initial_state(int(p["n"]), p["area_fraction"], p["ratio"], seed)
    out_dir = Path(outputs["summary"]).parent
    work = out_dir / f".{which}"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    atomic_write_json(outputs["params"], {"parameters": p, "engine": which, "tau": relaxation_time(p)})
    start = time.time()
    frames, pairs, boxes, sps = (_liggghts if which == "liggghts" else _yade)(p, state, work, engine)
    wall = time.time() - start
    pictures(out_dir, frames, pairs, which, p, boxes)
    clusters, euler = analyse_samples(frames, pairs, boxes, p["disk_eps"])
    bridges = clusters[clusters["method"] == "bridges"]
    dist = c2.cumulative_distribution(bridges["n"])
    tail = c2.tail_fit(dist)
    delta = c2.fractal_dimension(bridges, n_min=int(p["n_min_delta"]))
    i_min = int(np.argmin(euler["chi_per_particle"]))
    summary = pd.DataFrame(
        [
            {
                "engine": which,
                "gdot": p["gdot"],
                "realization": seed,
                "N_c": tail["N_c"],
                "N_c_stderr": tail["N_c_stderr"],
                "delta": delta["delta"],
                "delta_stderr": delta["delta_stderr"],
                "mean_cluster_size": float(bridges["n"].mean()),
                "largest_cluster": int(bridges["n"].max()),
                "bridges_per_particle": len(pairs) / len(frames),
                "chi_min": float(euler["chi_per_particle"].iloc[i_min]),
                "eps_min": float(euler["eps"].iloc[i_min]),
                "samples": int(frames["step"].nunique()),
                "steps_per_second": sps,
                "wall_seconds": wall,
            }
        ]
    )
    atomic_write_csv(outputs["clusters"], clusters)
    atomic_write_csv(outputs["euler"], euler)
    atomic_write_csv(outputs["summary"], summary)
    shutil.rmtree(work, ignore_errors=True)
    r = summary.iloc[0]
    print(
        f"raft run {which} gdot={p['gdot']:g} realization={seed}: {r['samples']} samples, N_c = {r['N_c']:.3g}, "
        f"delta = {r['delta']:.3g}, mean size {r['mean_cluster_size']:.2f}, {sps:.0f} steps/s, {wall:.1f} s"
    )
    return summary


def _pooled_estimates(part: pd.DataFrame) -> dict[tuple[str, float], tuple[float, float]]:
    """N_c and delta per gdot, delta of all rates, their mean and beta of one engine's bridge
    clusters, samples and realizations pooled.

    Returns
    -------
    dict
        ``(quantity, gdot) -> (value, stderr from the pooled samples)``; gdot NaN for ``delta``
        (one fit to every rate's clusters), ``delta_mean`` (the mean of the rates' deltas) and
        ``beta``.
    """
    out: dict[tuple[str, float], tuple[float, float]] = {}
    ncs, deltas = [], []
    for gdot, g in part.groupby("gdot"):
        t = c2.tail_fit(c2.cumulative_distribution(g["n"]))
        out[("N_c", float(gdot))] = (t["N_c"], t["N_c_stderr"])
        ncs.append((gdot, t["N_c"], t["N_c_stderr"]))
        dg = c2.fractal_dimension(g)
        out[("delta", float(gdot))] = (dg["delta"], dg["delta_stderr"])
        deltas.append((dg["delta"], dg["delta_stderr"]))
    d = c2.fractal_dimension(part)
    out[("delta", math.nan)] = (d["delta"], d["delta_stderr"])
    dv = np.array([x for x in deltas if np.isfinite(x[0])], dtype=float).reshape(-1, 2)
    if len(dv):
        # the mean over the shear rates of each rate's delta (the paper's Fig. 4 inset, "averaged over
        # all shear rates"), beside the one fit to every rate's clusters at once
        out[("delta_mean", math.nan)] = (
            float(dv[:, 0].mean()),
            float(np.sqrt(np.sum(dv[:, 1] ** 2)) / len(dv)),
        )
    arr = np.array([x for x in ncs if np.isfinite(x[1]) and x[1] > 0], dtype=float).reshape(-1, 3)
    if len(arr) >= 2:
        x, y = np.log(arr[:, 0]), np.log(arr[:, 1])
        if len(arr) >= 3:
            coef, cov = np.polyfit(x, y, 1, cov="unscaled")
            resid = y - np.polyval(coef, x)
            err = math.sqrt(cov[0, 0] * float(np.sum(resid**2)) / (len(x) - 2))
        else:
            coef = np.polyfit(x, y, 1)
            # two points: propagate the N_c errors
            rel = arr[:, 2] / arr[:, 1]
            err = float(math.sqrt(np.sum(rel**2)) / abs(x[1] - x[0]))
        out[("beta", math.nan)] = (-float(coef[0]), err)
    return out


def _key(quantity: str, gdot: float) -> tuple[str, float]:
    return (quantity, float(gdot))


def pooled_fits(clusters: pd.DataFrame) -> pd.DataFrame:
    """N_c per engine and shear rate, delta and beta per engine, with errors from the realizations.

    Every estimate pools the samples of all realizations (as the paper's ensemble
    average). Its error is the jackknife over realizations (each left out in turn,
    ``sqrt((R-1)/R sum (theta_r - mean theta_r)^2)``) when a shear rate or an engine
    has two or more realizations: the samples of one run are correlated, the
    realizations are independent. With one realization the error is the fit's own
    (``stderr_samples``), and ``errors_from`` says which.

    Parameters
    ----------
    clusters : pandas.DataFrame
        Concatenated cluster tables with ``engine gdot method n rg`` and
        optionally ``realization`` (one realization if absent).

    Returns
    -------
    pandas.DataFrame
        Rows ``engine quantity gdot value stderr stderr_samples realizations errors_from``
        for ``N_c`` (per gdot), ``delta`` and ``beta`` (gdot NaN), with the published values.
    """
    rows = []
    b = clusters[clusters["method"] == "bridges"]
    if "realization" not in b:
        b = b.assign(realization=1)
    for eng, part in b.groupby("engine"):
        full = _pooled_estimates(part)
        seeds = sorted(part["realization"].unique())
        left_out = (
            [_pooled_estimates(part[part["realization"] != r]) for r in seeds] if len(seeds) >= 2 else []
        )
        for (quantity, gdot), (value, err_samples) in full.items():
            if np.isfinite(gdot):  # a rate's own quantity: the realizations run at that rate
                present = part.loc[part["gdot"] == gdot, "realization"].unique()
                used = [e for r, e in zip(seeds, left_out) if r in present]
            else:
                present, used = seeds, left_out
            jack = np.array([e.get(_key(quantity, gdot), (math.nan, math.nan))[0] for e in used], dtype=float)
            if len(present) >= 2 and len(jack) == len(present) and np.all(np.isfinite(jack)):
                err, source = jackknife_stderr(jack), "realizations"
            else:
                err, source = err_samples, "samples"
            rows.append(
                {
                    "engine": eng,
                    "quantity": quantity,
                    "gdot": gdot,
                    "value": value,
                    "stderr": err,
                    "stderr_samples": err_samples,
                    "realizations": len(present),
                    "errors_from": source,
                }
            )
    table = pd.DataFrame(rows)
    table["published"] = table["quantity"].map(
        {"beta": PUBLISHED["beta"], "delta": PUBLISHED["delta"], "delta_mean": PUBLISHED["delta"]}
    )
    table.loc[(table["quantity"] == "delta") & table["gdot"].notna(), "published"] = math.nan
    return table


def realization_fits(clusters: pd.DataFrame) -> pd.DataFrame:
    """beta, delta and N_c of each realization on its own (its samples pooled over its shear rates).

    Parameters
    ----------
    clusters : pandas.DataFrame
        As for :func:`pooled_fits`, with ``realization``.

    Returns
    -------
    pandas.DataFrame
        ``engine realization quantity gdot value stderr`` (the fit's own error).
    """
    b = clusters[clusters["method"] == "bridges"]
    rows = []
    for (eng, seed), part in b.groupby(["engine", "realization"]):
        for (quantity, gdot), (value, err) in _pooled_estimates(part).items():
            rows.append(
                {
                    "engine": eng,
                    "realization": seed,
                    "quantity": quantity,
                    "gdot": gdot,
                    "value": value,
                    "stderr": err,
                }
            )
    return pd.DataFrame(rows)


# the rafts paper's numbers for the reproduction table (its simulations, §3.2-3.3; the
# experiments beside them where the paper gives them)
PUBLISHED_SOURCES = {
    "beta": "§3.3: beta = 0.68 ± 0.02 (DEM); 0.65 ± 0.06 (experiment)",
    "delta": "§3.2, Fig. 4: delta = 1.56 ± 0.03 (DEM, all shear rates); 1.5-1.6",
}


def reproduction_table(fits: pd.DataFrame, clusters: pd.DataFrame | None = None) -> pd.DataFrame:
    """The rafts paper reproduced: beta, delta and N_c per shear rate of each engine, with errors and ratios.

    Parameters
    ----------
    fits : pandas.DataFrame
        :func:`pooled_fits` of the sweep.
    clusters : pandas.DataFrame, optional
        The pooled cluster tables; when given, each N_c row also says how exponential
        the tail is: the rms residual of ln P about the fitted line over 0.001 <= P <= 0.1,
        and the largest cluster.

    Returns
    -------
    pandas.DataFrame
        ``engine quantity gdot measured error errors_from realizations published
        published_error source ratio deviation_sigma`` (``deviation_sigma``: the
        difference from the published value over the two errors in quadrature),
        plus ``tail_rms`` and ``largest`` for N_c rows when ``clusters`` is given.
    """
    rows = []
    for r in fits.itertuples():
        key = "delta" if r.quantity == "delta_mean" else r.quantity
        pub = (
            PUBLISHED.get(key, math.nan) if not (r.quantity == "delta" and np.isfinite(r.gdot)) else math.nan
        )
        pub_err = PUBLISHED.get(f"{key}_err", math.nan)
        row = {
            "engine": r.engine,
            "quantity": r.quantity,
            "gdot": r.gdot,
            "measured": r.value,
            "error": r.stderr,
            "errors_from": getattr(r, "errors_from", "samples"),
            "realizations": getattr(r, "realizations", 1),
            "published": pub,
            "published_error": pub_err,
            "source": (
                PUBLISHED_SOURCES.get(key, "Fig. 5 only (no value in the text)")
                if np.isfinite(pub) or r.quantity == "N_c"
                else "Fig. 4(b) inset only"
            ),
            "ratio": r.value / pub if np.isfinite(pub) else math.nan,
            "deviation_sigma": (
                (r.value - pub) / math.hypot(r.stderr, pub_err) if np.isfinite(pub) else math.nan
            ),
        }
        if clusters is not None and r.quantity == "N_c":
            g = clusters[
                (clusters["method"] == "bridges")
                & (clusters["engine"] == r.engine)
                & (clusters["gdot"] == r.gdot)
            ]
            d = c2.cumulative_distribution(g["n"])
            d = d[(d["P"] >= 0.001) & (d["P"] <= 0.1)]
            resid = (
                np.log(d["P"].to_numpy())
                + d["N"].to_numpy() / r.value
                - np.mean(np.log(d["P"].to_numpy()) + d["N"].to_numpy() / r.value)
            )
            row["tail_rms"] = float(np.sqrt(np.mean(resid**2))) if len(d) else math.nan
            row["largest"] = int(g["n"].max()) if len(g) else 0
        rows.append(row)
    return pd.DataFrame(rows)


def load_clusters(cluster_files: list[str]) -> pd.DataFrame:
    """The union of runs' ``clusters.csv`` with each run's engine, gdot and realization (from the
    ``summary.csv`` beside it)."""
    parts = []
    for f in cluster_files:
        s = pd.read_csv(Path(f).with_name("summary.csv")).iloc[0]
        part = pd.read_csv(f)
        part["engine"], part["gdot"] = s["engine"], float(s["gdot"])
        part["realization"] = int(s.get("realization", 1))
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


def sweep_cluster_files(results: str | Path) -> list[str]:
    """The ``clusters.csv`` of every finished raft run under a sweep's results folder."""
    runs = Path(results).glob("raft/*/runs/*/clusters.csv")
    return sorted(str(p) for p in runs if p.with_name("summary.csv").exists())


def master_curves(
    cluster_files: list[str], summary: str | Path, figure: str | Path, fit: str | Path
) -> pd.DataFrame:
    """P(N), its collapse, N against R_g and N_c against gdot, both engines.

    Parameters
    ----------
    cluster_files : list of str
        ``clusters.csv`` of every run (the engine and gdot come from the
        run's ``summary.csv`` beside it).
    summary : str or pathlib.Path
        The collected run table (for the figure title).
    figure, fit : str or pathlib.Path
        PNG and the pooled fit table.

    Returns
    -------
    pandas.DataFrame
        The fit table.
    """
    from ..observables.figures import new_figure

    clusters = load_clusters(cluster_files)
    fits = pooled_fits(clusters)
    atomic_write_csv(fit, fits)
    runs = pd.read_csv(summary)
    fig, axes = new_figure(4, width=3.9)
    marker = {"liggghts": "o", "yade": "s"}
    b = clusters[clusters["method"] == "bridges"]
    gdots = sorted(b["gdot"].unique())
    for eng, part in b.groupby("engine"):
        beta = fits[(fits["engine"] == eng) & (fits["quantity"] == "beta")]
        beta_v = float(beta["value"].iloc[0]) if len(beta) else PUBLISHED["beta"]
        for k, gdot in enumerate(gdots):
            g = part[part["gdot"] == gdot]
            if g.empty:
                continue
            d = c2.cumulative_distribution(g["n"])
            face = f"C{k}" if eng == "liggghts" else "none"
            axes[0].semilogy(
                d["N"], d["P"], marker[eng], ms=3, color=f"C{k}", mfc=face, label=f"{eng} γ̇={gdot:g}"
            )
            axes[1].semilogy(d["N"] * gdot**beta_v, d["P"], marker[eng], ms=3, color=f"C{k}", mfc=face)
        ok = part[np.isfinite(part["rg"]) & (part["rg"] > 0)]
        mean = ok.groupby("n")["rg"].mean()
        axes[2].loglog(
            mean.values, mean.index, marker[eng], ms=3, mfc="none" if eng == "yade" else None, label=f"{eng}"
        )
        d = fits[(fits["engine"] == eng) & (fits["quantity"] == "delta") & fits["gdot"].isna()]
        if len(d) and np.isfinite(d["value"].iloc[0]):
            rg = np.geomspace(max(0.5, mean.values.min()), mean.values.max(), 20)
            n5 = mean[mean.index >= 5]
            if len(n5):
                c = np.exp(np.mean(np.log(n5.index.to_numpy(float)) - d["value"].iloc[0] * np.log(n5.values)))
                axes[2].loglog(
                    rg,
                    c * rg ** d["value"].iloc[0],
                    "-",
                    lw=1,
                    label=f"{eng}: δ = {d['value'].iloc[0]:.2f} ± {d['stderr'].iloc[0]:.2f}"
                    + "".join(
                        f", mean of the rates' {m:.2f} ± {e:.2f}"
                        for m, e in fits.loc[
                            (fits["engine"] == eng) & (fits["quantity"] == "delta_mean"), ["value", "stderr"]
                        ].itertuples(index=False)
                    ),
                )
        nc = fits[(fits["engine"] == eng) & (fits["quantity"] == "N_c")]
        axes[3].errorbar(
            nc["gdot"],
            nc["value"],
            yerr=nc["stderr"],
            fmt=marker[eng],
            ms=4,
            capsize=2,
            mfc="none" if eng == "yade" else None,
            label=f"{eng}: β = {beta_v:.2f} ± {float(beta['stderr'].iloc[0]) if len(beta) else math.nan:.2f}",
        )
    ok_all = b[np.isfinite(b["rg"]) & (b["rg"] > 0) & (b["n"] >= 5)]
    if len(ok_all):
        rg = np.geomspace(ok_all["rg"].min(), ok_all["rg"].max(), 20)
        c = float(np.exp(np.mean(np.log(ok_all["n"]) - PUBLISHED["delta"] * np.log(ok_all["rg"]))))
        axes[2].loglog(rg, c * rg ** PUBLISHED["delta"], "k--", lw=1, label="rafts paper: δ = 1.56 ± 0.03")
    gg = np.geomspace(min(gdots) / 1.3, max(gdots) * 1.3, 20)
    ref = fits[fits["quantity"] == "N_c"]["value"].dropna()
    if len(ref):
        c0 = float(
            np.exp(
                np.mean(
                    np.log(ref.to_numpy())
                    + PUBLISHED["beta"]
                    * np.log(fits[fits["quantity"] == "N_c"].dropna(subset=["value"])["gdot"].to_numpy())
                )
            )
        )
        axes[3].plot(gg, c0 * gg ** -PUBLISHED["beta"], "k--", lw=1, label="rafts paper: β = 0.68 ± 0.02")
    axes[0].set_xlabel("N")
    axes[0].set_ylabel("P(N)")
    axes[1].set_xlabel(r"$N\,\dot\gamma^{\beta}$")
    axes[1].set_ylabel("P(N)")
    axes[2].set_xlabel(r"$R_g/D$")
    axes[2].set_ylabel("N")
    axes[3].set_xscale("log")
    axes[3].set_yscale("log")
    axes[3].set_xlabel(r"$\dot\gamma\,T_0$")
    axes[3].set_ylabel(r"$N_c$")
    from matplotlib.ticker import NullFormatter

    for ax in axes:
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        if ax.get_legend_handles_labels()[0]:  # a panel without labelled lines has no legend
            ax.legend(fontsize=6)
    fig.suptitle(f"2D wet rafts in shear (rafts paper): {len(runs)} runs; δ published 1.56 ± 0.03")
    fig.tight_layout()
    Path(figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(figure)
    print(f"raft figures: {figure}")
    return fits


# ----------------------------------------------------------------- the registry's interface
# (agglo.scenes.registry: what the CLI, the Snakemake rules and validation call)


def sweep_run(req: RunRequest) -> pd.DataFrame:
    """One sweep point in engine ``req.which`` (the raft has no shared input)."""
    return run_point(req.point, req.fixed, req.engine, req.which, req.outputs)


def draw_figures(scene_dir: Path, figures_dir: Path, runs: Sequence[Path] | None = None) -> list[Path]:
    """The cluster statistics and ``fit.csv`` from the ``runs`` (default: every finished run
    under ``scene_dir``)."""
    from .registry import SCENES

    if runs is None:
        files = sweep_cluster_files(Path(scene_dir).parent)
    else:
        files = [str(Path(r) / "clusters.csv") for r in runs]
    out = Path(figures_dir) / SCENES["raft"].figures[0]
    master_curves(files, Path(scene_dir) / "summary.csv", figure=out, fit=Path(scene_dir) / "fit.csv")
    return [out]
