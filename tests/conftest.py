"""Shared fixtures: the built launcher, deck paths, a two-particle runner."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import subprocess
import sys

import pandas as pd
import yaml
import pytest
from agglo.io import read_dump
from agglo.liggghts import RunResult, have_mpirun, run_deck
from agglo.paths import launcher, repo_root

ROOT = repo_root()
DECKS = Path(__file__).resolve().parent / "decks"
STOCK_LIGGGHTS = Path("/usr/bin/liggghts")

# test tiers: tests/durations.txt holds each test's measured time (setup + call + teardown, a
# 2-core machine; tests/update_durations.py writes it from a `pytest --durations=0` log). A test
# measured at most FAST_SECONDS is marked `fast`, every other one (a new test too, until it is
# measured) `slow`: `pytest -m fast` is the quick tier, `pytest -m slow` the rest.
DURATIONS = Path(__file__).resolve().parent / "durations.txt"
FAST_SECONDS = 1.0


def measured_durations(path: Path = DURATIONS) -> dict[str, float]:
    """``node id -> seconds`` from ``tests/durations.txt`` (empty if missing)."""
    if not path.exists():
        return {}
    out: dict[str, float] = {}
    for line in path.read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            seconds, node = line.split(maxsplit=1)
            out[node.strip()] = float(seconds)
    return out


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    measured = measured_durations()
    for item in items:
        seconds = measured.get(item.nodeid)
        item.add_marker(
            pytest.mark.fast if seconds is not None and seconds <= FAST_SECONDS else pytest.mark.slow
        )


@pytest.fixture(scope="session")
def agglo_launcher() -> Path:
    exe = launcher()
    if not exe.exists():
        pytest.fail(f"{exe} is not built: run ./setup.sh --no-run")
    return exe


@pytest.fixture(scope="session")
def mpi() -> None:
    if not have_mpirun():
        pytest.fail("mpirun not found: apt-get install openmpi-bin")


TWO_PARTICLE_DEFAULTS: dict[str, object] = {
    "gap": 1e-5,
    "d1": 1e-3,
    "d2": 1e-3,
    "type2": 1,
    "wet2": 1,
    "cohesion": 1,
    "formation": "initial",
    "lubrication": "explicit",
    "gamma": 0.072,
    "theta": 0.0,
    "vb": 1e-12,
    "eta": 0.0,
    "delta0": 4e-7,
    "v1": 0.0,
    "v2": 0.0,
    "dt": 1e-7,
    "nsteps": 0,
    "every": 1,
    "skin": 2e-4,
    "out": "dump.txt",
    "frozen": 0,
    "nsteps2": 0,
    "v1b": 0.0,
    "v2b": 0.0,
    "nsteps3": 0,
    "v1c": 0.0,
    "v2c": 0.0,
}


@pytest.fixture
def two_particles(tmp_path: Path, agglo_launcher: Path) -> Callable[..., pd.DataFrame]:
    """Run tests/decks/two_particles.in with overrides; return its dump table."""
    counter = {"n": 0}

    def run(nprocs: int = 1, check: bool = True, **overrides: object) -> pd.DataFrame:
        counter["n"] += 1
        work = tmp_path / f"run{counter['n']}"
        variables = {**TWO_PARTICLE_DEFAULTS, **overrides}
        result = run_deck(
            DECKS / "two_particles.in", work, variables, nprocs=nprocs, timeout=120, check=check
        )
        run.last = result  # type: ignore[attr-defined]
        if not check and result.error_message():
            return pd.DataFrame()
        return read_dump(work / str(variables["out"]))

    return run


def liggghts_error(result: RunResult) -> str:
    """The ERROR line of a failed run (fails the test if there is none)."""
    message = result.error_message()
    assert message, f"expected an ERROR, got:\n{result.output[-2000:]}"
    return message


SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def snakemake(
    config: dict | None, tmp: Path, *args: str, configfile: Path | None = None
) -> subprocess.CompletedProcess:
    if configfile is None:
        configfile = tmp / "config.yaml"
        configfile.write_text(yaml.safe_dump(config))
    return subprocess.run(
        [
            *SNAKEMAKE,
            "--snakefile",
            str(ROOT / "Snakefile"),
            "--directory",
            str(ROOT),
            "--configfile",
            str(configfile),
            *args,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=900,
    )


@pytest.fixture(scope="session")
def bonded_cluster(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """131 spheres of r = 0.25 mm in a 1.6 mm sphere with 339 BPM bonds (agglo.generators.bpm): ``agg.data``,
    ``agg_bonds.txt`` and the CSV tables in the returned folder."""
    import numpy as np
    from agglo.generators import bpm

    out = tmp_path_factory.mktemp("cluster")
    rng = np.random.default_rng(3)
    c = bpm.Container(1.6e-3)
    r = bpm.bidisperse_radii(c.volume, 0.5, 0.25e-3, 0.25e-3, 1.0, rng)
    p = bpm.force_biased_packing(r, c, seed=3)
    net = bpm.bond_network(p, 0.05, 0.4)
    bpm.write_bpm(p, net, out / "agg", 2500.0)
    return out
