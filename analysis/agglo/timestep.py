"""Time-step advice for a LIGGGHTS deck: ``agglo dt DECK``.

The deck is run up to its ``run``-th run command (earlier runs become ``run 0``)
with ``fix check/timestep/agglo`` added before it; the fix's table (the
limit of every mechanism present, the limiting one, the recommended step)
is printed and returned as a DataFrame.  See docs/timestep.md.
"""

from __future__ import annotations

import re
import tempfile
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from .liggghts import run_deck

FIX_ID = "agglo_dt"
_HEAD = re.compile(r"^fix check/timestep/agglo \S+: dt = ")
_ROW = re.compile(
    r"^  (?P<mechanism>.{46}) (?P<where>.{12}) +(?P<limit>\S+) +(?P<ratio>\S+)(?P<lim>  <- limiting)?$"
)


def _is_run(line: str) -> bool:
    words = line.split()
    if not words:
        return False
    if words[0] == "run":
        return True
    return words[0] == "if" and re.search(r"[\"']\s*run\s", line) is not None


def wrap_deck(text: str, run_index: int = 1, fraction: float = 0.2, vmax: float | None = None) -> str:
    """The deck up to its ``run_index``-th run command, with the advisor before it.

    Earlier top-level ``run N`` commands become ``run 0`` (the state is set up,
    not simulated); everything after the checked run is dropped.

    Raises
    ------
    ValueError
        If the deck has fewer run commands, or the checked one is inside an
        ``if`` (its arguments are not known before the deck runs).
    """
    lines = text.splitlines()
    # join continuation lines (trailing &) so that a command is one entry
    commands: list[str] = []
    buf = ""
    for line in lines:
        stripped = line.rstrip()
        if stripped.endswith("&"):
            buf += stripped[:-1] + " "
            continue
        commands.append(buf + line)
        buf = ""
    if buf:
        commands.append(buf)
    out: list[str] = []
    seen = 0
    options = f"fraction {fraction!r} error no" + ("" if vmax is None else f" vmax {float(vmax)!r}")
    for cmd in commands:
        if _is_run(cmd.split("#", 1)[0]):
            seen += 1
            if seen == run_index:
                if cmd.split()[0] == "if":
                    raise ValueError(f"run command {run_index} of the deck is inside an if: {cmd.strip()!r}")
                out.append(f"fix {FIX_ID} all check/timestep/agglo {options}")
                out.append("run 0")
                return "\n".join(out) + "\n"
            if cmd.split()[0] == "run":
                out.append("run 0")
                continue
        out.append(cmd)
    raise ValueError(f"the deck has {seen} run command(s), run {run_index} was asked for")


def parse_table(output: str) -> pd.DataFrame:
    """The rows of the last table a ``fix check/timestep/agglo`` printed in LIGGGHTS' output.

    Columns: ``mechanism``, ``where``, ``limit_s``, ``dt_over_limit``, ``limiting``.
    """
    rows = []
    inside = False
    for line in output.splitlines():
        if _HEAD.match(line):
            inside, rows = True, []
            continue
        if not inside:
            continue
        m = _ROW.match(line)
        if m and m.group("mechanism").strip() != "mechanism":
            rows.append(
                {
                    "mechanism": m.group("mechanism").strip(),
                    "where": m.group("where").strip(),
                    "limit_s": float(m.group("limit")),
                    "dt_over_limit": float(m.group("ratio")),
                    "limiting": bool(m.group("lim")),
                }
            )
        elif line.startswith("  limiting:") or line.startswith("  no mechanism"):
            inside = False
    return pd.DataFrame(rows, columns=["mechanism", "where", "limit_s", "dt_over_limit", "limiting"])


def advise(
    deck: str | Path,
    variables: Mapping[str, object] | None = None,
    *,
    run_index: int = 1,
    fraction: float = 0.2,
    vmax: float | None = None,
    timeout: float = 300.0,
) -> tuple[pd.DataFrame, str]:
    """Run the advisor on a deck.

    Parameters
    ----------
    deck : str or pathlib.Path
        The LIGGGHTS input deck.
    variables : mapping, optional
        ``-var`` values; relative paths that exist are made absolute (the
        deck runs in a temporary folder).
    run_index : int
        Which run command to check (1: the first).
    fraction : float
        Recommended fraction of the limiting mechanism's limit.
    vmax : float, optional
        Impact speed for the Hertz limit [m/s] (default: twice the largest
        speed at that run).
    timeout : float
        Wall-clock limit [s].

    Returns
    -------
    (pandas.DataFrame, str)
        The table (:func:`parse_table`) and the advisor's text.
    """
    deck = Path(deck).resolve()
    wrapped = wrap_deck(deck.read_text(), run_index, fraction, vmax)
    values = {}
    for k, v in (variables or {}).items():
        p = Path(str(v))
        values[k] = str(p.resolve()) if not p.is_absolute() and p.exists() else v
    with tempfile.TemporaryDirectory(prefix="agglo-dt-") as tmp:
        path = Path(tmp) / deck.name
        path.write_text(wrapped)
        result = run_deck(path, Path(tmp), values, timeout=timeout)
    text = []
    keep = False
    for line in result.output.splitlines():
        if _HEAD.match(line):
            keep, text = True, []
        if keep:
            text.append(line)
            if line.startswith("  limiting:") or line.startswith("  no mechanism"):
                keep = False
        elif "check/timestep/agglo" in line and "WARNING" in line:
            text.append(line)
    return parse_table(result.output), "\n".join(text)


def main(argv: list[str]) -> int:
    """``agglo dt DECK [--var NAME VALUE]... [--run K] [--fraction F] [--vmax V]``."""
    import argparse

    parser = argparse.ArgumentParser(
        prog="agglo dt",
        description="Time-step limits of every mechanism in a LIGGGHTS deck (fix check/timestep/agglo), "
        "the limiting one and a recommended dt. The deck runs up to the checked run command.",
    )
    parser.add_argument("deck", type=Path)
    parser.add_argument(
        "--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"), help="-var of the deck"
    )
    parser.add_argument(
        "--run", type=int, default=1, help="which run command to check (default: %(default)s)"
    )
    parser.add_argument(
        "--fraction", type=float, default=0.2, help="recommended fraction (default: %(default)s)"
    )
    parser.add_argument(
        "--vmax", type=float, help="impact speed for Hertz [m/s] (default: 2 x the largest speed)"
    )
    args = parser.parse_args(argv)
    try:
        table, text = advise(
            args.deck, dict(args.var), run_index=args.run, fraction=args.fraction, vmax=args.vmax
        )
    except ValueError as exc:
        parser.error(str(exc))
    print(text)
    return 0 if not table.empty or "no mechanism" in text else 1


__all__ = ["advise", "parse_table", "wrap_deck", "main"]
