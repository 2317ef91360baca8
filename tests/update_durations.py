"""Write tests/durations.txt (the test tiers of conftest.py) from a pytest log.

    .venv/bin/python -m pytest --durations=0 --durations-min=0 -q | tee pytest.log
    .venv/bin/python tests/update_durations.py pytest.log

Each test's time is the sum of its setup, call and teardown lines.
"""

from __future__ import annotations

import re
import sys
from collections import defaultdict
from pathlib import Path

LINE = re.compile(r"^\s*([0-9.]+)s\s+(setup|call|teardown)\s+(\S.*?)\s*$")


def durations(log: str) -> dict[str, float]:
    """``node id -> seconds`` summed over the phases of every ``--durations`` line in ``log``."""
    out: dict[str, float] = defaultdict(float)
    for line in log.splitlines():
        m = LINE.match(line)
        if m:
            out[m.group(3)] += float(m.group(1))
    return dict(out)


def main() -> None:
    measured = durations(Path(sys.argv[1]).read_text())
    if not measured:
        raise SystemExit(
            f"{sys.argv[1]}: no --durations lines (run pytest with --durations=0 --durations-min=0)"
        )
    target = Path(__file__).resolve().parent / "durations.txt"
    lines = ["# seconds node-id (setup + call + teardown), written by tests/update_durations.py"]
    lines += [f"{s:.3f} {node}" for node, s in sorted(measured.items())]
    target.write_text("\n".join(lines) + "\n")
    sys.path.insert(0, str(target.parent))
    from conftest import FAST_SECONDS

    fast = [s for s in measured.values() if s <= FAST_SECONDS]
    print(
        f"{target}: {len(measured)} tests, {len(fast)} fast (<= {FAST_SECONDS:g} s, {sum(fast):.0f} s in all)"
    )


if __name__ == "__main__":
    main()
