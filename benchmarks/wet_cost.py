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

With ``--np 1,2`` every case runs at each rank count back to back within a
repeat, and the speed-up is given as the ratio of the best times and as the
median (and range) of the ratios of the runs made back to back.  ``--work
S`` measures what the code gives a second rank independently of the
machine's load: per rank, the instructions per step outside MPI calls (a
rank that waits polls inside them) and the misses of a simulated last-level
cache of 2 MiB per process (callgrind, the same difference of two runs),
for every rank count of ``--np``.

    .venv/bin/python benchmarks/wet_cost.py [--n 5730] [--steps 3000] [--repeat 3] [--np 1 | --np 1,2]
        [--instructions 200] [--work 100]
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from agglo.generators import bpm
from agglo.io import write_data
from agglo.liggghts import mpirun_prefix, run_deck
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


def deck_command(data: Path, case: dict[str, object], nsteps: int) -> list[str]:
    """The launcher on the ball deck for ``case`` and ``nsteps``, quiet (for the valgrind runs)."""
    args = [str(launcher()), "-in", str(DECK), "-log", "none", "-screen", "none"]
    for key, value in {"data": data, "nsteps": nsteps, **case}.items():
        args += ["-var", key, str(value)]
    return args


def instructions(data: Path, case: dict[str, object], steps: int, start: int = 100) -> float:
    """Instructions per step of ``case`` (cachegrind): runs of ``start + steps`` and ``start``
    steps, difference over ``steps``."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        raise SystemExit("--instructions needs valgrind (Debian package valgrind)")

    def count(n: int) -> int:
        args = [valgrind, "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=/dev/null"]
        done = subprocess.run(
            args + deck_command(data, case, n), capture_output=True, text=True, check=True, cwd=data.parent
        )
        return int(re.findall(r"I\s+refs:\s+([0-9,]+)", done.stderr)[-1].replace(",", ""))

    return (count(start + steps) - count(start)) / steps


# the private L2 of this machine's cores (lscpu: 2 MiB per core) as the
# simulated last-level cache of each process
LL_CACHE = "--LL=2097152,16,64"
PROFILE_EVENTS = "Ir,ILmr,DLmr,DLmw"


def mpi_excluded(annotated: str) -> tuple[int, int]:
    """Instructions and last-level misses of one process outside MPI.

    Parameters
    ----------
    annotated : str
        ``callgrind_annotate --inclusive=yes --show=Ir,ILmr,DLmr,DLmw`` of one
        process.

    Returns
    -------
    tuple of int
        Instructions and last-level cache misses (instruction, data read,
        data write) of the whole run less the inclusive cost of the MPI
        calls (``PMPI_*``): the waiting of a rank that polls inside an MPI
        call is not work.
    """

    def events(line: str) -> list[int]:
        # "706,656,049 (100.0%)   584 ( 1.88%)   .   0   name": per event a
        # count, its share in parentheses unless it is 0, or "." for none
        tokens, values, k = line.split(), [], 0
        while len(values) < 4 and k < len(tokens):
            tok = tokens[k]
            k += 1
            if tok == ".":
                values.append(0)
            elif re.fullmatch(r"[0-9,]+", tok):
                values.append(int(tok.replace(",", "")))
                if k < len(tokens) and tokens[k].startswith("("):
                    while not tokens[k].endswith("%)"):
                        k += 1
                    k += 1
            else:
                break
        if len(values) != 4:
            raise ValueError(f"not a callgrind_annotate row of 4 events: {line!r}")
        return values

    total: list[int] | None = None
    mpi = [0, 0, 0, 0]
    for line in annotated.splitlines():
        if "PROGRAM TOTALS" in line:
            total = events(line)
        elif re.search(r":PMPI_\w+ ", line):
            mpi = [a + b for a, b in zip(mpi, events(line))]
    if total is None:
        raise ValueError("callgrind_annotate output without PROGRAM TOTALS")
    work = [a - b for a, b in zip(total, mpi)]
    return work[0], sum(work[1:])


def callgrind_rank_work(
    command: Callable[[int], Sequence[str]], nprocs: int, steps: int, start: int, workdir: Path
) -> list[tuple[float, float]]:
    """Work per step of each rank of a LIGGGHTS command (callgrind, MPI calls excluded).

    Parameters
    ----------
    command : callable
        The launcher's command line for a run of the given number of steps
        (without ``mpirun`` and valgrind); it runs in a temporary folder.
    nprocs : int
        MPI ranks.
    steps, start : int
        Runs of ``start + steps`` and ``start`` steps; their difference over
        ``steps`` cancels start-up and set-up.
    workdir : pathlib.Path
        Where the temporary folders of the runs go.

    Returns
    -------
    list of tuple of float
        Per rank, heaviest first: instructions and simulated last-level
        cache misses (a 2 MiB cache per process) per step.
    """
    valgrind, annotate = shutil.which("valgrind"), shutil.which("callgrind_annotate")
    if valgrind is None or annotate is None:
        raise SystemExit("--work needs valgrind and callgrind_annotate (Debian package valgrind)")

    def count(n: int) -> list[tuple[int, int]]:
        with tempfile.TemporaryDirectory(dir=workdir) as out:
            args = mpirun_prefix(nprocs) + [valgrind, "--tool=callgrind", "--cache-sim=yes", LL_CACHE]
            args += [f"--callgrind-out-file={out}/cg.%p", *command(n)]
            subprocess.run(args, capture_output=True, text=True, check=True, cwd=out)
            found = []
            for f in sorted(Path(out).glob("cg.*")):
                shown = subprocess.run(
                    [annotate, "--inclusive=yes", "--threshold=100", f"--show={PROFILE_EVENTS}", str(f)],
                    capture_output=True,
                    text=True,
                    check=True,
                ).stdout
                found.append(mpi_excluded(shown))
        if len(found) != nprocs:
            raise RuntimeError(f"{len(found)} callgrind outputs for {nprocs} ranks")
        return sorted(found, reverse=True)

    long, short = count(start + steps), count(start)
    return [((a[0] - b[0]) / steps, (a[1] - b[1]) / steps) for a, b in zip(long, short)]


def rank_work(
    data: Path, case: dict[str, object], nprocs: int, steps: int, start: int = 20
) -> list[tuple[float, float]]:
    """Work per step of each rank of ``case`` on ``nprocs`` ranks (:func:`callgrind_rank_work` on the ball deck).

    Parameters
    ----------
    data : pathlib.Path
        The ball's data file.
    case : dict
        Deck variables of the case.
    nprocs : int
        MPI ranks.
    steps, start : int
        Runs of ``start + steps`` and ``start`` steps.

    Returns
    -------
    list of tuple of float
        Per rank, heaviest first: instructions and last-level misses per step.
    """
    return callgrind_rank_work(lambda n: deck_command(data, case, n), nprocs, steps, start, data.parent)


def work_table(
    work: dict[tuple[int, str], list[tuple[float, float]]], ranks: list[int], cases: list[str]
) -> str:
    """Markdown table of the per-rank work and what it allows as a speed-up.

    Parameters
    ----------
    work : dict
        Per (ranks, case): per rank, heaviest first, instructions and
        last-level misses per step (:func:`rank_work`).
    ranks, cases : list
        Rank counts (the first is the reference) and case names.

    Returns
    -------
    str
        Per case and rank count: instructions per step of the heaviest rank,
        the work speed-up (reference instructions over the heaviest rank's),
        the balance (heaviest over mean), and the misses of all ranks and of
        the heaviest one as ratios to the reference's.
    """
    first = ranks[0]
    lines = [
        "| case | ranks | instructions per step, heaviest rank | work speed-up | heaviest / mean "
        "| misses per step, all ranks | misses: all ranks / reference | misses: heaviest rank / reference |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name in cases:
        ref_ir = sum(ir for ir, _ in work[first, name])
        ref_miss = sum(m for _, m in work[first, name])
        for k in ranks:
            per = work[k, name]
            ir_max = max(ir for ir, _ in per)
            ir_mean = sum(ir for ir, _ in per) / len(per)
            misses = sum(m for _, m in per)
            lines.append(
                f"| {name} | {k} | {ir_max:.4g} | {ref_ir / ir_max:.2f} | {ir_max / ir_mean:.3f} "
                f"| {misses:.4g} | {misses / ref_miss:.2f} | {max(m for _, m in per) / ref_miss:.2f} |"
            )
    return "\n".join(lines) + "\n"


def speedup_table(loop_t: dict[tuple[int, str], list[float]], ranks: list[int], cases: list[str]) -> str:
    """Markdown table of the speed-ups against ``ranks[0]``.

    Parameters
    ----------
    loop_t : dict
        Loop times [s] per (ranks, case), in the order of the repeats; the
        runs of one repeat were made back to back.
    ranks, cases : list
        Rank counts (the first is the reference) and case names.

    Returns
    -------
    str
        Per case and rank count: the ratio of the best loop times, and the
        median and range of the ratios of the runs made back to back.
    """
    first = ranks[0]
    lines = [
        f"Speed-up against {first} rank(s): loop time of {first} / loop time of k ranks; "
        "best: of the best times; back to back: median (min-max) of the repeats' ratios\n"
    ]
    lines.append("| case | " + " | ".join(f"{k} ranks: best | back to back" for k in ranks[1:]) + " |")
    lines.append("|---|" + "---|---|" * (len(ranks) - 1))
    for name in cases:
        cells = []
        for k in ranks[1:]:
            ratios = np.array(loop_t[first, name]) / np.array(loop_t[k, name])
            best = min(loop_t[first, name]) / min(loop_t[k, name])
            cells.append(f"{best:.2f} | {np.median(ratios):.2f} ({ratios.min():.2f}-{ratios.max():.2f})")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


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
    parser.add_argument(
        "--work",
        type=int,
        default=0,
        metavar="S",
        help="per-rank work over S steps at every --np (callgrind, MPI calls excluded); --repeat 0 skips the timing",
    )
    args = parser.parse_args()
    ranks = [int(x) for x in str(args.nprocs).split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "ball.data"
        n = make_ball(args.n, data)
        # every case runs at every rank count back to back, round-robin over
        # the repeats: a speed-up is then a ratio of runs minutes apart at
        # most, not of two blocks that met the machine at different speeds
        loop_t: dict[tuple[int, str], list[float]] = {(k, name): [] for k in ranks for name in CASES}
        pair_t: dict[tuple[int, str], list[float]] = {(k, name): [] for k in ranks for name in CASES}
        pairs: dict[str, tuple[float, float]] = {}
        for rep in range(args.repeat):
            for name, case in CASES.items():
                for nprocs in ranks:
                    out = run_deck(
                        DECK,
                        Path(tmp) / f"{nprocs}_{rep}",
                        {"data": data, "nsteps": args.steps, **case},
                        nprocs=nprocs,
                        timeout=1800,
                    )
                    loop, pair = times(out.output)
                    pairs[name] = counts(out.output)
                    loop_t[nprocs, name].append(loop)
                    pair_t[nprocs, name].append(pair)
        base = next(iter(CASES))
        for nprocs in ranks if args.repeat > 0 else []:
            base_loop, base_pair = min(loop_t[nprocs, base]), min(pair_t[nprocs, base])
            print(f"{n} spheres, {args.steps} steps, {nprocs} rank(s), best of {args.repeat}")
            print("| case | loop time [s] | ratio | pair time [s] | pair ratio | contacts | bridges |")
            print("|---|---|---|---|---|---|---|")
            for name in CASES:
                loop, pair = min(loop_t[nprocs, name]), min(pair_t[nprocs, name])
                nc, nb = pairs[name]
                print(
                    f"| {name} | {loop:.3f} | {loop / base_loop:.2f} | {pair:.3f} | {pair / base_pair:.2f} "
                    f"| {nc / 2:.0f} | {nb / 2:.0f} |"
                )
            print()
        if args.instructions > 0:
            per_step = {name: instructions(data, case, args.instructions) for name, case in CASES.items()}
            base_instr = per_step[next(iter(CASES))]
            print(f"{n} spheres, instructions per step over {args.instructions} steps (cachegrind, serial)\n")
            print("| case | instructions per step | ratio |")
            print("|---|---|---|")
            for name, value in per_step.items():
                print(f"| {name} | {value:.4g} | {value / base_instr:.3f} |")
            print()
        if len(ranks) > 1 and args.repeat > 0:
            print(speedup_table(loop_t, ranks, list(CASES)))
        if args.work > 0:
            work = {
                (k, name): rank_work(data, case, k, args.work) for name, case in CASES.items() for k in ranks
            }
            print(
                f"{n} spheres, work per step over {args.work} steps (callgrind, MPI calls excluded; "
                "misses of a simulated 2 MiB last-level cache per process)\n"
            )
            print(work_table(work, ranks, list(CASES)))


if __name__ == "__main__":
    main()
