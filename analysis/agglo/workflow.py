"""Helpers of the Snakemake workflow: sweep expansion, atomic outputs."""

from __future__ import annotations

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
        return [float(v) for v in axis]
    if isinstance(axis, Mapping) and "log" in axis:
        lo, hi, n = axis["log"]
        return [_round(v) for v in np.logspace(np.log10(lo), np.log10(hi), int(n))]
    if isinstance(axis, Mapping) and "lin" in axis:
        lo, hi, n = axis["lin"]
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
    import jsonschema

    scenes_schema = schema["properties"]["scenes"]["properties"]
    for scene, cfg in (config.get("scenes") or {}).items():
        if scene not in scenes_schema or not isinstance(cfg, Mapping):
            continue
        scene_schema = schema.get("definitions", {}).get(scene) or scenes_schema[scene]
        if "$ref" in scene_schema:
            scene_schema = schema["definitions"][scene_schema["$ref"].rsplit("/", 1)[-1]]
        for axis, spec in (cfg.get("sweep") or {}).items():
            found = axis_parameter_schema(scene_schema, axis)
            where = f"scenes.{scene}.sweep.{axis}"
            if found is None:
                raise ValueError(f"config: {where} sweeps no known parameter of scene {scene!r}")
            section, pschema = found
            pschema.pop("default", None)
            what = pschema.pop("description", None)
            for value in expand_axis(spec):
                v: float | int = (
                    int(value) if pschema.get("type") == "integer" and float(value).is_integer() else value
                )
                try:
                    jsonschema.validate(v, pschema)
                except jsonschema.ValidationError as err:
                    allowed = ", ".join(
                        f"{k} {pschema[k]!r}"
                        for k in (
                            "type",
                            "minimum",
                            "exclusiveMinimum",
                            "maximum",
                            "exclusiveMaximum",
                            "enum",
                        )
                        if k in pschema
                    )
                    raise ValueError(
                        f"config: {where} value {value!r} is not allowed: {err.message}; "
                        f"{axis} ({what or section + '.' + axis}) allows {allowed}"
                    ) from None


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
    finished run goes to both.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def __enter__(self) -> log_to:
        import sys

        self.path.parent.mkdir(parents=True, exist_ok=True)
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
        sys.stdout, sys.stderr = self._saved
        self._file.close()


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
