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
from dataclasses import dataclass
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


# ----------------------------------------------------------------- make


@dataclass
class Maker:
    """A generator of a scene's input: scene, schema section, and how to call it."""

    scene: str
    section: str
    help: str
    make: Callable[[dict[str, Any], Path], Any]


def _make_impact(cfg: dict[str, Any], out: Path) -> Any:
    from .scenes.impact import generate_agglomerate

    return generate_agglomerate(cfg, data=out, info=out.with_suffix(".json"))


def _make_bed(cfg: dict[str, Any], out: Path) -> Any:
    from .scenes.erosion import build_bed

    return build_bed(cfg, data=out, info=out.with_suffix(".json"))


def _make_cca(cfg: dict[str, Any], out: Path) -> Any:
    """OUT.csv: the unit-radius table (what the rule makes); OUT.data: also the LIGGGHTS data file
    of spheres of the default sweep's radius and density (``fixed.radius``, ``fixed.density``)."""
    from .scenes.shear_fragmentation import FIXED_DEFAULTS, generate_agglomerate, write_scaled_data

    table = out if out.suffix == ".csv" else out.with_suffix(".csv")
    report = generate_agglomerate(cfg, table=table, info=out.with_suffix(".json"))
    if out.suffix == ".data":
        fixed = {**FIXED_DEFAULTS, **(load_config(None)["scenes"]["shear_fragmentation"].get("fixed") or {})}
        write_scaled_data(table, float(fixed["radius"]), float(fixed["density"]), out)
    return report


def _make_bonded(cfg: dict[str, Any], out: Path) -> Any:
    from .scenes.compression import generate_agglomerate

    return generate_agglomerate(cfg, out.with_suffix(""))


MAKERS: dict[str, Maker] = {
    "impact-agglomerate": Maker(
        "impact",
        "agglomerate",
        "wet agglomerate of the impact paper (LIGGGHTS data file OUT and OUT's .json report)",
        _make_impact,
    ),
    "erosion-bed": Maker(
        "erosion",
        "bed",
        "sheared bed with two wet agglomerates of the erosion paper (data file OUT and .json)",
        _make_bed,
    ),
    "cca-agglomerate": Maker(
        "shear_fragmentation",
        "agglomerate",
        "CCA fractal agglomerate of the shear-fragmentation paper (OUT.csv: unit radius; OUT.data: also the data file for the default radius)",
        _make_cca,
    ),
    "bonded-agglomerate": Maker(
        "compression",
        "agglomerate",
        "bonded agglomerate of the BPM paper (OUT as prefix: .data, _bonds.txt, _particles.csv, _bonds.csv, .json)",
        _make_bonded,
    ),
}


# ----------------------------------------------------------------- run


@dataclass
class Runner:
    """One scene point: its input maker, its outputs (as the rule names them), its call."""

    maker: str | None
    outputs: dict[str, str]
    engines: tuple[str, ...] = ("liggghts",)


RUNNERS: dict[str, Runner] = {
    "impact": Runner(
        "impact-agglomerate",
        {
            "summary": "summary.csv",
            "series": "timeseries.csv",
            "stress": "sigma_zz.csv",
            "params": "params.json",
        },
    ),
    "erosion": Runner(
        "erosion-bed",
        {
            "summary": "summary.csv",
            "series": "timeseries.csv",
            "erosion": "cumulative_erosion.csv",
            "params": "params.json",
        },
    ),
    "shear_fragmentation": Runner(
        "cca-agglomerate",
        {"summary": "summary.csv", "series": "timeseries.csv", "params": "params.json"},
    ),
    "raft": Runner(
        None,
        {"summary": "summary.csv", "clusters": "clusters.csv", "euler": "euler.csv", "params": "params.json"},
        ("liggghts", "yade"),
    ),
    "compression": Runner(
        None,
        {"summary": "summary.csv", "curve": "curve.csv", "params": "params.json"},
        ("liggghts", "yade"),
    ),
}


def run_scene_point(
    scene: str,
    point: Mapping[str, Any],
    fixed: Mapping[str, Any],
    inputs_cfg: Mapping[str, Any],
    engine: Mapping[str, Any],
    out_dir: Path,
    which: str = "liggghts",
    data: Path | None = None,
) -> Any:
    """Run one point of a scene into ``out_dir`` exactly as the scene's Snakemake rule does.

    The scene's input (agglomerate, bed) is made into ``out_dir/input`` from
    ``inputs_cfg`` unless ``data`` names one made before (with its ``.json``).
    """
    runner = RUNNERS[scene]
    outputs = {k: str(out_dir / v) for k, v in runner.outputs.items()}
    if runner.maker and data is None:
        maker = MAKERS[runner.maker]
        suffix = ".csv" if scene == "shear_fragmentation" else ".data"
        data = out_dir / "input" / f"{runner.maker}{suffix}"
        data.parent.mkdir(parents=True, exist_ok=True)
        maker.make(dict(inputs_cfg), data)
    point, fixed = dict(point), dict(fixed)
    if scene == "impact":
        from .scenes.impact import run_point

        return run_point(point, fixed, engine, data, Path(data).with_suffix(".json"), outputs)
    if scene == "erosion":
        from .scenes.erosion import run_point as erosion_run

        return erosion_run(point, fixed, engine, data, Path(data).with_suffix(".json"), outputs)
    if scene == "shear_fragmentation":
        from .scenes.shear_fragmentation import run_point as shear_run

        return shear_run(point, fixed, engine, data, Path(data).with_suffix(".json"), outputs)
    if scene == "raft":
        from .scenes.raft import run_point as raft_run

        return raft_run(point, fixed, engine, which, outputs)
    from .scenes.compression import sweep_point

    return sweep_point(point, dict(inputs_cfg), fixed, engine, which, outputs)


# ----------------------------------------------------------------- figure / analyse


def figure(scene: str, results: Path) -> list[Path]:
    """Redraw a scene's figure (and refit) from ``results/<scene>/summary.csv``, as its rule does."""
    figures = results / "figures"
    if scene == "impact":
        from .scenes.impact import master_curves

        master_curves(
            results / "impact" / "summary.csv",
            figures / "impact_master_curves.png",
            results / "impact" / "fit.csv",
        )
        return [figures / "impact_master_curves.png"]
    if scene == "erosion":
        from .scenes.erosion import master_curve

        master_curve(
            results / "erosion" / "summary.csv",
            figures / "erosion_master_curve.png",
            results / "erosion" / "fit.csv",
        )
        return [figures / "erosion_master_curve.png"]
    if scene == "shear_fragmentation":
        from .scenes.shear_fragmentation import master_curves as shear_curves

        out = figures / "shear_fragmentation_master_curves.png"
        shear_curves(results / scene / "summary.csv", out, results / scene / "fit.csv")
        return [out]
    if scene == "raft":
        from .scenes.raft import master_curves as raft_curves

        clusters = sorted(glob.glob(str(results / "raft" / "*" / "runs" / "*" / "clusters.csv")))
        out = figures / "raft_cluster_statistics.png"
        raft_curves(clusters, results / "raft" / "summary.csv", figure=out, fit=results / "raft" / "fit.csv")
        return [out]
    from .scenes.compression import figures as compression_figures

    curves = sorted(glob.glob(str(results / "compression" / "*" / "runs" / "*" / "curve.csv")))
    out = figures / "compression_breakage.png"
    compression_figures(results / "compression" / "summary.csv", curves, out)
    return [out]


def analyse(scene: str, results: Path) -> Path:
    """Collect the finished runs of a scene under ``results`` into ``<scene>/summary.csv`` (as the
    collect rule does) and redraw its figure; runs without a summary are skipped and named."""
    from .workflow import collect_summaries

    pattern = "*/runs/*/summary.csv" if scene in ("raft", "compression") else "runs/*/summary.csv"
    summaries = sorted(glob.glob(str(results / scene / pattern)))
    if not summaries:
        raise SystemExit(f"agglo analyse: no finished run of {scene} under {results / scene}")
    runs = sorted(glob.glob(str(results / scene / pattern.replace("/summary.csv", ""))))
    missing = [r for r in runs if not (Path(r) / "summary.csv").exists()]
    for r in missing:
        print(f"agglo analyse: {r} has no summary (unfinished or failed): skipped")
    collect_summaries(summaries, results / scene / "summary.csv")
    figure(scene, results)
    return results / scene / "summary.csv"
