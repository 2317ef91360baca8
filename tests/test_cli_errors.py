"""The agglo command's user errors: one line naming the command and the cause, exit status 2,
a traceback only with --debug."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def _agglo(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "agglo", *args], cwd=cwd, capture_output=True, text=True, timeout=120
    )


@pytest.mark.parametrize(
    "args, words",
    [
        (
            ["make", "bonded-agglomerate", "agg", "--overlap", "2"],
            ["overlap value 2.0 is not allowed", "Maximum 1"],
        ),
        (
            ["make", "bonded-agglomerate", "agg", "--bonds", "threshold", "--bonds_per_particle", "40"],
            ["bonds_per_particle = 40.0 is not allowed for this packing", "bonds per particle"],
        ),
    ],
)
def test_user_error_is_one_line_and_exit_2(tmp_path: Path, args: list[str], words: list[str]) -> None:
    proc = _agglo(*args, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    first = proc.stderr.strip().splitlines()[0]
    assert first.startswith(f"agglo: {args[0]}: ")
    for w in words:
        assert w in first
    assert "Traceback" not in proc.stderr + proc.stdout
    debug = _agglo(*args, "--debug", cwd=tmp_path)
    assert debug.returncode not in (0, 2) and "Traceback" in debug.stderr and words[0] in debug.stderr


@pytest.mark.parametrize(
    "args, name",
    [
        (["run", "impact", "r", "--kn", "-1"], "kn"),
        (["run", "impact", "r", "--mu", "-1"], "mu"),
        (["run", "impact", "r", "--dt", "0"], "dt"),
        (["run", "impact", "r", "--dt", "nan"], "dt"),
        (["run", "erosion", "r", "--shear_velocity", "0"], "shear_velocity"),
        (["make", "impact-agglomerate", "a.data", "--n", "1"], "n"),
    ],
)
def test_cli_refuses_what_the_sweep_refuses(tmp_path: Path, args: list[str], name: str) -> None:
    """`agglo run` and `agglo make` check every parameter against the schema the sweep
    validation uses (they ran with these values and wrote NaN or divided by zero before)."""
    proc = _agglo(*args, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr[-2000:]
    line = proc.stderr.strip().splitlines()[0]
    assert line.startswith(f"agglo: {args[0]}: parameter {name} value ") and "is not allowed" in line
    assert "allows type" in line and "Traceback" not in proc.stderr
    assert not (tmp_path / "r" / "summary.csv").exists()
