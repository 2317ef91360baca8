"""Largest stable time step of the wet model against viscosity and surface tension.

The wet cluster of ``tests/decks/wet_cluster.in`` (64 bridged spheres,
d = 1 mm, expanding and shearing, a dry sphere hitting it at 2 m/s, Hertz
E = 1e7 Pa, delta0 = 4e-7 m) runs for 6e-4 s at a time step found by
bisection in log(dt) (10 halvings between 1e-9 s and 3e-5 s) for each
viscosity (gamma_s = 0.072 N/m) and each surface tension (eta = 0.01 Pa s),
with `lubrication explicit` and `stable`.  A run is unstable when it fails,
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

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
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
    fig.suptitle("wet cluster (64 spheres, d = 1 mm, δ0 = 4e-7 m): stability against Δt", fontsize="small")
    fig.tight_layout()
    out = ROOT / "docs" / "figures" / "stability_map.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"figure: {out}")


if __name__ == "__main__":
    main()
