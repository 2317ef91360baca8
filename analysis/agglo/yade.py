"""Running YADE scripts headless (``yade -n -x``), bounded in time."""

from __future__ import annotations

import shutil
from collections.abc import Sequence
from pathlib import Path

from .liggghts import RunResult, run_bounded


class YadeError(RuntimeError):
    """A YADE run failed; ``log`` holds the tail of its output."""

    def __init__(self, message: str, log: str) -> None:
        super().__init__(f"{message}\n--- last output ---\n{log}")
        self.log = log


def yade_executable() -> str:
    """The ``yade`` program (Debian package ``yade``)."""
    exe = shutil.which("yade")
    if not exe:
        raise FileNotFoundError("yade not found: apt-get install yade python3-yade")
    return exe


def run_script(
    script: str | Path,
    workdir: str | Path,
    args: Sequence[object] = (),
    timeout: float = 600.0,
    threads: int = 1,
    check: bool = True,
    total_steps: int | None = None,
    label: str = "",
    progress_s: float = 30.0,
) -> RunResult:
    """Run a YADE script headless.

    Parameters
    ----------
    script : str or pathlib.Path
        The Python script for YADE.
    workdir : str or pathlib.Path
        Folder to run in (created if missing).
    args : sequence
        Arguments after the script (``sys.argv[1:]`` inside it).
    timeout : float
        Wall-clock limit [s]; the run is killed with SIGKILL after it.
    threads : int
        ``-j`` threads of YADE.
    check : bool
        Raise :class:`YadeError` on failure.
    total_steps, label, progress_s
        With ``total_steps``: progress lines from the script's
        ``AGGLO_PROGRESS step=N`` lines (:class:`agglo.liggghts.Progress`), which the
        script prints because this sets ``AGGLO_PROGRESS=1``
        (``yade_scripts/agglo_progress.py``; without it a script shows one updating line).

    Returns
    -------
    RunResult
        Exit status and output.
    """
    cmd = [
        yade_executable(),
        "-n",
        "-j",
        str(threads),
        "-x",
        str(Path(script).resolve()),
        *[str(a) for a in args],
    ]
    from .liggghts import Progress

    progress = Progress(total_steps, label or Path(script).stem, progress_s) if total_steps else None
    extra = {"AGGLO_PROGRESS": "1"} if total_steps else None
    result = run_bounded(cmd, workdir, timeout, progress=progress, extra_env=extra)
    if check and result.returncode != 0:
        raise YadeError(f"YADE run of {script} {result.failure(timeout)}", result.output[-4000:])
    return result
