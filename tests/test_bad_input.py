"""Bad input named before the first step (docs: each model page's input rules).

The cases here are those the plugin's own checks catch before stock LIGGGHTS
would crash or take them silently."""

from __future__ import annotations

from pathlib import Path

import pytest
from agglo.liggghts import run_deck

DECK = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block 0 0.01 0 0.01 0 0.01 units box
create_box 1 box
create_atoms 1 single 0.005 0.005 0.005 units box
set atom 1 diameter 0.001 density 2500
fix m1 all property/global youngsModulus peratomtype 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
fix m5 all property/global surfaceTension scalar 0.072
fix m6 all property/global bridgeContactAngle scalar 0
fix m7 all property/global bridgeVolume scalar 1e-12
fix m8 all property/global fluidViscosity scalar 1e-3
fix m9 all property/global lubricationRoughness scalar 1e-6
fix m10 all property/global wetTypes peratomtype 1
pair_style gran model hertz tangential history {extra}
pair_coeff * *
timestep 1e-7
fix integr all nve/sphere
run 1
"""

WET = "cohesion richefeu/capillary/viscous"


@pytest.mark.parametrize(
    "extra, words",
    [
        (f"{WET} bridge_formation initial lubrication", ["keyword 'lubrication' has no value"]),
        (f"{WET} limitForce", ["keyword 'limitForce' has no value"]),
        (f"{WET} lubrication explicit bridge_formation", ["keyword 'bridge_formation' has no value"]),
        ("cohesion", ["keyword 'cohesion' has no value"]),
        (
            f"{WET} lubrication explicit lubrication stable",
            ["'lubrication' is given twice", "'explicit' and 'stable'"],
        ),
        (f"{WET} cohesion off", ["'cohesion' is given twice"]),
    ],
    ids=[
        "last-lubrication",
        "last-limitForce",
        "last-bridge_formation",
        "cohesion",
        "twice",
        "cohesion-twice",
    ],
)
def test_pair_style_keywords_each_with_one_value(
    tmp_path: Path, agglo_launcher: Path, extra: str, words: list[str]
) -> None:
    """A keyword without its value aborted in std::string (basic_string: construction from null);
    a repeated keyword took its last value silently."""
    (tmp_path / "in.bad").write_text(DECK.format(extra=extra))
    res = run_deck(tmp_path / "in.bad", tmp_path, {}, timeout=60, check=False)
    assert res.returncode != 0
    message = res.error_message()
    assert message and "logic_error" not in res.output and "basic_string" not in res.output
    for w in words:
        assert w in message, message


def test_the_good_line_runs(tmp_path: Path, agglo_launcher: Path) -> None:
    """The same deck with a complete line runs (the cases above fail for their line alone)."""
    (tmp_path / "in.good").write_text(DECK.format(extra=f"{WET} bridge_formation initial lubrication stable"))
    res = run_deck(tmp_path / "in.good", tmp_path, {}, timeout=60, check=False)
    assert res.returncode == 0, res.output[-2000:]


@pytest.mark.parametrize(
    "replace, words",
    [
        (
            ("", "fix m11 all property/global capillaryDecayPrefactor peratomtype 0.5\n"),
            ["capillaryDecayPrefactor is given as a vector", "'scalar'"],
        ),
        (
            (
                "fix m7 all property/global bridgeVolume scalar 1e-12",
                "fix m7 all property/global bridgeVolume vector 1e-12",
            ),
            ["bridgeVolume is given as a vector", "'scalar'"],
        ),
        (
            (
                "fix m10 all property/global wetTypes peratomtype 1",
                "fix m10 all property/global wetTypes scalar 1",
            ),
            ["wetTypes is given as a scalar", "'vector or peratomtype'"],
        ),
    ],
    ids=["decay-peratomtype", "volume-vector", "wettypes-scalar"],
)
def test_property_in_the_wrong_style_is_named(
    tmp_path: Path, agglo_launcher: Path, replace: tuple[str, str], words: list[str]
) -> None:
    """A property given in another style was not found: the model took its default (the decay
    prefactor 0.9) or every type wet, without a word."""
    deck = DECK.format(extra=f"{WET} bridge_formation initial lubrication stable")
    old, new = replace
    deck = deck.replace(old, new) if old else deck.replace("pair_style", new + "pair_style", 1)
    (tmp_path / "in.bad").write_text(deck)
    res = run_deck(tmp_path / "in.bad", tmp_path, {}, timeout=60, check=False)
    message = res.error_message()
    assert res.returncode != 0 and message, res.output[-1500:]
    for w in words:
        assert w in message, message


GOOD_PAIR = f"{WET} bridge_formation initial lubrication stable"


@pytest.mark.parametrize(
    "line, words",
    [
        ("fix b all bond/bpm file bonds.txt every 1.5", ["every = 1.5 is not allowed"]),
        ("fix b all bond/bpm file bonds.txt every 2x", ["every = 2x is not allowed"]),
        ("fix b all bond/bpm file bonds.txt every 10 every 20", ["'every' is given twice"]),
        ("fix dt all check/timestep/agglo fraction 0.5x", ["fraction 0.5x is not allowed"]),
        ("fix dt all check/timestep/agglo fraction nan", ["fraction nan is not allowed"]),
        ("fix dt all check/timestep/agglo vmax abc", ["vmax abc is not allowed"]),
        ("fix dt all check/timestep/agglo vmax 0", ["vmax 0 is not allowed"]),
        ("fix dt all check/timestep/agglo vmax inf", ["vmax inf is not allowed"]),
        ("fix dt all check/timestep/agglo vmax 1e999", ["vmax 1e999 is not allowed"]),
        ("fix dt all check/timestep/agglo error no error yes", ["keyword error is given twice"]),
        ("compute c all contact/forces force", ["keyword 'force' needs a value"]),
        ("compute c all contact/forces force solid", ["force 'solid' is not allowed", "liquid"]),
        ("compute c all contact/forces part compressive part tensile", ["keyword 'part' is given twice"]),
        ("compute c all contact/forces contacts bridges", ["contacts 'bridges' is not allowed"]),
    ],
    ids=lambda v: v if isinstance(v, str) else None,
)
def test_fix_and_compute_keywords_are_parsed_strictly(
    tmp_path: Path, agglo_launcher: Path, line: str, words: list[str]
) -> None:
    """A value with trailing characters was read as its leading number (`every 1.5` as 1,
    `fraction 0.5x` as 0.5), a non-number or 0 as `vmax` made the Hertz rows of the advisor
    vanish; a repeated keyword took its last value.  Each now stops before the first step."""
    deck = DECK.format(extra=GOOD_PAIR).replace("run 1", f"{line}\nrun 1")
    (tmp_path / "in.bad").write_text(deck)
    res = run_deck(tmp_path / "in.bad", tmp_path, {}, timeout=60, check=False)
    message = res.error_message()
    assert res.returncode != 0 and message, res.output[-1500:]
    assert "Step" not in res.output  # stopped before the run's first thermo line
    for w in words:
        assert w in message, message


def test_lost_atoms_left_at_the_default_are_warned_about(tmp_path: Path, agglo_launcher: Path) -> None:
    """LIGGGHTS 3.8 drops atoms that leave a fixed box without a word; a deck with a project
    model that keeps that default gets one warning saying how to switch it, a deck with
    `thermo_modify lost error` none."""
    deck = DECK.format(extra=GOOD_PAIR)
    (tmp_path / "in.default").write_text(deck)
    res = run_deck(tmp_path / "in.default", tmp_path, {}, timeout=60, check=False)
    assert res.returncode == 0, res.output[-1500:]
    assert res.output.count("thermo_modify lost ignore") == 1 and "thermo_modify lost error" in res.output
    (tmp_path / "in.error").write_text(deck.replace("timestep", "thermo_modify lost error\ntimestep"))
    res = run_deck(tmp_path / "in.error", tmp_path, {}, timeout=60, check=False)
    assert res.returncode == 0 and "lost ignore" not in res.output, res.output[-1500:]
