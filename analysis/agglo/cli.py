"""Command line: ``agglo doctor | main-job | validate | make | run | dt | analyse | figure``."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from . import __version__

from .scenes.registry import MAKERS, SCENES


class ArgumentParser(argparse.ArgumentParser):
    """argparse with the agglo command's error format: ``agglo: <command>: <why>`` on one line
    (the argument and its value, as argparse words it), where to find the options, exit status 2."""

    def error(self, message: str) -> NoReturn:  # noqa: D102
        words = self.prog.split()
        where = f"agglo: {words[1]}: " if len(words) > 1 else "agglo: "
        self.exit(2, f"{where}{message}\nagglo: (`{self.prog} --help` lists the options)\n")


def _input_section(scene: str) -> str | None:
    """The schema section of the input a scene's runs share, or None."""
    inp = SCENES[scene].input
    return inp.section if inp else None


def _config_path(argv: Sequence[str]) -> str | None:
    for k, word in enumerate(argv):
        if word == "--config" and k + 1 < len(argv):
            return argv[k + 1]
        if word.startswith("--config="):
            return word.split("=", 1)[1]
    return None


def _make_parser(kind: str, argv: Sequence[str]) -> tuple[argparse.ArgumentParser, list[str]]:
    from .commands import add_section_options, load_config

    sc = MAKERS[kind]
    inp = sc.input
    assert inp is not None
    cfg = (load_config(_config_path(argv)).get("scenes", {}).get(sc.name) or {}).get(inp.section, {})
    parser = ArgumentParser(
        prog=f"agglo make {kind}",
        description=f"Make the {inp.help}. Parameters from the config schema; unset ones from "
        f"the {sc.name} scene's {inp.section} section of the config, then the schema.",
    )
    parser.add_argument("out", type=Path, help="output file (or prefix)")
    parser.add_argument("--config", help="a sweep config (default: workflows/config/default.yaml)")
    names = add_section_options(parser, sc.name, inp.section, cfg, f"{inp.section} parameters")
    return parser, names


def _run_parser(scene: str, argv: Sequence[str]) -> tuple[argparse.ArgumentParser, list[str], list[str]]:
    from .commands import add_section_options, load_config

    cfg = load_config(_config_path(argv)).get("scenes", {}).get(scene) or {}
    sweep = cfg.get("sweep", {})
    parser = ArgumentParser(
        prog=f"agglo run {scene}",
        description=f"Run one {scene} point into OUTDIR exactly as the Snakemake rule {scene}_run does "
        "(same function, same output files). Unset parameters come from the config's "
        f"scenes.{scene} (fixed values; a swept parameter takes its first value), then the schema.",
    )
    parser.add_argument("outdir", type=Path, help="folder for the run's tables")
    parser.add_argument("--config", help="a sweep config (default: workflows/config/default.yaml)")
    engines = SCENES[scene].engines
    parser.add_argument("--engine", choices=engines, default=engines[0], help="default: %(default)s")
    parser.add_argument("--mpi-ranks", type=int, default=None, help="MPI ranks of a LIGGGHTS run")
    parser.add_argument("--timeout", type=float, default=None, help="wall-clock limit of the run [s]")
    parser.add_argument(
        "--vtk-every",
        type=int,
        default=None,
        help="steps between LIGGGHTS VTK dumps into OUTDIR/vtk (0: none)",
    )
    if SCENES[scene].input is not None and SCENES[scene].input.shared:
        parser.add_argument("--data", type=Path, help="an input made before by `agglo make` (else made here)")
    from .workflow import expand_axis

    defaults = dict(cfg.get("fixed", {}))
    for axis, spec in sweep.items():
        defaults[axis] = expand_axis(spec)[0]  # as a point of the sweep
    fixed_names = add_section_options(parser, scene, "fixed", defaults, "run parameters (fixed section)")
    input_names: list[str] = []
    section = _input_section(scene)
    if section:
        group_defaults = dict(cfg.get(section, {}))
        for axis, spec in sweep.items():
            group_defaults[axis] = expand_axis(spec)[0]
        sub = ArgumentParser(add_help=False)
        names = add_section_options(sub, scene, section, group_defaults, "x")
        group = parser.add_argument_group(f"{section} parameters (the input the run makes)")
        for action in sub._actions:
            if action.dest in names:
                group.add_argument(
                    f"--{section}-{action.dest}",
                    dest=f"{section}_{action.dest}",
                    type=action.type,
                    choices=action.choices,
                    metavar=action.metavar,
                    help=action.help,
                )
        input_names = names
    return parser, fixed_names, input_names


def _cmd_make(argv: list[str]) -> int:
    from .commands import given, load_config

    if not argv or argv[0] in ("-h", "--help") or argv[0] not in MAKERS:
        print("usage: agglo make {" + ",".join(MAKERS) + "} OUT [--PARAM VALUE ...]")
        for kind, sc in MAKERS.items():
            print(f"  {kind:20s} {sc.input.help if sc.input else ''}")
        print("`agglo make KIND --help` lists the parameters, units and defaults.")
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    kind = argv[0]
    parser, names = _make_parser(kind, argv[1:])
    args = parser.parse_args(argv[1:])
    sc = MAKERS[kind]
    section = _input_section(sc.name)
    assert section is not None
    cfg = dict((load_config(args.config).get("scenes", {}).get(sc.name) or {}).get(section, {}))
    cfg.update(given(args, names))
    from .commands import load_schema
    from .workflow import validate_section

    validate_section(load_schema(), sc.name, section, cfg, "parameter")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    sc.make_input(cfg, args.out)
    return 0


def _cmd_run(argv: list[str]) -> int:
    from .commands import given, load_config, run_scene_point

    if not argv or argv[0] in ("-h", "--help") or argv[0] not in SCENES:
        print("usage: agglo run {" + ",".join(SCENES) + "} OUTDIR [--PARAM VALUE ...]")
        print("`agglo run SCENE --help` lists the parameters, units and defaults.")
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    scene = argv[0]
    parser, fixed_names, input_names = _run_parser(scene, argv[1:])
    args = parser.parse_args(argv[1:])
    config = load_config(args.config)
    cfg = config.get("scenes", {}).get(scene) or {}
    from .workflow import expand_axis

    sweep = cfg.get("sweep", {})
    fixed = dict(cfg.get("fixed", {}))
    fixed.update(given(args, fixed_names))
    section = _input_section(scene)
    inputs = dict(cfg.get(section, {})) if section else {}
    inputs.update(
        {
            n: getattr(args, f"{section}_{n}")
            for n in input_names
            if getattr(args, f"{section}_{n}") is not None
        }
    )
    point = {}
    for axis, spec in sweep.items():
        if axis in fixed and axis in given(args, fixed_names):
            point[axis] = fixed.pop(axis)
        elif section and axis in inputs and getattr(args, f"{section}_{axis}", None) is not None:
            point[axis] = inputs[axis]
        else:
            point[axis] = expand_axis(spec)[0]
            print(f"agglo run: {axis} = {point[axis]!r} (first value of the config's sweep axis)")
            fixed.pop(axis, None)
    # what the sweep refuses, the run refuses: every value against the schema
    from .commands import load_schema
    from .workflow import validate_section

    schema = load_schema()
    validate_section(schema, scene, "fixed", {**fixed, **point}, "parameter")
    if section:
        validate_section(schema, scene, section, {**inputs, **point}, "parameter")
    engine = dict(config.get("engine", {}))
    if args.mpi_ranks is not None:
        engine["mpi_ranks"] = args.mpi_ranks
    if args.timeout is not None:
        engine["timeout_s"] = args.timeout
    if args.vtk_every is not None:
        engine["vtk_every"] = args.vtk_every
    args.outdir.mkdir(parents=True, exist_ok=True)
    data = getattr(args, "data", None)
    run_scene_point(scene, point, fixed, inputs, engine, args.outdir, which=args.engine, data=data)
    return 0


USER_ERRORS: tuple[type[BaseException], ...] = (ValueError, FileNotFoundError, NotADirectoryError)
"""Errors of the input (a parameter, a file): printed as ``agglo: <command>: <why>``, exit 2."""


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``agglo`` command (also ``python -m agglo``).

    An error of the input (:data:`USER_ERRORS`, a failed LIGGGHTS or YADE
    run) is printed as ``agglo: <command>: <why>`` and gives exit status 2;
    ``--debug`` (anywhere on the line) shows the traceback instead.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status.
    """
    from .liggghts import LiggghtsError

    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    command = argv[0] if argv else "agglo"
    try:
        return _main(argv)
    except (*USER_ERRORS, LiggghtsError) as exc:
        if debug:
            raise
        why = exc.message if isinstance(exc, LiggghtsError) else str(exc)
        print(f"agglo: {command}: {why}", file=sys.stderr)
        print("agglo: (run again with --debug for the traceback)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"agglo: {command}: interrupted", file=sys.stderr)
        return 130


def _main(argv: list[str]) -> int:
    """:func:`main` without the error handling."""
    # the subcommands with schema-generated options parse their own arguments
    if argv and argv[0] == "make":
        return _cmd_make(argv[1:])
    if argv and argv[0] == "run":
        return _cmd_run(argv[1:])
    if argv and argv[0] == "dt":
        from .timestep import main as dt_main

        return dt_main(argv[1:])
    parser = ArgumentParser(prog="agglo", description="agglo: DEM studies of particle agglomerates")
    parser.add_argument("--version", action="version", version=f"agglo {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser(
        "doctor", help="report LIGGGHTS, YADE, MPI, Snakemake and the plugin; say how to fix what is missing"
    )
    job = sub.add_parser("main-job", help="the README's main job (the default sweep of every scene)")
    job.add_argument("--out", default="results/main-job", help="output folder (default: %(default)s)")
    val = sub.add_parser(
        "validate",
        help="run a validation sweep (workflows/config/validate_SWEEP.yaml) into docs/validation/",
    )
    from .validation import OUTPUTS

    val.add_argument("scene", metavar="SWEEP", choices=sorted(OUTPUTS), help="one of %(choices)s")
    val.add_argument("--cores", type=int, default=None, help="cores for Snakemake (default: all)")
    sub.add_parser("make", help="make an agglomerate or bed (`agglo make --help`)", add_help=False)
    sub.add_parser("run", help="run one scene point (`agglo run --help`)", add_help=False)
    sub.add_parser("dt", help="time-step limits of a LIGGGHTS deck (`agglo dt --help`)", add_help=False)
    pic = sub.add_parser(
        "picture", help="render a run's particles.png that its sweep stored (engine.pictures: false)"
    )
    pic.add_argument("run", type=Path, help="the run's folder")
    mov = sub.add_parser("movie", help="an animated GIF of a run's frames (its vtk/ dumps, engine.vtk_every)")
    mov.add_argument("run", type=Path, help="the run's folder")
    mov.add_argument(
        "--color", default="type", help="frame column that colours the particles (default: %(default)s)"
    )
    mov.add_argument("--view", default="side", choices=["side", "top", "cut"], help="default: %(default)s")
    mov.add_argument("--out", type=Path, default=None, help="GIF to write (default: RUN/movie.gif)")
    mov.add_argument("--fps", type=float, default=8.0, help="frames per second (default: %(default)s)")
    for name, what in (
        ("analyse", "collect a scene's finished runs into its summary table and redraw its figure"),
        ("figure", "redraw a scene's figure from its summary table"),
    ):
        p = sub.add_parser(name, help=what)
        p.add_argument("scene", choices=SCENES)
        p.add_argument(
            "results",
            type=Path,
            nargs="?",
            default=Path("results"),
            help="results folder (default: %(default)s)",
        )
    args = parser.parse_args(argv)
    if args.command == "doctor":
        from .doctor import report

        return report()
    if args.command == "main-job":
        from .mainjob import main_job

        return main_job(args.out)
    if args.command == "validate":
        from .validation import validate

        return validate(args.scene, cores=args.cores)
    if args.command == "picture":
        from .pictures import render_stored

        print(f"picture: {render_stored(args.run)}")
        return 0
    if args.command == "movie":
        from .pictures import movie

        movie(args.run, color=args.color, view=args.view, out=args.out, fps=args.fps)
        return 0
    if args.command == "analyse":
        from .commands import analyse

        analyse(args.scene, args.results)
        return 0
    if args.command == "figure":
        from .commands import figure

        for f in figure(args.scene, args.results):
            print(f"figure: {f}")
        return 0
    parser.error(f"unknown command {args.command}")
    return 2


if __name__ == "__main__":
    sys.exit(main())
