"""Restart continuation with a stock-style deck (read_restart, properties, pair_coeff; no pair_style).

LIGGGHTS 3.8 writes only the contact models' hash code into a restart file
and rebuilds them without their settings; the plugin writes the pair style's
arguments after it and restores them (docs/restart.md).  Independent
reference: the same run without the restart, compared in its thermo output.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
from agglo.liggghts import LiggghtsError, run_deck
from conftest import DECKS

DECK = DECKS / "restart_continuation.in"


def _thermo(output: str, columns: int = 5) -> dict[int, str]:
    """step -> kinetic energy as printed (15 significant digits), from thermo lines of
    ``columns`` words: step atoms ke ..."""
    rows = {}
    pattern = r"^\s*(\d+)\s+(\d+)\s+(\S+)" + r"\s+\S+" * (columns - 3) + r"\s*$"
    for line in output.splitlines():
        m = re.match(pattern, line)
        if m:
            rows[int(m.group(1))] = m.group(3)
    return rows


@pytest.mark.parametrize("lubrication", ["explicit", "stable"])
@pytest.mark.parametrize("ranks", [(1, 1), (2, 2), (2, 1)])
def test_stock_style_continuation_equals_the_straight_run(
    tmp_path: Path, agglo_launcher: Path, mpi: None, lubrication: str, ranks: tuple[int, int]
) -> None:
    """3000 + restart + 1000 steps of a wet cluster (bridges forming and rupturing; the dry sphere
    has hit it, so damped frictional contacts exist at the restart step) equal 4000 straight
    steps to 12 significant digits of the kinetic energy at every thermo line, with the
    second part on the same or another rank count."""
    before, after = ranks
    base = {"n1": 3000, "n2": 1000, "lubrication": lubrication}
    straight = run_deck(DECK, tmp_path / "straight", {**base, "phase": 0}, nprocs=before, timeout=120)
    run_deck(DECK, tmp_path / "part", {**base, "phase": 1}, nprocs=before, timeout=120)
    second = run_deck(DECK, tmp_path / "part", {**base, "phase": 2}, nprocs=after, timeout=120)
    assert "pair_style gran restored from the restart file: model hertz tangential history" in second.output
    assert f"lubrication {lubrication}" in second.output
    a, b = _thermo(straight.output), _thermo(second.output)
    steps = [k for k in sorted(b) if k > 3000]
    assert steps and steps[-1] == 4000
    for k in steps:
        assert float(b[k]) == pytest.approx(float(a[k]), rel=1e-12), k


def test_restart_file_of_the_earlier_wet_history_layout_is_refused(
    tmp_path: Path, agglo_launcher: Path
) -> None:
    """A file marked with history layout 1 (richefeu/capillary/viscous kept three values per
    pair then; one now): reading it would misalign every pair's history, so the plugin refuses
    it with an error that names the layout and the way on.  The file is this version's own,
    its mark set back to layout 1 (the bytes "aglggPS2" -> "aglggPS1" after the hash code)."""
    base = {"n1": 200, "n2": 100, "lubrication": "stable"}
    run_deck(DECK, tmp_path, {**base, "phase": 1}, timeout=120)
    restart = tmp_path / "restart.bin"
    data = restart.read_bytes()
    assert data.count(b"aglggPS2") == 1
    restart.write_bytes(data.replace(b"aglggPS2", b"aglggPS1"))
    with pytest.raises(LiggghtsError) as err:
        run_deck(DECK, tmp_path, {**base, "phase": 2}, timeout=120)
    message = str(err.value)
    assert "history layout 1" in message and "richefeu/capillary/viscous" in message
    assert "restart the run from a data file" in message


def test_restart_file_of_a_stock_liggghts_needs_the_pair_style(tmp_path: Path, agglo_launcher: Path) -> None:
    """A restart file without the plugin's settings block: an error that says what to do; with
    pair_style given again the run continues."""
    stock = shutil.which("liggghts")
    if stock is None:
        pytest.fail("liggghts not found: apt-get install liggghts")
    deck = DECKS / "restart_stock.in"
    base = {"n1": 500, "n2": 500}
    run_deck(deck, tmp_path, {**base, "phase": 1, "again": 1}, executable=stock, timeout=120)
    with pytest.raises(LiggghtsError) as err:
        run_deck(deck, tmp_path, {**base, "phase": 2, "again": 0}, timeout=120)
    assert "written by a stock LIGGGHTS" in str(err.value) and "give the pair_style command again" in str(
        err.value
    )
    ok = run_deck(deck, tmp_path, {**base, "phase": 2, "again": 1}, timeout=120)
    assert max(_thermo(ok.output, columns=3)) == 1000


def test_progress_of_a_run_has_a_finite_estimate_and_does_not_flood(
    tmp_path: Path, agglo_launcher: Path
) -> None:
    """Progress lines from the thermo output of an 8000-step run: steps/s and a finite time left,
    at most one line per interval (plus the closing one)."""
    import io
    import time

    from agglo.liggghts import Progress

    log = io.StringIO()
    progress = Progress(8000, "wet cluster", interval=0.05, stream=log)
    start = time.time()
    run_deck(DECK, tmp_path, {"n1": 4000, "n2": 4000, "lubrication": "stable", "phase": 0}, progress=progress)
    wall = time.time() - start
    lines = log.getvalue().splitlines()
    assert lines and lines[-1].startswith("progress: wet cluster: 8000 steps in")
    estimates = [ln for ln in lines if "steps/s" in ln]
    assert estimates, lines
    for ln in estimates:
        m = re.search(r"step (\d+)/8000 \((\d+) %\), (\d+) steps/s, ~(\d+) s left", ln)
        assert m, ln
        assert 0 < int(m.group(1)) <= 8000 and int(m.group(3)) > 0
    assert len(lines) <= wall / 0.05 + 2
    # the same run, steps counted across runs that reset the step (restart phases)
    p2 = Progress(2000, "parts", interval=1e9, stream=io.StringIO())
    for text in (
        "Step Atoms KinEng",
        "0 65 1.0",
        "1000 65 1.0",
        "Loop time",
        "Step Atoms KinEng",
        "0 65 1.0",
        "500 65 1.0",
    ):
        p2.feed(text)
    assert p2.done() == 1500
