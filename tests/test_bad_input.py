"""Bad input named before the first step (docs/models/README.md: the input rules).

The cases found by hand first (those the plugin's own checks catch before stock
LIGGGHTS would crash or take them silently), then the generated ones
(``test_bad_input_fuzz``): for every project property, pair-style keyword and fix/compute keyword of the
plugin, and every parameter of ``agglo run``/``agglo make`` from the schema,
bad values are generated (negative, zero where excluded, NaN, inf, huge,
malformed, wrong style, missing) and each is run alone.  Its outcome is one
of:

- ``named``: stopped before the first step (no thermo line of the run) with an
  error that names the input;
- ``stock``: stopped before the first step by stock LIGGGHTS' own parser of
  ``fix property/global`` values, whose message does not name the property
  (``Expected floating point parameter ...``, a per-type-pair matrix that is
  not symmetric or too short): a known limit, listed in
  docs/models/README.md ("Known limits");
- ``warned``: a value the run may want (explicit lubrication beyond its step
  limit, as a test of the scheme does) named by a warning before the first step;
- ``crash`` (a signal, ``std::`` exception, MPI abort without an ERROR line),
  ``silent`` (it ran), ``unnamed`` (an error that does not name the input),
  ``late`` (an error after the run started), ``traceback`` (the CLI printed
  one).

The test prints the count per class and per group and fails on any case
outside ``named``, ``stock`` and ``warned``.
"""

from __future__ import annotations

import subprocess
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import yaml
from agglo.liggghts import launcher, run_deck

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


# ---- generated bad input (the fuzz)

ROOT = Path(__file__).resolve().parents[1]

HEAD = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block 0 0.01 0 0.01 0 0.01 units box
create_box 2 box
neigh_modify delay 0
create_atoms 1 single 0.005 0.005 0.005 units box
create_atoms 1 single 0.0061 0.005 0.005 units box
set atom 1 diameter 0.001 density 2500
set atom 2 diameter 0.0012 density 2500
fix m1 all property/global youngsModulus peratomtype 1e7 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
"""
TAIL = """pair_coeff * *
timestep 1e-8
fix integr all nve/sphere
{after}
run 1
"""


@dataclass
class Model:
    """A pair-style line and its properties: name -> (style, good value, rule)."""

    pair: str
    props: dict[str, tuple[str, str, str]]
    optional: tuple[str, ...] = ()
    extra: str = ""


# rules: "ge0" (>= 0), "gt0" (> 0), "angle" ([0, pi/2)), "flags" (0/1 per type), "matrix_gt0"
MODELS: dict[str, Model] = {
    "richefeu": Model(
        "pair_style gran model hertz tangential history cohesion richefeu/capillary/viscous "
        "bridge_formation initial lubrication stable",
        {
            "surfaceTension": ("scalar", "0.072", "ge0"),
            "bridgeContactAngle": ("scalar", "0", "angle"),
            "bridgeVolume": ("scalar", "1e-12", "gt0"),
            "fluidViscosity": ("scalar", "1e-3", "ge0"),
            "lubricationRoughness": ("scalar", "1e-6", "gt0"),
            "capillaryDecayPrefactor": ("scalar", "0.9", "gt0"),
            "wetTypes": ("peratomtype", "1 1", "flags"),
        },
        optional=("capillaryDecayPrefactor",),
    ),
    "constant": Model(
        "pair_style gran model hertz tangential history cohesion constant/capillary",
        {
            "surfaceTension": ("scalar", "0.072", "ge0"),
            "bridgeRuptureDistance": ("scalar", "1e-4", "gt0"),
            "wetTypes": ("peratomtype", "1 1", "flags"),
        },
        optional=("wetTypes",),
    ),
    "hamaker": Model(
        "pair_style gran model hertz tangential history cohesion hamaker",
        {
            "hamakerConstant": ("scalar", "1e-20", "gt0"),
            "vdwMinSeparation": ("scalar", "4e-10", "gt0"),
            "vdwCutoffSeparation": ("scalar", "4.8e-9", "gt0"),
        },
    ),
    "softcore": Model(
        "pair_style gran model softcore tangential no_history",
        {"softcorePrefactor": ("peratomtypepair", "2 100 100 100 100", "matrix_gt0")},
    ),
}

PAIR_KEYWORD_CASES = [
    ("cohesion richefeu/capillary/viscous bridge_formation sometimes", ["bridge_formation"]),
    ("cohesion richefeu/capillary/viscous lubrication implicit", ["lubrication"]),
    ("cohesion richefeu/capillary/viscous lubrication", ["lubrication"]),
    ("cohesion richefeu/capillary/viscous bridge_formation", ["bridge_formation"]),
    ("cohesion richefeu/capillary/viscous limitForce", ["limitForce"]),
    ("cohesion richefeu/capillary/viscous lubrication stable lubrication explicit", ["lubrication"]),
    (
        "cohesion richefeu/capillary/viscous bridge_formation initial bridge_formation contact",
        ["bridge_formation"],
    ),
    ("cohesion richefeu/capillary/viscous cohesion off", ["cohesion"]),
    ("cohesion", ["cohesion"]),
]

FIX_CASES = [
    # (the line, words of the message)
    *[
        (f"fix dt all check/timestep/agglo fraction {v}", ["fraction"])
        for v in ("0", "-0.1", "1.5", "nan", "inf", "abc", "0.5x", "")
    ],
    *[
        (f"fix dt all check/timestep/agglo vmax {v}", ["vmax"])
        for v in ("0", "-1", "nan", "inf", "abc", "1e999", "2m")
    ],
    *[(f"fix dt all check/timestep/agglo error {v}", ["error"]) for v in ("maybe", "1", "")],
    ("fix dt all check/timestep/agglo fraction 0.2 fraction 0.3", ["fraction"]),
    ("fix dt all check/timestep/agglo speed 1", ["speed"]),
    *[(f"compute c all contact/forces contacts {v}", ["contacts"]) for v in ("some", "", "1")],
    *[(f"compute c all contact/forces force {v}", ["force"]) for v in ("solid", "")],
    *[(f"compute c all contact/forces part {v}", ["part"]) for v in ("negative", "")],
    ("compute c all contact/forces contacts all contacts touching", ["contacts"]),
    ("compute c all contact/forces force liquid force total", ["force"]),
    ("compute c all contact/forces bridges yes", ["bridges"]),
    *[
        (f"fix s all stokes/flow eta {eta} gdot {gdot}", [word])
        for eta, gdot, word in (
            ("-1", "1", "eta"),
            ("nan", "1", "eta"),
            ("inf", "1", "eta"),
            ("abc", "1", "eta"),
            ("1e-3x", "1", "eta"),
            ("1e-3", "nan", "gdot"),
            ("1e-3", "inf", "gdot"),
            ("1e-3", "abc", "gdot"),
            ("1e-3", "2s", "gdot"),
        )
    ],
    *[
        (f"fix s all stokes/flow eta 1e-3 gdot 1 {key} {v}", [key])
        for key, vals in (
            ("k", ("0", "-1", "nan", "inf", "abc")),
            ("kr", ("0", "-1", "nan", "inf", "abc")),
            ("inertia", ("0", "-1", "nan", "abc")),
            ("origin", ("nan", "inf", "abc")),
            ("torque", ("maybe", "1")),
            ("flow", ("w", "1")),
            ("gradient", ("w",)),
            ("integrate", ("implicit",)),
        )
        for v in vals
    ],
    ("fix s all stokes/flow eta 1e-3 gdot 1 flow x gradient x", ["flow", "gradient"]),
    ("fix s all stokes/flow eta 1e-3 gdot 1 eta 2e-3", ["eta"]),
    ("fix s all stokes/flow eta 1e-3 gdot 1 k", ["k"]),
    ("fix s all stokes/flow gdot 1", ["eta"]),
    ("fix s all stokes/flow eta 1e-3 gdot 1 stokes 3", ["stokes"]),
]

BOND_PROPS = {
    "bondYoungsModulus": ("1e7", "gt0"),
    "bondPoissonsRatio": ("0.3", "poisson"),
    "bondTensileStrength": ("1e6", "ge0"),
    "bondShearStrength": ("1e6", "ge0"),
}
BOND_FIX = "fix bonds all bond/bpm file bonds.txt"
BOND_ROWS = "1 2 2.5e-4 1\n"


@dataclass
class Case:
    group: str
    name: str
    deck: str
    words: list[str]
    stock_ok: bool = False  # stock LIGGGHTS' parser may own the message
    files: dict[str, str] = field(default_factory=dict)
    warning: bool = False  # a run-time instability: a warning naming it before the first step


def _model_deck(
    model: Model, props: dict[str, tuple[str, str]], pair: str | None = None, after: str = ""
) -> str:
    lines = [
        f"fix p{k} all property/global {name} {style} {value}"
        for k, (name, (style, value)) in enumerate(props.items())
    ]
    return HEAD + "\n".join(lines) + "\n" + (pair or model.pair) + "\n" + TAIL.format(after=after)


def _bad_scalars(rule: str) -> list[tuple[str, bool]]:
    """(value, whether stock's parser may own the message)."""
    # stock's parser of fix property/global refuses the letters of nan, inf, abc: its message
    bad = [
        ("-1", False),
        ("nan", True),
        ("inf", True),
        ("-inf", True),
        ("abc", True),
        ("1e-3x", True),
        ("1e999", False),
    ]
    if rule == "gt0":
        bad.append(("0", False))
    if rule == "angle":
        bad += [("1.6", False), ("90", False)]
    return bad


def property_cases() -> list[Case]:
    cases = []
    for mname, model in MODELS.items():
        good = {n: (s, v) for n, (s, v, _) in model.props.items()}
        for name, (style, value, rule) in model.props.items():

            def with_(
                new: tuple[str, str] | None, model: Model = model, good: dict = good, name: str = name
            ) -> str:
                props = dict(good)
                if new is None:
                    props.pop(name)
                else:
                    props[name] = new
                return _model_deck(model, props)

            if style == "scalar":
                for v, stock in _bad_scalars(rule):
                    cases.append(Case(mname, f"{name}={v}", with_(("scalar", v)), [name], stock))
                for other in ("vector", "peratomtype"):
                    cases.append(
                        Case(
                            mname,
                            f"{name} as {other}",
                            with_((other, value if other == "vector" else "1 1")),
                            [name],
                        )
                    )
            elif style == "peratomtype":
                for v in ("2 1", "-1 1", "0.5 1", "1", "1 1 1"):
                    cases.append(Case(mname, f"{name}={v}", with_(("peratomtype", v)), [name]))
                cases.append(Case(mname, f"{name}=abc", with_(("peratomtype", "abc 1")), [name], True))
                cases.append(Case(mname, f"{name} as scalar", with_(("scalar", "1")), [name]))
            else:  # peratomtypepair
                for v in (
                    "2 -100 100 100 100",
                    "2 0 100 100 100",
                    "2 100 50 100 100",
                    "2 nan 100 100 100",
                    "2 100 100",
                ):
                    # stock checks symmetry and count of a per-type-pair matrix (its message names the fix id)
                    stock = "nan" in v or v in ("2 100 50 100 100", "2 100 100")
                    cases.append(Case(mname, f"{name}={v}", with_(("peratomtypepair", v)), [name], stock))
                cases.append(Case(mname, f"{name} as scalar", with_(("scalar", "100")), [name]))
            if name not in model.optional:
                cases.append(Case(mname, f"{name} missing", with_(None), [name]))
    # hamaker: the cut-off must lie beyond the minimum separation
    ham = MODELS["hamaker"]
    props = {n: (s, v) for n, (s, v, _) in ham.props.items()}
    props["vdwCutoffSeparation"] = ("scalar", "1e-10")
    cases.append(
        Case(
            "hamaker",
            "vdwCutoffSeparation < vdwMinSeparation",
            _model_deck(ham, props),
            ["vdwCutoffSeparation"],
        )
    )
    return cases


def keyword_cases() -> list[Case]:
    wet = MODELS["richefeu"]
    good = {n: (s, v) for n, (s, v, _) in wet.props.items()}
    cases = [
        Case(
            "pair_style",
            line,
            _model_deck(wet, good, pair=f"pair_style gran model hertz tangential history {line}"),
            words,
        )
        for line, words in PAIR_KEYWORD_CASES
    ]
    for line, words in FIX_CASES:
        cases.append(Case(line.split()[3], line, _model_deck(wet, good, after=line), words))
    return cases


def bond_cases() -> list[Case]:
    wet = MODELS["richefeu"]
    dry_pair = "pair_style gran model hertz tangential history"

    def deck(props: dict[str, tuple[str, str]], fix: str = BOND_FIX) -> str:
        lines = [f"fix b{k} all property/global {n} {s} {v}" for k, (n, (s, v)) in enumerate(props.items())]
        return HEAD + "\n".join(lines) + "\n" + dry_pair + "\n" + TAIL.format(after=fix)

    good = {n: ("vector", v) for n, (v, _) in BOND_PROPS.items()}
    cases = []
    for name, (value, rule) in BOND_PROPS.items():
        bad = [("-1", False), ("nan", True), ("inf", True), ("abc", True), ("1e999", False)]
        if rule == "gt0":
            bad.append(("0", False))
        if rule == "poisson":
            bad += [("0.5", False), ("-1", False)]
        for v, stock in bad:
            cases.append(
                Case(
                    "bond/bpm",
                    f"{name}={v}",
                    deck({**good, name: ("vector", v)}),
                    [name],
                    stock,
                    {"bonds.txt": BOND_ROWS},
                )
            )
        cases.append(
            Case(
                "bond/bpm",
                f"{name} as scalar",
                deck({**good, name: ("scalar", value)}),
                [name],
                False,
                {"bonds.txt": BOND_ROWS},
            )
        )
        missing = dict(good)
        missing.pop(name)
        cases.append(
            Case("bond/bpm", f"{name} missing", deck(missing), [name], False, {"bonds.txt": BOND_ROWS})
        )
    cases.append(
        Case(
            "bond/bpm",
            "two materials, one strength",
            deck({**good, "bondShearStrength": ("vector", "1e6 2e6")}),
            ["bondShearStrength"],
            False,
            {"bonds.txt": BOND_ROWS},
        )
    )
    for v, stock in (("-0.1", False), ("nan", True), ("inf", True), ("1e999", False)):
        cases.append(
            Case(
                "bond/bpm",
                f"bondDamping={v}",
                deck({**good, "bondDamping": ("scalar", v)}),
                ["bondDamping"],
                stock,
                {"bonds.txt": BOND_ROWS},
            )
        )
    cases.append(
        Case(
            "bond/bpm",
            "bondDamping as vector",
            deck({**good, "bondDamping": ("vector", "0.1")}),
            ["bondDamping"],
            False,
            {"bonds.txt": BOND_ROWS},
        )
    )
    for fix, words in (
        (f"{BOND_FIX} every 0", ["every"]),
        (f"{BOND_FIX} every 1.5", ["every"]),
        (f"{BOND_FIX} every -3", ["every"]),
        (f"{BOND_FIX} every", ["every"]),
        (f"{BOND_FIX} file other.txt", ["file"]),
        (f"{BOND_FIX} strength 3", ["strength"]),
        ("fix bonds all bond/bpm", ["file"]),
        ("fix bonds all bond/bpm file missing.txt", ["missing.txt"]),
    ):
        cases.append(Case("bond/bpm", fix, deck(good, fix), words, False, {"bonds.txt": BOND_ROWS}))
    for rows, what in (
        ("x 2 2.5e-4 1\n", "id 'x'"),
        ("1 2 2.5e-4 1 1.1e-3 7\n", "sixth column"),
        ("1 2 2.5e-4 1 nan\n", "L0 nan"),
        ("1 2 2.5e-4 1 abc\n", "L0 abc"),
        ("1 2 2.5e-4 1 -1e-3\n", "L0 < 0"),
        ("1 2 -2.5e-4 1\n", "r_b < 0"),
        ("1 2 2.5e-4 3\n", "material 3 of 1"),
        ("1 1 2.5e-4 1\n", "bond to itself"),
        ("1 9 2.5e-4 1\n", "atom 9"),
        ("1 2\n", "short row"),
    ):
        cases.append(Case("bond file", what, deck(good), ["bonds.txt"], False, {"bonds.txt": rows}))
    del wet
    return cases


def bound_cases() -> list[Case]:
    """Absurd but finite values: bounds that physics gives, named before the first step (the
    cases issue 30 found accepted, with atoms lost later)."""
    cases = []

    def model_with(mname: str, **changes: str) -> str:
        model = MODELS[mname]
        props = {n: (st, v) for n, (st, v, _) in model.props.items()}
        for name, value in changes.items():
            props[name] = (props[name][0], value)
        return _model_deck(model, props)

    for mname, name, value in (
        ("richefeu", "surfaceTension", "1e300"),
        ("richefeu", "surfaceTension", "1e4"),
        ("richefeu", "bridgeVolume", "1e-6"),
        ("richefeu", "lubricationRoughness", "6e-4"),
        ("constant", "surfaceTension", "1e300"),
        ("constant", "bridgeRuptureDistance", "0.01"),
        ("hamaker", "hamakerConstant", "1e-5"),
        ("hamaker", "vdwCutoffSeparation", "0.01"),
    ):
        cases.append(
            Case("physics bounds", f"{mname} {name}={value}", model_with(mname, **{name: value}), [name])
        )
    cases.append(
        Case(
            "physics bounds",
            "hamaker vdwMinSeparation=6e-4",
            model_with("hamaker", vdwMinSeparation="6e-4", vdwCutoffSeparation="1e-3"),
            ["vdwMinSeparation"],
        )
    )
    dry = "pair_style gran model hertz tangential history"
    good = {n: ("vector", v) for n, (v, _) in BOND_PROPS.items()}
    lines = "\n".join(
        f"fix b{k} all property/global {n} {st} {v}" for k, (n, (st, v)) in enumerate(good.items())
    )
    bond_deck = HEAD + lines + "\n" + dry + "\n" + TAIL.format(after=BOND_FIX)
    cases.append(
        Case(
            "physics bounds",
            "bondYoungsModulus=1e30",
            bond_deck.replace("bondYoungsModulus vector 1e7", "bondYoungsModulus vector 1e30"),
            ["bondYoungsModulus"],
            False,
            {"bonds.txt": BOND_ROWS},
        )
    )
    for rows, what in (("1 2 2.5e-4 1 1e30\n", "L0 = 1e30"), ("1 2 1e-3 1\n", "r_b = 1e-3")):
        cases.append(
            Case(
                "physics bounds",
                what,
                bond_deck,
                ["bonds.txt", what.split(" =")[0]],
                False,
                {"bonds.txt": rows},
            )
        )
    # the advisor in error mode stops a deck whose dt is 10x the bond limit (it let it through
    # when the smallest row was a resolution row)
    adv = bond_deck.replace("timestep 1e-8", "timestep 4e-4").replace(
        BOND_FIX, BOND_FIX + "\nfix dt all check/timestep/agglo"
    )
    cases.append(
        Case(
            "physics bounds",
            "advisor: dt 10x the bond limit",
            adv,
            ["check/timestep/agglo", "bonds"],
            False,
            {"bonds.txt": BOND_ROWS},
        )
    )
    # explicit lubrication far beyond its step (a test of the scheme may want that: a warning)
    wet = MODELS["richefeu"]
    props = {n: (st, v) for n, (st, v, _) in wet.props.items()}
    props["fluidViscosity"] = ("scalar", "1e3")
    deck = (
        _model_deck(
            wet,
            props,
            pair=wet.pair.replace("lubrication stable", "lubrication explicit"),
            after="thermo_modify lost error\nvelocity all set 0 0 0\nset atom 1 vx 0.5",
        )
        .replace("timestep 1e-8", "timestep 1e-7")
        .replace("run 1", "run 2000")
    )
    cases.append(
        Case(
            "physics bounds",
            "explicit lubrication, eta 1e3 Pa s at dt 1e-7 s",
            deck,
            ["lubrication explicit", "fluidViscosity"],
            warning=True,
        )
    )
    return cases


def deck_cases() -> list[Case]:
    return property_cases() + keyword_cases() + bond_cases() + bound_cases()


CRASH_MARKS = (
    "std::",
    "terminate called",
    "Segmentation",
    "signal",
    "Aborted",
    "core dumped",
    "basic_string",
)


def classify_deck(case: Case, workdir: Path) -> str:
    workdir.mkdir(parents=True, exist_ok=True)
    for fname, text in case.files.items():
        (workdir / fname).write_text(text)
    (workdir / "in.case").write_text(case.deck)
    try:
        proc = subprocess.run(
            [str(launcher()), "-in", "in.case", "-echo", "none", "-log", "none"],
            cwd=workdir,
            capture_output=True,
            encoding="utf-8",
            errors="replace",
            timeout=30,
        )
    except subprocess.TimeoutExpired:
        return "hung"
    out = proc.stdout + proc.stderr
    errors = [ln for ln in out.splitlines() if "ERROR" in ln]
    if case.warning:  # named by a warning before the run's first thermo line
        head = out.split("\nStep ")[0]
        warned = [ln for ln in head.splitlines() if "WARNING" in ln and all(w in ln for w in case.words)]
        return "warned" if warned else "unnamed"
    if proc.returncode < 0 or (any(m in out for m in CRASH_MARKS) and not errors):
        return "crash"
    if proc.returncode == 0 and not errors:
        return "silent"
    started = "\nStep " in out or out.startswith("Step ")
    if started and errors and out.index(errors[0]) > out.index("Step "):
        return "late"
    message = errors[0] if errors else ""
    if "\ufffd" in message:  # bytes that are no text: a message from uninitialised memory
        return "garbled"
    if all(w in message for w in case.words):
        return "named"
    if case.stock_ok and "fix_property_global.cpp" in message:
        return "stock"
    return "unnamed"


# ---- the CLI: every parameter of `agglo run` and `agglo make` from the schema


def cli_cases() -> list[tuple[str, list[str], str]]:
    """(group, argv, parameter name) for bad values of every schema parameter."""
    schema = yaml.safe_load((ROOT / "workflows" / "config" / "schema.yaml").read_text())
    from agglo.scenes.registry import MAKERS, SCENES
    from agglo.workflow import scene_schema_of

    sections = {
        "run": [(scene, "fixed") for scene in schema["properties"]["scenes"]["properties"]],
        "make": [(kind, sc.name, sc.input.section) for kind, sc in MAKERS.items() if sc.input],
    }
    out = []

    def bad_values(p: dict) -> list[str]:
        kind = p.get("type")
        if "enum" in p:
            return ["bogus"]
        if kind == "integer":
            vals = ["1.5", "abc"]
            if "minimum" in p:
                vals.append(str(int(p["minimum"]) - 1))
            return vals
        if kind == "number":
            vals = ["nan", "inf", "abc"]
            if "exclusiveMinimum" in p:
                vals.append(repr(float(p["exclusiveMinimum"])))
            if "minimum" in p:
                vals.append(repr(float(p["minimum"]) - 1.0))
            if "maximum" in p:
                vals.append(repr(float(p["maximum"]) + 1.0))
            if "exclusiveMaximum" in p:
                vals.append(repr(float(p["exclusiveMaximum"])))
            return vals
        return []

    for scene, section in sections["run"]:
        sch = scene_schema_of(schema, scene)
        for name, p in sch["properties"].get(section, {}).get("properties", {}).items():
            for v in bad_values(p):
                out.append((f"run {scene}", ["run", scene, "OUT", f"--{name}", v], name))
        # the input the run makes (--agglomerate-n, --bed-sigma_p ...)
        inp = SCENES[scene].input.section if SCENES[scene].input else None
        for name, p in (sch["properties"].get(inp, {}).get("properties", {}) if inp else {}).items():
            if p.get("type") == "array":
                continue
            for v in bad_values(p):
                out.append((f"run {scene} (input)", ["run", scene, "OUT", f"--{inp}-{name}", v], name))
    for kind, scene, section in sections["make"]:
        sch = scene_schema_of(schema, scene)
        for name, p in sch["properties"].get(section, {}).get("properties", {}).items():
            for v in bad_values(p):
                out.append((f"make {kind}", ["make", kind, "OUT", f"--{name}", v], name))
    return out


CLI_WORKER = r"""
import contextlib, io, json, subprocess, sys, traceback
class Reached(BaseException):
    pass
def _refuse(*a, **k):
    raise Reached()
subprocess.Popen.__init__ = _refuse
from agglo.cli import main
out = []
for argv in json.load(sys.stdin):
    err = io.StringIO()
    kind, rc = "", None
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            rc = main(argv)
        except SystemExit as exc:
            rc = exc.code
        except Reached:
            kind = "silent"
        except BaseException:
            kind = "traceback"
            traceback.print_exc()
    out.append([kind, rc, err.getvalue()])
print(json.dumps(out))
"""


def classify_cli_all(cases: list[tuple[str, list[str], str]], workdir: Path) -> list[str]:
    """Every CLI case in one Python process (the engines replaced by a guard that records a
    case the validation let through); returns the class of each."""
    import json
    import sys

    workdir.mkdir(parents=True, exist_ok=True)
    argvs = [
        [str(workdir / f"out{k}") if a == "OUT" else a for a in argv] for k, (_, argv, _) in enumerate(cases)
    ]

    def worker(chunk: list[list[str]]) -> list:
        proc = subprocess.run(
            [sys.executable, "-c", CLI_WORKER],
            input=json.dumps(chunk),
            cwd=workdir,
            capture_output=True,
            text=True,
            timeout=600,
        )
        assert proc.returncode == 0, proc.stderr[-3000:]
        return json.loads(proc.stdout.strip().splitlines()[-1])

    half = (len(argvs) + 1) // 2  # two processes: the 2-core machine
    with ThreadPoolExecutor(max_workers=2) as pool:
        parts = list(pool.map(worker, [argvs[:half], argvs[half:]]))
    results = parts[0] + parts[1]
    classes = []
    for (_, _, name), (kind, rc, err) in zip(cases, results):
        if kind:
            classes.append(kind)
        elif "Traceback" in err:
            classes.append("traceback")
        elif rc in (0, None):
            classes.append("silent")
        else:
            first = err.strip().splitlines()[0] if err.strip() else ""
            classes.append("named" if rc == 2 and name in first else "unnamed")
    return classes


def sweep_cases() -> list[tuple[str, dict, str]]:
    """(what, config, words) for bad sweep axes of every scene: the values the sweep
    validation must refuse before any job (as the Snakefile runs it)."""
    schema = yaml.safe_load((ROOT / "workflows" / "config" / "schema.yaml").read_text())
    default = yaml.safe_load((ROOT / "workflows" / "config" / "default.yaml").read_text())
    cases = []
    for scene, cfg in default["scenes"].items():
        for axis in cfg.get("sweep", {}):
            for bad, why in (
                ([float("nan")], "nan"),
                ([float("inf")], "inf"),
                ({"lin": [0.01, 1.0, 2.5]}, "n = 2.5"),
                ({"log": [-1.0, 1.0, 3]}, "log lo < 0"),
                ({"lin": [0.0, 1.0, 0]}, "n = 0"),
                ("abc", "a string"),
            ):
                config = {"scenes": {scene: {**cfg, "sweep": {**cfg["sweep"], axis: bad}}}}
                cases.append((f"{scene}.{axis} = {why}", config, axis))
        config = {"scenes": {scene: {**cfg, "sweep": {**cfg["sweep"], "bogus": [1.0]}}}}
        cases.append((f"{scene}.bogus", config, "bogus"))
    del schema
    return cases


def classify_sweep(config: dict, words: str) -> str:
    """The sweep validation of the Snakefile (schema, then every axis value against the
    parameter's schema): named if it raises with the axis in the message."""
    import jsonschema
    from agglo.workflow import validate_sweep_axes

    schema = yaml.safe_load((ROOT / "workflows" / "config" / "schema.yaml").read_text())
    try:
        validate_sweep_axes(config, schema)
    except ValueError as exc:
        return "named" if words in str(exc) else "unnamed"
    except Exception:  # noqa: BLE001
        return "traceback"
    try:  # what the Snakefile's schema validation says first
        jsonschema.validate(config, schema)
    except jsonschema.ValidationError as exc:
        return "named" if words in str(exc.path) + exc.message else "unnamed"
    return "silent"


def test_bad_input_fuzz(tmp_path: Path, agglo_launcher: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """At least 300 generated bad inputs: 0 crash, 0 silent, 0 unnamed, 0 late, 0 traceback."""
    decks = deck_cases()
    cli = cli_cases()
    with ThreadPoolExecutor(max_workers=2) as pool:
        deck_classes = list(
            pool.map(lambda kc: classify_deck(kc[1], tmp_path / f"d{kc[0]}"), enumerate(decks))
        )
    cli_classes = classify_cli_all(cli, tmp_path / "cli")
    sweeps = sweep_cases()
    rows = [(c.group, f"{c.group}: {c.name}", k) for c, k in zip(decks, deck_classes)]
    rows += [(g, " ".join(a), k) for (g, a, _), k in zip(cli, cli_classes)]
    rows += [("sweep config", what, classify_sweep(cfg, words)) for what, cfg, words in sweeps]
    totals = Counter(k for _, _, k in rows)
    groups = Counter((g, k) for g, _, k in rows)
    bad = [(what, k) for _, what, k in rows if k not in ("named", "stock", "warned")]
    with capsys.disabled():
        print(
            f"\nbad-input fuzz: {len(rows)} cases: "
            + ", ".join(f"{k} {n}" for k, n in sorted(totals.items()))
        )
        for (g, k), n in sorted(groups.items()):
            print(f"  {g:32s} {k:9s} {n}")
        for what, k in bad:
            print(f"  FAILED ({k}): {what}")
    assert len(rows) >= 300
    assert not bad, bad
