"""Largest stable time step of the wet model against viscosity and surface tension.

The wet cluster of ``tests/decks/wet_cluster.in`` (64 bridged spheres,
d = 1 mm, expanding and shearing, a dry sphere hitting it at 2 m/s, Hertz
E = 1e7 Pa, delta0 = 4e-7 m) runs for 6e-4 s at a time step found by
bisection in log(dt) (10 halvings between 1e-9 s and 3e-5 s) for each
viscosity (gamma_s = 0.072 N/m) and each surface tension (eta = 0.01 Pa s),
with `lubrication explicit` and `stable`; explicit drag (fix stokes/flow,
two free spheres of 0.1 mm in shear, 50 advisor limits of physical time)
against viscosity; bonds (fix bond/bpm, the tests' 131-sphere bonded
cluster, 200 advisor limits) against the bond modulus, each bisected
between 1/10 and 10 times the advisor's limit.  A run is unstable when it fails,
when atoms leave the box (lost), when a position or velocity is not finite,
or when a speed exceeds 10x the largest initial one (2 m/s: no force of the
model can accelerate a sphere that much from these initial conditions).
Next to it: the limit `fix check/timestep/agglo` predicts for the deck (the
smallest of its stability limits).  Writes a markdown table and
docs/figures/stability_map.png.

    .venv/bin/python benchmarks/stability_map.py
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from agglo.io import read_dump
from agglo.liggghts import run_deck
from agglo.timestep import advise
from conftest import DECKS

T_END = 6e-4
V_MAX0 = 2.0
DT_LO, DT_HI = 1e-9, 3e-5
ETAS = (0.001, 0.01, 0.1, 1.0, 10.0)
GAMMAS = (0.01, 0.072, 0.5, 5.0, 50.0)


def wet_cluster_variables(scheme: str, eta: float, gamma: float, dt: float, n: int) -> dict[str, object]:
    """Variables of tests/decks/wet_cluster.in: n steps of dt, the end state in end.dump."""
    return {
        "gamma": gamma,
        "eta": eta,
        "lubrication": scheme,
        "formation": "initial",
        "nsteps": n,
        "dumpevery": n,
        "out": "end.dump",
        "write_restart": 0,
        "dt": dt,
    }


def stable(scheme: str, eta: float, gamma: float, dt: float, work: Path) -> bool:
    n = max(1, int(round(T_END / dt)))
    result = run_deck(
        DECKS / "wet_cluster.in",
        work,
        wet_cluster_variables(scheme, eta, gamma, T_END / n, n),
        timeout=600,
        check=False,
    )
    if result.returncode != 0:
        return False
    frame = read_dump(work / "end.dump")
    last = frame[frame["step"] == frame["step"].max()]
    if len(last) != len(frame[frame["step"] == frame["step"].min()]):
        return False  # atoms left the box
    values = last[["x", "y", "z", "vx", "vy", "vz"]].to_numpy()
    if not np.all(np.isfinite(values)):
        return False
    speed = np.sqrt((last[["vx", "vy", "vz"]].to_numpy() ** 2).sum(axis=1)).max()
    return bool(speed <= 10 * V_MAX0)


def largest_stable_dt(scheme: str, eta: float, gamma: float, work: Path) -> float:
    lo, hi = math.log(DT_LO), math.log(DT_HI)
    if stable(scheme, eta, gamma, DT_HI, work):
        return DT_HI
    for _ in range(10):
        mid = 0.5 * (lo + hi)
        if stable(scheme, eta, gamma, math.exp(mid), work):
            lo = mid
        else:
            hi = mid
    return math.exp(lo)


def bisect(is_stable, lo: float, hi: float, halvings: int = 10) -> float:
    """Largest dt in [lo, hi] (log scale) for which ``is_stable(dt)``; hi if stable there."""
    if is_stable(hi):
        return hi
    a, b = math.log(lo), math.log(hi)
    for _ in range(halvings):
        mid = 0.5 * (a + b)
        if is_stable(math.exp(mid)):
            a = mid
        else:
            b = mid
    return math.exp(a)


def _finite_and_bounded(path: Path, vmax: float) -> bool:
    frame = read_dump(path)
    last = frame[frame["step"] == frame["step"].max()]
    values = last[[c for c in ("x", "y", "z", "vx", "vy", "vz") if c in last]].to_numpy()
    if not np.all(np.isfinite(values)):
        return False
    v = last[[c for c in ("vx", "vy", "vz") if c in last]].to_numpy()
    return bool(np.sqrt((v**2).sum(axis=1)).max() <= vmax)


def drag_map(work: Path) -> list[tuple[float, float, float]]:
    """fix stokes/flow, integrate explicit: two free spheres (d = 0.1 mm) in shear."""
    from test_vdw_drag import stokes_vars

    rows = []
    # viscosities where 50 relaxation times keep the spheres inside the deck's 1 cm box
    for eta in (0.1, 0.3, 1.0, 3.0):
        base = {**stokes_vars("explicit", 1e-9, 1), "eta": eta, "d": 1e-4, "vxa": 0.1, "vyb": -0.1}
        table, _ = advise(DECKS / "stokes_particles.in", base)
        limit = float(table[table["mechanism"].str.startswith("drag")]["limit_s"].iloc[0])

        def ok(dt: float, eta: float = eta, base: dict = base, limit: float = limit) -> bool:
            n = max(2, int(round(50 * limit / dt)))
            r = run_deck(
                DECKS / "stokes_particles.in", work, {**base, "dt": dt, "nsteps": n, "every": n}, check=False
            )
            return r.returncode == 0 and _finite_and_bounded(work / "s.txt", 10.0)

        rows.append((eta, bisect(ok, limit / 10, limit * 10), limit))
        print(f"drag eta={eta:g}: dt_max {rows[-1][1]:.3g} s, advisor {limit:.3g} s", flush=True)
    return rows


def bond_map(work: Path) -> list[tuple[float, float, float]]:
    """fix bond/bpm: the 131-sphere bonded cluster of the tests, bond modulus swept."""
    from agglo.generators import bpm

    work.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(3)
    c = bpm.Container(1.6e-3)
    r = bpm.bidisperse_radii(c.volume, 0.5, 0.25e-3, 0.25e-3, 1.0, rng)
    net = bpm.bond_network(bpm.force_biased_packing(r, c, seed=3), 0.05, 0.4)
    bpm.write_bpm(bpm.force_biased_packing(r, c, seed=3), net, work / "agg", 2500.0)
    rows = []
    for eb in (4e6, 4e7, 4e8, 4e9):
        base = {
            "data": work / "agg.data",
            "bonds": work / "agg_bonds.txt",
            "restart": 0,
            "n2": 0,
            "out": "end.dump",
            "table": "t.csv",
            "amp": 0.05,
            "Eb": eb,
        }
        text = (DECKS / "bpm_cluster.in").read_text()
        deck = work / "bpm_dt.in"
        deck.write_text(
            text[: text.index("thermo_style")] + "fix dt all check/timestep/agglo error no\nrun 0\n"
        )
        out = run_deck(deck, work, {**base, "n1": 1})
        from agglo.timestep import parse_table

        table = parse_table(out.output)
        limit = float(table[table["mechanism"].str.startswith("bonds")]["limit_s"].iloc[0])

        def ok(dt: float, base: dict = base, limit: float = limit) -> bool:
            n = max(2, int(round(200 * limit / dt)))
            res = run_deck(
                DECKS / "bpm_cluster.in", work, {**base, "dt": dt, "n1": n}, check=False, timeout=600
            )
            return res.returncode == 0 and _finite_and_bounded(work / "end.dump", 10 * 0.05)

        rows.append((eb, bisect(ok, limit / 10, limit * 10), limit))
        print(f"bonds Eb={eb:g}: dt_max {rows[-1][1]:.3g} s, advisor {limit:.3g} s", flush=True)
    return rows


def predicted(scheme: str, eta: float, gamma: float) -> tuple[float, str]:
    table, _ = advise(
        DECKS / "wet_cluster.in", wet_cluster_variables(scheme, eta, gamma, 2e-7, 1), vmax=V_MAX0
    )
    stab = table[~table["mechanism"].str.contains("resolution")]
    row = stab.loc[stab["limit_s"].idxmin()]
    return float(row["limit_s"]), str(row["mechanism"])


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for axis, values in (("eta", ETAS), ("gamma", GAMMAS)):
            for value in values:
                eta = value if axis == "eta" else 0.01
                gamma = value if axis == "gamma" else 0.072
                for scheme in ("explicit", "stable"):
                    dt = largest_stable_dt(scheme, eta, gamma, Path(tmp) / f"{axis}{value}{scheme}")
                    limit, mech = predicted(scheme, eta, gamma)
                    rows.append((axis, eta, gamma, scheme, dt, limit, mech))
                    print(
                        f"{axis} eta={eta:g} gamma={gamma:g} {scheme}: dt_max {dt:.3g} s, advisor {limit:.3g} s ({mech})"
                    )
        drag = drag_map(Path(tmp) / "drag")
        bonds = bond_map(Path(tmp) / "bonds")
    print()
    print(
        "| η [Pa s] (fix stokes/flow explicit) | largest stable dt [s] | advisor's limit 2 m/(k π η R) [s] |"
    )
    print("|---|---|---|")
    for eta, dt, limit in drag:
        print(f"| {eta:g} | {dt:.3g} | {limit:.3g} |")
    print()
    print(
        "| bond E [Pa] (fix bond/bpm) | largest stable dt [s] | advisor's limit (bond eigenvalue bound) [s] |"
    )
    print("|---|---|---|")
    for eb, dt, limit in bonds:
        print(f"| {eb:g} | {dt:.3g} | {limit:.3g} |")
    print()
    print(
        "| η [Pa s] | γ_s [N/m] | scheme | largest stable dt [s] | advisor's limit [s] | limiting (advisor) |"
    )
    print("|---|---|---|---|---|---|")
    for _axis, eta, gamma, scheme, dt, limit, mech in rows:
        print(f"| {eta:g} | {gamma:g} | {scheme} | {dt:.3g} | {limit:.3g} | {mech} |")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(17, 3.6))
    for ax, axis in ((axes[0], "eta"), (axes[1], "gamma")):
        for scheme, style in (("explicit", "o-"), ("stable", "s-")):
            sel = [r for r in rows if r[0] == axis and r[3] == scheme]
            x = [r[1] if axis == "eta" else r[2] for r in sel]
            ax.loglog(x, [r[4] for r in sel], style, label=f"{scheme}: largest stable dt")
            ax.loglog(x, [r[5] for r in sel], style[0] + "--", mfc="none", label=f"{scheme}: advisor's limit")
        ax.set_xlabel(r"$\eta$ [Pa s]" if axis == "eta" else r"$\gamma_s$ [N/m]")
        ax.set_ylabel(r"$\Delta t$ [s]")
        ax.set_title("γ_s = 0.072 N/m" if axis == "eta" else "η = 0.01 Pa s", fontsize="small")
    axes[0].legend(fontsize="x-small")
    for ax, rows_, xlabel, title in (
        (axes[2], drag, r"$\eta$ [Pa s]", "fix stokes/flow explicit"),
        (axes[3], bonds, r"bond $E$ [Pa]", "fix bond/bpm"),
    ):
        ax.loglog([r[0] for r in rows_], [r[1] for r in rows_], "o-", label="largest stable dt")
        ax.loglog([r[0] for r in rows_], [r[2] for r in rows_], "o--", mfc="none", label="advisor's limit")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(r"$\Delta t$ [s]")
        ax.set_title(title, fontsize="small")
        ax.legend(fontsize="x-small")
    fig.suptitle("wet cluster (64 spheres, d = 1 mm, δ0 = 4e-7 m): stability against Δt", fontsize="small")
    fig.tight_layout()
    out = ROOT / "docs" / "figures" / "stability_map.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"figure: {out}")


if __name__ == "__main__":
    main()
