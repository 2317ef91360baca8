"""Cost of richefeu/capillary/viscous against the plain Hertz contact.

Runs one block of spheres (benchmarks/decks/cost_block.in) with the plain
contact and with the model in several settings, in this one process, and
prints each run's loop time as a ratio to the plain contact.  The dry run
checks that dry pairs cost nothing; gamma_s = 0 / eta = 0 check that unused
terms are skipped.

    .venv/bin/python benchmarks/cost.py [--n 14] [--steps 2000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

from agglo.liggghts import run_deck

DECK = Path(__file__).resolve().parent / "decks" / "cost_block.in"

CASES = {
    "plain hertz (baseline)": {"cohesion": 0, "wet": 0, "gamma": 0.0, "eta": 0.0, "lubrication": "explicit"},
    "model, all dry": {"cohesion": 1, "wet": 0, "gamma": 0.072, "eta": 0.01, "lubrication": "explicit"},
    "model, wet, gamma only": {
        "cohesion": 1,
        "wet": 1,
        "gamma": 0.072,
        "eta": 0.0,
        "lubrication": "explicit",
    },
    "model, wet, eta only": {"cohesion": 1, "wet": 1, "gamma": 0.0, "eta": 0.01, "lubrication": "explicit"},
    "model, wet, both, explicit": {
        "cohesion": 1,
        "wet": 1,
        "gamma": 0.072,
        "eta": 0.01,
        "lubrication": "explicit",
    },
    "model, wet, both, stable": {
        "cohesion": 1,
        "wet": 1,
        "gamma": 0.072,
        "eta": 0.01,
        "lubrication": "stable",
    },
}


def loop_time(output: str) -> float:
    """Loop time [s] of the last run in a LIGGGHTS output."""
    times = re.findall(r"Loop time of ([0-9.eE+-]+) on", output)
    if not times:
        raise RuntimeError("no loop time in output:\n" + output[-2000:])
    return float(times[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=14, help="spheres per edge (n^3 in all)")
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=3, help="runs per case; the minimum counts")
    args = parser.parse_args()
    results: dict[str, float] = {name: float("inf") for name in CASES}
    with tempfile.TemporaryDirectory() as tmp:
        # round robin, so that drifts of the machine hit every case alike
        for k in range(args.repeat):
            for name, variables in CASES.items():
                out = run_deck(
                    DECK, Path(tmp) / f"r{k}", {**variables, "n": args.n, "nsteps": args.steps}, timeout=1800
                ).output
                results[name] = min(results[name], loop_time(out))
    base = results["plain hertz (baseline)"]
    print(f"{args.n ** 3} spheres, {args.steps} steps, best of {args.repeat}")
    print("| case | loop time [s] | ratio to plain |")
    print("|---|---|---|")
    for name, value in results.items():
        print(f"| {name} | {value:.3f} | {value / base:.2f} |")


if __name__ == "__main__":
    main()
