"""Helpers of the Snakemake workflow: sweep expansion, atomic outputs."""

from __future__ import annotations

import math

import functools
import itertools
import json
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd


def _round(value: float, digits: int = 4) -> float:
    """Round to ``digits`` significant digits (readable directory names)."""
    if value == 0 or not np.isfinite(value):
        return float(value)
    return float(f"{value:.{digits}g}")


def point_label(point: Mapping[str, Any]) -> str:
    """A parameter point as ``gamma=1, v0=4`` (log lines, progress, pictures)."""
    return ", ".join(f"{k}={float(v):g}" for k, v in point.items())


def expand_axis(axis: Any) -> list[float]:
    """Values of one sweep axis.

    Parameters
    ----------
    axis : list or dict
        A list of numbers, ``{"log": [lo, hi, n]}`` (log-spaced) or
        ``{"lin": [lo, hi, n]}``.

    Returns
    -------
    list of float
        The values, rounded to 4 significant digits.
    """
    if isinstance(axis, (list, tuple)):
        values = [float(v) for v in axis]
        bad = [v for v in values if not math.isfinite(v)]
        if bad:
            raise ValueError(f"sweep axis {list(axis)!r} is not allowed: {bad[0]!r} is not a finite number")
        return values
    for kind in ("log", "lin"):
        if isinstance(axis, Mapping) and kind in axis:
            lo, hi, n = (float(v) for v in axis[kind])
            if not (math.isfinite(lo) and math.isfinite(hi)):
                raise ValueError(
                    f"sweep axis {{{kind}: {axis[kind]!r}}} is not allowed: lo and hi must be finite"
                )
            if not (n.is_integer() and n >= 1):
                raise ValueError(
                    f"sweep axis {{{kind}: {axis[kind]!r}}} is not allowed: the count n = {n:g} must be an integer >= 1"
                )
            if kind == "log":
                if not (lo > 0 and hi > 0):
                    raise ValueError(
                        f"sweep axis {{log: {axis[kind]!r}}} is not allowed: lo and hi must be > 0"
                    )
                return [_round(v) for v in np.logspace(np.log10(lo), np.log10(hi), int(n))]
            return [_round(v) for v in np.linspace(lo, hi, int(n))]
    raise ValueError(
        f"sweep axis {axis!r} is not allowed: use a list, {{log: [lo, hi, n]}} or {{lin: [lo, hi, n]}}"
    )


def axis_parameter_schema(scene_schema: Mapping[str, Any], axis: str) -> tuple[str, dict[str, Any]] | None:
    """The schema of the parameter a sweep axis sets: the property ``axis`` of one of the
    scene's parameter sections (``fixed``, ``agglomerate``, ``bed``), and that section's name."""
    for section in ("fixed", "agglomerate", "bed"):
        props = scene_schema.get("properties", {}).get(section, {}).get("properties", {})
        if axis in props:
            return section, dict(props[axis])
    return None


@functools.lru_cache(maxsize=None)
def _schema() -> dict[str, Any]:
    """The config schema, read and parsed once per process (every scene module asks at import)."""
    import yaml

    from .paths import repo_root

    return yaml.safe_load((repo_root() / "workflows" / "config" / "schema.yaml").read_text())


def scene_defaults(scene: str, section: str) -> dict[str, Any]:
    """The defaults of one section (``fixed``, ``agglomerate``, ``bed``) of a scene, from
    ``workflows/config/schema.yaml``: the one place a default is written (a fresh dict each call).

    Raises
    ------
    KeyError
        For a scene or section the schema does not have.
    """
    import copy

    found = scene_schema_of(_schema(), scene)
    if found is None or section not in found["properties"]:
        raise KeyError(f"the config schema has no section {section!r} for scene {scene!r}")
    props = found["properties"][section].get("properties", {})
    return {name: copy.deepcopy(spec["default"]) for name, spec in props.items() if "default" in spec}


def scene_schema_of(schema: Mapping[str, Any], scene: str) -> Mapping[str, Any] | None:
    """The schema of one scene's config section (``$ref`` resolved), or None for an unknown scene."""
    scenes_schema = schema["properties"]["scenes"]["properties"]
    if scene not in scenes_schema:
        return None
    found = schema.get("definitions", {}).get(scene) or scenes_schema[scene]
    if "$ref" in found:
        found = schema["definitions"][found["$ref"].rsplit("/", 1)[-1]]
    return found


def check_parameter(where: str, name: str, value: Any, pschema: Mapping[str, Any]) -> None:
    """One parameter value against its schema: finite if a number, then type, range and choices.

    Raises
    ------
    ValueError
        ``<where> value <v> is not allowed: <why>; <name> (<description>) allows <type, range>``.
    """
    import jsonschema

    pschema = dict(pschema)
    pschema.pop("default", None)
    what = pschema.pop("description", None)
    allowed = ", ".join(
        f"{k} {pschema[k]!r}"
        for k in ("type", "minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum", "enum")
        if k in pschema
    )
    tail = f"{name} ({what or name}) allows {allowed or 'any value'}"
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError(f"{where} value {value!r} is not allowed: it must be a finite number; {tail}")
    v: Any = value
    if pschema.get("type") == "integer" and isinstance(value, float) and value.is_integer():
        v = int(value)
    try:
        jsonschema.validate(v, pschema)
    except jsonschema.ValidationError as err:
        raise ValueError(f"{where} value {value!r} is not allowed: {err.message}; {tail}") from None


def validate_section(
    schema: Mapping[str, Any], scene: str, section: str, values: Mapping[str, Any], where: str
) -> None:
    """Check the given parameters of one section (``fixed``, ``agglomerate``, ``bed`` ...) of a
    scene against the schema: the path of ``agglo run``, ``agglo make`` and the sweep axes.

    Parameters
    ----------
    where : str
        How the values were given, for the message (``--``-options, ``scenes.impact.fixed``).
    """
    found = scene_schema_of(schema, scene)
    props = (found or {}).get("properties", {}).get(section, {}).get("properties", {})
    for name, value in values.items():
        if name in props and value is not None:
            check_parameter(f"{where} {name}", name, value, props[name])


def validate_sweep_axes(config: Mapping[str, Any], schema: Mapping[str, Any]) -> None:
    """Check every value of every sweep axis against the schema of the parameter it sweeps.

    One schema definition per parameter serves both places: a value in a
    sweep axis must be allowed where the parameter is given once (``fixed``,
    ``agglomerate`` or ``bed``).  Runs before any job (the Snakefile calls it
    after the schema validation), so a bad value fails the dry run.

    Raises
    ------
    ValueError
        Naming the axis (``scenes.<scene>.sweep.<axis>``), the value and the
        allowed range; also for an axis without a parameter schema.
    """
    for scene, cfg in (config.get("scenes") or {}).items():
        scene_schema = scene_schema_of(schema, scene)
        if scene_schema is None or not isinstance(cfg, Mapping):
            continue
        for axis, spec in (cfg.get("sweep") or {}).items():
            found = axis_parameter_schema(scene_schema, axis)
            where = f"scenes.{scene}.sweep.{axis}"
            if found is None:
                raise ValueError(f"config: {where} sweeps no known parameter of scene {scene!r}")
            section, pschema = found
            try:
                values = expand_axis(spec)
            except ValueError as exc:
                raise ValueError(f"config: {where}: {exc}") from None
            for value in values:
                check_parameter(f"config: {where}", axis, value, pschema)


def sweep_table(sweep: Mapping[str, Any]) -> pd.DataFrame:
    """Cartesian product of the sweep axes, one row per parameter point.

    Columns keep the order of the config, so that the run directories read
    ``gamma~1.0/eta~0.01/v0~1.0``.
    """
    names = list(sweep)
    values = [expand_axis(sweep[name]) for name in names]
    return pd.DataFrame(list(itertools.product(*values)), columns=names)


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write a file so that it either exists complete or not at all."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_csv(path: str | Path, table: pd.DataFrame) -> None:
    """Atomic :meth:`pandas.DataFrame.to_csv` (no index)."""
    atomic_write_text(path, table.to_csv(index=False))


def atomic_write_json(path: str | Path, data: Any) -> None:
    """Atomic JSON dump (sorted keys, indented)."""
    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=True, default=float) + "\n")


class log_to:
    """Send stdout and stderr to a log file (and keep a copy on the terminal).

    Used by the Snakemake scripts so that each job has its log; a line per
    finished run goes to both.  Also:

    - an exclusive lock on ``<log>.lock`` for the job's lifetime: a job of
      the same output whose Snakemake was killed (SIGKILL leaves its jobs
      running) finishes before a rerun's job of it starts, so two never
      write one run's files at the same time (the kernel drops the lock when
      a process dies);
    - SIGTERM becomes an exception (exit status 143), so that the run's
      cleanup — killing the engine's process group, removing temporary files —
      happens as on SIGINT;
    - ``outputs`` (the job's output files, a mapping name -> path(s)):
      removed if the job ends with an exception (a failure, Ctrl-C, SIGTERM),
      so that an interrupted job never leaves part of its tables (each is
      written atomically, but a job writes several one after the other); the
      names in ``keep`` stay (``params``: the run's parameters, which tell
      :func:`failed_points` which point was tried).
    """

    def __init__(self, path: str | Path, outputs: Any = None, keep: tuple[str, ...] = ("params",)) -> None:
        self.path = Path(path)
        self.outputs: list[Path] = []
        if outputs is not None:
            items = [v for k, v in outputs.items() if k not in keep] if hasattr(outputs, "items") else outputs
            for item in items:
                if isinstance(item, (list, tuple)):
                    self.outputs.extend(Path(x) for x in item)
                else:
                    self.outputs.append(Path(item))

    def __enter__(self) -> log_to:
        import fcntl
        import signal
        import sys

        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = open(self.path.with_name(self.path.name + ".lock"), "a+")
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            print(
                f"{self.path}: an earlier job of this output is still running; waiting for it",
                file=sys.stderr,
            )
            fcntl.flock(self._lock, fcntl.LOCK_EX)

        def terminate(signum: int, frame: object) -> None:
            raise SystemExit(128 + signum)

        try:
            signal.signal(signal.SIGTERM, terminate)
        except ValueError:  # not the main thread
            pass
        self._file = open(self.path, "w")
        self._saved = (sys.stdout, sys.stderr)
        sys.stdout = _Tee(self._file, self._saved[0])
        sys.stderr = _Tee(self._file, self._saved[1])
        return self

    def __exit__(self, *exc: object) -> None:
        import sys
        import traceback

        if exc[0] is not None:
            traceback.print_exception(*exc, file=self._file)  # type: ignore[arg-type]
            for out in self.outputs:
                if out.is_file():
                    out.unlink()
                    print(f"removed the partial output {out}", file=self._file)
        sys.stdout, sys.stderr = self._saved
        self._file.close()
        self._lock.close()  # releases the lock


class _Tee:
    def __init__(self, *streams: Any) -> None:
        self.streams = streams

    def write(self, text: str) -> int:
        for s in self.streams:
            s.write(text)
            s.flush()
        return len(text)

    def flush(self) -> None:
        for s in self.streams:
            s.flush()


def collect_summaries(paths: list[str], output: str | Path) -> pd.DataFrame:
    """Concatenate one-row run summaries (each with its parameters) into one table.

    Parameters
    ----------
    paths : list of str
        ``summary.csv`` files of the runs.
    output : str or pathlib.Path
        Table to write (atomically).

    Returns
    -------
    pandas.DataFrame
        One row per run.
    """
    from tqdm import tqdm

    tables = [
        pd.read_csv(p) for p in tqdm(paths, desc="collecting runs", unit="run", file=__import__("sys").stderr)
    ]
    table = pd.concat(tables, ignore_index=True) if tables else pd.DataFrame()
    atomic_write_csv(output, table)
    print(f"collected {len(table)} runs into {output}")
    return table


def failed_points(results: str | Path) -> pd.DataFrame:
    """Sweep points whose run has a log but no summary, with the reason from the log.

    Run jobs log to ``logs/<scene>_run/[<engine>/]<point>.log`` and write
    ``<scene>/[<engine>/]runs/<point>/summary.csv`` last; a point with the
    first and without the second failed (or was interrupted).

    Returns
    -------
    pandas.DataFrame
        Columns ``scene engine point reason log`` (engine empty for
        single-engine scenes), one row per failed point.
    """
    import re

    results = Path(results)
    rows = []
    for log in sorted((results / "logs").glob("*_run/**/*.log")):
        rel = log.relative_to(results / "logs")
        scene = rel.parts[0][: -len("_run")]
        engine = rel.parts[1] if len(rel.parts) == 3 else ""
        run = results / scene / engine / "runs" / log.stem if engine else results / scene / "runs" / log.stem
        if (run / "summary.csv").exists():
            continue
        lines = [ln.strip() for ln in log.read_text(errors="replace").splitlines() if ln.strip()]
        hits = [
            ln for ln in lines if re.search(r"error|timed out|failed|exception|killed", ln, re.IGNORECASE)
        ]
        reason = (hits[-1] if hits else lines[-1] if lines else "no output (interrupted before it started)")[
            :300
        ]
        rows.append({"scene": scene, "engine": engine, "point": log.stem, "reason": reason, "log": str(log)})
    return pd.DataFrame(rows, columns=["scene", "engine", "point", "reason", "log"])


def format_failed_points(table: pd.DataFrame) -> str:
    """The failed points as lines for the end of a sweep (empty string when none)."""
    if table.empty:
        return ""
    lines = [f"failed points ({len(table)}):"]
    for r in table.itertuples():
        where = f"{r.scene}" + (f" [{r.engine}]" if r.engine else "")
        lines.append(f"  {where} {r.point}: {r.reason}  (log: {r.log})")
    return "\n".join(lines)
