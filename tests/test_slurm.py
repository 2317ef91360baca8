"""The SLURM profiles on a real SLURM: a one-node cluster on localhost.

The fixture starts munged, slurmctld and slurmd (Debian's slurm-wlm 22.05)
with their own configuration (``/etc/slurm/slurm.conf``, written only where
none exists, removed at the end), sockets and spool in a temporary folder,
as root and without systemd, and stops them by their pids at the end, also
when a test fails.  A tiny impact sweep (one point with 2 MPI ranks) then runs
through each profile: Debian's Snakemake 7.21 with ``workflows/profiles/slurm/v7``
(``--cluster sbatch``) and Snakemake 9 with ``workflows/profiles/slurm/v8``
(the executor plugin; without an accounting daemon it queries ``squeue``).
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import ROOT, SNAKEMAKE

pytestmark = pytest.mark.slurm

DAEMONS = ("munged", "slurmctld", "slurmd")


def _have_slurm() -> str | None:
    missing = [d for d in DAEMONS if shutil.which(d) is None and not Path(f"/usr/sbin/{d}").exists()]
    if missing:
        return f"{', '.join(missing)} not installed (./setup.sh installs slurm-wlm and munge)"
    if os.geteuid() != 0:
        return "the one-node SLURM is started as root"
    return None


def _stale_own_conf(conf: Path) -> bool:
    """Whether ``conf`` was left by an earlier run of this fixture that was killed.

    Such a file names the cluster ``agglotest`` and daemons whose pid files are gone or name
    no running process; a configuration of a real SLURM, or of a run still going, is neither.

    Parameters
    ----------
    conf : Path
        The SLURM configuration found at the standard place.

    Returns
    -------
    bool
        True when the file can be replaced.
    """
    text = conf.read_text(errors="replace")
    if "ClusterName=agglotest" not in text.splitlines()[:1]:
        return False
    for line in text.splitlines():
        key, _, value = line.partition("=")
        if key in ("SlurmctldPidFile", "SlurmdPidFile"):
            pidfile = Path(value)
            try:
                os.kill(int(pidfile.read_text().split()[0]), 0)
            except (OSError, ValueError, IndexError):
                continue
            return False  # a daemon of that run is alive
    return True


@pytest.fixture(scope="module")
def slurm(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, str]]:
    why = _have_slurm()
    if why:
        pytest.fail(why)
    base = tmp_path_factory.mktemp("slurm")
    host = socket.gethostname().split(".")[0]
    for d in ("spool", "state", "log", "munge"):
        (base / d).mkdir()
    sock = base / "munge" / "munge.socket"
    # the standard place: the executor plugin's job steps (srun inside the job) read it there,
    # they do not get SLURM_CONF; never over a machine's own configuration
    conf = Path("/etc/slurm/slurm.conf")
    if conf.exists() and not _stale_own_conf(conf):
        pytest.fail(f"{conf} exists (a real SLURM here?): the test does not replace it")
    conf.parent.mkdir(parents=True, exist_ok=True)
    cpus = os.cpu_count() or 2
    conf.write_text(f"""ClusterName=agglotest
SlurmctldHost={host}
AuthType=auth/munge
AuthInfo=socket={sock}
CredType=cred/munge
ProctrackType=proctrack/linuxproc
ReturnToService=2
SlurmctldPidFile={base}/slurmctld.pid
SlurmdPidFile={base}/slurmd.pid
SlurmdSpoolDir={base}/spool
StateSaveLocation={base}/state
SlurmctldPort=16917
SlurmdPort=16918
SlurmUser=root
SlurmdUser=root
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=3600
MpiDefault=none
SlurmctldLogFile={base}/log/slurmctld.log
SlurmdLogFile={base}/log/slurmd.log
NodeName={host} CPUs={cpus} RealMemory=4000 State=UNKNOWN
PartitionName=agglo Nodes={host} Default=YES MaxTime=INFINITE State=UP
""")
    env = dict(os.environ, SLURM_CONF=str(conf))
    pids: list[int] = []
    try:
        subprocess.run(
            ["munged", "--force", f"--socket={sock}", f"--pid-file={base}/munge/munged.pid",
             f"--log-file={base}/munge/munged.log", f"--seed-file={base}/munge/seed",
             "--key-file=/etc/munge/munge.key"],
            check=True, env=env,
        )  # fmt: skip
        pids.append(int((base / "munge" / "munged.pid").read_text()))
        subprocess.run(["slurmctld", "-f", str(conf)], check=True, env=env)
        subprocess.run(["slurmd", "-f", str(conf)], check=True, env=env)
        for name in ("slurmctld", "slurmd"):
            for _ in range(100):
                if (base / f"{name}.pid").exists():
                    break
                time.sleep(0.1)
            pids.append(int((base / f"{name}.pid").read_text()))
        for _ in range(100):
            out = subprocess.run(
                ["sinfo", "-h", "-o", "%t"], env=env, stdout=subprocess.PIPE, text=True
            ).stdout
            if out.strip() == "idle":
                break
            time.sleep(0.2)
        else:
            pytest.fail(
                f"the SLURM node did not come up: {(base / 'log' / 'slurmctld.log').read_text()[-2000:]}"
            )
        yield {"SLURM_CONF": str(conf), "base": str(base)}
    finally:
        conf.unlink(missing_ok=True)
        for pid in reversed(pids):
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        time.sleep(1)
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def _config(results: Path) -> dict:
    from test_workflow import tiny_config

    config = tiny_config(results, mpi_ranks=2)  # every point runs on 2 MPI ranks
    config["scenes"]["impact"]["sweep"] = {"gamma": [1.0, 14.4], "v0": [2.0]}
    return config


def _check(results: Path) -> None:
    table = pd.read_csv(results / "impact" / "summary.csv")
    assert len(table) == 2 and table["v_i"].gt(0).all()
    assert (results / "figures" / "impact_master_curves.png").stat().st_size > 10_000


def test_v7_profile_with_debian_snakemake_7(slurm: dict[str, str], tmp_path: Path) -> None:
    results = tmp_path / "results"
    configfile = tmp_path / "config.yaml"
    configfile.write_text(yaml.safe_dump(_config(results)))
    env = dict(os.environ, SLURM_CONF=slurm["SLURM_CONF"])
    proc = subprocess.run(
        ["/usr/bin/snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(ROOT),
         "--configfile", str(configfile), "--profile", str(ROOT / "workflows" / "profiles" / "slurm" / "v7"),
         "--jobs", "4"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=900,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-4000:]
    assert "Submitted batch job" in proc.stdout or "external jobid" in proc.stdout
    _check(results)


def test_v8_profile_with_snakemake_9_and_the_executor_plugin(slurm: dict[str, str], tmp_path: Path) -> None:
    results = tmp_path / "results"
    configfile = tmp_path / "config.yaml"
    configfile.write_text(yaml.safe_dump(_config(results)))
    env = dict(os.environ, SLURM_CONF=slurm["SLURM_CONF"])
    proc = subprocess.run(
        [*SNAKEMAKE, "--snakefile", str(ROOT / "Snakefile"), "--directory", str(ROOT),
         "--configfile", str(configfile), "--profile", str(ROOT / "workflows" / "profiles" / "slurm" / "v8"),
         "--jobs", "4", "--slurm-status-command", "squeue"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=900,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-4000:]
    assert "SLURM" in proc.stdout or "slurm" in proc.stdout
    _check(results)
