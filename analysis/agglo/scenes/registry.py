"""The scenes: one entry each, read by the CLI, the Snakemake rules, validation and pictures.

A scene is its module ``agglo.scenes.<name>`` (its deck or YADE script, inputs, run, figure)
plus one :class:`Scene` line in :data:`SCENES`.  The module provides

- ``sweep_run(req)``: one sweep point (a :class:`RunRequest`) into ``req.outputs`` (the files
  of :attr:`Scene.outputs`), as the scene's run rule does; a scene with a shared input may give
  ``run_point(point, fixed, engine, data, info, outputs)`` instead;
- its figure: the function :attr:`Scene.master_curve` names, ``(summary, figure, fit)``, or
  ``draw_figures(scene_dir, figures_dir, runs)`` where the figure reads the runs' own files;
- its input (agglomerate, bed), where it has one: the function :attr:`SceneInput.maker`
  names, ``(cfg, data, info)``, or ``make_input(cfg, out)``;
- ``validation_tables(sweep, results, dest, figure)``: the tables a validation sweep writes
  beyond the summary, figure and fit (optional).

This module imports nothing heavy: the Snakefile reads it on every start.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any


@dataclass(frozen=True)
class SceneInput:
    """The input a scene's runs share (an agglomerate, a bed), made by ``agglo make KIND``."""

    kind: str
    """The ``agglo make`` kind."""
    section: str
    """The schema section of its parameters."""
    help: str
    """One line for ``agglo make``'s usage."""
    suffix: str = ".data"
    """The file a run reads (its report: the same stem, ``.json``)."""
    shared: bool = True
    """Made once and read by every run (``agglo run --data``); else each run builds its own
    from the section (with the point's values of its keys)."""
    maker: str | None = None
    """Its module's generator of ``(cfg, data, info)`` (the input rule calls it; ``agglo make``
    too unless the module has a ``make_input(cfg, out)``)."""


@dataclass(frozen=True)
class RunRequest:
    """One sweep point as a scene's ``sweep_run`` receives it."""

    point: dict[str, Any]
    fixed: dict[str, Any]
    engine: dict[str, Any]
    outputs: dict[str, str]
    which: str
    """The engine."""
    data: str | Path | None = None
    """The shared input's file, where the scene has one."""
    info: str | Path | None = None
    """The shared input's report (default: ``data`` with the suffix .json)."""
    inputs: dict[str, Any] = field(default_factory=dict)
    """The config's section of the input (for scenes that build it per run)."""

    @property
    def info_path(self) -> Path:
        """The input's report."""
        if self.data is None:
            raise ValueError(
                "this scene's run needs its input: give data (agglo run --data, or the rule's input)"
            )
        return Path(self.info) if self.info is not None else Path(self.data).with_suffix(".json")


@dataclass(frozen=True)
class Scene:
    """What the tools know of one scene."""

    name: str
    engines: tuple[str, ...]
    """Engines its runs can use, the default first."""
    code: tuple[str, ...]
    """Decks and YADE scripts its runs execute, relative to the repository (rule inputs)."""
    outputs: Mapping[str, str] = field(default_factory=dict)
    """A run's files: key (as ``run_point`` and the rule name them) -> file name."""
    figures: tuple[str, ...] = ()
    """Its figures under ``results/figures/``."""
    figure_runs: str | None = None
    """The file of each run its figure reads besides the summary (a rule input), if any."""
    fit: bool = True
    """Whether its figure rule writes ``results/<scene>/fit.csv``."""
    master_curve: str | None = "master_curves"
    """Its module's figure function of ``(summary, figure, fit)``; None: ``draw_figures``."""
    input: SceneInput | None = None
    report_category: str = ""
    """The Snakemake report's category of its figures."""
    validation_tables: str | None = None
    """``module:function`` writing a validation sweep's own tables (see the module's doc)."""
    priority: str = ""
    """How long its runs are ("long", "medium", "short"): Snakemake starts the longest first."""
    mpi: bool = True
    """Whether a run takes ``engine.mpi_ranks`` cores (LIGGGHTS under MPI); else one."""

    @property
    def module(self) -> ModuleType:
        """``agglo.scenes.<name>``, imported on first use."""
        return importlib.import_module(f"agglo.scenes.{self.name}")

    @property
    def per_engine(self) -> bool:
        """Whether its runs lie under ``<scene>/<engine>/runs`` (more than one engine)."""
        return len(self.engines) > 1

    def run_dir(self, results: str | Path, point: str, engine: str = "{engine}") -> str:
        """The folder of one run: ``results/<scene>/runs/<point>``, with ``/<engine>`` before
        ``runs`` for a scene of several engines (``point``, ``engine``: names or patterns)."""
        middle = f"{engine}/runs" if self.per_engine else "runs"
        return f"{results}/{self.name}/{middle}/{point}"

    def run(
        self,
        point: Mapping[str, Any],
        fixed: Mapping[str, Any],
        engine: Mapping[str, Any],
        outputs: Mapping[str, str],
        *,
        which: str | None = None,
        data: str | Path | None = None,
        info: str | Path | None = None,
        inputs: Mapping[str, Any] | None = None,
    ) -> Any:
        """One sweep point, as the scene's run rule does: ``which`` engine (default the first),
        ``data`` its shared input (``info`` the input's report, default beside it), ``inputs``
        the config's section of that input."""
        which = which or self.engines[0]
        if which not in self.engines:
            raise ValueError(f"{self.name}: engine = {which!r} is not one of {list(self.engines)}")
        req = RunRequest(
            dict(point), dict(fixed), dict(engine), dict(outputs), which, data, info, dict(inputs or {})
        )
        if hasattr(self.module, "sweep_run"):
            return self.module.sweep_run(req)
        # the convention of a scene whose runs share an input
        return self.module.run_point(req.point, req.fixed, req.engine, req.data, req.info_path, req.outputs)

    def draw(
        self, scene_dir: str | Path, figures_dir: str | Path, runs: Sequence[str | Path] | None = None
    ) -> list[Path]:
        """Its figures from ``scene_dir`` (``results/<scene>``: the summary, the fit it writes)
        into ``figures_dir``; ``runs``: the run folders to draw (default: every finished one)."""
        scene_dir, figures_dir = Path(scene_dir), Path(figures_dir)
        if self.master_curve is None:
            folders = None if runs is None else [Path(r) for r in runs]
            return self.module.draw_figures(scene_dir, figures_dir, folders)
        out = figures_dir / self.figures[0]
        getattr(self.module, self.master_curve)(scene_dir / "summary.csv", out, scene_dir / "fit.csv")
        return [out]

    def make_input(self, cfg: Mapping[str, Any], out: str | Path) -> Any:
        """Make its input into ``out``, its report beside it (``agglo make``; see :class:`SceneInput`)."""
        if self.input is None:
            raise ValueError(f"{self.name} has no input to make")
        if hasattr(self.module, "make_input"):
            return self.module.make_input(dict(cfg), Path(out))
        return self.generate(cfg, out, Path(out).with_suffix(".json"))

    def generate(self, cfg: Mapping[str, Any], data: str | Path, info: str | Path) -> Any:
        """Make its input ``data`` and report ``info`` (the input rule's two files)."""
        if self.input is None or self.input.maker is None:
            raise ValueError(f"{self.name} has no input generator of (cfg, data, info)")
        return getattr(self.module, self.input.maker)(dict(cfg), data, info)


SCENES: dict[str, Scene] = {
    s.name: s
    for s in (
        Scene(
            "impact",
            ("liggghts",),
            ("workflows/decks/impact.in",),
            {
                "summary": "summary.csv",
                "series": "timeseries.csv",
                "stress": "sigma_zz.csv",
                "params": "params.json",
            },
            ("impact_master_curves.png",),
            input=SceneInput(
                "impact-agglomerate",
                "agglomerate",
                "wet agglomerate of the impact paper (LIGGGHTS data file OUT and OUT's .json report)",
                maker="generate_agglomerate",
            ),
            report_category="impact of wet agglomerates",
            priority="long",
            validation_tables="agglo.validation:impact_tables",
        ),
        Scene(
            "erosion",
            ("liggghts",),
            ("workflows/decks/erosion.in",),
            {
                "summary": "summary.csv",
                "series": "timeseries.csv",
                "erosion": "cumulative_erosion.csv",
                "params": "params.json",
            },
            ("erosion_master_curve.png",),
            master_curve="master_curve",
            input=SceneInput(
                "erosion-bed",
                "bed",
                "sheared bed with two wet agglomerates of the erosion paper (data file OUT and .json)",
                maker="build_bed",
            ),
            report_category="erosion of wet agglomerates",
            priority="long",
        ),
        Scene(
            "shear_fragmentation",
            ("liggghts",),
            ("workflows/decks/shear_fragmentation.in",),
            {"summary": "summary.csv", "series": "timeseries.csv", "params": "params.json"},
            ("shear_fragmentation_master_curves.png",),
            input=SceneInput(
                "cca-agglomerate",
                "agglomerate",
                "CCA fractal agglomerate of the shear-fragmentation paper (OUT.csv: unit radius; "
                "OUT.data: also the data file for the default radius)",
                suffix=".csv",
                maker="generate_agglomerate",
            ),
            report_category="shear fragmentation",
            priority="short",
            validation_tables="agglo.validation:shear_fragmentation_tables",
        ),
        Scene(
            "raft",
            ("liggghts", "yade"),
            ("workflows/decks/raft2d.in", "yade_scripts/raft2d.py"),
            {
                "summary": "summary.csv",
                "clusters": "clusters.csv",
                "euler": "euler.csv",
                "params": "params.json",
            },
            ("raft_cluster_statistics.png",),
            figure_runs="clusters.csv",
            master_curve=None,
            report_category="2D wet rafts",
            priority="medium",
            mpi=False,
            validation_tables="agglo.validation:raft_tables",
        ),
        Scene(
            "compression",
            ("liggghts", "yade"),
            ("workflows/decks/compression.in", "yade_scripts/compression.py"),
            {"summary": "summary.csv", "curve": "curve.csv", "params": "params.json"},
            ("compression_breakage.png",),
            figure_runs="curve.csv",
            fit=False,
            master_curve=None,
            input=SceneInput(
                "bonded-agglomerate",
                "agglomerate",
                "bonded agglomerate of the BPM paper (OUT as prefix: .data, _bonds.txt, _particles.csv, "
                "_bonds.csv, .json)",
                shared=False,
            ),
            report_category="compression (bonded agglomerates)",
            mpi=False,
            validation_tables="agglo.validation:compression_validation_tables",
        ),
    )
}
"""Every scene, in the order the tools list them."""

MAKERS: dict[str, Scene] = {s.input.kind: s for s in SCENES.values() if s.input is not None}
"""The scenes by the ``agglo make`` kind of their input."""


def scene(name: str) -> Scene:
    """The scene called ``name``; a ValueError naming the scenes there are otherwise."""
    if name not in SCENES:
        raise ValueError(f"scene = {name!r} is not one of {list(SCENES)}")
    return SCENES[name]


def scene_of_sweep(sweep: str) -> Scene:
    """The scene of a sweep named ``<scene>`` or ``<scene>_<arm>`` (the longest name that fits)."""
    fits = [s for s in SCENES.values() if sweep == s.name or sweep.startswith(s.name + "_")]
    if not fits:
        raise ValueError(f"sweep = {sweep!r} names no scene: it must begin with one of {list(SCENES)}")
    return max(fits, key=lambda s: len(s.name))


def resolve(ref: str) -> Any:
    """The object ``module:name`` names."""
    module, _, name = ref.partition(":")
    return getattr(importlib.import_module(module), name)
