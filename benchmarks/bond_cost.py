"""Cost of fix bond/bpm per bonded pair against the plain contact per contact, in one process.

A cubic block of n^3 touching spheres (benchmarks/decks/bond_block.in): plain
Hertz + history (every lattice neighbour in contact: 3 n^2 (n-1) contacts)
against the same with a bond on every one of those pairs.  The extra loop
time per bond and step is compared with the pair style's time per contact
and step (LIGGGHTS' Pair timer of the plain run).

With ``--agglomerate PREFIX`` (``agglo make bonded-agglomerate PREFIX``: PREFIX.data,
PREFIX_bonds.txt) the same is measured on that agglomerate at rest
(benchmarks/decks/bond_agglomerate.in, atoms sorted in space as LIGGGHTS does by
default), with fix bond/bpm's own timer (its time in the bond forces per bond
and step, which a run without bonds cannot give there: unbonded, the
overlapping spheres fly apart and the contacts' work changes); the block's
timer beside it is the baseline.

    .venv/bin/python benchmarks/bond_cost.py [--n 14] [--steps 2000] [--repeat 3] [--agglomerate PREFIX]
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

from agglo.liggghts import run_deck

DECK = Path(__file__).resolve().parent / "decks" / "bond_block.in"
AGGLOMERATE_DECK = Path(__file__).resolve().parent / "decks" / "bond_agglomerate.in"


def timers(output: str) -> tuple[float, float, float]:
    """(loop, pair) times [s] of the last run, and fix bond/bpm's own time per bond and step [ns] (NaN if none)."""
    loop = float(re.findall(r"Loop time of ([0-9.eE+-]+) on", output)[-1])
    pair = float(re.findall(r"Pair  time \(%\) = ([0-9.eE+-]+)", output)[-1])
    own = re.findall(r"([0-9.eE+-]+) ns per bond and step", output)
    return loop, pair, float(own[-1]) if own else float("nan")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=14)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument(
        "--launcher", type=Path, help="another build's liggghts-agglo (a before/after comparison)"
    )
    parser.add_argument(
        "--agglomerate", type=Path, help="prefix of a bonded agglomerate (PREFIX.data, PREFIX_bonds.txt)"
    )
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
    best = {0: (float("inf"), 0.0, float("nan")), 1: (float("inf"), 0.0, float("nan"))}
    own_agg = float("inf")
    agg_loop = {0: float("inf"), 1: float("inf")}
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "bonds.txt").write_text("\n".join(lines) + "\n")
        for _ in range(args.repeat):
            for bonded in (0, 1):
                out = run_deck(
                    DECK,
                    tmp,
                    {"n": n, "nsteps": args.steps, "bonded": bonded},
                    timeout=1800,
                    executable=args.launcher,
                ).output
                t = timers(out)
                if t[0] < best[bonded][0]:
                    best[bonded] = t
            if args.agglomerate:
                variables = {
                    "data": f"{args.agglomerate}.data",
                    "bonds": f"{args.agglomerate}_bonds.txt",
                    "nsteps": args.steps // 4,
                    "sort": 1000,
                    "cutoff": 1.2e-3,
                    "dt": 1e-7,
                }
                for bonded in (0, 1):
                    out = run_deck(AGGLOMERATE_DECK, Path(tmp) / "agg", {**variables, "bonded": bonded}, timeout=1800,
                                   executable=args.launcher).output  # fmt: skip
                    agg_loop[bonded] = min(agg_loop[bonded], timers(out)[0])
                    if bonded:
                        own_agg = min(own_agg, timers(out)[2])
    nb = len(lines)
    plain, pair, _ = best[0]
    bonded, _, own_block = best[1]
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
        f"{per_contact * 1e9:.0f} ns; ratio {per_bond / per_contact:.2f}; fix bond/bpm's own timer: {own_block:.0f} ns"
    )
    if args.agglomerate:
        nagg = sum(1 for line in Path(f"{args.agglomerate}_bonds.txt").read_text().splitlines()
                   if line.strip() and not line.startswith("#"))  # fmt: skip
        diff = (agg_loop[1] - agg_loop[0]) / (nagg * (args.steps // 4)) * 1e9
        print(
            f"agglomerate {args.agglomerate} ({nagg} bonds, {args.steps // 4} steps, best of {args.repeat}): "
            f"fix bond/bpm's own timer {own_agg:.0f} ns per bond and step, {own_agg / own_block:.2f} x the block's; "
            f"loop time with bonds less without, per bond and step, {diff:.0f} ns (includes the contacts that the "
            "unbonded spheres lose)"
        )


if __name__ == "__main__":
    main()
