"""Generator and impact deck (seed 003)."""

from __future__ import annotations

import itertools

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from agglo.generators import packing as gen
from agglo.observables import impact as obs
from agglo.liggghts import run_deck
from agglo.scenes.impact import deck_variables, generate_agglomerate

D_MIN = 6.0e-4


def test_size_classes_have_equal_volumes() -> None:
    table = gen.size_classes(D_MIN, 400)
    vols = gen.class_volumes(table)
    assert len(vols) == 3
    assert (vols.max() - vols.min()) / vols.mean() < 0.05
    assert table["d"].min() >= D_MIN and table["d"].max() <= 2 * D_MIN
    with pytest.raises(ValueError, match="d_min"):
        gen.size_classes(-1.0, 400)


def test_probe_holds_exactly_n_and_everything_is_inside() -> None:
    table = gen.size_classes(D_MIN, 300)
    pos, box = gen.loose_packing(table["d"].to_numpy(), 0.25, seed=3)
    table[["x", "y", "z"]] = pos
    agg = gen.probe(table, box, 57)
    assert len(agg.particles) == 57
    reach = np.sqrt((agg.particles[["x", "y", "z"]] ** 2).sum(axis=1)) + 0.5 * agg.particles["d"]
    assert reach.max() == pytest.approx(agg.probe_radius)
    # no overlap in a random sequential packing
    assert agg.max_overlap() == 0.0


def test_loose_packing_has_no_periodic_overlap_and_its_solid_fraction() -> None:
    """Random sequential placement in cells (m >= 3 cells a side): no two spheres overlap
    across the periodic boundaries, checked over all pairs and the 26 images, and the cube
    holds the requested solid fraction exactly."""
    table = gen.size_classes(D_MIN, 1200)
    d = table["d"].to_numpy()
    pos, box = gen.loose_packing(d, 0.3, seed=5)
    assert box // d.max() >= 3  # the cell path
    assert np.sum(np.pi / 6 * d**3) / box**3 == pytest.approx(0.3, rel=1e-12)
    assert pos.min() >= 0 and pos.max() <= box
    closest = np.inf
    for shift in itertools.product((-box, 0.0, box), repeat=3):
        delta = pos[:, None, :] - (pos[None, :, :] + np.array(shift))
        gap = np.sqrt((delta**2).sum(axis=2)) - 0.5 * (d[:, None] + d[None, :])
        if shift == (0.0, 0.0, 0.0):
            np.fill_diagonal(gap, np.inf)
        closest = min(closest, float(gap.min()))
    assert 0.0 <= closest < 0.05 * D_MIN  # touching neighbours exist, none overlaps


@pytest.fixture(scope="module")
def agglomerate(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    folder = tmp_path_factory.mktemp("agg")
    info = generate_agglomerate(
        {"n": 80, "d_min": D_MIN, "compaction_steps": 4000, "compaction_relax_steps": 2000},
        folder / "agg.data",
        folder / "agg.json",
    )
    return folder, info


def test_slab_placement_in_cells_is_the_all_pairs_placement() -> None:
    """The erosion bed's loose slab (periodic in x and y, walls in z), unequal diameters: the
    cell search accepts exactly the trials that a test against every placed sphere with the
    minimum image in x and y accepts (the same draws, written out here), so the positions are
    the same to the bit; none overlaps across the periodic sides, none crosses a wall."""
    from agglo.scenes.erosion import _slab_packing

    rng = np.random.default_rng(11)
    d = rng.uniform(0.8e-3, 1.3e-3, 400)
    lx, zlo, zhi = 8.0e-3, 0.0, 12.0e-3
    pos = _slab_packing(d, lx, zlo, zhi, seed=4)
    draws = np.random.default_rng(4)
    ref = np.full((len(d), 3), np.nan)
    for idx in np.argsort(-d):
        r = 0.5 * d[idx]
        while True:
            trial = np.array([draws.uniform(0, lx), draws.uniform(0, lx), draws.uniform(zlo + r, zhi - r)])
            placed = ~np.isnan(ref[:, 0])
            delta = ref[placed] - trial
            delta[:, :2] -= lx * np.rint(delta[:, :2] / lx)
            if not np.any(np.sqrt((delta**2).sum(axis=1)) < 0.5 * (d[placed] + d[idx])):
                ref[idx] = trial
                break
    assert np.array_equal(pos, ref)
    assert np.all(pos[:, 2] - 0.5 * d >= zlo) and np.all(pos[:, 2] + 0.5 * d <= zhi)
    delta = pos[:, None, :] - pos[None, :, :]
    delta[..., :2] -= lx * np.rint(delta[..., :2] / lx)
    gap = np.sqrt((delta**2).sum(axis=2)) - 0.5 * (d[:, None] + d[None, :])
    np.fill_diagonal(gap, np.inf)
    assert gap.min() >= 0.0


def test_generator_returns_exactly_n_dense_and_without_large_overlaps(agglomerate: tuple[Path, dict]) -> None:
    folder, info = agglomerate
    assert info["n"] == 80
    assert json.loads((folder / "agg.json").read_text())["n"] == 80
    lines = (folder / "agg.data").read_text().splitlines()
    assert "80 atoms" in lines
    # compacted to phi = 0.62 with soft frictionless spheres: overlaps stay below 1 % of d_min
    assert info["max_overlap_over_dmin"] < 0.01
    assert info["coordination"] > 3.0
    assert 0.45 < info["packing_fraction"] < 0.70
    assert info["count_class0"] + info["count_class1"] + info["count_class2"] == 80
    assert sum(info["size_histogram_counts"]) == 80 and len(info["size_histogram_edges_over_dmin"]) == 11
    atoms = [l.split() for l in lines[lines.index("Atoms") + 2 :] if l.strip()]
    z_low = min(float(a[6]) - 0.5 * float(a[2]) for a in atoms)
    assert z_low == pytest.approx(0.5 * info["radius"], rel=1e-12)


def _impact_params(**overrides: float) -> dict[str, float]:
    params = {
        "gamma": 4.0,
        "eta": 0.1,
        "v0": 1.5,
        "drupt_over_dmin": 0.1,
        "delta0_over_dmin": 5e-4,
        "kn": 1e6,
        "kt": 8e5,
        "gn": 0.5,
        "gt": 0.5,
        "mu": 0.5,
        "g": 9.81,
        "dt": 2e-7,
        "relax_steps": 3000,
        "impact_time": 1.5e-3,
        "every": 5,
        "pair_every": 1000,
    }
    params.update(overrides)
    return params


DECK = Path(__file__).resolve().parents[1] / "workflows" / "decks" / "impact.in"


def test_momentum_changes_only_by_gravity_before_contact(
    agglomerate: tuple[Path, dict], tmp_path: Path, agglo_launcher: Path
) -> None:
    folder, info = agglomerate
    params = _impact_params()
    variables = deck_variables(params, info, str(folder / "agg.data"))
    run_deck(DECK, tmp_path, variables, timeout=300)
    series = obs.read_timeseries(tmp_path / "timeseries.txt")
    g, v0, h = params["g"], params["v0"], variables["hdrop"]
    t0 = series["t"].iloc[0]  # the first sample follows the release by `every` steps
    # the lowest point starts at h (it also moves inside the agglomerate: 1e-5)
    assert series["z_low"].iloc[0] == pytest.approx(h - v0 * t0 - 0.5 * g * t0**2, rel=1e-5)
    expected = -v0 - g * series["t"]
    free = series["t"] < 0.8 * (math.sqrt(v0**2 + 2 * g * h) - v0) / g
    assert free.sum() > 10
    # internal forces cancel: the centre of mass falls freely, to round-off
    assert np.allclose(series.loc[free, "vz_cm"], expected[free], rtol=1e-10, atol=0)
    assert series["bonds"].iloc[0] > 2 * info["n"], "the wet agglomerate is held by its bridges"
    # after contact the plane decelerates the agglomerate
    assert series["vz_cm"].iloc[-1] > expected.iloc[-1] + 0.5


def test_impact_velocity_is_the_free_fall_velocity(
    agglomerate: tuple[Path, dict], tmp_path: Path, agglo_launcher: Path
) -> None:
    """A rigid (dry, non-touching) agglomerate hits the plane at sqrt(v0^2 + 2 g h).

    A wet agglomerate is not rigid: its lowest particle moves by ~1e-6 m
    relative to the centre of mass during the fall (see docs/scenes/impact.md).
    """
    folder, info = agglomerate
    lines = (folder / "agg.data").read_text().splitlines()
    start = lines.index("Atoms") + 2
    atoms = np.array([l.split() for l in lines[start:] if l.strip()], dtype=float)
    centre = atoms[:, 4:7].mean(axis=0)
    atoms[:, 4:7] = centre + 1.05 * (atoms[:, 4:7] - centre)  # nobody touches
    body = [
        f"{int(a[0])} {int(a[1])} {a[2]:.17g} {a[3]:.17g} {a[4]:.17g} {a[5]:.17g} {a[6]:.17g}" for a in atoms
    ]
    (tmp_path / "rigid.data").write_text("\n".join(lines[:start] + body) + "\n")
    params = _impact_params(gamma=0.0, eta=0.0, v0=1.5)
    variables = deck_variables(params, info, str(tmp_path / "rigid.data"))
    run_deck(DECK, tmp_path / "run", variables, timeout=300)
    series = obs.read_timeseries(tmp_path / "run" / "timeseries.txt")
    v_i, t_i = obs.impact_velocity(series, params["g"])
    h = variables["hdrop"]
    assert v_i == pytest.approx(math.sqrt(params["v0"] ** 2 + 2 * params["g"] * h), rel=1e-6)
    assert t_i == pytest.approx((v_i - params["v0"]) / params["g"], rel=1e-6)


def test_erosion_bed_is_pressure_controlled(tmp_path: Path, agglo_launcher: Path) -> None:
    """Seed 001 bed: exactly n_wet particles per agglomerate; the bottom wall carries sigma_p,
    and so does the bed's contact stress from the integrated forces."""
    from agglo.scenes.erosion import build_bed, run_point

    info = build_bed(
        {
            "d_min": 8e-4,
            "cell_over_dmin": 9.0,
            "height_over_dmin": 20.0,
            "n_wet": 25,
            "prepare_steps": 15000,
            "sigma_p": 100.0,
        },
        tmp_path / "bed.data",
        tmp_path / "bed.json",
    )
    assert info["n_wet"] == {"A": 25, "B": 25}
    # the preparation's thermo output carries the top plate's height (compaction_drift)
    assert math.isfinite(info["compaction_drift"])
    out = {k: str(tmp_path / "run" / f"{k}.csv") for k in ("summary", "series", "erosion")}
    out["params"] = str(tmp_path / "run" / "params.json")
    summary = run_point(
        {"shear_velocity": 0.05},
        {
            "gamma": 0.072,
            "eta": 0.001,
            "drupt_over_dmin": 0.125,
            "shear_time": 0.1,
            "kn": 1e3,
            "gn": 0.05,
            "dt": 2.5e-6,
            "relax_steps": 4000,
            "every": 200,
            "snap_every": 4000,
        },
        {"timeout_s": 300, "vtk_every": 20000},
        tmp_path / "bed.data",
        tmp_path / "bed.json",
        out,
    )
    row = summary.iloc[0]
    assert row["sigma_zz"] == pytest.approx(100.0, rel=0.1)
    # the bed's contact stress from the integrated forces carries sigma_p too, and the wall's
    # shear stress: measured 107-108 Pa and within 4 % of the wall's sigma_xz for shear
    # velocities 1e-6 and 2e-6 apart (at the old 5e-6 s step, above the tangential contact
    # limit, sigma_zz_bed had moved between 1.1 and 2 sigma_p: docs/scenes/erosion.md)
    assert row["sigma_zz_bed"] == pytest.approx(100.0, rel=0.15)
    assert row["sigma_xz_bed"] == pytest.approx(row["sigma_xz"], rel=0.25)
    # the dry bed's contacts (compute contact/forces): repulsive, of the order of sigma_p d^2,
    # their mean tangential force below mu = 0.3 times the mean normal force (measured 0.22;
    # it was 0.6 above the tangential limit)
    assert row["n_contacts_dry"] > 100
    assert 0 < row["ft_dry"] < 0.3 * row["fn_dry"]
    assert 0.1 < row["fn_dry_star"] < 10
    from agglo.pictures import is_blank

    assert not is_blank(tmp_path / "run" / "particles.png")
    assert "POINT_DATA" in (tmp_path / "run" / "particles_end.vtk").read_text()
    # LIGGGHTS' own VTK dumps (engine.vtk_every) next to the run's tables
    dumps = sorted((tmp_path / "run" / "vtk").glob("particles_[0-9]*.vtk"))
    assert len(dumps) >= 2 and "POINTS" in dumps[-1].read_text()[:300]
    # a movie of them (agglo movie RUN), every particle of every frame drawn
    from agglo.pictures import movie, read_vtk
    from PIL import Image

    gif = movie(tmp_path / "run", color="type")
    assert Image.open(gif).n_frames == len(dumps)
    assert len(read_vtk(dumps[-1])) == info["n_bed"] + 2 * info["n_top"]  # bed and both walls
    assert 0 <= row["C_e_final_A"] <= 1 and 0 <= row["C_e_final_B"] <= 1
    assert row["gdot"] > 0 and row["I"] > 0


def test_impact_run_under_mpi_matches_serial(
    agglomerate: tuple[Path, dict], tmp_path: Path, mpi: None
) -> None:
    """engine.mpi_ranks = 2 runs the same point and gives the same observables.

    Round-off differences between the decompositions grow during the relaxation
    (the agglomerate's internal motion, ~1e-6 m before impact), so the impact
    speed agrees to 1e-4, not to round-off.
    """
    from agglo.scenes.impact import run_point

    folder, _ = agglomerate
    fixed = {
        "gamma": 4.0,
        "eta": 0.1,
        "v0": 2.0,
        "drupt_over_dmin": 0.1,
        "relax_steps": 500,
        "impact_time": 0.0012,
        "every": 10,
        "pair_every": 100,
    }
    rows = {}
    for n in (1, 2):
        out = {k: str(tmp_path / f"np{n}" / f"{k}.csv") for k in ("summary", "series", "stress")}
        out["params"] = str(tmp_path / f"np{n}" / "params.json")
        rows[n] = run_point(
            {"gamma": 4.0},
            fixed,
            {"mpi_ranks": n, "timeout_s": 300},
            folder / "agg.data",
            folder / "agg.json",
            out,
        ).iloc[0]
    assert rows[2]["v_i"] == pytest.approx(rows[1]["v_i"], rel=1e-4)
    assert rows[2]["D0"] == pytest.approx(rows[1]["D0"], rel=1e-3)
    # 1.2 ms after the release the agglomerate has just touched the plane: one piece
    assert rows[1]["deposit_fraction"] == rows[2]["deposit_fraction"] == 1.0
    # the bond network at release is the same (the stress peaks of an
    # 80-particle agglomerate are too chaotic to compare across decompositions)
    release = {n: pd.read_csv(tmp_path / f"np{n}" / "stress.csv").iloc[0] for n in (1, 2)}
    assert release[1]["n_pairs"] == release[2]["n_pairs"]


def _free_flight(folder: Path, tmp_path: Path, rest: dict) -> tuple[list[str], pd.DataFrame]:
    """The impact deck's free flight with at-rest checks (g = 0, 0.2 m/s, 5 mm above the plane,
    relaxed for 1 ms, checks every 500 steps, a window of 3, at most 4000 steps; ``rest`` sets
    the criterion): the words of rest.txt and the time series."""
    variables = {
        "data": str(folder / "agg.data"),
        "nrelax": 20000,  # 1 ms (the scene default): relaxed, free flight keeps its energy
        "nimpact": 4000,
        "restchunk": 500,
        "restwindow": 3,
        "v0": 0.2,
        "g": 0.0,
        "hdrop": 5e-3,
        "every": 100,
        "dt": 5e-8,
        "restplane": 0,  # the detector's tolerances alone (in flight it never touches the plane)
        **rest,
    }
    run_deck(DECK, tmp_path, variables, timeout=120)
    words = (tmp_path / "rest.txt").read_text().split()
    return words, pd.read_csv(tmp_path / "timeseries.txt", sep=r"\s+")


@pytest.mark.parametrize(
    "ketol, ztol, stops",
    [(10.0, 1.0, True), (1e-4, 1e-3, False)],
)
def test_at_rest_detector_of_the_impact_deck(
    tmp_path: Path,
    agglo_launcher: Path,
    agglomerate: tuple[Path, dict],
    ketol: float,
    ztol: float,
    stops: bool,
) -> None:
    """An agglomerate in free flight (g = 0, 0.2 m/s, 5 mm above the plane: constant kinetic
    energy) with checks every 500 steps and a window of 3: with tolerances that free flight
    meets (KE < 10 KE0, top moving by less than its height per check) the run stops at the
    first check after three in a row without a lost bridge (found here from the time series)
    and reports rest; with the default tolerances it is not at rest and runs to its maximum
    (4000 steps)."""
    words, series = _free_flight(agglomerate[0], tmp_path, {"ketol": ketol, "ztol": ztol})
    rest, step = int(words[1]), int(words[3])
    assert series["t"].iloc[-1] == pytest.approx(step * 5e-8)
    if stops:
        # a lost bridge (if any is lost in flight) restarts the window: the first check
        # whose three predecessors saw the same count
        lost = series.set_index((series["t"] / 5e-8).round().astype(int))["lost"]
        from agglo.io import read_dump

        at_release = float(read_dump(tmp_path / "release.dump")["c_br[2]"].sum())
        checks = [at_release] + [lost.loc[500 * i] for i in range(1, step // 500 + 1)]
        first = next(i for i in range(3, len(checks)) if len(set(checks[i - 3 : i + 1])) == 1)
        assert (rest, step) == (1, 500 * first)
        assert step < 4000
    else:
        assert (rest, step) == (0, 4000)
        assert float(words[5]) == pytest.approx(1.0, rel=0.05)  # free flight keeps its energy


@pytest.mark.parametrize("vntol, stops", [(1e-2, True), (1e-12, False)])
def test_shape_at_rest_detector_of_the_impact_deck(
    tmp_path: Path,
    agglo_launcher: Path,
    agglomerate: tuple[Path, dict],
    vntol: float,
    stops: bool,
) -> None:
    """At rest in shape (restshape 1): the free flight of the energy test above, whose kinetic
    energy never falls (the energy criterion never stops it), is at rest in shape once the
    interacting pairs' mean relative normal speed (the time series' vn_all, averaged over each
    chunk's samples) has been below vntol x v0 at three checks in a row without a lost bridge: the run stops
    at the first such check; with vntol below the relaxed agglomerate's residual motion it
    runs to its maximum."""
    words, series = _free_flight(agglomerate[0], tmp_path, {"restshape": 1, "vntol": vntol})
    rest, step = int(words[1]), int(words[3])
    by_step = series.set_index((series["t"] / 5e-8).round().astype(int))
    from agglo.io import read_dump

    at_release = float(read_dump(tmp_path / "release.dump")["c_br[2]"].sum())
    lost = [at_release] + [by_step["lost"].loc[500 * i] for i in range(1, step // 500 + 1)]
    # the speed of a check: the mean of the chunk's five samples (every 100 steps)
    speed = [0.0] + [
        float(by_step["vn_all"].loc[[500 * (i - 1) + 100 * k for k in range(1, 6)]].mean())
        for i in range(1, step // 500 + 1)
    ]
    calm = [False] + [v <= vntol * 0.2 for v in speed[1:]]
    assert float(words[7]) == pytest.approx(speed[-1] / 0.2, rel=1e-6)
    assert float(words[5]) == pytest.approx(1.0, rel=0.05)  # free flight: the energy is kept
    assert (by_step["vn_all"] > 0).all()  # a relaxed agglomerate still moves inside
    if stops:
        first = next(
            i for i in range(3, len(lost)) if len(set(lost[i - 3 : i + 1])) == 1 and all(calm[i - 2 : i + 1])
        )
        assert (rest, step) == (1, 500 * first) and step < 4000
    else:
        assert (rest, step) == (0, 4000)


@pytest.mark.parametrize("restshape", [0, 1])
def test_a_drop_in_flight_is_never_at_rest(
    tmp_path: Path, agglo_launcher: Path, agglomerate: tuple[Path, dict], restshape: int
) -> None:
    """The free flight that stops above with tolerances it meets runs to its maximum when a
    check counts only on the plane (restplane 1, the default): a slow drop (v0 = 0.25 m/s on
    400 spheres falls 6.7 ms, longer than five 1 ms checks) was declared at rest in flight."""
    tol = {"restshape": 1, "vntol": 1e-2} if restshape else {"ketol": 10.0, "ztol": 1.0}
    words, series = _free_flight(agglomerate[0], tmp_path, {**tol, "restplane": 1})
    assert (int(words[1]), int(words[3])) == (0, 4000)
    assert float(series["z_low"].min()) > 0  # it never reached the plane


@pytest.mark.parametrize(
    "extra, message",
    [
        ({"rest_criterion": "calm"}, "rest_criterion = 'calm' is not allowed"),
        (
            {"rest_criterion": "shape", "rest_check_steps": 1000, "every": 300},
            "rest_check_steps = 1000 is not a multiple of every = 300",
        ),
        ({"lubrication": "implicit"}, "lubrication = 'implicit' is not allowed"),
        ({"skin_over_dmin": 0.0}, "skin_over_dmin = 0.0 is not allowed"),
    ],
)
def test_rest_settings_that_the_deck_cannot_run_are_refused(
    agglomerate: tuple[Path, dict], extra: dict, message: str
) -> None:
    """An unknown at-rest criterion, a shape test whose checks fall between the time series'
    samples (the force passes it reads), an unknown lubrication scheme and a skin that is not
    positive stop with the parameter named; the scheme and the skin reach the deck."""
    folder, info = agglomerate
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        deck_variables({**_impact_params(), **extra}, info, str(folder / "agg.data"))
    # energy-based checks need no alignment with the samples
    ok = deck_variables({**_impact_params(), "rest_check_steps": 1000, "every": 300}, info, "x")
    assert ok["restshape"] == 0 and ok["restchunk"] == 1000
    assert ok["lubrication"] == "stable" and ok["skin"] == pytest.approx(0.2 * info["d_min"])
    other = deck_variables({**_impact_params(), "lubrication": "explicit", "skin_over_dmin": 0.4}, info, "x")
    assert other["lubrication"] == "explicit" and other["skin"] == pytest.approx(0.4 * info["d_min"])


def test_compaction_drift_reads_the_top_plate_over_the_last_half() -> None:
    """The shrinkage of the top plate's height between the first thermo line at half the
    preparation and the last one: z 1.3 -> 1.2 (half) -> 1.0 (end) gives 0.2; a plate at rest 0;
    an output without thermo lines NaN."""
    from agglo.scenes.erosion import compaction_drift

    lines = ["Step Atoms KinEng v_ztop", "0 900 0.0 1.3", "1000 900 1e-6 1.25", "2000 900 1e-7 1.2"]
    lines += ["3000 900 1e-8 1.1", "4000 900 1e-9 1.0", "Loop time of 1.0 on 1 procs for 4000 steps"]
    assert compaction_drift("\n".join(lines)) == pytest.approx(0.2)
    rest = ["Step Atoms KinEng v_ztop"] + [f"{k * 1000} 900 0.0 0.0125" for k in range(5)]
    assert compaction_drift("\n".join(rest)) == 0.0
    assert math.isnan(compaction_drift("no thermo here"))
