"""A short YADE run through agglo.yade (engine and runner check)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from agglo.yade import YadeError, run_script
from conftest import ROOT

SCRIPT = ROOT / "yade_scripts" / "free_fall_check.py"


def test_yade_free_fall_is_exact(tmp_path: Path) -> None:
    steps, dt, g = 2000, 5e-5, 9.81
    result = run_script(SCRIPT, tmp_path, [steps, dt, g], timeout=120)
    m = re.search(r"AGGLO_FREE_FALL vz=(\S+) time=(\S+)", result.output)
    assert m, result.output[-2000:]
    vz, t = float(m.group(1)), float(m.group(2))
    assert t == pytest.approx(steps * dt, rel=1e-12)
    assert vz == pytest.approx(-g * steps * dt, rel=1e-12)


def test_yade_failure_is_reported(tmp_path: Path) -> None:
    bad = tmp_path / "bad.py"
    bad.write_text("raise SystemExit(3)\n")
    with pytest.raises(YadeError, match="failed"):
        run_script(bad, tmp_path, timeout=60)
