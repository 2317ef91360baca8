"""Validation sweeps: ``agglo validate SCENE`` runs ``workflows/config/validate_<scene>.yaml``
and writes its results under ``docs/validation/<scene>/`` next to the published fits."""

from __future__ import annotations

import glob
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from .mainjob import snakemake_command
from .paths import repo_root


def _sweeps() -> dict[str, tuple[str, str | None, str]]:
    """sweep -> (scene, fit table or None, figure), relative to the sweep's results folder, for
    every ``workflows/config/validate_<sweep>.yaml`` (its scene: the registry's name it begins with)."""
    from .scenes.registry import scene_of_sweep

    out = {}
    for path in sorted((repo_root() / "workflows" / "config").glob("validate_*.yaml")):
        sweep = path.stem[len("validate_") :]
        sc = scene_of_sweep(sweep)
        out[sweep] = (sc.name, f"{sc.name}/fit.csv" if sc.fit else None, f"figures/{sc.figures[0]}")
    return out


OUTPUTS: dict[str, tuple[str, str | None, str]] = _sweeps()
"""Every validation sweep: (scene, fit table or None, figure)."""


def destination(sweep: str) -> Path:
    """Where a validation sweep's results go, relative to the repository: ``docs/validation/<scene>``
    for a scene's main sweep, ``docs/validation/<scene>/<arm>`` for a sweep named ``<scene>_<arm>``."""
    scene = OUTPUTS[sweep][0]
    arm = sweep[len(scene) + 1 :] if sweep != scene else ""
    return Path("docs") / "validation" / scene / arm if arm else Path("docs") / "validation" / scene


def fit_markdown(fit: pd.DataFrame) -> str:
    """The fit table as markdown: quantity, parameter, fitted value ± its standard error, published.

    Parameters
    ----------
    fit : pandas.DataFrame
        Columns ``parameter value stderr published`` and optionally ``quantity``.
    """
    head = "| quantity | parameter | fitted (± 1σ) | published |\n|---|---|---|---|"
    rows = []
    for _, r in fit.iterrows():
        value = "not fitted" if pd.isna(r["value"]) else f"{r['value']:.3g} ± {r['stderr']:.2g}"
        published = "" if pd.isna(r.get("published")) else f"{r['published']:g}"
        rows.append(f"| {r.get('quantity', '')} | {r['parameter']} | {value} | {published} |")
    return "\n".join([head, *rows])


# readings of the impact paper's sigma_p: column -> what it is
IMPACT_READINGS: dict[str, str] = {
    "sigma_p": "Eq. 11 over the capillary bonds, five largest samples (the scene's sigma_p)",
    "sigma_p_all_pairs": "Eq. 11 over every interacting pair, five largest samples",
    "sigma_p_around_peak": "over the bonds, the five samples around the largest in time",
    "sigma_p_liquid": "over the bonds, each with its bridge's own force (capillary + lubrication), five largest",
    "sigma_p_compressive": "over the bonds in compression only, five largest",
    "sigma_p_tau1e-4": "over the bonds, five largest of samples every t g/v0 = 1e-4",
    "sigma_p_tau1e-3": "over the bonds, five largest of samples every t g/v0 = 1e-3",
}


def impact_readings(runs: list[tuple[pd.Series, pd.DataFrame]], g: float = 9.81) -> pd.DataFrame:
    """sigma_p/sigma_c of every impact run under each reading of the impact paper (``IMPACT_READINGS``).

    Parameters
    ----------
    runs : list of (pandas.Series, pandas.DataFrame)
        Per run its one-row summary (``gamma eta v0 sigma_c I_CS``) and its stress
        table (``t sigma_zz sigma_zz_all_pairs``).
    g : float
        Gravity, for the sampling intervals given in units of v0/g (the paper's time axis).

    Returns
    -------
    pandas.DataFrame
        ``gamma eta v0 I_CS`` and one ``<reading>_over_sigma_c`` column per reading.
    """
    from .observables.impact import peak_strength

    rows = []
    for run, stress in runs:
        point = {k: float(run[k]) for k in ("gamma", "eta", "v0")}
        row = {**point, "I_CS": float(run["I_CS"])}
        row["sigma_p"] = peak_strength(stress)[0]
        row["sigma_p_all_pairs"] = peak_strength(stress.assign(sigma_zz=stress["sigma_zz_all_pairs"]))[0]
        row["sigma_p_around_peak"] = peak_strength(stress, reading="around_peak")[0]
        for name in ("liquid", "compressive"):  # NaN for runs made before the deck wrote them
            column = f"sigma_zz_{name}"
            row[f"sigma_p_{name}"] = (
                peak_strength(stress.assign(sigma_zz=stress[column]))[0] if column in stress else float("nan")
            )
        dt_sample = float(np.median(np.diff(stress["t"].to_numpy())))
        for name, tau in (("sigma_p_tau1e-4", 1e-4), ("sigma_p_tau1e-3", 1e-3)):
            stride = max(int(round(tau * point["v0"] / g / dt_sample)), 1)
            row[name] = peak_strength(stress.iloc[::stride])[0]
        for key in IMPACT_READINGS:
            row[f"{key}_over_sigma_c"] = row.pop(key) / float(run["sigma_c"])
        rows.append(row)
    return pd.DataFrame(rows)


def readings_fits(readings: pd.DataFrame) -> pd.DataFrame:
    """The quadratic master curve of the impact paper (Eq. 14) fitted to each reading of sigma_p."""
    from .observables import fitting

    out = []
    for key, what in IMPACT_READINGS.items():
        try:
            fit = fitting.fit_quadratic(readings["I_CS"], readings[f"{key}_over_sigma_c"])
            values = dict(zip(fit["parameter"], fit["value"]))
            errors = dict(zip(fit["parameter"], fit["stderr"]))
        except (ValueError, RuntimeError, TypeError):
            values, errors = {}, {}
        pub = fitting.PUBLISHED["impact_strength"]
        ratio = readings[f"{key}_over_sigma_c"] / fitting.quadratic(
            readings["I_CS"], pub["a"], pub["b"], pub["c"]
        )
        out.append(
            {
                "reading": key,
                "what": what,
                **{p: values.get(p, np.nan) for p in ("a", "b", "c")},
                **{f"{p}_err": errors.get(p, np.nan) for p in ("a", "b", "c")},
                "median_over_published": float(np.median(ratio)),
            }
        )
    return pd.DataFrame(out)


def collect(scene: str, results: str | Path, dest: str | Path) -> list[Path]:
    """Copy a finished validation sweep's summary, fit and figure into ``dest`` and write ``fit.md``.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    if scene not in OUTPUTS:
        raise ValueError(f"scene = {scene!r} has no validation sweep: one of {sorted(OUTPUTS)}")
    results, dest = Path(results), Path(dest)
    sweep, (scene, fit_rel, fig_rel) = scene, OUTPUTS[scene]
    sources = {"summary.csv": results / scene / "summary.csv", Path(fig_rel).name: results / fig_rel}
    if fit_rel is not None:
        sources["fit.csv"] = results / fit_rel
    missing = [str(p) for p in sources.values() if not p.exists()]
    if missing:
        raise FileNotFoundError(f"the validation sweep of {scene} has not written {missing}")
    dest.mkdir(parents=True, exist_ok=True)
    written = []
    for name, src in sources.items():
        shutil.copyfile(src, dest / name)
        written.append(dest / name)
    from .scenes.registry import SCENES, resolve

    hook = SCENES[scene].validation_tables
    if hook is None and fit_rel is not None:
        (dest / "fit.md").write_text(fit_markdown(pd.read_csv(sources["fit.csv"])) + "\n")
        written.append(dest / "fit.md")
    if hook is not None:  # the scene's own tables (they may rewrite fit.csv from the runs)
        written += resolve(hook)(sweep, results, dest, Path(fig_rel).name)
    return written


def impact_tables(sweep: str, results: Path, dest: Path, figure: str) -> list[Path]:
    """The impact sweep's ``fit.md`` and its readings of sigma_p: ``readings.csv`` (every run by
    every reading, :func:`impact_readings`) and ``readings_fit.csv`` (Eq. 14 fitted to each)."""
    from .workflow import atomic_write_csv

    (dest / "fit.md").write_text(fit_markdown(pd.read_csv(dest / "fit.csv")) + "\n")
    runs = [
        (pd.read_csv(folder / "summary.csv").iloc[0], pd.read_csv(folder / "sigma_zz.csv"))
        for folder in sorted((results / "impact" / "runs").iterdir())
        if (folder / "sigma_zz.csv").exists() and (folder / "summary.csv").exists()
    ]
    readings = impact_readings(runs)
    atomic_write_csv(dest / "readings.csv", readings)
    atomic_write_csv(dest / "readings_fit.csv", readings_fits(readings))
    return [dest / "fit.md", dest / "readings.csv", dest / "readings_fit.csv"]


def compression_validation_tables(sweep: str, results: Path, dest: Path, figure: str) -> list[Path]:
    """The breakage quantities of every compression run from its curve, by the present analysis
    (``summary.csv`` rewritten), the sweep's tables (:func:`compression_tables`) and the figure
    from the same table."""
    from .scenes.compression import figures, resummarize
    from .scenes.registry import SCENES
    from .workflow import atomic_write_csv

    runs = sorted(
        Path(r)
        for r in glob.glob(SCENES["compression"].run_dir(results, "*", "*"))
        if Path(r, "curve.csv").exists()
    )
    table = (
        pd.concat([resummarize(r) for r in runs], ignore_index=True)
        if runs
        else pd.read_csv(dest / "summary.csv")
    )
    atomic_write_csv(dest / "summary.csv", table)
    written = compression_tables(sweep, table, dest)
    if runs:
        figures(dest / "summary.csv", [str(r / "curve.csv") for r in runs], dest / figure)
    return written


def raft_tables(sweep: str, results: Path, dest: Path, figure: str) -> list[Path]:
    """The raft sweep's fits, figure and reproduction table recomputed from its runs' clusters by the
    present analysis (errors from the realizations): ``fit.csv``, ``realizations.csv`` (each
    realization's own beta, delta, N_c), ``reproduction.csv`` and ``reproduction.md``."""
    from .scenes import raft
    from .workflow import atomic_write_csv, atomic_write_text

    files = raft.sweep_cluster_files(results)
    fits = raft.master_curves(
        files, results / "raft" / "summary.csv", figure=dest / figure, fit=dest / "fit.csv"
    )
    clusters = raft.load_clusters(files)
    atomic_write_csv(dest / "realizations.csv", raft.realization_fits(clusters))
    table = raft.reproduction_table(fits, clusters)
    atomic_write_csv(dest / "reproduction.csv", table)
    head = (
        "| engine | quantity | γ̇ T0 | measured ± error (from) | published | ratio | deviation / σ | tail rms, largest |\n"
        "|---|---|---|---|---|---|---|---|"
    )
    rows = []
    for r in table.itertuples():
        gdot = "" if pd.isna(r.gdot) else f"{r.gdot:g}"
        pub = "–" if pd.isna(r.published) else f"{r.published:g} ± {r.published_error:g}"
        ratio = "–" if pd.isna(r.ratio) else f"{r.ratio:.3g}"
        dev = "–" if pd.isna(r.deviation_sigma) else f"{r.deviation_sigma:+.1f}"
        tail = f"{r.tail_rms:.2f}, {int(r.largest)}" if r.quantity == "N_c" and "tail_rms" in table else ""
        rows.append(
            f"| {r.engine} | {r.quantity} | {gdot} | {r.measured:.3g} ± {r.error:.2g} ({r.realizations} "
            f"{r.errors_from}) | {pub} | {ratio} | {dev} | {tail} |"
        )
    atomic_write_text(dest / "reproduction.md", "\n".join([head, *rows]) + "\n")
    return [
        dest / n for n in ("realizations.csv", "reproduction.csv", "reproduction.md")
    ]  # fit.csv: rewritten


def shear_fragmentation_tables(sweep: str, results: Path, dest: Path, figure: str) -> list[Path]:
    """The shear-fragmentation sweep's exponents recomputed from its runs by the present analysis
    (errors from the CCA realizations): ``fit.csv`` and the figure; ``agreement.csv``/``.md``
    (whether the contexts' exponents agree, per observable and fragment criterion);
    ``means.csv`` (every observable's mean and SD over realizations per context and Fa, or
    per h0 for the ladder, with the run cost)."""
    from .observables import fragments as frag
    from .scenes import shear_fragmentation as sf
    from .workflow import atomic_write_csv, atomic_write_text

    summary = results / "shear_fragmentation" / "summary.csv"
    sf.master_curves(summary, figure=dest / figure, fit=dest / "fit.csv")
    table = pd.read_csv(summary)
    table["context"] = sf.context_label(table)
    realization = "seed" if "seed" in table else None
    parts = []
    for suffix, what in (
        ("", "gap <= 0.1 a (the scene's)"),
        ("_contact", "gap <= 0.02 a"),
        ("_hc", "gap <= h_c"),
    ):
        columns = [f"{q}{suffix}" for q in sf.OBSERVABLES]
        if not all(c in table for c in columns):
            continue
        f = frag.exponent_table(table, columns, group="context", realization=realization)
        agree = frag.exponent_agreement(f)
        agree.insert(0, "criterion", what)
        parts.append(agree)
    agreement = pd.concat(parts, ignore_index=True)
    atomic_write_csv(dest / "agreement.csv", agreement)
    head = (
        "| criterion | quantity | contexts | weighted mean α | χ² (dof) | p | largest pair difference / σ |\n"
    )
    head += "|---|---|---|---|---|---|---|"
    rows = [
        f"| {r.criterion} | {r.quantity} | {r.contexts} | {r.alpha_mean:.3f} ± {r.alpha_mean_stderr:.3f} | "
        f"{r.chi2:.2f} ({r.dof}) | {r.p:.3g} | {r.max_pair_sigma:.2f} |"
        for r in agreement.itertuples()
    ]
    atomic_write_text(dest / "agreement.md", "\n".join([head, *rows]) + "\n")
    table["Fa_point"] = [float(f"{v:.6g}") for v in table["Fa"]]  # Fa recomputed per run: round-off
    keys = ["h0"] if table["h0"].nunique() > 1 else ["context", "Fa_point"]
    observed = [f"{q}{s}" for s in ("", "_contact", "_hc") for q in sf.OBSERVABLES]
    cols = [c for c in observed if c in table] + ["steps", "wall_seconds", "dt", "strain"]
    g = table.groupby(keys)[cols]
    means = g.mean().add_suffix("_mean").join(g.std(ddof=1).add_suffix("_sd")).reset_index()
    means["runs"] = g.size().to_numpy()
    means["steady_runs"] = table.groupby(keys)["steady"].sum().to_numpy()
    atomic_write_csv(dest / "means.csv", means)
    return [dest / n for n in ("agreement.csv", "agreement.md", "means.csv")]  # fit.csv: rewritten


def compression_tables(name: str, summary: pd.DataFrame, dest: Path) -> list[Path]:
    """The compression sweeps' tables: ``reproduction.csv``/``.md`` (the BPM paper §3.3 against the runs,
    :func:`agglo.scenes.compression.reproduction_table`) for the sweeps over E_D (all but
    ``compression_bonds``); ``means.csv`` (mean and SD over realizations per point) for all."""
    from .scenes import compression
    from .workflow import atomic_write_csv, atomic_write_text

    written = []
    axis = "material_fraction" if name == "compression_bonds" else "Eb1"
    atomic_write_csv(dest / "means.csv", compression.sweep_means(summary, axis))
    written.append(dest / "means.csv")
    if axis == "Eb1":
        table = compression.reproduction_table(summary)
        atomic_write_csv(dest / "reproduction.csv", table)
        head = (
            "| quantity | condition | measured (± SD, n) | seed | source | ratio |\n|---|---|---|---|---|---|"
        )
        rows = [
            f"| {r.quantity} | {r.condition} | {r.measured:.4g} ± {r.sd:.2g} ({r.n}) | {r.seed:.4g} | "
            f"{r.source} | {r.ratio:.3g} |"
            for r in table.itertuples()
        ]
        atomic_write_text(dest / "reproduction.md", "\n".join([head, *rows]) + "\n")
        written += [dest / "reproduction.csv", dest / "reproduction.md"]
    return written


def validate(scene: str, cores: int | None = None, dest: str | Path | None = None) -> int:
    """Run the validation sweep of ``scene`` with Snakemake, then :func:`collect` it.

    Parameters
    ----------
    scene : str
        ``impact`` or ``erosion``.
    cores : int, optional
        Cores for Snakemake (default: all).
    dest : str or pathlib.Path, optional
        Where the results go (default ``docs/validation/<scene>``).

    Returns
    -------
    int
        Exit status of Snakemake (0 when the results were collected).
    """
    if scene not in OUTPUTS:
        raise ValueError(f"scene = {scene!r} has no validation sweep: one of {sorted(OUTPUTS)}")
    root = repo_root()
    config = root / "workflows" / "config" / f"validate_{scene}.yaml"
    results = root / yaml.safe_load(config.read_text())["results"]
    cmd = snakemake_command(config, cores)
    status = subprocess.call(cmd, cwd=root)
    if status != 0:
        return status
    default = root / destination(scene)
    for path in collect(scene, results, dest or default):
        print(f"validation: {path}")
    return 0


SEED_IMPACT_N = 31470  # spheres of the impact paper's agglomerate
# the ladder's observables as the tables and the figure name them
LADDER_NAMES = {"sigma_p_over_sigma_c": "σ_p/σ_c", "D_stop_over_D0": "D_stop/D_0", "Z_lost": "Z_lost"}


def impact_published(observable: str, i_cs: float) -> float:
    """The impact paper's fitted curve of an observable at ``i_cs``: Eq. 14 for sigma_p/sigma_c, Eq. 15
    for D_stop/D_0; NaN for Z_lost (the seed shows it in Figs. 10 and 15 only)."""
    from .observables import fitting

    if observable == "sigma_p_over_sigma_c":
        p = fitting.PUBLISHED["impact_strength"]
        return float(fitting.quadratic(i_cs, p["a"], p["b"], p["c"]))
    if observable == "D_stop_over_D0":
        p = fitting.PUBLISHED["impact_deposit"]
        return float(fitting.inverse_power(i_cs, p["d"], p["n"]))
    return float("nan")


def impact_ladder_reproduction(ladder: pd.DataFrame, target_n: float = SEED_IMPACT_N) -> pd.DataFrame:
    """The size ladder against the impact paper: per point and observable, the largest run at its own
    I_CS and the value carried to the seed's size (:func:`agglo.observables.impact.size_ladder_extrapolation`)
    at the I_CS it has there, each with the published curve and the ratio."""
    from .observables.impact import size_ladder_extrapolation

    out = size_ladder_extrapolation(ladder, target_n)
    largest = (
        ladder.sort_values("n")
        .groupby(["gamma", "eta", "v0"], sort=False)
        .tail(1)
        .set_index(["gamma", "eta", "v0"])
    )
    rows = []
    for r in out.itertuples():
        big = largest.loc[(r.gamma, r.eta, r.v0)]
        pub_big = impact_published(r.observable, float(big["I_CS"]))
        pub_target = impact_published(r.observable, r.I_CS_target)
        rows.append(
            {
                "gamma": r.gamma,
                "eta": r.eta,
                "v0": r.v0,
                "observable": r.observable,
                "largest_n": r.largest_n,
                "I_CS_largest": float(big["I_CS"]),
                "measured_largest": r.at_largest,
                "published_largest": pub_big,
                "ratio_largest": r.at_largest / pub_big,
                "sizes": r.sizes,
                "I_CS_seed": r.I_CS_target,
                "extrapolated": r.extrapolated,
                "stderr": r.stderr,
                "published_seed": pub_target,
                "ratio_seed": r.extrapolated / pub_target,
            }
        )
    return pd.DataFrame(rows)


def impact_ladder_markdown(table: pd.DataFrame) -> str:
    """:func:`impact_ladder_reproduction` as a markdown table (published, measured, ratio)."""
    names = LADDER_NAMES
    head = (
        "| γ_s, η, v0 | quantity | largest run: N, I_CS | measured | published | ratio "
        "| at 31,470 (sizes): I_CS | carried to 31,470 | published | ratio |\n"
        "|---|---|---|---|---|---|---|---|---|---|"
    )

    def num(v: float, fmt: str = ".3g") -> str:
        return "–" if not np.isfinite(v) else format(v, fmt)

    rows = []
    order = {name: k for k, name in enumerate(names)}
    table = table.assign(_o=table["observable"].map(order)).sort_values(["I_CS_seed", "_o"])
    for r in table.itertuples():
        err = "" if not np.isfinite(r.stderr) else f" ± {r.stderr:.2g}"
        rows.append(
            f"| {r.gamma:g} N/m, {1e3 * r.eta:g} mPa s, {r.v0:g} m/s | {names.get(r.observable, r.observable)} "
            f"| {r.largest_n:.0f}, {r.I_CS_largest:.3g} | {num(r.measured_largest)} | {num(r.published_largest)} "
            f"| {num(r.ratio_largest)} | ({r.sizes}) {r.I_CS_seed:.3g} | {num(r.extrapolated)}{err} "
            f"| {num(r.published_seed)} | {num(r.ratio_seed)} |"
        )
    return "\n".join([head, *rows])


def impact_ladder_figure(ladder: pd.DataFrame, path: str | Path, target_n: float = SEED_IMPACT_N) -> Path:
    """Each observable of the size ladder against N (one colour per point), its fit carried to
    ``target_n`` (the law of :data:`agglo.observables.impact.LADDER_LAWS`), and the impact paper's curves
    at each run's I_CS (open markers, dashed) and at the seed's size (star)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .observables.impact import LADDER_OBSERVABLES, size_ladder_extrapolation

    names = LADDER_NAMES
    fits = size_ladder_extrapolation(ladder, target_n)
    fig, axes = plt.subplots(1, len(LADDER_OBSERVABLES), figsize=(4.2 * len(LADDER_OBSERVABLES), 3.8))
    grid = np.geomspace(ladder["n"].min(), target_n, 50)
    for (point, runs), colour in zip(
        ladder.groupby(["gamma", "eta", "v0"], sort=False),
        plt.rcParams["axes.prop_cycle"].by_key()["color"],
    ):
        runs = runs.sort_values("n")
        label = f"γ_s {point[0]:g}, η {1e3 * point[1]:g} mPa s, v0 {point[2]:g}"
        for ax, name in zip(axes, LADDER_OBSERVABLES):
            ax.plot(
                runs["n"],
                runs[name],
                "o-",
                color=colour,
                label=label if name == LADDER_OBSERVABLES[0] else None,
            )
            fit = fits[
                (fits["observable"] == name)
                & (fits["gamma"] == point[0])
                & (fits["eta"] == point[1])
                & (fits["v0"] == point[2])
            ].iloc[0]
            if np.isfinite(fit["extrapolated"]):
                if fit["law"] == "power":
                    curve = fit["extrapolated"] * (grid / target_n) ** fit["slope"]
                else:
                    curve = fit["extrapolated"] + fit["slope"] * (grid ** (-1 / 3) - target_n ** (-1 / 3))
                ax.plot(grid, curve, ":", color=colour)
            published = [impact_published(name, i) for i in runs["I_CS"]]
            if np.isfinite(published).any():
                ax.plot(runs["n"], published, "s--", mfc="none", color=colour, alpha=0.7)
                ax.plot([target_n], [impact_published(name, fit["I_CS_target"])], "*", ms=11, color=colour)
    for ax, name in zip(axes, LADDER_OBSERVABLES):
        ax.set_xscale("log")
        ax.axvline(target_n, color="0.6", lw=0.8)
        ax.set_xlabel("particles N")
        ax.set_ylabel(names[name])
        if name == "sigma_p_over_sigma_c":
            ax.set_yscale("log")
    axes[0].legend(fontsize=7)
    fig.suptitle(
        "impact size ladder: runs (●), carried to 31,470 (dotted: σ_p ~ N^b, others y_inf + b N^-1/3), "
        "impact paper, Eqs. 14–15 (□ at each run's I_CS, ★ at 31,470)",
        fontsize=9,
    )
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
