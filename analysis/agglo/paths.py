"""Where the project's built artefacts are."""

from __future__ import annotations

import os
import shutil
from pathlib import Path


def repo_root() -> Path:
    """Return the repository root (the folder holding ``liggghts_plugins/``).

    ``AGGLO_ROOT`` overrides the search, which otherwise walks up from this
    file and then from the working directory.

    Returns
    -------
    pathlib.Path
        The root folder.

    Raises
    ------
    FileNotFoundError
        If no folder with ``liggghts_plugins/CMakeLists.txt`` is found.
    """
    env = os.environ.get("AGGLO_ROOT")
    if env:
        return Path(env).resolve()
    for start in (Path(__file__).resolve(), Path.cwd().resolve()):
        for folder in (start, *start.parents):
            if (folder / "liggghts_plugins" / "CMakeLists.txt").is_file():
                return folder
    raise FileNotFoundError("agglo repository root not found; set AGGLO_ROOT to the checkout folder")


def launcher() -> Path:
    """Return the path of the ``liggghts-agglo`` launcher.

    ``AGGLO_LAUNCHER`` overrides; otherwise ``<root>/build/liggghts-agglo``,
    then the first ``liggghts-agglo`` on ``PATH``.

    Returns
    -------
    pathlib.Path
        The launcher (it may not exist yet if the plugin is not built).
    """
    env = os.environ.get("AGGLO_LAUNCHER")
    if env:
        return Path(env)
    try:
        built = repo_root() / "build" / "liggghts-agglo"
        if built.exists():
            return built
    except FileNotFoundError:
        built = Path("build/liggghts-agglo")
    found = shutil.which("liggghts-agglo")
    return Path(found) if found else built
