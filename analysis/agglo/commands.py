"""The ``agglo`` subcommands for what a user does by hand: make, run, analyse, figure.

Each goes through the same functions as the Snakemake rules (the scripts in
``workflows/scripts/``), with the parameters, units and defaults of the
configuration schema (``workflows/config/schema.yaml``): a value not given on
the command line comes from the scene's section of
``workflows/config/default.yaml`` (or of ``--config FILE``), then from the
schema's default.
"""

from __future__ import annotations

import argparse
import glob
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from .paths import repo_root


def load_schema() -> dict[str, Any]:
    """The configuration schema (a dict)."""
    return yaml.safe_load((repo_root() / "workflows" / "config" / "schema.yaml").read_text())


def load_config(path: str | Path | None) -> dict[str, Any]:
    """A sweep configuration (default: ``workflows/config/default.yaml``)."""
    path = Path(path) if path else repo_root() / "workflows" / "config" / "default.yaml"
    return yaml.safe_load(Path(path).read_text())


def section_schema(scene: str, section: str, schema: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The ``properties`` of one section (``fixed``, ``agglomerate``, ``bed``) of a scene."""
    schema = schema or load_schema()
    return dict(schema["definitions"][scene]["properties"][section].get("properties", {}))


def _type_of(spec: Mapping[str, Any]) -> Callable[[str], Any]:
    kind = spec.get("type")
    if kind == "integer":
        return int
    if kind == "number":
        return float
    if kind == "boolean":
        return lambda s: s.lower() in ("1", "true", "yes", "on")
    return str


def add_section_options(
    parser: argparse.ArgumentParser, scene: str, section: str, defaults: Mapping[str, Any], title: str
) -> list[str]:
    """One ``--NAME VALUE`` option per parameter of a schema section; returns the names."""
    group = parser.add_argument_group(title)
    names = []
    for name, spec in section_schema(scene, section).items():
        if "type" not in spec and "enum" not in spec:
            continue  # arrays and objects: config file only
        default = defaults.get(name, spec.get("default"))
        what = spec.get("description", "")
        shown = "required (no default)" if default is None else f"default {default!r}"
        choices = spec.get("enum")
        group.add_argument(
            f"--{name}",
            type=_type_of(spec) if not choices else str,
            choices=choices,
            default=None,
            metavar=name.upper() if not choices else None,
            help=f"{what} ({shown})".strip(),
        )
        names.append(name)
    return names


def given(args: argparse.Namespace, names: Sequence[str]) -> dict[str, Any]:
    """The options of ``names`` that were given on the command line."""
    return {n: getattr(args, n) for n in names if getattr(args, n, None) is not None}


# ----------------------------------------------------------------- run


def run_scene_point(
    scene: str,
    point: Mapping[str, Any],
    fixed: Mapping[str, Any],
    inputs_cfg: Mapping[str, Any],
    engine: Mapping[str, Any],
    out_dir: Path,
    which: str | None = None,
    data: Path | None = None,
) -> Any:
    """Run one point of a scene into ``out_dir`` exactly as the scene's Snakemake rule does.

    The scene's input (agglomerate, bed) is made into ``out_dir/input`` from
    ``inputs_cfg`` unless ``data`` names one made before (with its ``.json``).
    """
    from .scenes.registry import scene as find_scene

    sc = find_scene(scene)
    outputs = {k: str(out_dir / v) for k, v in sc.outputs.items()}
    if sc.input is not None and sc.input.shared and data is None:
        data = out_dir / "input" / f"{sc.input.kind}{sc.input.suffix}"
        data.parent.mkdir(parents=True, exist_ok=True)
        sc.make_input(dict(inputs_cfg), data)
    return sc.run(point, fixed, engine, outputs, which=which, data=data, inputs=inputs_cfg)


# ----------------------------------------------------------------- figure / analyse


def figure(scene: str, results: Path) -> list[Path]:
    """Redraw a scene's figure (and refit) from ``results/<scene>/summary.csv``, as its rule does."""
    from .scenes.registry import scene as find_scene

    results = Path(results)
    return find_scene(scene).draw(results / scene, results / "figures")


def analyse(scene: str, results: Path) -> Path:
    """Collect the finished runs of a scene under ``results`` into ``<scene>/summary.csv`` (as the
    collect rule does) and redraw its figure; runs without a summary are skipped and named."""
    from .scenes.registry import scene as find_scene
    from .workflow import collect_summaries

    sc = find_scene(scene)
    runs = sorted(glob.glob(sc.run_dir(results, "*", "*")))
    summaries = sorted(f"{r}/summary.csv" for r in runs if Path(r, "summary.csv").exists())
    if not summaries:
        raise SystemExit(f"agglo analyse: no finished run of {scene} under {results / scene}")
    missing = [r for r in runs if not (Path(r) / "summary.csv").exists()]
    for r in missing:
        print(f"agglo analyse: {r} has no summary (unfinished or failed): skipped")
    collect_summaries(summaries, results / scene / "summary.csv")
    figure(scene, results)
    return results / scene / "summary.csv"
