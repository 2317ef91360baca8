"""Run the benchmarks and rewrite their measured section of docs/benchmarks.md.

Each benchmark is a script of this folder that prints markdown (tables of
ratios against a baseline run in the same script); this runner starts them
one after the other, and replaces the part of docs/benchmarks.md between
the markers ``<!-- BEGIN run_all -->`` and ``<!-- END run_all -->`` with the
machine, the date, each command and its output (figures a script writes to
docs/figures/ are linked).  Results of benchmarks not run this time are
kept from the previous rewrite.

    .venv/bin/python benchmarks/run_all.py                 # all
    .venv/bin/python benchmarks/run_all.py --only wet_cost,lubrication_dt
    .venv/bin/python benchmarks/run_all.py --list
    .venv/bin/python benchmarks/run_all.py --saved impact_convergence=out.md   # a saved output
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import platform
import re
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
DOC = ROOT / "docs" / "benchmarks.md"
BEGIN, END = "<!-- BEGIN run_all -->", "<!-- END run_all -->"

# name -> (arguments, figure written, what it measures); sizes of docs/benchmarks.md
BENCHMARKS: dict[str, tuple[list[str], str | None, str]] = {
    "cost": (
        ["--n", "16", "--steps", "3000", "--repeat", "3"],
        None,
        "richefeu/capillary/viscous on a lattice block",
    ),
    "wet_cost": (
        ["--n", "5730", "--steps", "3000", "--repeat", "3", "--instructions", "200"],
        None,
        "wet models, same pairs as dry (loop time and instructions)",
    ),
    "machine_scaling": ([], None, "the machine: what two processes at once get (2-rank ceiling)"),
    "wet_cost_21k_np2": (
        ["--n", "21000", "--steps", "3000", "--repeat", "5", "--np", "1,2"],
        None,
        "wet models, 21 000 spheres, serial and 2 ranks (speed-up)",
    ),
    "wet_cost_21k_work": (
        ["--n", "21000", "--repeat", "0", "--np", "1,2", "--work", "100"],
        None,
        "wet models, 21 000 spheres: work per rank on 1 and 2 ranks (callgrind, load-independent)",
    ),
    "lubrication_dt": ([], None, "lubrication schemes: error against dt, isolated pair"),
    "lubrication_packing": ([], None, "lubrication schemes: error against dt in a packing"),
    "stability_map": ([], "figures/stability_map.png", "largest stable dt against eta and gamma_s"),
    "vdw_drag_cost": (["--n", "16", "--steps", "3000", "--repeat", "3"], None, "hamaker and stokes/flow"),
    "bond_cost": (["--n", "14", "--steps", "2000", "--repeat", "3"], None, "fix bond/bpm"),
    "generator_cost": (["--sizes", "2000,4000,8000"], None, "impact agglomerate: loose packing in cells"),
    "shear_fragmentation_scale": ([], None, "shear-fragmentation scene: scale-down effects"),
    "raft_engines": ([], None, "raft scene: LIGGGHTS against YADE"),
    "compression_speed": ([], None, "compression scene: plate speed"),
    "impact_convergence": (
        ["--study", "dt", "--jobs", "1"],
        "figures/impact_convergence.png",
        "impact scene: run time against error (time step)",
    ),
    "impact_settings": (
        ["--study", "settings", "--jobs", "1"],
        "figures/impact_settings.png",
        "impact scene: neighbour skin and lubrication scheme against run time",
    ),
    "erosion_convergence": (
        ["--jobs", "1"],
        "figures/erosion_convergence.png",
        "erosion scene: run time against error (time step, neighbour skin)",
    ),
    "erosion_sensitivity": (
        ["--jobs", "2"],
        None,
        "erosion scene: the erosion rate against stiffness, damping, liquid volume, sigma_p, cell width",
    ),
    "erosion_bed_compaction": (
        ["--study", "compaction", "--jobs", "2"],
        None,
        "erosion scene: the erosion rate against the bed's compaction (two beds each)",
    ),
    "erosion_bed_height": (
        ["--study", "height", "--shear-time", "1.2", "--jobs", "2"],
        None,
        "erosion scene: the erosion rate against the bed's height (compacted beds, two each)",
    ),
    "shear_fragmentation_convergence": (
        ["--jobs", "1"],
        "figures/shear_fragmentation_convergence.png",
        "shear-fragmentation scene: run time against error (time step, run length, neighbour skin)",
    ),
    "raft_convergence": (
        ["--jobs", "1"],
        "figures/raft_convergence.png",
        "raft scene: run time against error (time step, sampled strain, neighbour skin)",
    ),
    "raft_size": (
        ["--study", "size", "--jobs", "1"],
        "figures/raft_size.png",
        "raft scene: the observables against the particle number",
    ),
    "compression_convergence": (
        ["--jobs", "1"],
        "figures/compression_convergence.png",
        "compression scene: run time against error (time step, plate speed, neighbour skin)",
    ),
}


# benchmarks that are a second study of another one's script
SCRIPT_OF = {
    "impact_settings": "impact_convergence",
    "erosion_bed_compaction": "erosion_bed",
    "erosion_bed_height": "erosion_bed",
    "raft_size": "raft_convergence",
}


def script_of(name: str) -> Path:
    """The script of a benchmark: its name, the name before ``_21k`` (a second size) or
    ``SCRIPT_OF``'s entry (a second study)."""
    return HERE / f"{SCRIPT_OF.get(name, name.split('_21k')[0])}.py"


def machine() -> str:
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    liggghts = subprocess.run(
        ["dpkg-query", "-W", "-f=${Version}", "liggghts"], stdout=subprocess.PIPE, text=True
    )
    return (
        f"{platform.node()}: {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, "
        f"Python {platform.python_version()}, LIGGGHTS package {liggghts.stdout.strip() or 'unknown'}"
    )


def run(name: str, saved: Path | None = None) -> str:
    """Run one benchmark (or take ``saved``, the stdout of the same command run before) and
    return its markdown block."""
    args, figure, what = BENCHMARKS[name]
    script = script_of(name)
    command = [sys.executable, str(script), *args]
    shown = " ".join([".venv/bin/python", str(script.relative_to(ROOT)), *args])
    if saved is not None:
        body, returncode = saved.read_text().strip(), 0
        when = _dt.datetime.fromtimestamp(saved.stat().st_mtime).strftime("%Y-%m-%d %H:%M")
        timing = f"output of a run finished {when}"
    else:
        print(f"== {name}: {shown}", flush=True)
        start = time.perf_counter()
        proc = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=ROOT)
        body, returncode = proc.stdout.strip(), proc.returncode
        timing = f"{time.perf_counter() - start:.0f} s"
    # keep the script's markdown and summary lines, not the engines' chatter
    lines: list[str] = []
    for ln in body.splitlines():
        if ln.startswith(
            ("== ", "progress:", "figure:", "impact run ", "erosion run ", "agglomerate:", "erosion bed:")
        ):
            continue
        if ln.startswith("|") and lines and not lines[-1].startswith("|") and lines[-1] != "":
            lines.append("")  # a markdown table needs a blank line before it
        lines.append(ln)
    status = (
        ""
        if returncode == 0
        else f"\n\n**failed (exit {returncode})**; last output:\n\n```\n{body[-2000:]}\n```"
    )
    fig = f"\n\n![{name}]({figure})" if figure and returncode == 0 else ""
    return (
        f"<!-- bench {name} -->\n### {name}: {what}\n\n`{shown}` ({timing})\n\n"
        + "\n".join(lines)
        + status
        + fig
        + "\n<!-- /bench -->"
    )


def rewrite(results: dict[str, str]) -> None:
    text = DOC.read_text()
    if BEGIN not in text:
        text = text.rstrip() + f"\n\n## Measured by `benchmarks/run_all.py`\n\n{BEGIN}\n{END}\n"
    head, rest = text.split(BEGIN, 1)
    old, tail = rest.split(END, 1)
    previous = {m[1]: m[0] for m in re.findall(r"(<!-- bench (\S+) -->.*?<!-- /bench -->)", old, re.S)}
    stamp = _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    header = f"Last rewrite {stamp} on {machine()}; ratios are against a baseline run in the same script.\n"
    blocks = [results.get(name) or previous.get(name) for name in BENCHMARKS]
    body = "\n\n".join(b for b in blocks if b)
    DOC.write_text(f"{head}{BEGIN}\n{header}\n{body}\n{END}{tail}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="comma-separated names (default: all)")
    parser.add_argument("--list", action="store_true", help="list the benchmarks and exit")
    parser.add_argument(
        "--saved",
        action="append",
        default=[],
        metavar="NAME=FILE",
        help="take NAME's block from FILE, the saved stdout of its command, instead of running it",
    )
    args = parser.parse_args()
    if args.list:
        for name, (a, _, what) in BENCHMARKS.items():
            print(f"{name}: {what} ({' '.join(a) or 'defaults'})")
        return 0
    saved = dict(item.split("=", 1) for item in args.saved)
    names = list(BENCHMARKS) if not args.only else [n.strip() for n in args.only.split(",")]
    unknown = [n for n in [*names, *saved] if n not in BENCHMARKS]
    if unknown:
        parser.error(f"unknown benchmark(s) {unknown}; --list shows them")
    if args.saved and not args.only:
        names = []
    results = {name: run(name) for name in names if name not in saved}
    results.update({name: run(name, Path(path)) for name, path in saved.items()})
    rewrite(results)
    print(f"rewrote {DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
