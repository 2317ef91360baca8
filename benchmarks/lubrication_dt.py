"""Run time against error for the lubrication integrators.

Two spheres (d = 1 mm) approach head-on under lubrication alone; the closing
speed from the positions is compared with the exact solution
``v(gap) = v0 - (c'/m*) ln((gap0 + delta0)/(gap + delta0))`` over the whole
approach, for time steps from 1/100 to 30 times the explicit stability limit
``2 m*/c``; `stable` from the release and from the bridge's first pass that
updates history (step 1; the run's setup pass leaves the new bridge alone).
Prints a markdown table (max error relative to the start speed, loop time).

    .venv/bin/python benchmarks/lubrication_dt.py
"""

from __future__ import annotations

import math
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from agglo import capillary as cap
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS, TWO_PARTICLE_DEFAULTS

D, ETA, DELTA0, RHO = 1.0e-3, 1.0, 1.0e-8, 2600.0
MEFF = RHO * math.pi / 6 * D**3 / 2
LIMIT = cap.explicit_lubrication_dt_limit(MEFF, D / 2, D / 2, ETA, DELTA0)
GAP0 = 1.0e4 * DELTA0
CPRIME_M = 1.5 * math.pi * (D / 2) ** 2 * ETA / MEFF
VREL = 2 * CPRIME_M * math.log(GAP0 / DELTA0)


def error_and_time(scheme: str, factor: float, work: Path) -> tuple[float, float, float, int]:
    dt = factor * LIMIT
    nsteps = int(1.05 * GAP0 / (0.5 * VREL * dt)) + 2
    variables = {
        **TWO_PARTICLE_DEFAULTS,
        "gamma": 0.0,
        "eta": ETA,
        "delta0": DELTA0,
        "lubrication": scheme,
        "vb": cap.bridge_volume_from_rupture(1.2 * GAP0, 0.0),
        "gap": GAP0,
        "v1": VREL / 2,
        "v2": -VREL / 2,
        "dt": dt,
        "nsteps": nsteps,
        "every": 1,
    }
    result = run_deck(DECKS / "two_particles.in", work, variables, timeout=600, check=False)
    loop = float(re.findall(r"Loop time of ([0-9.eE+-]+)", result.output)[-1])
    table = read_dump(work / "dump.txt")
    wide = table.pivot(index="step", columns="id", values="x")
    gap = (wide[2] - wide[1] - D).to_numpy()
    v = (gap[:-1] - gap[1:]) / dt
    ok = (gap[:-1] > 0) & (gap[1:] > 0) & np.isfinite(v)
    if ok.sum() < 3:
        return float("nan"), float("nan"), loop, nsteps
    gap_n, v = gap[:-1][ok], v[ok]
    if scheme == "stable":
        # v_{n+1/2} against the law at gap_n, from the release (gap0, VREL) and from the
        # bridge's first pass that updates history (step 1: the setup pass does not)
        release = cap.lubrication_approach_velocity(gap_n, VREL, GAP0, D / 2, D / 2, ETA, DELTA0, MEFF)
        first = cap.lubrication_approach_velocity(gap_n[1:], v[0], gap_n[1], D / 2, D / 2, ETA, DELTA0, MEFF)
        err_release = float(np.max(np.abs(v - release)) / VREL)
        err_first = float(np.max(np.abs(v[1:] - first)) / VREL)
    else:
        # explicit: against the law at the displacement's mean gap
        at = 0.5 * (gap_n + (gap_n - v * dt))
        release = cap.lubrication_approach_velocity(at, VREL, GAP0, D / 2, D / 2, ETA, DELTA0, MEFF)
        err_release = err_first = float(np.max(np.abs(v - release)) / VREL)
    if not np.all(np.isfinite(table["vx"])) or np.max(np.abs(table["vx"])) > 10 * VREL:
        err_release = err_first = float("inf")
    return err_release, err_first, loop, nsteps


def main() -> None:
    print(f"explicit limit 2m*/c = {LIMIT:.3e} s; approach from {GAP0 / DELTA0:.0f} delta0 at {VREL:.1f} m/s")
    print(
        "| dt / limit | steps | explicit: max rel. error | stable: from release | stable: from the bridge's"
        " first stored pass | stable/explicit loop time |"
    )
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for factor in (0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0):
            e_exp, _, t_exp, n = error_and_time("explicit", factor, Path(tmp) / f"e{factor}")
            e_rel, e_first, t_st, _ = error_and_time("stable", factor, Path(tmp) / f"s{factor}")
            fmt = lambda e: "diverges" if not math.isfinite(e) else f"{e:.2e}"
            ratio = t_st / t_exp if t_exp > 0 else float("nan")
            print(f"| {factor:g} | {n} | {fmt(e_exp)} | {fmt(e_rel)} | {fmt(e_first)} | {ratio:.2f} |")


if __name__ == "__main__":
    main()
