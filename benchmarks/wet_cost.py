"""Cost of the wet models on a deck where wet and dry interact through the same pairs.

A dense ball of touching spheres (d = 1 mm; a force-biased packing cut to a
sphere, positions shrunk by 1 % so that neighbours overlap) hits a plane
(benchmarks/decks/wet_ball.in).  Wet: richefeu/capillary/viscous with a
bridge volume so small that d_rupt = 1e-3 d, i.e. the bridges are the
contacts; LIGGGHTS' own easo/capillary/viscous on the same particles in the
same script.  Each case runs ``--repeat`` times round-robin; the best loop
time (and pair time) is reported as a ratio to plain Hertz + history.

Loop times on a shared virtual machine move by 10-25 % between runs of the
same deck.  ``--instructions`` adds a measure that does not: the
instructions executed per step (valgrind's cachegrind, Debian package
``valgrind``; the difference of a run of ``S0 + S`` and one of ``S0``
steps, so that start-up and set-up cancel), as a ratio to plain Hertz.  It
counts work, not memory stalls: the two columns together say what a
ratio is made of.

    .venv/bin/python benchmarks/wet_cost.py [--n 5730] [--steps 3000] [--repeat 3] [--np 1 | --np 1,2]
        [--instructions 200]
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
from agglo import bpm
from agglo.generator import write_data
from agglo.liggghts import run_deck
from agglo.paths import launcher

DECK = Path(__file__).resolve().parent / "decks" / "wet_ball.in"
CASES = {
    "plain hertz + history (baseline)": {"model": 0, "lubrication": "explicit"},
    "richefeu/capillary/viscous, lubrication explicit": {"model": 1, "lubrication": "explicit"},
    "richefeu/capillary/viscous, lubrication stable": {"model": 1, "lubrication": "stable"},
    "easo/capillary/viscous (LIGGGHTS)": {"model": 2, "lubrication": "explicit"},
}


def make_ball(n: int, path: Path, seed: int = 5) -> int:
    """A ball of about ``n`` spheres of d = 1 mm at packing density 0.62, shrunk by 1 %."""
    r = 0.5e-3
    radius = r * (n / 0.62) ** (1 / 3)
    c = bpm.Container(radius)
    p = bpm.cut_packing(c, 0.62, r, r, 1.0, seed=seed)
    x = p.x * 0.99
    lo, hi = x.min(axis=0) - 3e-3, x.max(axis=0) + 3e-3
    lo[2] -= 2e-3
    parts = pd.DataFrame({"x": x[:, 0], "y": x[:, 1], "z": x[:, 2], "d": 2 * p.r})
    write_data(path, parts, (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]), 2600.0)
    return len(parts)


def counts(output: str) -> tuple[float, float]:
    """Contacts and bridges (sums over atoms: twice the pairs) at the last thermo line."""
    rows = re.findall(r"^\s*\d+\s+\d+\s+(\S+)\s+(\S+)\s*$", output, re.M)
    return float(rows[-1][0]), float(rows[-1][1])


def times(output: str) -> tuple[float, float]:
    """Loop time and pair time [s] of the last run."""
    loop = float(re.findall(r"Loop time of ([0-9.eE+-]+) on", output)[-1])
    pair = float(re.findall(r"Pair  time \(%\) = ([0-9.eE+-]+)", output)[-1])
    return loop, pair


def instructions(data: Path, case: dict[str, object], steps: int, start: int = 100) -> float:
    """Instructions per step of ``case`` (cachegrind): runs of ``start + steps`` and ``start``
    steps, difference over ``steps``."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        raise SystemExit("--instructions needs valgrind (Debian package valgrind)")

    def count(n: int) -> int:
        args = [valgrind, "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=/dev/null"]
        args += [str(launcher()), "-in", str(DECK), "-log", "none", "-screen", "none"]
        for key, value in {"data": data, "nsteps": n, **case}.items():
            args += ["-var", key, str(value)]
        done = subprocess.run(args, capture_output=True, text=True, check=True, cwd=data.parent)
        return int(re.findall(r"I\s+refs:\s+([0-9,]+)", done.stderr)[-1].replace(",", ""))

    return (count(start + steps) - count(start)) / steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=5730)
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument(
        "--np", default="1", dest="nprocs", help="MPI ranks, or a list (1,2): one table each and the speed-up"
    )
    parser.add_argument(
        "--instructions",
        type=int,
        default=0,
        metavar="S",
        help="also count the instructions per step over S steps (valgrind; serial)",
    )
    args = parser.parse_args()
    ranks = [int(x) for x in str(args.nprocs).split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "ball.data"
        n = make_ball(args.n, data)
        loops: dict[int, dict[str, float]] = {}
        for nprocs in ranks:
            best = {k: (np.inf, np.inf) for k in CASES}
            pairs: dict[str, tuple[float, float]] = {}
            for rep in range(args.repeat):
                for name, case in CASES.items():
                    out = run_deck(
                        DECK,
                        Path(tmp) / f"{nprocs}_{rep}",
                        {"data": data, "nsteps": args.steps, **case},
                        nprocs=nprocs,
                        timeout=1800,
                    )
                    loop, pair = times(out.output)
                    pairs[name] = counts(out.output)
                    best[name] = (min(best[name][0], loop), min(best[name][1], pair))
            loops[nprocs] = {name: loop for name, (loop, _) in best.items()}
            base_loop, base_pair = best[next(iter(CASES))]
            print(f"{n} spheres, {args.steps} steps, {nprocs} rank(s), best of {args.repeat}")
            print("| case | loop time [s] | ratio | pair time [s] | pair ratio | contacts | bridges |")
            print("|---|---|---|---|---|---|---|")
            for name, (loop, pair) in best.items():
                nc, nb = pairs[name]
                print(
                    f"| {name} | {loop:.3f} | {loop / base_loop:.2f} | {pair:.3f} | {pair / base_pair:.2f} "
                    f"| {nc / 2:.0f} | {nb / 2:.0f} |"
                )
            print()
        if args.instructions > 0:
            per_step = {name: instructions(data, case, args.instructions) for name, case in CASES.items()}
            base = per_step[next(iter(CASES))]
            print(f"{n} spheres, instructions per step over {args.instructions} steps (cachegrind, serial)\n")
            print("| case | instructions per step | ratio |")
            print("|---|---|---|")
            for name, value in per_step.items():
                print(f"| {name} | {value:.4g} | {value / base:.3f} |")
            print()
        if len(ranks) > 1:
            first = ranks[0]
            print(f"Speed-up against {first} rank(s) (loop time of {first} / loop time of k ranks):\n")
            print("| case | " + " | ".join(f"{k} ranks" for k in ranks[1:]) + " |")
            print("|---|" + "---|" * (len(ranks) - 1))
            for name in CASES:
                cells = [f"{loops[first][name] / loops[k][name]:.2f}" for k in ranks[1:]]
                print(f"| {name} | " + " | ".join(cells) + " |")
            print()


if __name__ == "__main__":
    main()
