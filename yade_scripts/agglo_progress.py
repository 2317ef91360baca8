"""Progress of a YADE script: one updating line for a person, machine lines for agglo's runner.

``agglo.yade.run_script`` sets ``AGGLO_PROGRESS=1``; the script then prints
``AGGLO_PROGRESS step=N`` lines, which the runner turns into its own progress
lines.  Without it (the YADE console, ``yade -x`` by hand) a terminal gets one
line that updates in place (step, steps/s, time left); output to a file or a
pipe gets a line at every tenth of the run.
"""

from __future__ import annotations

import math
import os
import sys
import time


class Progress:
    """Call with the current step (``O.iter``) as often as wanted."""

    def __init__(self, total: int, label: str, first_step: int = 0) -> None:
        self.total = max(int(total), 1)
        self.label = label
        self.first = int(first_step)
        self.machine = os.environ.get("AGGLO_PROGRESS") == "1"
        self.tty = sys.stdout.isatty()
        self.start = time.time()
        self.tenth = 0

    def line(self, step: int) -> str:
        """The human-readable line at ``step``."""
        done = max(int(step) - self.first, 0)
        elapsed = time.time() - self.start
        rate = done / elapsed if elapsed > 0 else 0.0
        left = (self.total - done) / rate if rate > 0 else math.nan
        eta = f"~{left:.0f} s left" if math.isfinite(left) else "time left unknown"
        pct = 100.0 * min(done / self.total, 1.0)
        return f"{self.label}: step {done}/{self.total} ({pct:.0f} %), {rate:.0f} steps/s, {eta}"

    def __call__(self, step: int) -> None:
        if self.machine:
            print(f"AGGLO_PROGRESS step={int(step)}", flush=True)
            return
        done = max(int(step) - self.first, 0)
        if self.tty:
            end = "\n" if done >= self.total else ""
            print("\r" + self.line(step).ljust(78), end=end, flush=True)
        elif done * 10 >= (self.tenth + 1) * self.total:
            self.tenth = done * 10 // self.total
            print(self.line(step), flush=True)
