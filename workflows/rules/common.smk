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
# the decks and YADE scripts a scene's runs execute: inputs of the run rules, so
# that editing one reruns the points it made (Snakemake's mtime trigger)
SCENE_CODE = {
    scene: [str(Path(workflow.basedir) / f) for f in files]
    for scene, files in {
        "impact": ["workflows/decks/impact.in"],
        "erosion": ["workflows/decks/erosion.in"],
        "shear_fragmentation": ["workflows/decks/shear_fragmentation.in"],
        "raft": ["workflows/decks/raft2d.in", "yade_scripts/raft2d.py"],
        "compression": ["workflows/decks/compression.in", "yade_scripts/compression.py"],
    }.items()
}
sys.path.insert(0, AGGLO_ANALYSIS)
os.environ.update(PYTHONPATH=os.pathsep.join(p for p in (AGGLO_ANALYSIS, os.getenv("PYTHONPATH")) if p))
from agglo.workflow import sweep_table, validate_sweep_axes  # noqa: E402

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


def scene_targets():
    targets = []
    if scene_enabled("impact"):
        targets += [f"{RESULTS}/figures/impact_master_curves.png", f"{RESULTS}/impact/fit.csv"]
    if scene_enabled("erosion"):
        targets += [f"{RESULTS}/figures/erosion_master_curve.png", f"{RESULTS}/erosion/fit.csv"]
    if scene_enabled("shear_fragmentation"):
        targets += [
            f"{RESULTS}/figures/shear_fragmentation_master_curves.png",
            f"{RESULTS}/shear_fragmentation/fit.csv",
        ]
    if scene_enabled("compression"):
        targets += [f"{RESULTS}/figures/compression_breakage.png"]
    if scene_enabled("raft"):
        targets += [f"{RESULTS}/figures/raft_cluster_statistics.png", f"{RESULTS}/raft/fit.csv"]
    targets += [
        f"{RESULTS}/figures/{s}_particles.png"
        for s in ("impact", "erosion", "shear_fragmentation", "raft", "compression")
        if scene_enabled(s)
    ]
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
