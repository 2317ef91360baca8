"""``agglo doctor``: what is installed, what is missing, and how to fix it."""

from __future__ import annotations

import shutil
import subprocess
from dataclasses import dataclass
from importlib import metadata

from .paths import launcher, repo_root


@dataclass
class Check:
    """One line of the doctor's report.

    Attributes
    ----------
    name : str
        What was checked.
    ok : bool
        Whether it is usable.
    detail : str
        Version or finding.
    fix : str
        Command that repairs it (empty when ``ok``).
    """

    name: str
    ok: bool
    detail: str
    fix: str = ""


def _run(cmd: list[str], timeout: float = 30.0) -> tuple[int, str]:
    try:
        proc = subprocess.run(
            cmd,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            timeout=timeout,
            stdin=subprocess.DEVNULL,
        )
        return proc.returncode, proc.stdout
    except (OSError, subprocess.TimeoutExpired) as exc:
        return 127, str(exc)


def _deb_version(package: str) -> str | None:
    code, out = _run(["dpkg-query", "-W", "-f=${Status} ${Version}", package])
    if code == 0 and out.startswith("install ok installed"):
        return out.split()[-1]
    return None


def _apt(package: str) -> str:
    return f"sudo apt-get install -y {package}"


def _yade_check() -> Check:
    """Run yade_scripts/free_fall_check.py headless."""
    import tempfile

    if not shutil.which("yade"):
        return Check("YADE headless run", False, "yade not on PATH", _apt("yade python3-yade"))
    try:
        from .yade import run_script

        with tempfile.TemporaryDirectory() as tmp:
            text = run_script(
                repo_root() / "yade_scripts" / "free_fall_check.py", tmp, [10], timeout=120
            ).output
    except Exception as exc:  # noqa: BLE001 - report whatever went wrong
        return Check("YADE headless run", False, f"failed: {str(exc).splitlines()[0]}", _apt("python3-yade"))
    if "AGGLO_FREE_FALL" not in text:
        return Check(
            "YADE headless run", False, "ran, but the check script printed nothing", _apt("python3-yade")
        )
    return Check("YADE headless run", True, "yade -n -x works")


def _renderer_check() -> Check:
    """OVITO renders a sphere off-screen (the pictures; flat discs without it)."""
    import pandas as pd

    from . import pictures

    fix = "./setup.sh --no-run  (installs OVITO and Mesa's Vulkan driver: libvulkan1 mesa-vulkan-drivers)"
    try:
        from ovito import version_string
    except ImportError:
        return Check("OVITO renderer (pictures)", False, "ovito not installed", fix)
    frame = pd.DataFrame({"x": [0.0], "y": [0.0], "z": [0.0], "radius": [1.0]})
    try:
        to_rgb, _ = pictures.colour_scale([frame], None, False)
        pictures.render_image(pictures.prepare(frame, to_rgb, None, pictures.SIDE), pictures.SIDE, (32, 32))
    except RuntimeError as exc:
        return Check(
            "OVITO renderer (pictures)", False, f"ovito {version_string}: {str(exc).splitlines()[0]}", fix
        )
    return Check("OVITO renderer (pictures)", True, f"ovito {version_string} renders off-screen")


def checks() -> list[Check]:
    """Run every check.

    Returns
    -------
    list of Check
        LIGGGHTS, its headers, MPI, YADE, Snakemake, the renderer, the plugin and launcher.
    """
    out: list[Check] = []
    for package, what in [
        ("liggghts", "LIGGGHTS (Debian package liggghts)"),
        ("libliggghts-dev", "LIGGGHTS headers and library (libliggghts-dev)"),
        ("libopenmpi-dev", "MPI headers (libopenmpi-dev)"),
        ("yade", "YADE (Debian package yade)"),
        ("python3-yade", "YADE Python modules (python3-yade)"),
    ]:
        version = _deb_version(package)
        out.append(
            Check(what, version is not None, version or "not installed", "" if version else _apt(package))
        )
    out.append(_yade_check())
    mpirun = shutil.which("mpirun")
    if mpirun:
        _, text = _run([mpirun, "--version"])
        out.append(Check("mpirun", True, text.splitlines()[0] if text else mpirun))
    else:
        out.append(Check("mpirun", False, "not on PATH", _apt("openmpi-bin")))
    try:
        out.append(Check("Snakemake", True, metadata.version("snakemake")))
    except metadata.PackageNotFoundError:
        exe = shutil.which("snakemake")
        if exe:
            _, text = _run([exe, "--version"])
            out.append(Check("Snakemake", True, text.strip() + f" ({exe})"))
        else:
            out.append(Check("Snakemake", False, "not installed", "./setup.sh --no-run"))
    try:
        root = repo_root()
        lib = root / "build" / "libagglo_liggghts.so"
        out.append(
            Check(
                "agglo plugin library",
                lib.is_file(),
                str(lib),
                "" if lib.is_file() else "./setup.sh --no-run",
            )
        )
    except FileNotFoundError as exc:
        out.append(Check("agglo repository", False, str(exc), "cd <your agglo checkout>"))
    out.append(_renderer_check())
    exe = launcher()
    if exe.exists():
        code, text = _run([str(exe), "-h"], timeout=60)
        loadable = "agglo plugin" in text and "richefeu/capillary/viscous" in text
        detail = f"{exe}: " + (
            "loads, project styles registered" if loadable else f"exit {code}, plugin styles missing"
        )
        out.append(
            Check("liggghts-agglo launcher", loadable, detail, "" if loadable else "./setup.sh --no-run")
        )
    else:
        out.append(Check("liggghts-agglo launcher", False, f"{exe} not built", "./setup.sh --no-run"))
    return out


def report() -> int:
    """Print the report; return 0 if everything is usable, 1 otherwise."""
    results = checks()
    width = max(len(c.name) for c in results)
    for c in results:
        mark = "ok  " if c.ok else "MISS"
        print(f"[{mark}] {c.name:<{width}}  {c.detail}")
    missing = [c for c in results if not c.ok]
    if missing:
        print("\nTo fix:")
        for fix in dict.fromkeys(c.fix for c in missing if c.fix):
            print(f"  {fix}")
        return 1
    print("\nEverything agglo needs is in place.")
    return 0
