"""The scene registry (agglo.scenes.registry) is the one list of scenes: the CLI, the Snakemake
rules, validation and pictures read it, and no other code lists the scenes."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
from conftest import ROOT, snakemake

from agglo.scenes.registry import MAKERS, SCENES, scene, scene_of_sweep

NAMES = set(SCENES)


def _lists_of_scenes(path: Path) -> list[tuple[int, list[str]]]:
    """Literal tuples, lists, sets and dict keys of ``path`` that hold three or more scene names."""
    text = path.read_text()
    found = []
    if path.suffix == ".py":
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.Tuple, ast.List, ast.Set, ast.Dict)):
                items = node.keys if isinstance(node, ast.Dict) else node.elts
                names = {e.value for e in items if isinstance(e, ast.Constant) and e.value in NAMES}
                if len(names) >= 3:
                    found.append((node.lineno, sorted(names)))
    else:  # Snakemake files: any bracketed group
        for m in re.finditer(r"[(\[{][^)\]}]*[)\]}]", text):
            names = set(re.findall(r"[\"'](\w+)[\"']", m.group(0))) & NAMES
            if len(names) >= 3:
                found.append((text[: m.start()].count("\n") + 1, sorted(names)))
    return found


def _code_files() -> list[Path]:
    files = [ROOT / "Snakefile"]
    for top in ("analysis", "workflows", "yade_scripts", "benchmarks"):
        files += sorted(p for p in (ROOT / top).rglob("*.py") if "egg-info" not in str(p))
    files += sorted((ROOT / "workflows").rglob("*.smk"))
    return [f for f in files if f.name != "registry.py"]


def test_no_list_of_the_scenes_outside_the_registry(tmp_path: Path) -> None:
    """A sixth scene is one registry line: no tuple, list, set or dict of three or more scene
    names anywhere else in the code (Python, Snakefile, rules); the scan itself finds one."""
    planted = tmp_path / "planted.py"
    planted.write_text('X = ("impact", "raft", "erosion")\nY = {"raft": 1, "compression": 2}\n')
    assert _lists_of_scenes(planted) == [(1, ["erosion", "impact", "raft"])]
    smk = tmp_path / "planted.smk"
    smk.write_text('T = [s for s in ("impact", "erosion",\n "raft") if ok(s)]\n')
    assert _lists_of_scenes(smk) == [(1, ["erosion", "impact", "raft"])]
    offenders = {str(f.relative_to(ROOT)): hits for f in _code_files() if (hits := _lists_of_scenes(f))}
    assert not offenders, offenders


def test_every_scene_module_has_the_registry_interface() -> None:
    """Each scene's module runs a point and draws its figures; one with a shared input makes it;
    its decks and scripts exist; an engine is named by every scene with more than one."""
    for sc in SCENES.values():
        module = sc.module
        figure = getattr(module, sc.master_curve or "draw_figures", None)
        run = getattr(module, "sweep_run", None) or (sc.input and sc.input.shared and module.run_point)
        assert callable(run) and callable(figure), sc.name
        if sc.input is not None:
            assert callable(getattr(module, sc.input.maker or "make_input")), sc.name
        assert sc.code and all((ROOT / f).is_file() for f in sc.code), sc.code
        assert "summary" in sc.outputs and "params" in sc.outputs, sc.name
        run = sc.run_dir("results", "p~1", "yade")
        assert run == (
            f"results/{sc.name}/yade/runs/p~1" if len(sc.engines) > 1 else f"results/{sc.name}/runs/p~1"
        )
    assert set(MAKERS) == {sc.input.kind for sc in SCENES.values() if sc.input}


def test_lookups_name_what_exists() -> None:
    """An unknown scene, engine or sweep: an error naming the value and what exists."""
    assert scene_of_sweep("shear_fragmentation_h0").name == "shear_fragmentation"
    assert scene_of_sweep("raft_rho").name == "raft" and scene_of_sweep("impact").name == "impact"
    with pytest.raises(ValueError, match="granular_gas.*impact"):
        scene_of_sweep("granular_gas")
    with pytest.raises(ValueError, match="'rafts'.*raft"):
        scene("rafts")
    with pytest.raises(ValueError, match="engine = 'yade'.*liggghts"):
        SCENES["impact"].run({}, {}, {}, {}, which="yade")


def test_the_tools_read_the_registry() -> None:
    """The CLI's scenes and `agglo make` kinds, the validation sweeps (one per
    workflows/config/validate_*.yaml, each with its scene) and the Snakemake targets all come
    from the registry."""
    from agglo import cli
    from agglo.validation import OUTPUTS

    assert list(cli.SCENES) == list(SCENES) and list(cli.MAKERS) == list(MAKERS)
    configs = {p.stem[len("validate_") :] for p in (ROOT / "workflows" / "config").glob("validate_*.yaml")}
    assert set(OUTPUTS) == configs
    for sweep, (name, fit, fig) in OUTPUTS.items():
        assert sweep.startswith(name) and (fit is not None) == SCENES[name].fit
        assert fig == f"figures/{SCENES[name].figures[0]}"
    smk = (ROOT / "workflows" / "rules" / "common.smk").read_text()
    assert "REGISTRY" in smk and "SCENE_CODE = {name:" in smk


def test_the_rules_of_every_scene_come_from_the_registry(tmp_path: Path) -> None:
    """Snakemake's rules: a run, a collect and a figure rule for every scene (named as before
    the registry), an input rule for each scene whose runs share one, and no other rule."""
    out = snakemake(None, tmp_path, "--list-rules", configfile=ROOT / "workflows" / "config" / "default.yaml")
    assert out.returncode == 0, out.stderr
    rules = set(out.stdout.split())
    expected = {"all", "pictures"}
    for sc in SCENES.values():
        expected |= {f"{sc.name}_run", f"{sc.name}_collect"}
        expected.add(f"{sc.name}_master_curve" if sc.fit else f"{sc.name}_figures")
    expected |= {"impact_agglomerate", "erosion_bed", "shear_fragmentation_agglomerate"}
    assert rules == expected


def test_a_point_reaches_its_scene_s_run_function(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Scene.run hands a point to the scene's own function: a scene whose runs share an input
    gets run_point(point, fixed, engine, data, info, outputs), its report beside the data when
    no info is given; a scene with several engines gets sweep_run with the engine it names; one
    that needs its input and is given none is told so."""
    import agglo.scenes.impact as impact
    import agglo.scenes.raft as raft

    seen: dict[str, tuple] = {}
    monkeypatch.setattr(impact, "run_point", lambda *a: seen.setdefault("impact", a))
    monkeypatch.setattr(raft, "run_point", lambda *a: seen.setdefault("raft", a))
    data = tmp_path / "agg.data"
    SCENES["impact"].run({"v0": 1.0}, {"dt": 1e-7}, {}, {"summary": "s.csv"}, data=data)
    point, fixed, engine, got_data, info, outputs = seen["impact"]
    assert point == {"v0": 1.0} and fixed == {"dt": 1e-7} and outputs == {"summary": "s.csv"}
    assert got_data == data and info == tmp_path / "agg.json"
    SCENES["raft"].run({"gdot": 1.0}, {}, {}, {}, which="yade")
    assert seen["raft"][3] == "yade"
    with pytest.raises(ValueError, match="needs its input"):
        SCENES["erosion"].run({}, {}, {}, {})
