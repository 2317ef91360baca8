"""Pictures of the particles: shaded renders (OVITO, headless) and legacy VTK files.

Engine-independent: a frame is a DataFrame with ``x y z`` (or ``x y`` in 2D),
``radius`` and any scalar columns.  ``write_vtk`` writes a legacy ASCII VTK
POLYDATA file (points with their radius and scalars) that ParaView opens
directly (Glyph filter, scale by ``radius``).  ``before_after`` renders a row
of frames as shaded spheres with OVITO's Python module (its OpenGL renderer
off-screen, Tachyon where OpenGL is not available), seen along a
:class:`View` (optionally a slab cut through the middle), coloured by one
column on one scale; matplotlib adds the titles and one legend (categories)
or one colour bar (only where the field varies).  ``render`` is the flat
matplotlib drawing of earlier versions, kept for machines without OVITO.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd


def write_vtk(frame: pd.DataFrame, path: str | Path, scalars: Sequence[str] = ()) -> Path:
    """Legacy VTK (POLYDATA, ASCII) of one frame: points, ``radius`` and the given scalar columns.

    Parameters
    ----------
    frame : pandas.DataFrame
        Columns ``x y`` (``z`` optional, 0 if missing), ``radius`` and ``scalars``.
    path : str or pathlib.Path
        File to write (atomically).
    scalars : sequence of str
        More point-data columns (numeric).

    Returns
    -------
    pathlib.Path
    """
    from .workflow import atomic_write_text

    n = len(frame)
    z = frame["z"].to_numpy(float) if "z" in frame else np.zeros(n)
    pts = np.column_stack([frame["x"].to_numpy(float), frame["y"].to_numpy(float), z])
    lines = [
        "# vtk DataFile Version 3.0",
        "agglo particles",
        "ASCII",
        "DATASET POLYDATA",
        f"POINTS {n} double",
    ]
    lines += [f"{a!r} {b!r} {c!r}" for a, b, c in pts.tolist()]
    lines += [f"VERTICES {n} {2 * n}"] + [f"1 {k}" for k in range(n)]
    lines += [f"POINT_DATA {n}"]
    for name in ("radius", *scalars):
        lines += [f"SCALARS {name.replace(' ', '_')} double 1", "LOOKUP_TABLE default"]
        lines += [repr(float(v)) for v in frame[name].to_numpy(float)]
    atomic_write_text(path, "\n".join(lines) + "\n")
    return Path(path)


def read_vtk(path: str | Path) -> pd.DataFrame:
    """The particles of a legacy VTK POLYDATA file: those :func:`write_vtk` writes and LIGGGHTS'
    ``dump custom/vtk`` (``engine.vtk_every``): ``x y z``, every one-component array (SCALARS or
    FIELD arrays: ``radius``, ``type``, ...) and vector arrays as ``<name>x <name>y <name>z``.

    Raises
    ------
    ValueError
        The file is not such a file, or has no radius.
    """
    tokens = Path(path).read_text().split()
    try:
        k = tokens.index("POINTS")
        n = int(tokens[k + 1])
        pts = np.array(tokens[k + 3 : k + 3 + 3 * n], dtype=float).reshape(n, 3)
        frame = pd.DataFrame(pts, columns=["x", "y", "z"])
        if "POINT_DATA" in tokens:
            i = tokens.index("POINT_DATA") + 2
            while i < len(tokens):
                word = tokens[i]
                if word == "SCALARS":
                    name, comps = tokens[i + 1], 1
                    i += 3
                    if tokens[i] != "LOOKUP_TABLE":  # the optional component count
                        comps = int(tokens[i])
                        i += 1
                    i += 2  # LOOKUP_TABLE default
                elif word == "VECTORS":
                    name, comps = tokens[i + 1], 3
                    i += 3
                elif word == "FIELD":
                    i += 3
                    continue
                else:  # an array of a FIELD: name components tuples type
                    name, comps = word, int(tokens[i + 1])
                    i += 4
                values = np.array(tokens[i : i + comps * n], dtype=float).reshape(n, comps)
                i += comps * n
                if comps == 1:
                    frame[name] = values[:, 0]
                else:
                    for c, axis in zip(range(comps), "xyz"):
                        frame[f"{name}{axis}"] = values[:, c]
    except (ValueError, IndexError) as exc:
        raise ValueError(f"{path}: not a legacy VTK file of particles ({exc})") from exc
    if "radius" not in frame:
        raise ValueError(f"{path}: no radius array")
    return frame


def render(
    ax: object,
    frame: pd.DataFrame,
    color: str | None = None,
    plane: tuple[str, str] = ("x", "z"),
    title: str = "",
    cmap: str = "viridis",
    categorical: bool = False,
    labels: dict[int, str] | None = None,
    on_top: str | None = None,
    clim: tuple[float, float] | None = None,
) -> None:
    """Draw the particles of one frame on a matplotlib Axes.

    Discs of the particles' radius in the ``plane`` (e.g. ``("x", "z")``: a
    side view), drawn far to near along the third axis (rows where the
    column ``on_top`` is true last of all); coloured by the column ``color``:
    a colour map, or (``categorical``) one colour per integer value, the same
    value the same colour in every frame, named in a legend by ``labels``.
    """
    from matplotlib.collections import EllipseCollection

    a, b = plane
    depth_axis = ({"x", "y", "z"} - {a, b}).pop()
    depth = frame[depth_axis].to_numpy(float) if depth_axis in frame else np.zeros(len(frame))
    top = frame[on_top].to_numpy(bool) if on_top else np.zeros(len(frame), dtype=bool)
    order = np.lexsort((depth, top))
    f = frame.iloc[order]
    d = 2.0 * f["radius"].to_numpy(float)
    xy = np.column_stack([f[a].to_numpy(float), f[b].to_numpy(float)])
    values = np.zeros(len(f)) if color is None else f[color].to_numpy(float)
    coll = EllipseCollection(d, d, np.zeros(len(f)), units="xy", offsets=xy, offset_transform=ax.transData)
    if categorical:
        import matplotlib

        palette = matplotlib.colormaps["tab20"]
        coll.set_facecolor([palette(int(v) % 20) for v in values])
    else:
        coll.set_array(values)
        coll.set_cmap(cmap)
        if clim is not None:
            coll.set_clim(*clim)
    coll.set_edgecolor("k")
    coll.set_linewidth(0.2)
    ax.add_collection(coll)
    pad = float(d.max()) if len(d) else 1.0
    ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
    ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{a} [m]" if pad < 1 else a)
    ax.set_ylabel(f"{b} [m]" if pad < 1 else b)
    ax.set_title(title, fontsize=9)
    if categorical and labels:
        import matplotlib
        from matplotlib.patches import Patch

        palette = matplotlib.colormaps["tab20"]
        present = sorted({int(v) for v in values})
        ax.legend(
            handles=[Patch(color=palette(k % 20), label=labels.get(k, str(k))) for k in present],
            fontsize=6,
            loc="upper right",
        )
    elif color is not None and not categorical:
        ax.figure.colorbar(coll, ax=ax, shrink=0.8, label=color)


@dataclass(frozen=True)
class View:
    """Where the camera looks from and what it keeps.

    Attributes
    ----------
    direction : tuple of float
        Viewing direction (the camera looks along it), orthographic.
    up : tuple of float
        The picture's up direction.
    cut : tuple of (str, float) or None
        ``(axis, half-width)``: only the particles whose centre lies within
        ``half-width`` (in mean particle diameters) of the frame's middle
        along ``axis``: a slab cut through the sample.
    scale : str
        Frames of one picture drawn with equal views and equal ``scale`` share one scale (the
        default); a different ``scale`` gives a frame its own.
    """

    direction: tuple[float, float, float] = (0.0, 1.0, 0.0)
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    cut: tuple[str, float] | None = None
    scale: str = ""


NO_VALUE = (0.78, 0.78, 0.78)  # the grey of particles without a value of the colour field
SIDE = View()  # looking along +y, z up: the x-z plane
TOP = View(direction=(0.0, 0.0, -1.0), up=(0.0, 1.0, 0.0))  # looking down, y up: the x-y plane
PLANES: dict[tuple[str, str], View] = {("x", "z"): SIDE, ("x", "y"): TOP}


@dataclass
class Panel:
    """One frame made ready to draw: what :func:`render_image` draws and what it stands for."""

    positions: np.ndarray
    radii: np.ndarray
    rgb: np.ndarray
    values: np.ndarray


def colour_scale(
    frames: Sequence[pd.DataFrame],
    color: str | None,
    categorical: bool,
    cmap: str = "viridis",
    clim: tuple[float, float] | None = None,
) -> tuple[Any, tuple[float, float] | None]:
    """The function from values to RGB shared by all frames, and the value range it spans
    (``None`` for categories or a field without a colour)."""
    import matplotlib

    if color is None:
        return (lambda v: np.tile([0.35, 0.55, 0.8], (len(v), 1))), None
    if categorical:
        palette = matplotlib.colormaps["tab20"]
        return (lambda v: np.array([palette(int(k) % 20)[:3] for k in v]).reshape(-1, 3)), None
    values = np.concatenate([f[color].to_numpy(float) for f in frames]) if frames else np.zeros(0)
    if not np.isfinite(values).any():
        values = np.zeros(1)
    lo, hi = clim if clim is not None else (float(np.nanmin(values)), float(np.nanmax(values)))
    norm = matplotlib.colors.Normalize(lo, hi if hi > lo else lo + 1.0)
    cm = matplotlib.colormaps[cmap]

    def to_rgb(v: np.ndarray) -> np.ndarray:
        v = np.asarray(v, float)
        rgb = np.asarray(cm(norm(v)))[..., :3].reshape(-1, 3)
        rgb[np.isnan(v)] = NO_VALUE  # particles the field does not apply to
        return rgb

    return to_rgb, (lo, hi)


def prepare(frame: pd.DataFrame, to_rgb: Any, color: str | None, view: View) -> Panel:
    """The particles of ``frame`` that ``view`` keeps, with their colours."""
    keep = np.ones(len(frame), dtype=bool)
    if view.cut is not None:
        axis, half = view.cut
        along = frame[axis].to_numpy(float)
        middle = 0.5 * (float(along.min()) + float(along.max()))
        keep = np.abs(along - middle) <= half * 2.0 * float(frame["radius"].mean())
    f = frame[keep]
    z = f["z"].to_numpy(float) if "z" in f else np.zeros(len(f))
    values = np.zeros(len(f)) if color is None else f[color].to_numpy(float)
    return Panel(
        positions=np.column_stack([f["x"].to_numpy(float), f["y"].to_numpy(float), z]),
        radii=f["radius"].to_numpy(float),
        rgb=to_rgb(values),
        values=values,
    )


def frame_extent(panels: Sequence[Panel], view: View) -> tuple[np.ndarray, float, float]:
    """The centre and the half widths (right, up) of the smallest box of the picture plane that
    holds every sphere of ``panels`` seen along ``view``: one scale for the frames of a row."""
    d = np.asarray(view.direction, float) / np.linalg.norm(view.direction)
    up = np.asarray(view.up, float) - np.dot(view.up, d) * d
    up /= np.linalg.norm(up)
    right = np.cross(d, up)
    pts = np.vstack([p.positions for p in panels if len(p.radii)])
    rad = np.concatenate([p.radii for p in panels if len(p.radii)])
    lo_r, hi_r = float(np.min(pts @ right - rad)), float(np.max(pts @ right + rad))
    lo_u, hi_u = float(np.min(pts @ up - rad)), float(np.max(pts @ up + rad))
    lo_d = float(np.min(pts @ d - rad))
    centre = (
        0.5 * (lo_r + hi_r) * right
        + 0.5 * (lo_u + hi_u) * up
        + (lo_d - 1.0 * (hi_u - lo_u + hi_r - lo_r)) * d
    )
    return centre, 0.5 * (hi_r - lo_r), 0.5 * (hi_u - lo_u)


def render_image(
    panel: Panel,
    view: View,
    size: tuple[int, int] = (640, 480),
    extent: tuple[np.ndarray, float, float] | None = None,
) -> np.ndarray:
    """Render one panel's spheres with OVITO off-screen; the image as an RGBA array.

    ``extent`` (:func:`frame_extent`) fixes the camera, so that panels rendered with the same
    extent share one scale; without it the camera fits this panel.

    Raises
    ------
    ImportError
        OVITO's Python module is missing (``./setup.sh`` installs it).
    """
    import tempfile

    import matplotlib.pyplot as plt
    from ovito.data import DataCollection, Particles
    from ovito.pipeline import Pipeline, StaticSource
    from ovito.vis import OpenGLRenderer, TachyonRenderer, Viewport

    data = DataCollection()
    particles = Particles(count=len(panel.radii))
    particles.create_property("Position", data=panel.positions)
    particles.create_property("Radius", data=panel.radii)
    particles.create_property("Color", data=panel.rgb)
    data.objects.append(particles)
    pipeline = Pipeline(source=StaticSource(data=data))
    pipeline.add_to_scene()
    try:
        vp = Viewport(type=Viewport.Type.Ortho, camera_dir=view.direction, camera_up=view.up)
        if extent is None:
            vp.zoom_all(size=size)
        else:
            centre, half_right, half_up = extent
            vp.camera_pos = tuple(float(c) for c in centre)
            vp.fov = 1.05 * max(half_up, half_right * size[1] / size[0])
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "panel.png"
            try:
                vp.render_image(size=size, filename=str(out), background=(1, 1, 1), renderer=OpenGLRenderer())
            except Exception:  # no OpenGL/Vulkan device: OVITO's software ray tracer
                vp.render_image(
                    size=size, filename=str(out), background=(1, 1, 1), renderer=TachyonRenderer()
                )
            return plt.imread(out)
    finally:
        pipeline.remove_from_scene()


def key_kind(
    span: tuple[float, float] | None, categorical: bool, labels: dict[int, str] | None
) -> str | None:
    """What explains the colours: ``"legend"`` (named categories), ``"colorbar"`` (a field that
    varies over the frames) or ``None`` (one colour, or a field without a spread)."""
    if categorical:
        return "legend" if labels else None
    return "colorbar" if span is not None and span[1] > span[0] else None


@dataclass(frozen=True)
class PictureOptions:
    """How :func:`before_after` colours and titles a picture (its keyword arguments but the
    frames, titles, path and views); stored with a deferred picture as they are."""

    color: str | None = None
    plane: tuple[str, str] = ("x", "z")
    categorical: bool = False
    suptitle: str = ""
    labels: dict[int, str] | None = None
    on_top: str | None = None
    clim: tuple[float, float] | None = None

    def to_json(self) -> dict[str, Any]:
        """The options as JSON values (integer label keys as strings)."""
        return {
            **asdict(self),
            "plane": list(self.plane),
            "labels": {str(k): v for k, v in (self.labels or {}).items()},
            "clim": list(self.clim) if self.clim is not None else None,
        }

    @classmethod
    def from_json(cls, spec: Mapping[str, Any]) -> PictureOptions:
        """The options :meth:`to_json` wrote."""
        return cls(
            color=spec["color"],
            plane=tuple(spec["plane"]),
            categorical=bool(spec["categorical"]),
            suptitle=spec["suptitle"],
            labels={int(k): v for k, v in spec["labels"].items()} or None,
            on_top=spec["on_top"],
            clim=tuple(spec["clim"]) if spec["clim"] else None,
        )


def before_after(
    frames: Sequence[pd.DataFrame],
    titles: Sequence[str],
    path: str | Path,
    color: str | None = None,
    plane: tuple[str, str] = ("x", "z"),
    categorical: bool = False,
    suptitle: str = "",
    labels: dict[int, str] | None = None,
    on_top: str | None = None,
    view: View | None = None,
    views: Sequence[View] | None = None,
    clim: tuple[float, float] | None = None,
) -> Path:
    """A row of rendered frames (e.g. before and after) saved as one PNG, on one colour scale.

    Parameters
    ----------
    frames, titles : sequences
        The frames (``x y z radius`` and the colour column) and a title each.
    path : str or pathlib.Path
        The PNG to write.
    color : str, optional
        Column that colours the particles: a colour map (one bar, drawn only where the values
        vary) or, ``categorical``, one colour per integer value named by ``labels``.
    plane : tuple of str
        ``("x", "z")`` side view or ``("x", "y")`` top view, when neither ``view`` nor ``views``
        is given.
    view, views : View, optional
        One view for every frame, or one view per frame.
    on_top : str, optional
        Only for the flat fallback renderer (:func:`render`): rows drawn last.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if views is None:
        views = [view or PLANES.get(tuple(plane), SIDE)] * len(frames)
    opts = PictureOptions(color, tuple(plane), categorical, suptitle, labels, on_top, clim)
    if os.environ.get("AGGLO_PICTURES") == "defer":
        _store(frames, titles, path, opts, views)
        return Path(path)
    to_rgb, span = colour_scale(frames, color, categorical, clim=clim)
    panels = [prepare(f, to_rgb, color, v) for f, v in zip(frames, views)]
    # frames seen along the same view share one scale (a deposit's flattening shows)
    extents = {v: frame_extent([p for p, w in zip(panels, views) if w == v], v) for v in set(views)}
    try:
        images = [render_image(panel, v, extent=extents[v]) for panel, v in zip(panels, views)]
    except (ImportError, RuntimeError) as exc:  # no OVITO, or no Vulkan driver for it
        why = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(
            f"pictures: OVITO cannot render here ({why}; ./setup.sh installs it and the Vulkan "
            "driver it needs); drawing flat discs instead"
        )
        return _flat_before_after(frames, titles, path, opts)
    fig, axes = plt.subplots(1, len(frames), figsize=(4.2 * len(frames), 3.6), squeeze=False)
    for ax, image, title in zip(axes[0], images, titles):
        ax.imshow(image)
        ax.set_axis_off()
        ax.set_title(title, fontsize=9)
    key = key_kind(span, categorical, labels)
    if key == "legend":
        from matplotlib.patches import Patch

        palette = matplotlib.colormaps["tab20"]
        present = sorted({int(k) for p in panels for k in p.values})
        fig.legend(
            handles=[Patch(color=palette(k % 20), label=labels.get(k, str(k))) for k in present],
            fontsize=7,
            loc="lower center",
            ncol=min(6, max(1, len(present))),
            frameon=False,
        )
    elif key == "colorbar":
        mappable = matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(*span), cmap="viridis")
        fig.colorbar(mappable, ax=list(axes[0]), shrink=0.8, label=color)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return Path(path)


def _store(
    frames: Sequence[pd.DataFrame],
    titles: Sequence[str],
    path: str | Path,
    opts: PictureOptions,
    views: Sequence[View],
) -> None:
    """What :func:`before_after` would draw into ``path``: the frames' drawn columns in
    ``<path>.npz`` and the rest in ``<path>.json`` (:func:`render_stored` draws it)."""
    from .workflow import atomic_write_json

    path = Path(path)
    keep = [c for c in ("x", "y", "z", "radius", opts.color, opts.on_top) if c]
    arrays = {}
    for k, f in enumerate(frames):
        for c in keep:
            if c in f:
                arrays[f"{k}:{c}"] = f[c].to_numpy(float)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    tmp.replace(path.with_name(path.name + ".npz"))
    spec = {
        "frames": len(frames),
        "titles": list(titles),
        **opts.to_json(),
        "views": [asdict(v) for v in views],
    }
    atomic_write_json(path.with_name(path.name + ".json"), spec)


def render_stored(path: str | Path) -> Path:
    """Render the picture that a run stored instead of drawing (``engine.pictures: false``).

    Raises
    ------
    FileNotFoundError
        Neither the picture's stored frames nor a folder holding them.
    """
    path = Path(path)
    if path.is_dir():
        path = path / "particles.png"
    spec_file, data_file = path.with_name(path.name + ".json"), path.with_name(path.name + ".npz")
    if not spec_file.exists() or not data_file.exists():
        raise FileNotFoundError(
            f"{path.parent}: no stored picture ({spec_file.name} and {data_file.name}); its run "
            "drew particles.png itself or wrote no picture"
        )
    spec = json.loads(spec_file.read_text())
    data = np.load(data_file)
    frames = []
    for k in range(int(spec["frames"])):
        cols = {key.split(":", 1)[1]: data[key] for key in data.files if key.startswith(f"{k}:")}
        frames.append(pd.DataFrame(cols))
    views = [
        View(
            direction=tuple(v["direction"]),
            up=tuple(v["up"]),
            cut=tuple(v["cut"]) if v["cut"] else None,
            scale=v.get("scale", ""),
        )
        for v in spec["views"]
    ]
    saved = os.environ.pop("AGGLO_PICTURES", None)
    try:
        return before_after(
            frames, spec["titles"], path, views=views, **asdict(PictureOptions.from_json(spec))
        )
    finally:
        if saved is not None:
            os.environ["AGGLO_PICTURES"] = saved


def _flat_before_after(
    frames: Sequence[pd.DataFrame], titles: Sequence[str], path: str | Path, opts: PictureOptions
) -> Path:
    """:func:`before_after` with the flat matplotlib discs of :func:`render`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(frames), figsize=(4.2 * len(frames), 4.0), squeeze=False)
    for ax, frame, title in zip(axes[0], frames, titles):
        render(
            ax,
            frame,
            color=opts.color,
            plane=opts.plane,
            title=title,
            categorical=opts.categorical,
            labels=opts.labels,
            on_top=opts.on_top,
        )
    if opts.suptitle:
        fig.suptitle(opts.suptitle, fontsize=10)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def montage(images: Sequence[str | Path], path: str | Path, titles: Sequence[str] | None = None) -> Path:
    """Stack PNG images (each a run's picture) into one figure, one per row."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    images = [Path(p) for p in images if Path(p).exists()]
    if not images:
        raise ValueError("montage: none of the pictures exists")
    fig, axes = plt.subplots(len(images), 1, figsize=(9, 3.9 * len(images)), squeeze=False)
    for k, (ax, img) in enumerate(zip(axes[:, 0], images)):
        ax.imshow(plt.imread(img))
        ax.axis("off")
        if titles:
            ax.set_title(titles[k], fontsize=9)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def is_blank(path: str | Path, tol: float = 1e-3) -> bool:
    """Whether an image is (nearly) one colour."""
    import matplotlib.pyplot as plt

    img = plt.imread(path)
    return float(np.std(img[..., :3])) < tol


def scene_montage(scene: str, summary: str | Path, out: str | Path, at_most: int = 3) -> Path:
    """The ``particles.png`` of up to ``at_most`` runs of a scene (first, middle and last in the
    order of their folders) next to its ``summary.csv``, in one figure."""
    root = Path(summary).parent
    found = sorted(root.glob("runs/*/particles.png*")) + sorted(root.glob("*/runs/*/particles.png*"))
    images = sorted(
        {p.parent / "particles.png" for p in found if p.name in ("particles.png", "particles.png.json")}
    )
    if not images:
        raise ValueError(f"{scene}: no run wrote particles.png under {root}")
    pick = sorted({0, len(images) // 2, len(images) - 1})[:at_most]
    chosen = [images[k] for k in pick]
    for image in chosen:
        if not image.exists():  # stored by a run with engine.pictures false
            render_stored(image)
    titles = [str(p.parent.relative_to(root)) for p in chosen]
    path = montage(chosen, out, titles)
    print(f"{scene}: pictures of {len(chosen)} of {len(images)} runs in {out}")
    return path


def frame_series(run: str | Path) -> list[Path]:
    """A run's frame series: LIGGGHTS' VTK dumps ``vtk/particles_<step>.vtk`` (``engine.vtk_every``)
    in the order of their steps.

    Raises
    ------
    FileNotFoundError
        ``run`` is not a folder, or holds no frame series (the message says how to get one).
    """
    run = Path(run)
    if not run.is_dir():
        raise FileNotFoundError(f"{run}: no such run folder")
    series = []
    for p in (run / "vtk").glob("particles_*.vtk"):
        step = p.stem[len("particles_") :]
        if step.isdigit():  # not LIGGGHTS' particles_boundingBox_<step>.vtk
            series.append((int(step), p))
    if not series:
        have = sorted(p.name for p in run.glob("particles_*.vtk"))
        if "yade" in run.resolve().parts:
            raise FileNotFoundError(
                f"{run} is a YADE run: the YADE scripts keep only the pictures' frames "
                f"({', '.join(have) or 'none'}); a movie needs the LIGGGHTS run of the point "
                "(`agglo run SCENE OUT --engine liggghts --vtk-every N`)"
            )
        raise FileNotFoundError(
            f"{run} holds no frame series (vtk/particles_<step>.vtk"
            + (f"; only the pictures' frames {', '.join(have)}" if have else "")
            + "): run the point again with `agglo run ... --vtk-every N` or engine.vtk_every: N in the config"
        )
    return [p for _, p in sorted(series)]


MOVIE_VIEWS: dict[str, View] = {"side": SIDE, "top": TOP, "cut": View(cut=("y", 1.5))}


def movie(
    run: str | Path,
    color: str = "type",
    view: str = "side",
    out: str | Path | None = None,
    fps: float = 8.0,
    size: tuple[int, int] = (480, 360),
) -> Path:
    """An animated GIF of a run's frame series (:func:`frame_series`), every frame rendered as
    :func:`before_after` renders one, on one colour scale.

    Parameters
    ----------
    run : str or pathlib.Path
        The run's folder.
    color : str
        Column of the frames that colours the particles (``type`` by default).
    view : str
        One of :data:`MOVIE_VIEWS`.
    out : str or pathlib.Path, optional
        The GIF (default ``<run>/movie.gif``).
    fps : float
        Frames per second.

    Raises
    ------
    FileNotFoundError, ValueError
        No frame series; an unknown view or colour field (the message lists what exists).
    """
    from PIL import Image

    if view not in MOVIE_VIEWS:
        raise ValueError(f"view {view!r} is not one of {', '.join(MOVIE_VIEWS)}")
    paths = frame_series(run)
    frames = [read_vtk(p) for p in paths]
    if color not in frames[0]:
        fields = ", ".join(c for c in frames[0].columns if c not in ("x", "y", "z"))
        raise ValueError(f"colour field {color!r} is not in the frames of {run}; they have: {fields}")
    categorical = color in ("type", "fragment", "cluster")
    to_rgb, _ = colour_scale(frames, color, categorical)
    images = []
    for f in frames:
        img = render_image(prepare(f, to_rgb, color, MOVIE_VIEWS[view]), MOVIE_VIEWS[view], size)
        images.append(Image.fromarray((np.clip(img[..., :3], 0, 1) * 255).astype(np.uint8)))
    target = Path(out) if out is not None else Path(run) / "movie.gif"
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(target.name + ".tmp.gif")
    images[0].save(tmp, save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0)
    tmp.replace(target)
    print(f"movie: {len(images)} frames of {run} in {target}")
    return target
