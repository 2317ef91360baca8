"""Running LIGGGHTS decks through the ``liggghts-agglo`` launcher.

Every run is bounded: LIGGGHTS ignores SIGTERM, so a run that outlives its
time limit is killed with SIGKILL (``timeout -s KILL``).
"""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from .paths import launcher


class LiggghtsError(RuntimeError):
    """A LIGGGHTS run failed; ``log`` holds the tail of its output."""

    def __init__(self, message: str, log: str) -> None:
        super().__init__(f"{message}\n--- last output ---\n{log}")
        self.log = log


@dataclass
class RunResult:
    """Outcome of one LIGGGHTS run.

    Attributes
    ----------
    returncode : int
        Exit status of the launcher (or of ``mpirun``).
    output : str
        Everything the run printed (stdout and stderr).
    workdir : pathlib.Path
        Folder the run ran in.
    """

    returncode: int
    output: str
    workdir: Path

    def failure(self, timeout: float) -> str:
        """'timed out (limit ...)' or 'failed (exit N)', for error messages."""
        # run_bounded's limit: 137 (also -9 and 124 of earlier versions)
        if self.returncode in (124, 137, -9):
            return f"timed out (limit {timeout:g} s)"
        return f"failed (exit {self.returncode})"

    def error_message(self) -> str | None:
        """Return the first ``ERROR`` line LIGGGHTS printed, if any."""
        for line in self.output.splitlines():
            if "ERROR" in line:
                return line.strip()
        return None


def mpirun_prefix(nprocs: int) -> list[str]:
    """Return the ``mpirun`` words for ``nprocs`` ranks (empty for serial).

    ``--oversubscribe`` lets a 2-rank run go on a machine with fewer free
    slots; ``--allow-run-as-root`` is added when running as root (CI, docker).
    """
    if nprocs <= 1:
        return []
    import os

    words = ["mpirun", "-np", str(nprocs), "--oversubscribe"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        words.append("--allow-run-as-root")
    return words


def run_deck(
    deck: str | Path,
    workdir: str | Path,
    variables: Mapping[str, object] | None = None,
    nprocs: int = 1,
    timeout: float = 300.0,
    extra_args: Sequence[str] = (),
    check: bool = True,
    executable: str | Path | None = None,
) -> RunResult:
    """Run a LIGGGHTS input deck.

    Parameters
    ----------
    deck : str or pathlib.Path
        Path of the input deck.
    workdir : str or pathlib.Path
        Folder to run in (created if missing); relative output paths of the
        deck land here.
    variables : mapping, optional
        ``-var NAME VALUE`` pairs; floats are written with full precision.
    nprocs : int
        MPI ranks; 1 runs without ``mpirun``.
    timeout : float
        Wall-clock limit in seconds; the run is killed with SIGKILL after it.
    extra_args : sequence of str
        More command-line arguments for the launcher.
    check : bool
        Raise :class:`LiggghtsError` if the run fails.
    executable : str or pathlib.Path, optional
        Program to run instead of ``liggghts-agglo`` (e.g. ``/usr/bin/liggghts``).

    Returns
    -------
    RunResult
        Exit status and output.
    """
    exe = str(executable) if executable else str(launcher())
    cmd: list[str] = mpirun_prefix(nprocs)
    cmd += [exe, "-in", str(Path(deck).resolve()), "-log", "log.liggghts", "-echo", "none"]
    for name, value in (variables or {}).items():
        text = repr(float(value)) if isinstance(value, float) else str(value)
        cmd += ["-var", name, text]
    cmd += list(extra_args)
    result = run_bounded(cmd, workdir, timeout)
    if check and (result.returncode != 0 or result.error_message()):
        raise LiggghtsError(f"LIGGGHTS run of {deck} {result.failure(timeout)}", result.output[-4000:])
    return result


def run_with_engine(
    deck: str | Path, workdir: str | Path, variables: Mapping[str, object], engine: Mapping[str, object]
) -> RunResult:
    """Run a deck as a workflow config's ``engine`` section says.

    Parameters
    ----------
    deck : str or pathlib.Path
        Input deck.
    workdir : str or pathlib.Path
        Folder to run in.
    variables : mapping
        ``-var`` pairs.
    engine : mapping
        ``liggghts`` (launcher, relative to the repository root unless
        absolute; default ``build/liggghts-agglo``), ``mpi_ranks`` (default 1),
        ``timeout_s`` (default 1800).

    Returns
    -------
    RunResult
        Exit status and output (raises :class:`LiggghtsError` on failure).
    """
    from .paths import repo_root

    exe = Path(str(engine.get("liggghts", "build/liggghts-agglo")))
    return run_deck(
        deck,
        workdir,
        variables,
        nprocs=int(engine.get("mpi_ranks", 1)),  # type: ignore[arg-type]
        timeout=float(engine.get("timeout_s", 1800)),  # type: ignore[arg-type]
        executable=exe if exe.is_absolute() else repo_root() / exe,
    )


def _die_with_parent() -> None:  # pragma: no cover - runs in the child before exec
    """Child side of :func:`run_bounded`: SIGKILL when the parent (the Python driver) dies."""
    import ctypes
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def run_bounded(cmd: Sequence[str], workdir: str | Path, timeout: float) -> RunResult:
    """Run a command in ``workdir`` (created if missing), killed with SIGKILL after ``timeout`` s.

    The command runs in its own process group (LIGGGHTS ignores SIGTERM, and
    ``mpirun`` has children): on the time limit, and whenever this process
    is interrupted (SIGINT, or SIGTERM once :class:`agglo.workflow.log_to`
    has turned it into an exception), the whole group gets SIGKILL; if this
    process itself is killed, the kernel sends SIGKILL to the command
    (``PR_SET_PDEATHSIG``).  Nothing of a run outlives its driver.  stdout
    and stderr are captured together; a run past its limit returns code 137.
    """
    import os
    import signal

    work = Path(workdir)
    work.mkdir(parents=True, exist_ok=True)
    proc = subprocess.Popen(
        list(cmd),
        cwd=work,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        errors="replace",
        stdin=subprocess.DEVNULL,
        start_new_session=True,
        preexec_fn=_die_with_parent,
    )

    def kill_group() -> None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass

    try:
        output, _ = proc.communicate(timeout=timeout + 1)
        code = proc.returncode
    except subprocess.TimeoutExpired:
        kill_group()
        output, _ = proc.communicate()
        code = 137
    except BaseException:
        kill_group()
        proc.wait()
        raise
    kill_group()  # stray children of mpirun, if any
    return RunResult(code, output, work)


def have_mpirun() -> bool:
    """Return whether ``mpirun`` is on ``PATH``."""
    return shutil.which("mpirun") is not None
