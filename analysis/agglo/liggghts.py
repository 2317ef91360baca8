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
from typing import Any

from .paths import launcher


class LiggghtsError(RuntimeError):
    """A LIGGGHTS run failed; ``log`` holds the tail of its output."""

    def __init__(self, message: str, log: str) -> None:
        super().__init__(f"{message}\n--- last output ---\n{log}")
        self.message = message
        self.log = log

    def __reduce__(self) -> tuple[type, tuple[str, str]]:
        # picklable with both arguments: a failed run in a process pool (benchmarks, sweeps)
        # reaches the caller as itself instead of breaking the pool
        return (type(self), (self.message, self.log))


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


class Progress:
    """Progress of a LIGGGHTS run from its thermo output: steps done, steps/s, time left.

    Thermo lines are the lines of numbers after a ``Step ...`` header; their
    first number is the step (YADE scripts print ``AGGLO_PROGRESS step=N``
    instead).  A step that goes down (``reset_timestep``)
    starts a new run whose steps add to those before.  On a terminal a bar
    is redrawn at most every 0.5 s; otherwise (a log) a line is written at
    most every ``interval`` seconds, and one at the end.

    Parameters
    ----------
    total : int
        Steps of all runs of the deck together (an upper bound is fine).
    label : str
        What runs (e.g. ``impact run gamma=1, v0=4``).
    interval : float
        Seconds between two log lines.
    stream : file, optional
        Where to write (default: ``sys.stderr``).
    """

    def __init__(self, total: int, label: str = "", interval: float = 30.0, stream: Any = None) -> None:
        import sys
        import time

        self.total = max(1, int(total))
        self.label = label
        self.interval = interval
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.start = time.time()
        self.last = self.start
        self.offset = 0
        self.step = 0
        self.previous = -1
        self.in_thermo = False
        self.lines = 0

    def done(self) -> int:
        """Steps done so far, over all runs."""
        return self.offset + self.step

    def feed(self, line: str) -> None:
        """One line of the run's output."""
        import time

        words = line.split()
        if words[:1] == ["Step"]:
            self.in_thermo = True
            return
        if words[:1] == ["AGGLO_PROGRESS"] and len(words) > 1 and words[1].startswith("step="):
            # the YADE scripts' progress lines (absolute iteration counts)
            self.in_thermo = True
            words = [words[1][len("step=") :]]
        if not self.in_thermo or not words:
            return
        try:
            step = int(words[0])
        except ValueError:
            self.in_thermo = False
            return
        if step < self.previous:
            self.offset += self.previous
        self.previous = step
        self.step = step
        now = time.time()
        if self.done() > 0 and now - self.last >= (0.5 if self.tty else self.interval):
            self.last = now
            self.report(now)

    def text(self, now: float) -> str:
        """The progress line: steps, per cent, steps/s and the estimated time left."""
        done = min(self.done(), self.total)
        elapsed = max(now - self.start, 1e-9)
        rate = done / elapsed
        left = (self.total - done) / rate if rate > 0 else float("inf")
        eta = f"~{left:.0f} s left" if left != float("inf") else "time left unknown"
        return f"{self.label}: step {done}/{self.total} ({100 * done / self.total:.0f} %), {rate:.0f} steps/s, {eta}"

    def report(self, now: float) -> None:
        """Write the line (redraw the bar on a terminal)."""
        if self.tty:
            self.stream.write("\r" + self.text(now)[:150])
        else:
            self.stream.write("progress: " + self.text(now) + "\n")
        self.stream.flush()
        self.lines += 1

    def finish(self) -> None:
        """The closing line."""
        import time

        now = time.time()
        self.step = max(self.step, 0)
        if self.tty:
            self.stream.write("\r" + self.text(now)[:150] + "\n")
        else:
            self.stream.write(f"progress: {self.label}: {self.done()} steps in {now - self.start:.1f} s\n")
        self.stream.flush()
        self.lines += 1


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
    progress: Progress | None = None,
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
    progress : Progress, optional
        Fed with the run's output as it comes.

    Returns
    -------
    RunResult
        Exit status and output.
    """
    exe = str(executable) if executable else str(launcher())
    cmd: list[str] = mpirun_prefix(nprocs)
    # LIGGGHTS' screen output to a pipe is block-buffered: its thermo lines would come in
    # bursts (a progress estimate from the first burst was 30x too long) and a run killed
    # on its time limit would lose the last of them; line buffering keeps them in step
    stdbuf = shutil.which("stdbuf")
    if stdbuf:
        cmd += [stdbuf, "-oL"]
    cmd += [exe, "-in", str(Path(deck).resolve()), "-log", "log.liggghts", "-echo", "none"]
    for name, value in (variables or {}).items():
        text = repr(float(value)) if isinstance(value, float) else str(value)
        cmd += ["-var", name, text]
    cmd += list(extra_args)
    result = run_bounded(cmd, workdir, timeout, progress=progress)
    if check and (result.returncode != 0 or result.error_message()):
        raise LiggghtsError(f"LIGGGHTS run of {deck} {result.failure(timeout)}", result.output[-4000:])
    return result


def run_with_engine(
    deck: str | Path,
    workdir: str | Path,
    variables: Mapping[str, object],
    engine: Mapping[str, object],
    total_steps: int | None = None,
    label: str = "",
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
        ``timeout_s`` (default 1800), ``progress_s`` (seconds between two
        progress lines in a log, default 30), ``vtk_every`` (steps between
        LIGGGHTS' own VTK dumps, ``dump custom/vtk``, into ``vtk/`` next to
        the run's work folder; default 0: none).
    total_steps : int, optional
        Steps of the deck's runs together: with it, progress (steps/s, time
        left) is shown while the run goes (:class:`Progress`).
    label : str
        The run's name in the progress lines.

    Returns
    -------
    RunResult
        Exit status and output (raises :class:`LiggghtsError` on failure).
    """
    from .paths import repo_root

    exe = Path(str(engine.get("liggghts", "build/liggghts-agglo")))
    if int(engine.get("vtk_every", 0)):  # type: ignore[call-overload]
        variables = {**dict(variables), "vtkevery": int(engine["vtk_every"])}  # type: ignore[call-overload]
    return run_deck(
        deck,
        workdir,
        variables,
        nprocs=int(engine.get("mpi_ranks", 1)),  # type: ignore[arg-type]
        timeout=float(engine.get("timeout_s", 1800)),  # type: ignore[arg-type]
        executable=exe if exe.is_absolute() else repo_root() / exe,
        progress=(
            Progress(total_steps, label or Path(deck).stem, float(engine.get("progress_s", 30.0)))  # type: ignore[arg-type]
            if total_steps
            else None
        ),
    )


def _die_with_parent() -> None:  # pragma: no cover - runs in the child before exec
    """Child side of :func:`run_bounded`: SIGKILL when the parent (the Python driver) dies."""
    import ctypes
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def run_bounded(
    cmd: Sequence[str],
    workdir: str | Path,
    timeout: float,
    progress: Progress | None = None,
    extra_env: Mapping[str, str] | None = None,
) -> RunResult:
    """Run a command in ``workdir`` (created if missing), killed with SIGKILL after ``timeout`` s.

    The command runs in its own process group (LIGGGHTS ignores SIGTERM, and
    ``mpirun`` has children): on the time limit, and whenever this process
    is interrupted (SIGINT, or SIGTERM once :class:`agglo.workflow.log_to`
    has turned it into an exception), the whole group gets SIGKILL; if this
    process itself is killed, the kernel sends SIGKILL to the command
    (``PR_SET_PDEATHSIG``).  Nothing of a run outlives its driver.  stdout
    and stderr are captured together (and fed line by line to ``progress``);
    a run past its limit returns code 137. ``extra_env`` adds variables to the command's
    environment.
    """
    import os
    import signal
    import threading

    work = Path(workdir)
    work.mkdir(parents=True, exist_ok=True)
    env = None
    if "SLURM_STEP_ID" in os.environ:
        # inside a SLURM job step (Snakemake's slurm executor runs each job under srun):
        # Debian's Open MPI has no SLURM PMI, and sees a direct launch by srun in these
        # variables; without them a serial run is a singleton and mpirun launches on this node
        env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "PMI_", "PMIX_"))}
    if extra_env:
        env = {**(os.environ if env is None else env), **extra_env}
    proc = subprocess.Popen(
        list(cmd),
        cwd=work,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        errors="replace",
        stdin=subprocess.DEVNULL,
        start_new_session=True,
        preexec_fn=_die_with_parent,
    )
    chunks: list[str] = []

    def read() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            chunks.append(line)
            if progress is not None:
                progress.feed(line)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()

    def kill_group() -> None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass

    try:
        try:
            code = proc.wait(timeout=timeout + 1)
        except subprocess.TimeoutExpired:
            kill_group()
            proc.wait()
            code = 137
    except BaseException:
        kill_group()
        proc.wait()
        raise
    kill_group()  # stray children of mpirun, if any
    reader.join(timeout=10)
    if progress is not None:
        progress.finish()
    return RunResult(code, "".join(chunks), work)


def have_mpirun() -> bool:
    """Return whether ``mpirun`` is on ``PATH``."""
    return shutil.which("mpirun") is not None
