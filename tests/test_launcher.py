"""The launcher liggghts-agglo: a drop-in replacement for /usr/bin/liggghts."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
from agglo.io import read_dump
from agglo.liggghts import run_deck
from conftest import DECKS, ROOT, STOCK_LIGGGHTS, liggghts_error

STOCK_EXAMPLE = Path("/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public/cohesion/in.cohesion")

# the sections that `liggghts -h` prints, and the generated header of each
HELP_SECTIONS = {
    "Atom styles": ("atom", "AtomStyle"),
    "Integrate styles": ("integrate", "IntegrateStyle"),
    "Pair styles": ("pair", "PairStyle"),
    "Fix styles": ("fix", "FixStyle"),
    "Compute styles": ("compute", "ComputeStyle"),
    "Region styles": ("region", "RegionStyle"),
    "Dump styles": ("dump", "DumpStyle"),
    "Command styles": ("command", "CommandStyle"),
    "Normal models for pair gran": ("normal_model", "NORMAL_MODEL"),
    "Tangential models for pair gran": ("tangential_model", "TANGENTIAL_MODEL"),
    "Cohesion models for pair gran": ("cohesion_model", "COHESION_MODEL"),
    "Rolling models for pair gran": ("rolling_model", "ROLLING_MODEL"),
    "Surface models for pair gran": ("surface_model", "SURFACE_MODEL"),
}


def help_text(exe: Path | str) -> str:
    """Output of ``exe -h`` (LIGGGHTS exits with status 1 after its help)."""
    proc = subprocess.run(
        [str(exe), "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60
    )
    assert proc.returncode == 1, proc.stdout[-2000:]
    return proc.stdout


def help_sections(text: str) -> dict[str, set[str]]:
    sections: dict[str, set[str]] = {}
    current: str | None = None
    for line in text.splitlines():
        m = re.match(r"^\* (.+?):?\s*$", line)
        if m:
            current = m.group(1)
            sections[current] = set()
        elif current and line.strip() and not line.startswith("agglo plugin"):
            sections[current].update(line.split())
        elif line.startswith("agglo plugin"):
            current = None
    return sections


def header_styles(name: str, macro: str) -> set[str]:
    """Style names that the generated build/generated/style_<name>.h defines.

    The header goes through the C preprocessor with the same macro convention
    as the library's own sources (``FIX_CLASS`` + ``FixStyle(key, Class)``,
    ``NORMAL_MODEL(ID, name, constant)``), so conditional blocks count as the
    compiler sees them.
    """
    header = ROOT / "build" / "generated" / f"style_{name}.h"
    if macro.endswith("_MODEL"):
        defines = [f"-D{macro}(ID,NAME,CONST)=AGGLO_STYLE:NAME"]
    else:
        tag = {
            "AtomStyle": "ATOM_CLASS",
            "IntegrateStyle": "INTEGRATE_CLASS",
            "PairStyle": "PAIR_CLASS",
            "FixStyle": "FIX_CLASS",
            "ComputeStyle": "COMPUTE_CLASS",
            "RegionStyle": "REGION_CLASS",
            "DumpStyle": "DUMP_CLASS",
            "CommandStyle": "COMMAND_CLASS",
        }[macro]
        defines = [f"-D{tag}", f"-D{macro}(KEY,CLASS)=AGGLO_STYLE:KEY"]
    proc = subprocess.run(
        # Debian builds libliggghts with LAMMPS_VTK and LAMMPS_JPEG
        [
            "g++",
            "-E",
            "-P",
            "-x",
            "c++",
            "-DLAMMPS_VTK",
            "-DLAMMPS_JPEG",
            *defines,
            "-I",
            "/usr/include/liggghts",
            str(header),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    return set(re.findall(r"AGGLO_STYLE:\s*(\S+)", proc.stdout))


def test_help_lists_project_styles_next_to_stock(agglo_launcher: Path) -> None:
    text = help_text(agglo_launcher)
    stock = help_sections(help_text(STOCK_LIGGGHTS))
    ours = help_sections(text)
    assert ours == stock, "the stock style lists of -h must be unchanged"
    tail = text[text.index("agglo plugin") :]
    assert "richefeu/capillary/viscous" in tail
    assert "bridges/atom" in tail
    assert "hertz/stiffness" in tail and "epsd2" in tail


@pytest.mark.parametrize("section", sorted(HELP_SECTIONS))
def test_generated_style_headers_match_installed_library(section: str) -> None:
    """Regenerated style_*.h headers list exactly the styles compiled into libliggghts."""
    stock = help_sections(help_text(STOCK_LIGGGHTS))
    name, macro = HELP_SECTIONS[section]
    assert stock.get(section), f"section {section!r} missing from liggghts -h"
    # -h hides internal styles, whose names are all upper case (RESPA, STORE, ...);
    # the C++ check (agglo_style_check) compares those through the fix table
    public = {s for s in header_styles(name, macro) if not s.isupper()}
    assert public == stock[section]


def test_style_check_program_passes() -> None:
    """Contact-model ids and the fix/compute tables of the library vs the headers."""
    exe = ROOT / "build" / "agglo_style_check"
    proc = subprocess.run([str(exe)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout
    assert "contact models checked: 24" in proc.stdout


def _stock_example(tmp: Path) -> Path:
    """in.cohesion of liggghts-doc, shortened, with a text dump instead of VTK."""
    if not STOCK_EXAMPLE.exists():
        pytest.fail(f"{STOCK_EXAMPLE} missing: apt-get install liggghts-doc")
    text = STOCK_EXAMPLE.read_text()
    text = re.sub(
        r"^dump\s.*$",
        "dump dmp all custom 400 dump.cohesion id type x y z vx vy vz fx fy fz omegax",
        text,
        flags=re.MULTILINE,
    )
    text = text.replace("run\t\t\t10000", "run 1500").replace("run\t\t\t50000 upto", "run 2500 upto")
    text = re.sub(r"^run\s+10000\s*$", "run 1500", text, flags=re.MULTILINE)
    text = re.sub(r"^run\s+50000 upto\s*$", "run 2500 upto", text, flags=re.MULTILINE)
    text = text.replace("thermo			1000", "thermo 100")
    deck = tmp / "in.cohesion"
    deck.write_text(text + "\ndump_modify dmp sort id\n" if False else text)
    return deck


def _thermo_lines(output: str) -> list[str]:
    keep = []
    for line in output.splitlines():
        if re.match(r"^\s*\d+\s+\d+\s", line) or line.startswith("Step"):
            keep.append(line)
    return keep


def test_stock_example_identical_to_system_liggghts(tmp_path: Path, agglo_launcher: Path) -> None:
    deck = _stock_example(tmp_path)
    outputs = {}
    for label, exe in (("stock", STOCK_LIGGGHTS), ("agglo", agglo_launcher)):
        work = tmp_path / label
        result = run_deck(deck, work, executable=exe, timeout=300)
        outputs[label] = (result.output, (work / "dump.cohesion").read_bytes())
    assert _thermo_lines(outputs["stock"][0]) and len(_thermo_lines(outputs["stock"][0])) > 10
    assert _thermo_lines(outputs["agglo"][0]) == _thermo_lines(outputs["stock"][0])
    assert outputs["agglo"][1] == outputs["stock"][1]


def test_project_styles_survive_clear(tmp_path: Path, agglo_launcher: Path) -> None:
    deck_text = (DECKS / "two_particles.in").read_text()
    deck = tmp_path / "in.clear"
    deck.write_text(deck_text + "\nclear\n" + deck_text + '\nprint "SECOND_PASS_DONE"\n')
    from conftest import TWO_PARTICLE_DEFAULTS

    variables = {**TWO_PARTICLE_DEFAULTS, "nsteps": 2}
    result = run_deck(deck, tmp_path / "run", variables, timeout=120)
    assert "SECOND_PASS_DONE" in result.output
    table = read_dump(tmp_path / "run" / "dump.txt")
    # the second pass rewrote the dump: the bridge force is there again
    assert (table["c_br[1]"].iloc[-2:] == 1).all()
    assert abs(table["fx"].iloc[-1]) > 1e-5


def _pair_force(tmp_path: Path, label: str, tilt: float, nprocs: int, exe: Path | None = None) -> float:
    work = tmp_path / label
    run_deck(
        DECKS / "periodic_pair.in",
        work,
        {"tilt": tilt, "deform": 0, "out": "dump.txt", "nsteps": 0},
        nprocs=nprocs,
        timeout=60,
        executable=exe,
    )
    table = read_dump(work / "dump.txt")
    return float(table.loc[table["id"] == 1, "fx"].iloc[0])


@pytest.mark.parametrize("nprocs", [1, 2])
def test_triclinic_contact_across_periodic_boundary(
    tmp_path: Path, agglo_launcher: Path, mpi: None, nprocs: int
) -> None:
    """Tilted box: the contact across the x boundary has the orthogonal-box force."""
    f_ortho = _pair_force(tmp_path, f"ortho{nprocs}", 0.0, nprocs)
    f_tilted = _pair_force(tmp_path, f"tilt{nprocs}", 0.3, nprocs)
    assert f_ortho > 1e-3  # the spheres overlap by 5 % of a diameter
    assert f_tilted == pytest.approx(f_ortho, rel=1e-12)


def test_stock_liggghts_misses_triclinic_contact(tmp_path: Path) -> None:
    """Control: the upstream prd_lamda bug that the launcher repairs."""
    assert _pair_force(tmp_path, "stock", 0.3, 1, exe=STOCK_LIGGGHTS) == 0.0


def test_lees_edwards_deform_serial_equals_np2(tmp_path: Path, agglo_launcher: Path, mpi: None) -> None:
    tables = {}
    for n in (1, 2):
        work = tmp_path / f"np{n}"
        result = run_deck(
            DECKS / "periodic_pair.in",
            work,
            {"tilt": 0.3, "deform": 1, "out": "dump.txt", "nsteps": 3000},
            nprocs=n,
            timeout=120,
        )
        assert "Lost atoms" not in result.output
        tables[n] = read_dump(work / "dump.txt")
    last = {n: t[t["step"] == t["step"].max()] for n, t in tables.items()}
    assert len(last[2]) == 2
    for col in ("x", "y", "fx"):
        assert last[2][col].to_numpy() == pytest.approx(last[1][col].to_numpy(), rel=1e-9, abs=1e-15)


def test_unregistered_combination_lists_registered_ones(two_particles) -> None:
    two_particles(check=False, formation="bogus")
    # a keyword error of our enum setting
    assert "bridge_formation" in liggghts_error(two_particles.last)


def test_unregistered_rolling_model_fails_with_list(tmp_path: Path, agglo_launcher: Path) -> None:
    deck = tmp_path / "in.bad"
    text = (
        (DECKS / "two_particles.in")
        .read_text()
        .replace(
            "cohesion richefeu/capillary/viscous", "cohesion richefeu/capillary/viscous rolling_friction cdt"
        )
    )
    deck.write_text(text)
    from conftest import TWO_PARTICLE_DEFAULTS

    result = run_deck(deck, tmp_path / "run", TWO_PARTICLE_DEFAULTS, check=False, timeout=60)
    message = liggghts_error(result)
    assert "rolling_friction cdt" in message
    assert "not compiled into the agglo plugin" in message
    assert "model {hooke, hooke/stiffness, hertz, hertz/stiffness, softcore}" in message
    assert "rolling_friction {off, epsd2}" in message


def test_bad_style_names(tmp_path: Path, agglo_launcher: Path) -> None:
    from conftest import TWO_PARTICLE_DEFAULTS

    def run_with(good: str, bad: str):
        deck = tmp_path / "in.bad"
        text = (DECKS / "two_particles.in").read_text()
        assert good in text
        deck.write_text(text.replace(good, bad))
        return run_deck(deck, tmp_path / "run", TWO_PARTICLE_DEFAULTS, check=False, timeout=60)

    result = run_with("cohesion richefeu/capillary/viscous", "cohesion richefeu/capilary/viscous")
    assert "Invalid model specified" in liggghts_error(result)
    assert "unknown cohesion model 'richefeu/capilary/viscous'" in result.output
    assert "sjkr, sjkr2" in result.output and "richefeu/capillary/viscous" in result.output
    result = run_with("model hertz tangential history cohesion", "model herz tangential history cohesion")
    assert "unknown model model 'herz'; known model models: hooke" in result.output
    result = run_with("compute         br all bridges/atom", "compute         br all bridges/atoms")
    assert "Invalid compute style" in liggghts_error(result)


def test_runs_under_mpirun(tmp_path: Path, agglo_launcher: Path, mpi: None) -> None:
    result = run_deck(
        DECKS / "periodic_pair.in",
        tmp_path,
        {"tilt": 0.0, "deform": 0, "out": "d.txt", "nsteps": 10},
        nprocs=2,
        timeout=60,
    )
    grid = re.search(r"(\d+) by (\d+) by (\d+) MPI processor grid", result.output)
    assert grid and int(grid[1]) * int(grid[2]) * int(grid[3]) == 2


def test_doctor_reports_everything() -> None:
    proc = subprocess.run(
        [
            str(ROOT / ".venv" / "bin" / "python") if (ROOT / ".venv").exists() else "python3",
            "-m",
            "agglo",
            "doctor",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stdout
    for word in ("LIGGGHTS", "YADE", "mpirun", "Snakemake", "liggghts-agglo launcher"):
        assert word in proc.stdout
    assert shutil.which("dpkg-query")


def test_screen_output_arrives_as_it_is_written(tmp_path: Path, agglo_launcher: Path) -> None:
    """A line LIGGGHTS prints reaches the driver (progress, a run killed on its time limit) when
    it is printed, not when the launcher exits: two lines 2 s apart arrive about 2 s apart (a
    block-buffered pipe delivered both at the exit)."""
    import time

    deck = tmp_path / "two_lines.in"
    deck.write_text('print "first line"\nshell sleep 2\nprint "second line"\n')

    class Arrivals:
        def __init__(self) -> None:
            self.t: dict[str, float] = {}

        def feed(self, line: str) -> None:
            if line.strip() in ("first line", "second line"):
                self.t[line.strip()] = time.time()

        def finish(self) -> None:
            pass

    seen = Arrivals()
    run_deck(deck, tmp_path / "run", progress=seen, timeout=60)  # type: ignore[arg-type]
    assert set(seen.t) == {"first line", "second line"}
    assert seen.t["second line"] - seen.t["first line"] > 1.5


def test_a_failed_run_crosses_a_process_pool_as_itself(tmp_path: Path) -> None:
    """A LiggghtsError raised in a worker process (benchmarks and sweeps run points in process
    pools) reaches the caller with its message and log; before, unpickling it failed and broke
    the pool, hiding the run's error."""
    import pickle

    from agglo.liggghts import LiggghtsError

    err = LiggghtsError("LIGGGHTS run of deck.in failed (exit 1)", "ERROR: Lost atoms: original 10 current 9")
    back = pickle.loads(pickle.dumps(err))
    assert isinstance(back, LiggghtsError)
    assert back.log == err.log and str(back) == str(err)


def test_an_error_on_one_rank_reaches_the_output(tmp_path: Path, agglo_launcher: Path) -> None:
    """LIGGGHTS' error->one prints its line and aborts at once: through a pipe (how the scenes
    and agglo run read a run) the line used to be lost with the buffer, leaving only MPI's
    abort banner.  The launcher's stdout is line-buffered: the message arrives, and the run's
    error names it."""
    result = run_deck(DECKS / "error_one.in", tmp_path / "run", {}, check=False, timeout=60)
    assert result.returncode != 0
    assert "ERROR on proc 0: Too many atom sorting bins" in result.output
    assert "Too many atom sorting bins" in liggghts_error(result)
