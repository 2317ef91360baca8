"""The Snakemake spine: config validation, atomic outputs and resuming, lint."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import ROOT, snakemake
from agglo.scenes.registry import SCENES as REGISTRY


def tiny_config(results: Path, **engine: object) -> dict:
    return {
        "results": str(results),
        "engine": {"mpi_ranks": 1, "timeout_s": 300, **engine},
        "scenes": {
            "impact": {
                "agglomerate": {
                    "n": 40,
                    "d_min": 6.0e-4,
                    "compaction_steps": 2000,
                    "compaction_relax_steps": 500,
                },
                "fixed": {
                    "gamma": 4.0,
                    "eta": 0.1,
                    "v0": 2.0,
                    "drupt_over_dmin": 0.1,
                    # tests of the workflow, not of the physics: a step of 2/3 of the
                    # tangential contact limit (stable, 2x the default) keeps them short
                    "dt": 1e-7,
                    "relax_steps": 500,
                    "impact_time": 0.0015,
                    "every": 40,
                    "pair_every": 200,
                },
                "sweep": {"gamma": [1.0, 14.4], "v0": [1.0, 4.0]},
            }
        },
    }


def planned_jobs(output: str) -> dict[str, int]:
    """Rule -> count from the job table of a dry run."""
    jobs: dict[str, int] = {}
    table = output.split("Job stats:")[-1] if "Job stats:" in output else ""
    for line in table.splitlines():
        m = re.match(r"^\s*([A-Za-z_]\w*)\s+(\d+)\s*$", line)
        if m and m.group(1) != "total":
            jobs[m.group(1)] = int(m.group(2))
    return jobs


@pytest.mark.parametrize(
    "change, key",
    [
        (lambda c: c["scenes"]["impact"]["agglomerate"].update(d_min=-1.0), "d_min"),
        (lambda c: c["scenes"]["impact"]["sweep"].update(gama=[1.0]), "gama"),
        (lambda c: c["scenes"]["impact"]["agglomerate"].pop("n"), "'n' is a required property"),
        (lambda c: c["engine"].update(mpi_ranks=0), "mpi_ranks"),
        (lambda c: c["scenes"]["impact"]["sweep"].update(eta={"log": [0.1, 1.0]}), "eta"),
    ],
)
def test_schema_rejects_bad_config_naming_the_key(tmp_path: Path, change, key: str) -> None:
    config = tiny_config(tmp_path / "results")
    change(config)
    proc = snakemake(config, tmp_path, "-n")
    assert proc.returncode != 0
    assert "Error validating config" in proc.stdout
    assert key in proc.stdout, proc.stdout[-3000:]


def _with_compression(config: dict) -> dict:
    default = yaml.safe_load((ROOT / "workflows" / "config" / "default.yaml").read_text())
    config["scenes"]["compression"] = default["scenes"]["compression"]
    return config


@pytest.mark.parametrize(
    "change, where, value",
    [
        (
            lambda c: c["scenes"]["impact"]["sweep"].update(gamma=[1.0, -1.0]),
            "scenes.impact.sweep.gamma",
            "-1.0",
        ),
        (
            lambda c: c["scenes"]["impact"]["sweep"].update(drupt_over_dmin={"lin": [0.0, 0.2, 3]}),
            "scenes.impact.sweep.drupt_over_dmin",
            "0.0",
        ),
        (
            lambda c: _with_compression(c)["scenes"]["compression"]["sweep"].update(Eb_ratio=[1.0, 0.0]),
            "scenes.compression.sweep.Eb_ratio",
            "0.0",
        ),
        (
            lambda c: _with_compression(c)["scenes"]["compression"]["sweep"].update(mixing=[0.5, 1.5]),
            "scenes.compression.sweep.mixing",
            "1.5",
        ),
    ],
)
def test_sweep_axis_values_are_checked_against_their_parameter(
    tmp_path: Path, change, where: str, value: str
) -> None:
    """A value outside the swept parameter's range fails before any job runs, naming the axis."""
    config = tiny_config(tmp_path / "results")
    change(config)
    proc = snakemake(config, tmp_path, "--cores", "1")
    assert proc.returncode != 0
    assert f"{where} value {value} is not allowed" in proc.stdout, proc.stdout[-3000:]
    assert not (tmp_path / "results").exists()


def test_shipped_configs_are_valid(tmp_path: Path) -> None:
    names = sorted(p.name for p in (ROOT / "workflows" / "config").glob("*.yaml") if p.name != "schema.yaml")
    assert {"default.yaml", "paper_compression_stiffness.yaml", "paper_raft.yaml"} <= set(names)
    for name in names:
        proc = snakemake(None, tmp_path, "-n", "--quiet", configfile=ROOT / "workflows" / "config" / name)
        assert proc.returncode == 0, proc.stdout[-3000:]


def test_lint_is_clean(tmp_path: Path) -> None:
    proc = snakemake(tiny_config(tmp_path / "results"), tmp_path, "--lint")
    assert proc.returncode == 0, proc.stdout[-3000:]


@pytest.fixture(scope="module")
def finished_sweep(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    tmp = tmp_path_factory.mktemp("sweep")
    config = tiny_config(tmp / "results")
    proc = snakemake(config, tmp, "--cores", "2")
    assert proc.returncode == 0, proc.stdout[-4000:]
    return tmp, config


def test_sweep_ends_in_figure_fit_and_tidy_tables(finished_sweep: tuple[Path, dict]) -> None:
    tmp, config = finished_sweep
    results = Path(config["results"])
    assert (results / "figures" / "impact_master_curves.png").stat().st_size > 10_000
    from agglo.pictures import is_blank

    assert not is_blank(results / "figures" / "impact_particles.png")
    assert not is_blank(results / "impact" / "runs" / "gamma~14.4_v0~4.0" / "particles.png")
    table = pd.read_csv(results / "impact" / "summary.csv")
    assert len(table) == 4 and {"gamma", "v0", "I_CS", "sigma_p_over_sigma_c", "D_stop_over_D0"} <= set(table)
    fit = pd.read_csv(results / "impact" / "fit.csv")
    assert {"quantity", "parameter", "value", "stderr", "published"} <= set(fit)
    run = results / "impact" / "runs" / "gamma~14.4_v0~4.0"
    assert {p.name for p in run.iterdir()} >= {"summary.csv", "timeseries.csv", "sigma_zz.csv", "params.json"}
    log = (results / "logs" / "impact_run" / "gamma~14.4_v0~4.0.log").read_text()
    assert re.search(r"impact run gamma=14.4, v0=4: done in [0-9.]+ s", log)
    # a finished sweep has nothing left to do
    proc = snakemake(config, tmp, "-n")
    assert proc.returncode == 0 and "Nothing to be done" in proc.stdout


def test_rerun_resumes_only_what_is_missing(finished_sweep: tuple[Path, dict]) -> None:
    tmp, config = finished_sweep
    results = Path(config["results"])
    # the state of a sweep interrupted while one run was going: that run's
    # outputs and the downstream tables and figure are missing
    for path in (
        "impact/runs/gamma~1.0_v0~4.0/summary.csv",
        "impact/summary.csv",
        "impact/fit.csv",
        "figures/impact_master_curves.png",
    ):
        (results / path).unlink()
    jobs = planned_jobs(snakemake(config, tmp, "-n").stdout)
    assert jobs == {"impact_run": 1, "impact_collect": 1, "impact_master_curve": 1, "pictures": 1, "all": 1}


def test_killed_run_leaves_no_complete_output(tmp_path: Path, finished_sweep: tuple[Path, dict]) -> None:
    """A run killed at its time limit leaves nothing that looks complete; a rerun resumes it."""
    _, done = finished_sweep
    results = tmp_path / "results"
    shutil.copytree(Path(done["results"]) / "impact" / "agglomerate", results / "impact" / "agglomerate")
    killed = tiny_config(results, timeout_s=0.5)
    killed["scenes"]["impact"]["fixed"]["impact_time"] = 0.5  # far longer than the limit
    proc = snakemake(killed, tmp_path, "--cores", "2", "--keep-going")
    assert proc.returncode != 0
    logs = list((results / "logs" / "impact_run").glob("*.log"))
    assert len(logs) == 4 and all("timed out" in log.read_text() for log in logs)
    # listed at the end, each with its reason
    assert "failed points (4):" in proc.stdout
    for point in ("gamma~1.0_v0~1.0", "gamma~14.4_v0~4.0"):
        assert re.search(rf"impact {re.escape(point)}: .*timed out", proc.stdout), proc.stdout[-3000:]
    for run in (results / "impact" / "runs").iterdir():
        assert not any(run.glob("*.csv")), f"complete-looking output left in {run}"
        assert not (run / "params.json").exists() or not (run / "summary.csv").exists()
    jobs = planned_jobs(snakemake(tiny_config(results), tmp_path, "-n").stdout)
    assert jobs.get("impact_run") == 4 and "impact_agglomerate" not in jobs


def _agglo(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    import sys

    return subprocess.run(
        [sys.executable, "-m", "agglo", *args],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def test_agglo_make_run_analyse_figure_match_the_workflow(
    tmp_path: Path, finished_sweep: tuple[Path, dict]
) -> None:
    """The hand-run subcommands give what the Snakemake rules gave for the same config."""
    tmp, config = finished_sweep
    results = Path(config["results"])
    # other tests of this module take parts of the finished sweep away: complete it again
    assert snakemake(config, tmp, "--cores", "2").returncode == 0
    configfile = tmp_path / "config.yaml"
    configfile.write_text(yaml.safe_dump(config))
    # make: the same agglomerate, byte for byte
    made = _agglo(
        "make", "impact-agglomerate", "--config", str(configfile), str(tmp_path / "agg.data"), cwd=tmp_path
    )
    assert made.returncode == 0, made.stdout
    assert (tmp_path / "agg.data").read_text() == (
        results / "impact" / "agglomerate" / "agglomerate.data"
    ).read_text()
    # run: one point, the same summary
    run = _agglo(
        "run", "impact", str(tmp_path / "run"), "--config", str(configfile), "--data", str(tmp_path / "agg.data"),
        "--gamma", "14.4", "--v0", "4.0", cwd=tmp_path,
    )  # fmt: skip
    assert run.returncode == 0, run.stdout[-3000:]
    mine = pd.read_csv(tmp_path / "run" / "summary.csv").drop(columns=["wall_seconds"])
    theirs = pd.read_csv(results / "impact" / "runs" / "gamma~14.4_v0~4.0" / "summary.csv").drop(
        columns=["wall_seconds"]
    )
    pd.testing.assert_frame_equal(mine, theirs, check_exact=False, rtol=1e-12)
    assert {p.name for p in (tmp_path / "run").iterdir()} >= set(RUN_OUTPUTS)
    # analyse + figure on a copy of the finished results: the same collected table
    copy = tmp_path / "results"
    shutil.copytree(results / "impact" / "runs", copy / "impact" / "runs")
    done = _agglo("analyse", "impact", str(copy), cwd=tmp_path)
    assert done.returncode == 0, done.stdout[-3000:]
    ours = _comparable(copy / "impact" / "summary.csv")
    pd.testing.assert_frame_equal(
        ours, _comparable(results / "impact" / "summary.csv"), check_exact=False, rtol=1e-12
    )
    fit = pd.read_csv(copy / "impact" / "fit.csv").select_dtypes("number")
    pd.testing.assert_frame_equal(
        fit, pd.read_csv(results / "impact" / "fit.csv").select_dtypes("number"), rtol=1e-9
    )
    (copy / "figures" / "impact_master_curves.png").unlink()
    drawn = _agglo("figure", "impact", str(copy), cwd=tmp_path)
    assert drawn.returncode == 0 and (copy / "figures" / "impact_master_curves.png").stat().st_size > 10_000
    # --help lists the parameters with units and defaults from the schema and the config
    helptext = _agglo("run", "impact", "--help", "--config", str(configfile), cwd=tmp_path).stdout
    assert "surface tension [N/m] (default 1.0)" in helptext and "--agglomerate-n" in helptext


def test_readme_hand_run_works_as_written(tmp_path: Path) -> None:
    """The README's hand-run block, command by command, in an empty folder with the repository's
    tools on PATH (as after ``source .venv/bin/activate``)."""
    import os
    import sys

    text = (ROOT / "README.md").read_text()
    block = text.split("<!-- hand-run:", 1)[1].split("```", 2)[1]
    commands = [ln for ln in block.splitlines()[1:] if ln.strip()]
    assert commands[0].startswith("agglo make") and any(c.startswith("liggghts-agglo") for c in commands)
    env = dict(
        os.environ,
        PATH=os.pathsep.join([str(Path(sys.executable).parent), str(ROOT / "build"), os.environ["PATH"]]),
    )
    for cmd in commands:
        cmd = cmd.replace("workflows/decks/", str(ROOT / "workflows" / "decks") + "/")
        proc = subprocess.run(
            cmd,
            shell=True,
            cwd=tmp_path,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            timeout=600,
        )
        assert proc.returncode == 0, f"{cmd}\n{proc.stdout[-3000:]}"
    assert (tmp_path / "timeseries.txt").exists() and (tmp_path / "final.dump").exists()
    assert (tmp_path / "results" / "impact" / "runs" / "point1" / "summary.csv").exists()
    assert (tmp_path / "results" / "figures" / "impact_master_curves.png").stat().st_size > 10_000


RUN_OUTPUTS = ("summary.csv", "timeseries.csv", "sigma_zz.csv", "params.json")


def _slow_config(results: Path) -> dict:
    """The tiny sweep with runs long enough (~4 s each) to be killed in the middle."""
    config = tiny_config(results)
    config["scenes"]["impact"]["fixed"]["impact_time"] = 0.06
    # six points on two cores: some are always still to run when the kill comes
    config["scenes"]["impact"]["sweep"] = {"gamma": [1.0, 4.0, 14.4], "v0": [1.0, 4.0]}
    return config


@pytest.fixture(scope="module")
def slow_sweep(tmp_path_factory: pytest.TempPathFactory, finished_sweep: tuple[Path, dict]) -> Path:
    """The uninterrupted reference of the kill tests: its impact/summary.csv."""
    tmp = tmp_path_factory.mktemp("slow")
    results = tmp / "results"
    shutil.copytree(
        Path(finished_sweep[1]["results"]) / "impact" / "agglomerate", results / "impact" / "agglomerate"
    )
    proc = snakemake(_slow_config(results), tmp, "--cores", "2")
    assert proc.returncode == 0, proc.stdout[-4000:]
    return results / "impact" / "summary.csv"


def _comparable(summary: Path) -> pd.DataFrame:
    table = pd.read_csv(summary).drop(columns=["wall_seconds"])
    return table.sort_values(list(table.columns[:2])).reset_index(drop=True)


@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM", "SIGKILL"])
def test_killed_sweep_resumes_to_the_same_results(
    tmp_path: Path, finished_sweep: tuple[Path, dict], slow_sweep: Path, sig: str
) -> None:
    """Snakemake killed while runs are going (Ctrl-C, i.e. SIGINT to its process group; SIGTERM
    and SIGKILL to its pid): no run folder holds a
    partial set of outputs, no engine process is left behind, and the rerun (after --unlock)
    finishes only what is missing, with the results of the uninterrupted sweep."""
    import os
    import signal
    import time

    _, done = finished_sweep
    results = tmp_path / "results"
    shutil.copytree(Path(done["results"]) / "impact" / "agglomerate", results / "impact" / "agglomerate")
    config = _slow_config(results)
    configfile = tmp_path / "config.yaml"
    configfile.write_text(yaml.safe_dump(config))
    from conftest import SNAKEMAKE

    cmd = [*SNAKEMAKE, "--snakefile", str(ROOT / "Snakefile"), "--directory", str(ROOT)]
    cmd += ["--configfile", str(configfile), "--cores", "2"]
    log = tmp_path / "snakemake.out"
    with open(log, "w") as out:
        # SIGINT back to its default: a suite started in the background of a
        # non-interactive shell (nohup ... &) inherits SIGINT ignored, and then
        # so would Snakemake and its jobs
        proc = subprocess.Popen(
            cmd,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )
    runs = results / "impact" / "runs"
    deadline = time.time() + 120
    # kill once Snakemake has recorded a finished run (a run's summary.csv comes before
    # its pictures and before Snakemake's own record of the job)
    while time.time() < deadline and "Finished job" not in log.read_text():
        time.sleep(0.05)
    assert "Finished job" in log.read_text(), "no run finished within 120 s"
    time.sleep(0.3)  # the next runs are going now
    if sig == "SIGINT":
        # Ctrl-C in a terminal: SIGINT to the whole foreground process group (Snakemake and
        # its jobs)
        os.killpg(proc.pid, signal.SIGINT)
    else:
        os.kill(proc.pid, getattr(signal, sig))
    proc.wait(timeout=120)
    engines = ["pgrep", "-f", f"liggghts-agglo.*{results}"]
    # after SIGKILL its jobs go on (nobody tells them): wait for them as a user would; after
    # SIGINT/SIGTERM the engines must be gone within seconds
    deadline = time.time() + (120 if sig == "SIGKILL" else 5)
    quiet_since = time.time()
    # no engine for 5 s in a row (a job that is still starting has not spawned its engine yet)
    while time.time() < deadline and (sig != "SIGKILL" or time.time() - quiet_since < 5):
        if subprocess.run(engines, stdout=subprocess.DEVNULL).returncode == 0:
            quiet_since = time.time()
        elif sig != "SIGKILL":
            break
        time.sleep(0.2)
    for run in runs.iterdir():
        present = {name for name in RUN_OUTPUTS if (run / name).exists()}
        assert not (present - {"params.json"}) or present == set(
            RUN_OUTPUTS
        ), f"partial outputs in {run}: {present}"
    leftover = subprocess.run(engines, stdout=subprocess.PIPE, text=True)
    assert leftover.returncode != 0, f"engine processes left: {leftover.stdout}"
    finished_before = len(list(runs.glob("*/summary.csv")))
    assert finished_before < 6 or sig == "SIGKILL", log.read_text()[-3000:]
    subprocess.run([*cmd, "--unlock"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    dry = subprocess.run(
        [*cmd, "-n", "--rerun-incomplete"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    # the missing points, plus those Snakemake saw start but not end (their outputs are
    # complete, being written atomically, but it has no record of them); never all six
    planned = planned_jobs(dry.stdout).get("impact_run", 0)
    assert 6 - finished_before <= planned < 6, dry.stdout[-3000:]
    rerun = subprocess.run(
        [*cmd, "--rerun-incomplete"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    assert rerun.returncode == 0, rerun.stdout[-3000:]
    a = _comparable(slow_sweep)
    b = _comparable(results / "impact" / "summary.csv")
    pd.testing.assert_frame_equal(a, b, check_exact=False, rtol=1e-12)


DEBIAN_SNAKEMAKE = Path("/usr/bin/snakemake")


def test_debian_snakemake_7_runs_the_sweep(tmp_path: Path) -> None:
    """The workflow also runs on Debian's Snakemake 7.21 (installed by ./setup.sh)."""
    assert DEBIAN_SNAKEMAKE.exists(), "Debian's snakemake missing: ./setup.sh installs it"
    version = subprocess.run([str(DEBIAN_SNAKEMAKE), "--version"], stdout=subprocess.PIPE, text=True).stdout
    assert version.startswith("7."), version
    config = tiny_config(tmp_path / "results")
    config["scenes"]["impact"]["sweep"] = {"gamma": [1.0, 14.4]}
    configfile = tmp_path / "config.yaml"
    configfile.write_text(yaml.safe_dump(config))
    base = [
        str(DEBIAN_SNAKEMAKE),
        "--snakefile",
        str(ROOT / "Snakefile"),
        "--directory",
        str(ROOT),
        "--configfile",
        str(configfile),
    ]
    lint = subprocess.run(
        [*base, "--lint"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300
    )
    assert lint.returncode == 0, lint.stdout[-3000:]
    run = subprocess.run(
        [*base, "--cores", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600
    )
    assert run.returncode == 0, run.stdout[-3000:]
    assert len(pd.read_csv(tmp_path / "results" / "impact" / "summary.csv")) == 2
    assert (tmp_path / "results" / "figures" / "impact_master_curves.png").exists()


def test_log_to_removes_the_outputs_of_a_job_that_fails(tmp_path: Path) -> None:
    """A job that stops with an exception (failure, Ctrl-C, SIGTERM) leaves none of its
    outputs, even those written before the exception; a job that succeeds keeps them."""
    from agglo.workflow import log_to

    a, b, p = tmp_path / "a.csv", tmp_path / "b.csv", tmp_path / "params.json"
    with pytest.raises(KeyboardInterrupt):
        with log_to(tmp_path / "job.log", outputs={"a": str(a), "b": [str(b)], "params": str(p)}):
            a.write_text("x")
            p.write_text("{}")
            raise KeyboardInterrupt
    assert not a.exists() and not b.exists()
    assert p.exists()  # which point was tried: kept for failed_points
    assert "removed the partial output" in (tmp_path / "job.log").read_text()
    with log_to(tmp_path / "job2.log", outputs={"a": str(a)}):
        a.write_text("x")
    assert a.exists()


# deck or YADE-script names for a schema parameter, and names that mean something else there
ALIASES = {("raft", "kn"): "kn_yade", ("raft", "seed"): "realization", ("compression", "Ep"): "Ep1"}
OTHER_MEANING = {
    ("compression", "bonds")
}  # a bond file in the deck and the script, a bond rule in the schema


def _schema_defaults(scene: str) -> dict[str, object]:
    from agglo.workflow import scene_defaults

    out: dict[str, object] = {}
    for section in ("fixed", "agglomerate", "bed"):
        try:
            out.update(scene_defaults(scene, section))
        except KeyError:
            pass
    return out


def _same(a: object, b: object) -> bool:
    try:
        return float(a) == pytest.approx(float(b), rel=1e-12)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return str(a) == str(b)


@pytest.mark.parametrize("scene", list(REGISTRY))
def test_defaults_are_written_once(scene: str) -> None:
    """The schema is the one source of defaults: the scene's Python defaults are the schema's,
    and every ``variable NAME index VALUE`` of the scene's deck and every entry of its YADE
    script's ``DEFAULTS`` that names a schema parameter holds the schema's default (the
    compression scene's strain was 0.15 in Python and 0.12 in the config and the YADE script)."""
    import ast
    import importlib

    module = importlib.import_module(f"agglo.scenes.{scene}")
    schema = _schema_defaults(scene)
    for name in ("FIXED_DEFAULTS", "AGGLOMERATE_DEFAULTS", "BED_DEFAULTS"):
        for key, value in getattr(module, name, {}).items():
            assert _same(value, schema[key]), (name, key)
    compared = []
    code = [ROOT / f for f in REGISTRY[scene].code]
    (deck_path,) = [f for f in code if f.suffix == ".in"]
    deck = deck_path.read_text()
    for name, value in re.findall(r"^variable\s+(\w+)\s+index\s+(\S+)", deck, re.M):
        key = ALIASES.get((scene, name), name)
        if key in schema and (scene, name) not in OTHER_MEANING:
            assert _same(value, schema[key]), (deck_path.name, name, value, schema[key])
            compared.append(name)
    for script in [f for f in code if f.suffix == ".py"]:
        found = re.search(r"^DEFAULTS = (\{.*?\n\})", script.read_text(), re.M | re.S)
        assert found, script
        for name, value in ast.literal_eval(found.group(1)).items():
            key = ALIASES.get((scene, name), name)
            if key in schema and (scene, name) not in OTHER_MEANING:
                assert _same(value, schema[key]), (script.name, name, value, schema[key])
                compared.append(f"yade:{name}")
    assert len(compared) >= 4, compared  # the deck (and script) share parameters with the schema


def test_test_tiers_from_measured_durations(tmp_path: Path) -> None:
    """The tiers of conftest.py: a pytest --durations log summed per test (setup + call +
    teardown), a test at most FAST_SECONDS (1 s) marked fast, a slower or an unmeasured one slow."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("update_durations", ROOT / "tests" / "update_durations.py")
    module = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(module)
    log = (
        "============ slowest durations ============\n"
        "12.50s call     tests/test_a.py::test_slow[x-1]\n"
        "0.50s setup    tests/test_a.py::test_slow[x-1]\n"
        "0.60s call     tests/test_b.py::test_quick\n"
        "0.30s teardown tests/test_b.py::test_quick\n"
        "0.00s setup    tests/test_b.py::test_instant\n"
    )
    d = module.durations(log)
    assert d == pytest.approx({"tests/test_a.py::test_slow[x-1]": 13.0, "tests/test_b.py::test_quick": 0.9,
                               "tests/test_b.py::test_instant": 0.0})  # fmt: skip
    from conftest import FAST_SECONDS, measured_durations

    path = tmp_path / "durations.txt"
    path.write_text("# header\n" + "".join(f"{s} {n}\n" for n, s in d.items()))
    back = measured_durations(path)
    assert back == pytest.approx(d)
    assert [n for n, s in back.items() if s <= FAST_SECONDS] == [
        "tests/test_b.py::test_quick",
        "tests/test_b.py::test_instant",
    ]
