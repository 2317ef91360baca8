"""The erosion rate against the bed's height, on the erosion paper's definitions (its 300-sphere
agglomerates, sigma_p from its gamma_s range, its damping ratio, gdot = v/h).

A ladder of compacted beds (gaps of about 30, 45 and 60 d_min; the paper's bed of 20,000
particles in a cell as wide as this one would be about 90 d_min tall, its dimensions are not
given), two packing seeds each, in a periodic cell of 22.3 d_min (a 300-sphere agglomerate is
about 11 d_min across).  Every run is at one point of the paper's Figs. 7-8 family: cohesion
index xi = 2 at sigma_p = 165 Pa (the paper's gamma_s = 0.057-0.458 N/m for xi = 1-8 fixes
sigma_p; gamma_s here 0.114 N/m), inertial number I = 0.15 with gdot = v/h (v scaled with the
gap), eta = 1 mPa s, d_rupt/d_min = 0.125.  Contacts: the scene's k_n = 1e3 N/m with the damping
at the paper's ratio (Table 1: gamma_n = 0.8 N s/m at k_n = 1e6 N/m, 0.68 of critical for two
d_min spheres: gamma_n = 0.0253 N s/m here), Delta t = 2.5e-6 s.  The agglomerates are carved at
0.3 (A) and 0.7 (B) of the gap: the paper does not say where; it says A erodes more.

``--kns``, ``--etas``, ``--xis``, ``--drupts`` and ``--inertials`` add arms on the same beds:
stiffer contacts (the damping ratio and the fraction of the contact limit kept), other liquid
viscosities, other cohesion indices (gamma_s = xi sigma_p <d> / pi), other rupture distances
(liquid volumes), other inertial numbers (the wall's speed v = I h sqrt(sigma_p/rho) / <d>).

Each run is kept under ``--out`` (default ``results-validate-erosion-height``; a folder per bed
and seed, ``_kn``, ``_eta``, ``_xi``, ``_drupt``, ``_I`` suffixes for the arms) and skipped when its summary
exists, so a killed ladder resumes.  Writes, from every finished run under ``--out`` (not only
this call's; ``--collect --only-asked`` for those the options name), ``runs.csv`` (one row per
run: the bed, K_e of A and B over the fitted window, C_e at the end), ``erosion.csv`` (C_e(t)
of every run) and ``profile.csv`` (the bed's v_x(z) at every snapshot) into ``--dest``
(default ``docs/validation/erosion/height``).

    .venv/bin/python benchmarks/erosion_height.py --jobs 2
    .venv/bin/python benchmarks/erosion_height.py --gaps 30 --seeds 1 --kns 1e3,1e4,1e5   # stiffness
    .venv/bin/python benchmarks/erosion_height.py --gaps 30 --seeds 1 --etas 1e-3,0.03,0.3,3 --xis 2,8
    .venv/bin/python benchmarks/erosion_height.py --gaps 30 --seeds 1 --xis 1,4,8 --inertials 0.15,0.3 \
        --shear-time 2 --out results-validate-erosion-sweep --dest docs/validation/erosion/sweep
    .venv/bin/python benchmarks/erosion_height.py --collect    # the finished runs only
"""

from __future__ import annotations

import argparse
import json
import math
import re
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import curve_fit

import convergence as cv
from agglo.observables import fitting
from agglo.observables.dimensionless import modified_inertial_number
from agglo.scenes import erosion as sc

ROOT = Path(__file__).resolve().parents[1]
D_MIN = 8.0e-4
SIGMA_P = 165.0  # Pa: pi gamma_s / (xi <d>) with the paper's gamma_s = 0.057 N/m at xi = 1
XI, INERTIAL = 2.0, 0.15
KN, ETA, DRUPT = 1000.0, 1.0e-3, 0.125
# the paper's damping ratio (0.8 N s/m at 1e6 N/m on two d_min spheres of 2600 kg/m^3)
M_STAR = 0.5 * 2600.0 * math.pi / 6 * D_MIN**3
ZETA_PAPER = 0.8 / (2 * math.sqrt(1.0e6 * M_STAR))
GN = ZETA_PAPER * 2 * math.sqrt(KN * M_STAR)
DT = 2.5e-6
GAP_OVER_LOOSE = 0.485  # a compacted bed's gap over its loose height (measured: 0.48-0.49)
GAPS = (30.0, 45.0, 60.0)
SEEDS = (1, 2)


def bed_config(gap: float, seed: int) -> dict[str, float]:
    """The bed of one rung: a loose height that compacts to about ``gap`` d_min."""
    loose = gap / GAP_OVER_LOOSE
    return {
        "d_min": D_MIN,
        "cell_over_dmin": 22.0,
        "height_over_dmin": loose,
        "sigma_p": SIGMA_P,
        "kn": KN,
        "gn": 0.05,
        # steps ~ height^2 beyond twice the default height (a bed 4x as tall still compacted by
        # 7 % over the last half of 80,000 steps)
        "prepare_steps": int(10000 * (loose / 26.0) ** 2),
        "heights": [0.3, 0.7],
        "n_wet": 300,
        "seed": seed,
    }


def run_folder(
    out_root: str,
    gap: float,
    seed: int,
    kn: float,
    eta: float,
    xi: float,
    drupt: float = DRUPT,
    inertial: float = INERTIAL,
) -> Path:
    """The run's folder: the bed's own for the base settings, a suffix per changed one."""
    name = f"gap{gap:.0f}_s{seed}"
    if kn != KN:
        name += f"_kn{kn:.0e}"
    if eta != ETA:
        name += f"_eta{eta:g}"
    if xi != XI:
        name += f"_xi{xi:g}"
    if drupt != DRUPT:
        name += f"_drupt{drupt:g}"
    if inertial != INERTIAL:
        name += f"_I{inertial:g}"
    return Path(out_root) / name


def finished_runs(out_root: str) -> list[tuple[float, int, float, float, float, float, float]]:
    """(gap, seed, k_n, eta, xi, d_rupt/d_min, I) of every run under ``out_root`` with a summary, read from the
    folder names of :func:`run_folder` (gap to its nominal rung of 15 d_min)."""
    pattern = re.compile(
        r"gap(\d+)_s(\d+)(?:_kn([^_]+))?(?:_eta([^_]+))?(?:_xi([^_]+))?(?:_drupt([^_]+))?(?:_I([^_]+))?$"
    )
    found = []
    for summary in sorted(Path(out_root).glob("*/summary.csv")):
        m = pattern.match(summary.parent.name)
        if m:
            gap, seed, kn, eta, xi, drupt, inertial = m.groups()
            found.append(
                (
                    float(gap),
                    int(seed),
                    float(kn or KN),
                    float(eta or ETA),
                    float(xi or XI),
                    float(drupt or DRUPT),
                    float(inertial or INERTIAL),
                )
            )
    return found


def ensure_bed(args: tuple[float, int, str]) -> None:
    """Build the bed (gap, seed) under ``out_root`` unless it exists (before the runs, once per
    bed: two runs on one bed started side by side would otherwise both build it)."""
    gap, seed, out_root = args
    bed_folder = Path(out_root) / f"gap{gap:.0f}_s{seed}" / "bed"
    if not (bed_folder / "bed.json").exists():
        sc.build_bed(bed_config(gap, seed), bed_folder / "bed.data", bed_folder / "bed.json")


def run_one(
    args: tuple[float, int, str, float, bool, float, float, float, float, float],
) -> dict[str, float] | None:
    """One bed (gap, seed) and its run at contact stiffness ``kn``, viscosity ``eta``, cohesion
    index ``xi``, rupture distance ``drupt`` (over d_min) and inertial number ``inertial``, or the stored result of a finished one (``None`` for an unfinished
    one when only collecting).

    A stiffer contact keeps the damping ratio (gamma_n ~ sqrt(k_n)) and the fraction of the
    contact limit (Delta t ~ 1/sqrt(k_n)); the bed is the one made at 1e3 N/m (sigma_p d / k_n
    = 1.3e-4 there: the geometry hardly depends on k_n)."""
    gap, seed, out_root, shear_time, collect_only, kn, eta, xi, drupt, inertial = args
    bed_folder = Path(out_root) / f"gap{gap:.0f}_s{seed}"
    folder = run_folder(out_root, gap, seed, kn, eta, xi, drupt, inertial)
    bed_data, bed_info = bed_folder / "bed" / "bed.data", bed_folder / "bed" / "bed.json"
    if collect_only and not (folder / "summary.csv").exists():
        return None
    ensure_bed((gap, seed, out_root))
    info = json.loads(bed_info.read_text())
    outputs = cv.run_outputs(folder, ("summary", "series", "erosion", "profile"))
    if not Path(outputs["summary"]).exists():
        gdot = inertial * math.sqrt(SIGMA_P / info["density"]) / info["d_mean"]
        point = {
            "gamma": xi * SIGMA_P * info["d_mean"] / math.pi,
            "shear_velocity": gdot * info["gap"],
        }
        stiff = math.sqrt(kn / KN)
        dt = DT / stiff
        fixed = {
            "eta": eta,
            "drupt_over_dmin": drupt,
            "kn": kn,
            "gn": GN * stiff,
            "shear_time": shear_time,
            "dt": dt,
            "relax_steps": int(round(0.025 / dt)),
            "every": int(round(1e-3 / dt)),
            "snap_every": int(round(2e-2 / dt)),
        }
        sc.run_point(point, fixed, {"timeout_s": 14400}, bed_data, bed_info, outputs)
    s = pd.read_csv(outputs["summary"]).iloc[0]
    run_shear = float(json.loads((folder / "params.json").read_text())["parameters"]["shear_time"])
    keep = [c for c in s.index if c.startswith(("K_e", "C_e", "t_start", "t_end", "steady"))]
    return {
        "gap_over_dmin": info["gap"] / D_MIN,
        "seed": seed,
        "kn": kn,
        "eta": eta,
        "xi_set": xi,
        "drupt_over_dmin": drupt,
        "I_set": inertial,
        "n_bed": info["n_bed"],
        "packing_fraction": info["packing_fraction"],
        "compaction_drift": info["compaction_drift"],
        **{k: float(s[k]) for k in ("gamma", "shear_velocity", "gdot", "gdot_measured", "I", "xi", "St")},
        **{k: s[k] for k in keep},
        "shear_time": run_shear,
        # the rate of A read in the steady flow (after 0.3 of the run), not from an agglomerate
        # eroded beyond C_e = 0.6 before it (summarize's fallback window)
        "A_read_in_steady_flow": bool(float(s["K_e_t_start_A"]) >= 0.3 * run_shear - 1e-9),
        "wall_seconds": float(s["wall_seconds"]),
        "folder": str(folder),
    }


def reproduction_table(table: pd.DataFrame) -> pd.DataFrame | None:
    """The published law refitted to the runs at the base stiffness, viscosity and liquid volume
    (``K_e/gdot = A (I_m^alpha_e - I_0^alpha_e)``, beta kept at the published value: every run
    has St >> beta): rows ``a``, ``x0``, ``alpha`` with the fitted value, its standard error,
    the published value and their ratio; ``None`` where fewer than four runs with positive
    rates at two or more cohesion indices exist.  Runs whose agglomerate A was eroded beyond
    C_e = 0.6 before the steady flow (``A_read_in_steady_flow`` False: its rate is read from the
    start-up) are left out."""
    base = table[(table["kn"] == KN) & (table["eta"] == ETA) & (table["drupt_over_dmin"] == DRUPT)]
    base = base[base["K_e_over_gdot"] > 0]
    if "A_read_in_steady_flow" in base:
        base = base[base["A_read_in_steady_flow"].fillna(True).astype(bool)]
    if len(base) < 4 or base["xi"].round(6).nunique() < 2:
        return None
    pub = fitting.PUBLISHED["erosion"]
    fit = fitting.fit_im_collapse(
        base["I"],
        base["St"],
        base["xi"],
        base["K_e_over_gdot"],
        beta=pub["beta"],
        p0=(pub["beta"], 0.05, 0.05, 1.5),
    )
    fit = fit[fit["parameter"] != "beta"].reset_index(drop=True)
    fit.insert(0, "fit", "A, I_0, alpha_e free")
    # the amplitude and threshold with the published exponent (what A means next to 0.045)
    i_m = np.asarray(modified_inertial_number(base["I"], base["St"], base["xi"], pub["beta"]), float)
    (a, x0), cov = curve_fit(
        lambda x, a, x0: a * (x ** pub["alpha"] - x0 ** pub["alpha"]),
        i_m,
        base["K_e_over_gdot"].to_numpy(float),
        p0=(pub["a"], pub["x0"]),
        bounds=([0, 0], [np.inf, np.inf]),
        maxfev=20000,
    )
    err = np.sqrt(np.diag(cov))
    fixed = pd.DataFrame(
        {
            "fit": "alpha_e fixed at the published 1.45",
            "parameter": ["a", "x0", "alpha"],
            "value": [a, x0, pub["alpha"]],
            "stderr": [err[0], err[1], np.nan],
        }
    )
    fit = pd.concat([fit, fixed], ignore_index=True)
    fit["published"] = [pub[k] for k in fit["parameter"]]
    fit["ratio"] = fit["value"] / fit["published"]
    fit.insert(2, "runs", len(base))
    return fit


def profile_figure(
    profile: pd.DataFrame, path: Path, times: tuple[float, ...] = (0.1, 0.25, 0.5, 1.0)
) -> Path | None:
    """v_x(z)/v of the bed at a few times after the start of the shear, one panel per gap (seed 1,
    or the first seed; the base settings only), with the linear profile of a uniform shear and
    the agglomerates' heights; ``None`` (nothing drawn) if no base run has a profile."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    base = pd.Series(True, index=profile.index)
    base_values = (("kn", KN), ("eta", ETA), ("xi_set", XI), ("drupt_over_dmin", DRUPT), ("I_set", INERTIAL))
    for key, value in base_values:
        if key in profile:  # runs of the arms (stiffness, viscosity, cohesion, liquid, I) are not drawn
            base &= profile[key] == value
    profile = profile[base]
    if profile.empty:
        return None
    rung = (profile["gap_over_dmin"] / 15.0).round() * 15.0  # the ladder's nominal gaps
    gaps = sorted(rung.unique())
    fig, axes = plt.subplots(1, len(gaps), figsize=(3.2 * len(gaps), 3.4), squeeze=False, sharey=True)
    for ax, gap in zip(axes[0], gaps):
        run = profile[rung == gap]
        run = run[run["seed"] == run["seed"].min()]
        t0 = run["t"].min()
        for t in times:
            at = run["t"].unique()[abs(run["t"].unique() - t0 - t).argmin()]
            snap = run[run["t"] == at]
            ax.plot(snap["vx_over_v"], snap["z_over_h"], "o-", ms=3, label=f"{at - t0:.2g} s")
        ax.plot([0, 1], [0, 1], "k:", lw=1, label="uniform shear")
        for h, name in ((0.3, "A"), (0.7, "B")):
            ax.axhline(h, color="grey", lw=0.6)
            ax.text(0.98, h + 0.01, name, ha="right", fontsize=7, color="grey")
        ax.set_title(f"gap {run['gap_over_dmin'].iloc[0]:.1f} d_min, seed {run['seed'].iloc[0]}", fontsize=9)
        ax.set_xlabel("v_x / v")
    axes[0][0].set_ylabel("z / h")
    axes[0][-1].legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--gaps", default=",".join(f"{g:g}" for g in GAPS), help="gaps / d_min")
    parser.add_argument("--seeds", default=",".join(str(s) for s in SEEDS))
    parser.add_argument("--shear-time", type=float, default=1.2, help="seconds of shear")
    parser.add_argument("--out", default=str(ROOT / "results-validate-erosion-height"))
    parser.add_argument("--dest", default=str(ROOT / "docs" / "validation" / "erosion" / "height"))
    parser.add_argument("--collect", action="store_true", help="only gather the finished runs")
    parser.add_argument(
        "--only-asked",
        action="store_true",
        help="with --collect: only the runs that --gaps, --seeds, --kns, --etas, --xis, --drupts, --inertials name",
    )
    parser.add_argument(
        "--kns", default=f"{KN:g}", help="contact stiffnesses k_n [N/m] (the stiffness ladder)"
    )
    parser.add_argument("--etas", default=f"{ETA:g}", help="liquid viscosities [Pa s]")
    parser.add_argument("--xis", default=f"{XI:g}", help="cohesion indices xi")
    parser.add_argument("--drupts", default=f"{DRUPT:g}", help="rupture distances d_rupt / d_min")
    parser.add_argument(
        "--fit-also",
        default="",
        help="runs.csv tables of earlier calls (comma separated) whose base runs join the fit "
        "(fit.csv only; columns the older tables lack take the base values)",
    )
    parser.add_argument("--inertials", default=f"{INERTIAL:g}", help="inertial numbers I (gdot = v/h)")
    args = parser.parse_args()
    gaps = [float(g) for g in args.gaps.split(",")]
    seeds = [int(s) for s in args.seeds.split(",")]
    # the tallest beds first: they take longest
    kns = [float(k) for k in args.kns.split(",")]
    etas = [float(e) for e in args.etas.split(",")]
    xis = [float(x) for x in args.xis.split(",")]
    drupts = [float(d) for d in args.drupts.split(",")]
    inertials = [float(i) for i in args.inertials.split(",")]
    arms = (
        ("--kns", kns),
        ("--etas", etas),
        ("--xis", xis),
        ("--drupts", drupts),
        ("--inertials", inertials),
    )
    for name, values in arms:
        if not values or min(values) <= 0:
            parser.error(f"{name}: {values} must be positive numbers")
    tasks = [
        (g, s, args.out, args.shear_time, args.collect, k, e, x, d, i)
        for k in sorted(kns, reverse=True)
        for g in sorted(gaps, reverse=True)
        for s in seeds
        for e in sorted(etas, reverse=True)
        for x in xis
        for d in drupts
        for i in inertials
    ]
    if not args.collect:
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            list(pool.map(ensure_bed, sorted({(t[0], t[1], t[2]) for t in tasks}, reverse=True)))
            list(pool.map(run_one, tasks))
    # the tables hold every finished run under --out, not only this call's (a call that adds
    # one arm would otherwise overwrite the ladder's tables with that arm alone)
    wanted = {(t[0], t[1], t[5], t[6], t[7], t[8], t[9]) for t in tasks}
    done = [
        (g, s, args.out, args.shear_time, True, k, e, x, d, i)
        for g, s, k, e, x, d, i in finished_runs(args.out)
        if not args.only_asked or (g, s, k, e, x, d, i) in wanted
    ]
    rows = [r for r in map(run_one, done) if r is not None]
    if not rows:
        raise SystemExit(f"no finished run under {args.out}")
    table = pd.DataFrame(rows)
    table = table.sort_values(["kn", "eta", "xi_set", "drupt_over_dmin", "I_set", "gap_over_dmin", "seed"])
    table = table.reset_index(drop=True)
    pub = fitting.PUBLISHED["erosion"]
    im = modified_inertial_number(table["I"], table["St"], table["xi"], pub["beta"])
    table["I_m"] = im
    table["published_K_e_over_gdot"] = pub["a"] * (im ** pub["alpha"] - pub["x0"] ** pub["alpha"])
    table["ratio_to_published"] = table["K_e_over_gdot"] / table["published_K_e_over_gdot"]
    dest = Path(args.dest)
    dest.mkdir(parents=True, exist_ok=True)
    table.drop(columns="folder").to_csv(dest / "runs.csv", index=False)
    for name in ("erosion", "profile"):
        # C_e(t) of every run; the bed's v_x(z) over time (runs made before the profile was
        # written have none)
        per_run = []
        for _, r in table.iterrows():
            path = Path(r["folder"]) / f"{name}.csv"
            if path.exists():
                e = pd.read_csv(path)
                for key in ("I_set", "drupt_over_dmin", "xi_set", "eta", "kn", "seed", "gap_over_dmin"):
                    e.insert(0, key, r[key])
                per_run.append(e)
        if per_run:
            pd.concat(per_run, ignore_index=True).to_csv(dest / f"{name}.csv", index=False)
    if (dest / "profile.csv").exists():
        profile_figure(pd.read_csv(dest / "profile.csv"), dest / "profile.png")
    fitted = table
    for extra in [e for e in args.fit_also.split(",") if e]:
        more = pd.read_csv(extra)
        for key, value in (("eta", ETA), ("drupt_over_dmin", DRUPT), ("kn", KN)):
            if key not in more:
                more[key] = value
        fitted = pd.concat([fitted, more], ignore_index=True)
    fit = reproduction_table(fitted)
    if fit is not None:
        fit.to_csv(dest / "fit.csv", index=False)
        print(fit.to_string(index=False, float_format="%.4g"))
    cols = [
        "kn",
        "eta",
        "xi",
        "gap_over_dmin",
        "seed",
        "n_bed",
        "packing_fraction",
        "gdot",
        "gdot_measured",
        "I",
        "K_e_A",
        "K_e_B",
        "K_e_over_gdot",
        "ratio_to_published",
        "C_e_final_A",
        "C_e_final_B",
        "wall_seconds",
    ]
    print(table[[c for c in cols if c in table]].to_string(index=False, float_format="%.4g"))


if __name__ == "__main__":
    main()
