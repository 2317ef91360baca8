"""Pictures of the particles: rendered images (headless matplotlib) and legacy VTK files.

Engine-independent: a frame is a DataFrame with ``x y z`` (or ``x y`` in 2D),
``radius`` and any scalar columns.  ``write_vtk`` writes a legacy ASCII VTK
POLYDATA file (points with their radius and scalars) that ParaView opens
directly (Glyph filter, scale by ``radius``); ``render`` draws the spheres as
discs of their true radius projected on a plane, far ones first, coloured
by one column.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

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
) -> Path:
    """A row of rendered frames (e.g. before and after) saved as one PNG (see :func:`render`),
    on one colour scale."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(frames), figsize=(4.2 * len(frames), 4.0), squeeze=False)
    for ax, frame, title in zip(axes[0], frames, titles):
        render(
            ax,
            frame,
            color=color,
            plane=plane,
            title=title,
            categorical=categorical,
            labels=labels,
            on_top=on_top,
        )
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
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
    images = sorted(root.glob("runs/*/particles.png")) + sorted(root.glob("*/runs/*/particles.png"))
    if not images:
        raise ValueError(f"{scene}: no run wrote particles.png under {root}")
    pick = sorted({0, len(images) // 2, len(images) - 1})[:at_most]
    chosen = [images[k] for k in pick]
    titles = [str(p.parent.relative_to(root)) for p in chosen]
    path = montage(chosen, out, titles)
    print(f"{scene}: pictures of {len(chosen)} of {len(images)} runs in {out}")
    return path
