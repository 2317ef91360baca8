"""Cost of fix bond/bpm per bonded pair against the plain contact per contact, in one process.

A cubic block of n^3 touching spheres (benchmarks/decks/bond_block.in): plain
Hertz + history (every lattice neighbour in contact: 3 n^2 (n-1) contacts)
against the same with a bond on every one of those pairs.  The extra loop
time per bond and step is compared with the pair style's time per contact
and step (LIGGGHTS' Pair timer of the plain run).

    .venv/bin/python benchmarks/bond_cost.py [--n 14] [--steps 2000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

from agglo.liggghts import run_deck

DECK = Path(__file__).resolve().parent / "decks" / "bond_block.in"


def timers(output: str) -> tuple[float, float]:
    """(loop, pair) times [s] of the last run."""
    loop = float(re.findall(r"Loop time of ([0-9.eE+-]+) on", output)[-1])
    pair = float(re.findall(r"Pair  time \(%\) = ([0-9.eE+-]+)", output)[-1])
    return loop, pair


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=14)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    n = args.n
    idx = {}
    k = 0
    # LIGGGHTS creates lattice atoms x fastest, then y, then z
    for z in range(n):
        for y in range(n):
            for x in range(n):
                k += 1
                idx[(x, y, z)] = k
    lines = []
    for (x, y, z), i in idx.items():
        for dx, dy, dz in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
            j = idx.get((x + dx, y + dy, z + dz))
            if j:
                lines.append(f"{i} {j} 0.00025 1")
    best = {0: (float("inf"), 0.0), 1: (float("inf"), 0.0)}
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "bonds.txt").write_text("\n".join(lines) + "\n")
        for _ in range(args.repeat):
            for bonded in (0, 1):
                out = run_deck(
                    DECK, tmp, {"n": n, "nsteps": args.steps, "bonded": bonded}, timeout=1800
                ).output
                t = timers(out)
                if t[0] < best[bonded][0]:
                    best[bonded] = t
    nb = len(lines)
    plain, pair = best[0]
    bonded = best[1][0]
    per_bond = (bonded - plain) / (nb * args.steps)
    per_contact = pair / (nb * args.steps)
    print(
        f"{n ** 3} spheres, {nb} touching neighbour pairs (= bonds), {args.steps} steps, best of {args.repeat}"
    )
    print("| case | loop time [s] | ratio |")
    print("|---|---|---|")
    print(f"| plain hertz + history | {plain:.3f} | 1.00 |")
    print(f"| + bond/bpm on every contact | {bonded:.3f} | {bonded / plain:.2f} |")
    print(
        f"\nper bond and step: {per_bond * 1e9:.0f} ns; plain contact per contact and step (Pair timer): "
        f"{per_contact * 1e9:.0f} ns; ratio {per_bond / per_contact:.2f}"
    )


if __name__ == "__main__":
    main()
