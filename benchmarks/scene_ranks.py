"""Scene decks on 1 and 2 MPI ranks: which processor grid splits the work, and what 2 ranks give.

The impact deck (the impact paper) at 8000 spheres and the erosion bed (the erosion paper) at
the validation sweep's size run a short window of their main phase: the
impact from contact with the plane (the agglomerate released just above it,
where the deck spends its run time), the erosion from the start of the
shear.  Each grid runs on 2 ranks, the serial run beside it, ``--repeat``
times round-robin.  Reported per grid:

- loop time, serial over 2 ranks (best of the repeats, and the median of the
  back-to-back ratios);
- per rank, the atoms and neighbour pairs LIGGGHTS counts at the end of the
  window (``Nlocal``, ``Neighs``: max over mean), independent of the load;
- with ``--work S``, per rank the instructions per step outside MPI calls
  (callgrind, the difference of a run of 20 + S and one of 20 steps; a rank
  that waits polls inside MPI), and the work speed-up (serial instructions
  over the heaviest rank's).

    .venv/bin/python benchmarks/scene_ranks.py [--impact-data AGG.data] [--erosion-bed BED.data]
        [--steps 3000] [--repeat 3] [--work 40] [--out docs/benchmarks/scene_ranks.md]

Without ``--impact-data`` / ``--erosion-bed`` the inputs are made first (agglo make, about 4 and 2
minutes).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from agglo.liggghts import run_deck
from agglo.paths import launcher, repo_root
from agglo.scenes import erosion, impact

sys.path.insert(0, str(Path(__file__).resolve().parent))
from wet_cost import callgrind_rank_work  # noqa: E402

ROOT = repo_root()
GRIDS = {
    "impact": {"deck: * * 1 (side by side across the fall)": "* * 1", "* * * (LAMMPS' default)": "* * *"},
    "erosion": {"deck: * * 1 (side by side in the shear plane)": "* * 1", "* * * (LAMMPS' default)": "* * *"},
}  # fmt: skip


def _report(data: Path) -> dict:
    """The generator's report beside a data file (agglo make: OUT.json; the scenes' folders: generator.json)."""
    for path in (data.with_suffix(".json"), data.parent / "generator.json"):
        if path.exists():
            return json.loads(path.read_text())
    raise SystemExit(
        f"no report {data.with_suffix('.json')} or {data.parent / 'generator.json'} beside {data}"
    )


def _fixed(config: str, scene: str) -> dict[str, float]:
    """The fixed parameters of a validation config's scene (a swept one takes its first value)."""
    cfg = yaml.safe_load((ROOT / "workflows" / "config" / config).read_text())["scenes"][scene]
    return dict(cfg.get("fixed", {}))


def impact_inputs(data: Path, steps: int) -> tuple[Path, dict[str, object]]:
    """Deck and variables of an 8000-sphere impact at the validation's fastest point, released at contact."""
    info = _report(data)
    fixed = _fixed("validate_impact.yaml", "impact")
    params = {**impact.FIXED_DEFAULTS, **fixed, "gamma": 14.4, "eta": 0.01, "v0": 5.0}
    variables = impact.deck_variables(params, info, str(data.resolve()))
    # the release just above the plane: the window is the impact, not the fall
    variables.update(nrelax=20, hdrop=1e-6, restchunk=0, nimpact=steps)
    return ROOT / impact.DECK, variables


def erosion_inputs(data: Path, steps: int) -> tuple[Path, dict[str, object]]:
    """Deck and variables of the validation bed sheared at its middle point."""
    info = _report(data)
    fixed = _fixed("validate_erosion.yaml", "erosion")
    params = {**erosion.FIXED_DEFAULTS, **fixed, "gamma": 0.072, "shear_velocity": 0.3}
    variables = erosion.deck_variables(params, info, str(data.resolve()))
    variables.update(nrelax=20, nsteps=steps)
    return ROOT / "workflows" / "decks" / "erosion.in", variables


def parse_run(output: str) -> dict[str, float]:
    """Loop time and per-rank atom and pair counts of the longest run in a LIGGGHTS output."""
    loops = list(re.finditer(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", output))
    main = max(loops, key=lambda m: (int(m.group(3)), m.start()))
    tail = output[main.start() :]

    def ave_max(name: str) -> tuple[float, float]:
        m = re.search(rf"{name}:\s+([0-9.eE+-]+) ave\s+([0-9.eE+-]+) max", tail)
        if m is None:
            raise ValueError(f"no {name} statistics after the run of {main.group(3)} steps")
        return float(m.group(1)), float(m.group(2))

    na, nm = ave_max("Nlocal")
    pa, pm = ave_max("Neighs")
    grid = re.findall(r"(\d+) by (\d+) by (\d+) MPI processor grid", output)
    return {"loop": float(main.group(1)), "atoms_max_over_mean": nm / na, "pairs_max_over_mean": pm / pa,
            "grid": " x ".join(grid[-1]) if grid else "?"}  # fmt: skip


def rank_work(
    deck: Path, variables: dict[str, object], procs: str, nprocs: int, steps: int, work: Path
) -> list[int]:
    """Instructions per step of each rank outside MPI, heaviest first (callgrind, the difference of two runs)."""
    key = "nimpact" if "nimpact" in variables else "nsteps"

    def command(n: int) -> list[str]:
        cmd = [str(launcher()), "-in", str(deck), "-echo", "none", "-screen", "none", "-log", "none"]
        for name, value in {**variables, key: n, "procs": procs}.items():
            cmd += ["-var", name, repr(value) if isinstance(value, float) else str(value)]
        return cmd

    return [int(ir) for ir, _ in callgrind_rank_work(command, nprocs, steps, 20, work)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--impact-data", type=Path, help="an 8000-sphere agglomerate (agglo make impact-agglomerate)"
    )
    parser.add_argument("--erosion-bed", type=Path, help="the validation bed (agglo make erosion-bed)")
    parser.add_argument("--steps", type=int, default=3000, help="steps of the timed window")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--work", type=int, default=0, metavar="S", help="per-rank instructions over S steps")
    parser.add_argument("--scenes", default="impact,erosion")
    parser.add_argument("--out", type=Path, help="write the tables to this file as well")
    args = parser.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="scene_ranks_"))
    agglo = [sys.executable, "-m", "agglo", "make"]
    scenes = args.scenes.split(",")
    inputs = {}
    if "impact" in scenes:
        data = args.impact_data
        if data is None:
            data = tmp / "agglomerate.data"
            subprocess.run(agglo + ["impact-agglomerate", str(data), "--config",
                                    str(ROOT / "workflows/config/validate_impact.yaml"), "--n", "8000"],
                           check=True)  # fmt: skip
        inputs["impact"] = impact_inputs(data, args.steps)
    if "erosion" in scenes:
        data = args.erosion_bed
        if data is None:
            data = tmp / "bed.data"
            subprocess.run(agglo + ["erosion-bed", str(data), "--config",
                                    str(ROOT / "workflows/config/validate_erosion.yaml")], check=True)  # fmt: skip
        inputs["erosion"] = erosion_inputs(data, args.steps)
    lines = []
    for scene, (deck, variables) in inputs.items():
        grids = GRIDS[scene]
        first = next(iter(grids.values()))
        runs: dict[str, list[dict[str, float]]] = {"serial": [], **{g: [] for g in grids}}
        for rep in range(args.repeat):
            runs["serial"].append(parse_run(run_deck(deck, tmp / f"{scene}_s{rep}", {**variables, "procs": first},
                                                     timeout=3600).output))  # fmt: skip
            for name, procs in grids.items():
                res = run_deck(
                    deck, tmp / f"{scene}_{rep}", {**variables, "procs": procs}, nprocs=2, timeout=3600
                )
                runs[name].append(parse_run(res.output))
        header = Path(str(variables["data"])).read_text().splitlines()[:20]
        n_atoms = next(int(line.split()[0]) for line in header if line.strip().endswith("atoms"))
        lines += [f"### {scene} ({n_atoms} particles; {args.steps} steps, best of {args.repeat})", ""]
        work = {}
        if args.work:
            serial = rank_work(deck, variables, first, 1, args.work, tmp)[0]
            work = {
                name: (serial, rank_work(deck, variables, procs, 2, args.work, tmp))
                for name, procs in grids.items()
            }
        lines += ["| grid on 2 ranks (chosen) | loop time: serial / 2 ranks (best) | median of back-to-back ratios (range) "
                  "| atoms: heaviest / mean | pairs: heaviest / mean | instructions per step: serial, heaviest rank "
                  "| work speed-up |", "|---|---|---|---|---|---|---|"]  # fmt: skip
        best_serial = min(r["loop"] for r in runs["serial"])
        for name in grids:
            rs = runs[name]
            ratios = [s["loop"] / r["loop"] for s, r in zip(runs["serial"], rs)]
            w = work.get(name)
            wtxt = f"{w[0]:.4g}, {w[1][0]:.4g} | {w[0] / w[1][0]:.2f}" if w else "- | -"
            lines.append(
                f"| {name} ({rs[-1]['grid']}) | {best_serial / min(r['loop'] for r in rs):.2f} | {statistics.median(ratios):.2f} "
                f"({min(ratios):.2f}-{max(ratios):.2f}) | {rs[-1]['atoms_max_over_mean']:.3f} "
                f"| {rs[-1]['pairs_max_over_mean']:.3f} | {wtxt} |"
            )
        lines += ["", f"Serial loop time (best): {best_serial:.2f} s.", ""]
        print("\n".join(lines[-len(grids) - 6 :]), flush=True)  # each scene as it ends
    text = "\n".join(lines)
    print(text)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text + "\n")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
