"""Rendered pictures of the particles (OVITO, headless): what is drawn is what the run holds.

The reference pictures under ``tests/data/pictures/`` are each scene's own picture function
on a fixed synthetic input; ``AGGLO_UPDATE_PICTURES=1`` rewrites them (look at them first).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from agglo import pictures as pic

REFERENCE = Path(__file__).parent / "data" / "pictures"


def spheres(n: int, seed: int, box: float = 10.0) -> pd.DataFrame:
    """``n`` spheres of radius 0.3-0.5 at random in a cube of side ``box``."""
    rng = np.random.default_rng(seed)
    return pd.DataFrame(
        {
            "id": np.arange(1, n + 1),
            "x": rng.uniform(0, box, n),
            "y": rng.uniform(0, box, n),
            "z": rng.uniform(0, box, n),
            "radius": rng.uniform(0.3, 0.5, n),
        }
    )


def test_every_particle_is_drawn_and_a_cut_keeps_its_slab() -> None:
    f = spheres(400, 1)
    f["value"] = np.arange(400.0)
    to_rgb, _ = pic.colour_scale([f], "value", categorical=False)
    whole = pic.prepare(f, to_rgb, "value", pic.SIDE)
    assert len(whole.radii) == 400 and np.array_equal(whole.positions[:, 1], f["y"].to_numpy())
    # a slab of 1.5 mean diameters each side of the middle in y
    cut = pic.prepare(f, to_rgb, "value", pic.View(cut=("y", 1.5)))
    middle = 0.5 * (f["y"].min() + f["y"].max())
    inside = (f["y"] - middle).abs() <= 1.5 * 2 * f["radius"].mean()
    assert len(cut.radii) == int(inside.sum()) and 0 < len(cut.radii) < 400
    assert set(cut.values) == set(f.loc[inside, "value"])


def test_colour_scale_spans_the_data_and_greys_what_has_no_value() -> None:
    a, b = spheres(50, 2), spheres(60, 3)
    a["bridges"] = np.linspace(2.0, 5.0, 50)
    b["bridges"] = np.where(np.arange(60) % 2 == 0, np.nan, np.linspace(0.0, 9.0, 60))
    to_rgb, span = pic.colour_scale([a, b], "bridges", categorical=False)
    finite = np.concatenate([a["bridges"], b["bridges"].dropna()])
    assert span == (finite.min(), finite.max())  # one scale for both frames, NaN left out
    rgb = to_rgb(b["bridges"].to_numpy())
    assert np.allclose(rgb[::2], pic.NO_VALUE) and not np.allclose(rgb[1::2], pic.NO_VALUE)
    _, none = pic.colour_scale([a], "bridges", categorical=True)
    assert none is None


def test_a_colour_bar_only_where_the_field_varies(tmp_path: Path) -> None:
    f = spheres(80, 4)
    f["zero"] = 0.0
    f["varies"] = np.arange(80.0)
    for column, kind in (("zero", None), ("varies", "colorbar")):
        _, span = pic.colour_scale([f, f], column, categorical=False)
        assert pic.key_kind(span, False, None) == kind
    assert pic.key_kind(None, True, {1: "bed"}) == "legend" and pic.key_kind(None, True, None) is None
    assert not pic.is_blank(pic.before_after([f, f], ["a", "b"], tmp_path / "flat.png", color="zero"))


def test_read_vtk_returns_the_frame_and_names_a_bad_file(tmp_path: Path) -> None:
    f = spheres(7, 5)
    f["bridges"] = np.arange(7.0)
    back = pic.read_vtk(pic.write_vtk(f, tmp_path / "f.vtk", scalars=("bridges",)))
    assert np.array_equal(
        back[["x", "y", "z", "radius", "bridges"]].to_numpy(),
        f[["x", "y", "z", "radius", "bridges"]].to_numpy(),
    )
    (tmp_path / "bad.vtk").write_text("hello\n")
    with pytest.raises(ValueError, match="bad.vtk"):
        pic.read_vtk(tmp_path / "bad.vtk")


def _erosion(out: Path) -> Path:
    from agglo.scenes import erosion

    f = spheres(500, 6)
    f["type"] = np.where(f["z"] < 1.0, 4, np.where(f["z"] > 9.0, 4, 1))
    centre = np.array([5.0, 5.0, 5.0])
    wet = np.linalg.norm(f[["x", "y", "z"]].to_numpy() - centre, axis=1) < 2.5
    f.loc[wet, "type"] = 2
    snaps = []
    for step, lost in ((0, 0.0), (1000, 1.0)):
        g = f.copy()
        g["step"] = step
        g["c_br[1]"] = np.where(wet, 3.0 - lost * (g["x"] > 5.5), 0.0)
        g["c_br[2]"] = np.where(wet, lost * 3.0 * (g["x"] > 5.5), 0.0)
        snaps.append(g)
    return erosion.pictures(out, pd.concat(snaps, ignore_index=True), {"gamma": 0.1})


def _impact(out: Path) -> Path:
    from agglo.scenes import impact

    release = spheres(300, 7)
    release["z"] += 5.0
    release["c_br[1]"] = np.round(np.linspace(0, 8, 300))
    release["c_br[2]"] = 0.0
    final = release.copy()
    final["z"] = 0.3 * (final["z"] - 5.0)
    final["x"] = 5.0 + 1.5 * (final["x"] - 5.0)
    final["c_br[1]"] = np.maximum(0.0, release["c_br[1]"] - 2)
    return impact.pictures(out, release, final, {"v0": 1.0})


def _compression(out: Path) -> Path:
    from agglo.scenes import compression

    parts = spheres(300, 8)
    k = np.arange(299)
    bonds = pd.DataFrame({"id1": k + 1, "id2": k + 2, "broken_step": np.where(k % 7 == 0, 10, -1)})
    final = parts.copy()
    final["z"] *= 0.95
    return compression.pictures(out, parts, final, bonds, {"Eb": 1.0})


def _shear_fragmentation(out: Path) -> Path:
    from agglo.scenes import shear_fragmentation

    start = spheres(120, 9, box=6.0)
    start["step"] = 0
    end = start.copy()
    end["step"] = 100
    end.loc[end["x"] > 3.0, "x"] += 6.0  # two fragments
    return shear_fragmentation.pictures(out, pd.concat([start, end], ignore_index=True), 2.0, {"Fa": 0.2})


def _raft(out: Path) -> Path:
    from agglo.scenes import raft

    f = spheres(200, 10, box=20.0).drop(columns="z")
    f["type"] = 1
    frames = pd.concat([f.assign(step=0), f.assign(step=50, x=(f["x"] + f["y"] * 0.5) % 20.0)])
    ids = f["id"].to_numpy()
    pairs = pd.concat(
        [pd.DataFrame({"step": s, "id1": ids[:-1:3], "id2": ids[1::3][: len(ids[:-1:3])]}) for s in (0, 50)]
    )
    boxes = pd.DataFrame({"step": [0, 50], "L": [20.0, 20.0], "shift": [0.0, 5.0]})
    return raft.pictures(out, frames, pairs, "liggghts", {"gdot": 1.0}, boxes)


SCENES = {
    "erosion": _erosion,
    "impact": _impact,
    "compression": _compression,
    "shear_fragmentation": _shear_fragmentation,
    "raft": _raft,
}


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_each_scene_draws_its_reference_picture(scene: str, tmp_path: Path) -> None:
    """The scene's picture of a fixed input against the stored one: the same size and on average
    within 2 % per channel (renders differ by antialiasing between machines)."""
    import matplotlib.pyplot as plt

    path = SCENES[scene](tmp_path)
    assert path is not None and not pic.is_blank(path)
    reference = REFERENCE / f"{scene}.png"
    if os.environ.get("AGGLO_UPDATE_PICTURES") == "1":
        reference.parent.mkdir(parents=True, exist_ok=True)
        reference.write_bytes(Path(path).read_bytes())
    new, old = plt.imread(path)[..., :3], plt.imread(reference)[..., :3]
    assert new.shape == old.shape, (new.shape, old.shape)
    assert float(np.abs(new - old).mean()) < 0.02


def test_movie_names_the_folder_without_frames_and_the_unknown_field(tmp_path: Path) -> None:
    from agglo.cli import main

    with pytest.raises(FileNotFoundError, match="no such run folder"):
        pic.movie(tmp_path / "nowhere")
    run = tmp_path / "run"
    run.mkdir()
    pic.write_vtk(spheres(5, 1), run / "particles_end.vtk")
    with pytest.raises(FileNotFoundError, match=r"holds no frame series.*particles_end.vtk.*--vtk-every"):
        pic.movie(run)
    yade_run = tmp_path / "raft" / "yade" / "runs" / "gdot~1"
    yade_run.mkdir(parents=True)
    with pytest.raises(FileNotFoundError, match="is a YADE run.*--engine liggghts --vtk-every"):
        pic.movie(yade_run)
    (run / "vtk").mkdir()
    for step in (0, 100, 20):
        f = spheres(30, step)
        f["type"] = 1.0
        pic.write_vtk(f, run / "vtk" / f"particles_{step}.vtk", scalars=("type",))
    (run / "vtk" / "particles_boundingBox_0.vtk").write_text("not particles\n")
    assert [p.name for p in pic.frame_series(run)] == [
        "particles_0.vtk",
        "particles_20.vtk",
        "particles_100.vtk",
    ]
    with pytest.raises(
        ValueError, match=r"colour field 'bridges' is not in the frames.*they have: radius, type"
    ):
        pic.movie(run, color="bridges")
    with pytest.raises(ValueError, match="view 'oblique' is not one of side, top, cut"):
        pic.movie(run, view="oblique")
    # the command line: the error, not a traceback, and exit status 2
    assert main(["movie", str(run), "--color", "bridges"]) == 2
    assert main(["movie", str(run), "--out", str(tmp_path / "m.gif")]) == 0
    from PIL import Image

    assert Image.open(tmp_path / "m.gif").n_frames == 3


def test_a_stored_picture_renders_as_the_run_would_have(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """engine.pictures false: the run stores its picture's frames; `agglo picture RUN` and the
    pictures rule draw the same image later."""
    import matplotlib.pyplot as plt

    from agglo.cli import main

    f = spheres(120, 11)
    f["bridges"] = np.arange(120.0)
    direct = pic.before_after([f, f], ["a", "b"], tmp_path / "direct.png", color="bridges", view=pic.TOP)
    run = tmp_path / "run"
    run.mkdir()
    monkeypatch.setenv("AGGLO_PICTURES", "defer")
    stored = pic.before_after([f, f], ["a", "b"], run / "particles.png", color="bridges", view=pic.TOP)
    assert (
        not stored.exists() and (run / "particles.png.npz").exists() and (run / "particles.png.json").exists()
    )
    assert main(["picture", str(run)]) == 0  # renders even though the sweep deferred
    a, b = plt.imread(direct), plt.imread(run / "particles.png")
    assert a.shape == b.shape and float(np.abs(a - b).mean()) < 1e-3
    with pytest.raises(FileNotFoundError, match="no stored picture"):
        pic.render_stored(tmp_path / "nothing")
    assert main(["picture", str(tmp_path / "nothing")]) == 2


def test_the_pictures_rule_renders_the_stored_pictures_it_shows(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    f = spheres(60, 12)
    f["type"] = 1.0
    monkeypatch.setenv("AGGLO_PICTURES", "defer")
    for name in ("a", "b", "c", "d"):
        (tmp_path / "erosion" / "runs" / name).mkdir(parents=True)
        pic.before_after([f], [name], tmp_path / "erosion" / "runs" / name / "particles.png", color="type")
    (tmp_path / "erosion" / "summary.csv").write_text("x\n1\n")
    out = pic.scene_montage("erosion", tmp_path / "erosion" / "summary.csv", tmp_path / "fig.png")
    assert not pic.is_blank(out)
    drawn = sorted(p.parent.name for p in (tmp_path / "erosion" / "runs").glob("*/particles.png"))
    assert drawn == ["a", "c", "d"]  # first, middle and last: only those are rendered
