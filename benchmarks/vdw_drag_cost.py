"""Cost of the seed-000 models against the plain Hertz contact, in one process.

Runs one block of spheres (benchmarks/decks/vdw_block.in): plain Hertz,
the hamaker model with A = 0 for every pair of types (inactive: must cost
nothing), the hamaker model active, and plain Hertz with fix stokes/flow
(explicit drag in post_force, and the exact integrator in place of
nve/sphere).  Prints each case's best loop time as a ratio to plain Hertz.

    .venv/bin/python benchmarks/vdw_drag_cost.py [--n 16] [--steps 3000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

from agglo.liggghts import run_deck

DECK = Path(__file__).resolve().parent / "decks" / "vdw_block.in"

CASES = {
    "plain hertz (baseline)": {"cohesion": 0, "A": 0.0, "drag": 0},
    "hamaker, A = 0 for all type pairs": {"cohesion": 1, "A": 0.0, "drag": 0},
    "hamaker, A = 1e-20 J": {"cohesion": 1, "A": 1e-20, "drag": 0},
    "plain + stokes/flow explicit": {"cohesion": 0, "A": 0.0, "drag": 1},
    "plain + stokes/flow exact (no nve/sphere)": {"cohesion": 0, "A": 0.0, "drag": 2},
    "hamaker + stokes/flow exact (the seed-000 scene)": {"cohesion": 1, "A": 1e-20, "drag": 2},
}


def loop_time(output: str) -> float:
    """Loop time [s] of the last run in a LIGGGHTS output."""
    times = re.findall(r"Loop time of ([0-9.eE+-]+) on", output)
    if not times:
        raise RuntimeError("no loop time in output:\n" + output[-2000:])
    return float(times[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=16, help="spheres per edge (n^3 in all)")
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--repeat", type=int, default=3, help="runs per case; the minimum counts")
    parser.add_argument(
        "--spacing",
        type=float,
        default=2.02e-6,
        help="lattice constant [m]: 2.02e-6 gaps of 0.02 a (default), 1.998e-6 every neighbour in contact",
    )
    args = parser.parse_args()
    results: dict[str, float] = {name: float("inf") for name in CASES}
    with tempfile.TemporaryDirectory() as tmp:
        # round robin, so that drifts of the machine hit every case alike
        for k in range(args.repeat):
            for name, variables in CASES.items():
                out = run_deck(
                    DECK,
                    Path(tmp) / f"r{k}",
                    {**variables, "n": args.n, "nsteps": args.steps, "spacing": args.spacing},
                    timeout=1800,
                ).output
                results[name] = min(results[name], loop_time(out))
    base = results["plain hertz (baseline)"]
    print(f"{args.n ** 3} spheres, spacing {args.spacing:g} m, {args.steps} steps, best of {args.repeat}")
    print("| case | loop time [s] | ratio to plain |")
    print("|---|---|---|")
    for name, value in results.items():
        print(f"| {name} | {value:.3f} | {value / base:.2f} |")
    scene = results["hamaker + stokes/flow exact (the seed-000 scene)"] / results["hamaker, A = 1e-20 J"]
    print(f"\ndrag (exact) in a vdW step: {scene:.3f} x the step with nve/sphere and no drag")


if __name__ == "__main__":
    main()
