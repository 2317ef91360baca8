# Shared set-up of every scene: config validation, result folder, sweeps.

import os
import sys
from pathlib import Path

from snakemake.utils import Paramspace, validate

# the agglo package, for this file and for the rules' scripts (subprocesses)
AGGLO_ANALYSIS = str(Path(workflow.basedir) / "analysis")
# the order in which ready jobs start: the generators first (each unlocks a scene's runs),
# then the longest runs, so that a job on 2 cores ends on short runs, not on one long one
PRIORITY = {"generator": 50, "long": 20, "medium": 15, "short": 10}
# the rules of the scenes' shared inputs (agglomerate, bed) as the run rules read them:
# scene -> {"data": ..., "info": ...}, filled by the scenes' .smk files (runs.smk uses it)
RUN_INPUTS = {}
sys.path.insert(0, AGGLO_ANALYSIS)
os.environ.update(PYTHONPATH=os.pathsep.join(p for p in (AGGLO_ANALYSIS, os.getenv("PYTHONPATH")) if p))
from agglo.scenes.registry import SCENES as REGISTRY  # noqa: E402
from agglo.workflow import sweep_table, validate_sweep_axes  # noqa: E402

# the decks and YADE scripts a scene's runs execute: inputs of the run rules, so
# that editing one reruns the points it made (Snakemake's mtime trigger)
SCENE_CODE = {name: [str(Path(workflow.basedir) / f) for f in sc.code] for name, sc in REGISTRY.items()}

validate(config, "../config/schema.yaml")
import yaml  # noqa: E402

with open(Path(workflow.basedir) / "workflows" / "config" / "schema.yaml") as _schema:
    validate_sweep_axes(config, yaml.safe_load(_schema))

RESULTS = config.get("results", "results")
ENGINE = config.get("engine", {})
# engine.pictures false: the runs store what their picture shows (particles.png.npz, .json) and
# only the `pictures` rule renders, three runs a scene (OVITO's start-up costs seconds a process)
if not ENGINE.get("pictures", True):
    os.environ.update(AGGLO_PICTURES="defer")
SCENES = config["scenes"]


def scene_enabled(name):
    return name in SCENES and SCENES[name].get("enabled", True)


def paramspace(name):
    """One readable directory per parameter point: gamma~1.0/eta~0.01/..."""
    return Paramspace(sweep_table(SCENES[name]["sweep"]), filename_params="*", param_sep="~")


def scene_engines(name):
    """The engines a scene's sweep runs: its config's ``engines``, else the registry's."""
    return list(SCENES[name].get("engines", REGISTRY[name].engines))


def run_files(name, file):
    """One file of every run of a scene's sweep: its points (and engines, where it has several)."""
    sc = REGISTRY[name]
    engines = {"engine": scene_engines(name)} if sc.per_engine else {}
    # the engines vary slowest, as the rules have always listed the runs
    return expand(os.path.join(sc.run_dir(RESULTS, "{params}"), file), **engines, params=paramspace(name).instance_patterns)


def run_outputs(name, folder):
    """A run rule's named outputs: the registry's files of the scene, in ``folder``."""
    return {key: f"{folder}/{file}" for key, file in REGISTRY[name].outputs.items()}


def figure_output(name):
    """A scene's figure (the first of the registry's), in the Snakemake report."""
    sc = REGISTRY[name]
    return report(f"{RESULTS}/figures/{sc.figures[0]}", category=sc.report_category)


def scene_targets():
    """Every enabled scene's figures, fit table and pictures."""
    targets = []
    for name, sc in REGISTRY.items():
        if scene_enabled(name):
            targets += [f"{RESULTS}/figures/{f}" for f in sc.figures]
            targets += [f"{RESULTS}/{name}/fit.csv"] if sc.fit else []
            targets += [f"{RESULTS}/figures/{name}_particles.png"]
    return targets


report: "../report/workflow.rst"


def realization_path(folder, seeded, name):
    """A generated input's path: ``folder/name``, or ``folder/seed~S/name`` when the sweep has a
    ``seed`` axis (one agglomerate per realization); ``S`` stays a wildcard."""
    return os.path.join(folder, "seed~{seed}", name) if seeded else os.path.join(folder, name)


def realization_input(folder, seeded, name):
    """Input function of a run rule: its realization's generated file (see realization_path)."""
    return lambda wildcards: realization_path(folder, seeded, name).format(
        seed=getattr(wildcards, "seed", "")
    )
