"""Seed 004 generator: force-biased packing, RNG/MST bonds with the binder threshold, Eq. 10.

Expected numbers come from independent estimates: a Monte-Carlo volume of
the union of the spheres, a numerical integral of the bond volume, the
binomial statistics of the radii.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from agglo.generators import bpm
from scipy.integrate import quad
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

R1, R2 = 0.5e-3, 0.25e-3


def union_density(p: bpm.Packing, samples: int = 200_000, seed: int = 9) -> tuple[float, float]:
    """Monte-Carlo fraction of the container covered by the union of the spheres (and its error)."""
    rng = np.random.default_rng(seed)
    c = p.container
    pts = c.random_points(samples, np.zeros(samples), rng)
    tree = cKDTree(p.x)
    dist, idx = tree.query(pts, k=8)
    inside = np.any(dist <= p.r[idx], axis=1)
    f = float(inside.mean())
    return f, math.sqrt(f * (1 - f) / samples)


@pytest.fixture(scope="module")
def sphere_packing() -> bpm.Packing:
    rng = np.random.default_rng(1)
    c = bpm.Container(3e-3)
    r = bpm.bidisperse_radii(c.volume, 0.58, R1, R2, 0.5, rng)
    return bpm.force_biased_packing(r, c, seed=1)


@pytest.fixture(scope="module")
def cylinder_packing() -> bpm.Packing:
    rng = np.random.default_rng(2)
    c = bpm.Container(3e-3, 6e-3)
    r = bpm.bidisperse_radii(c.volume, 0.58, R1, R2, 0.5, rng)
    return bpm.force_biased_packing(r, c, seed=2)


@pytest.mark.parametrize("which", ["sphere_packing", "cylinder_packing"])
def test_packing_density_within_one_percent_all_inside(which: str, request: pytest.FixtureRequest) -> None:
    p: bpm.Packing = request.getfixturevalue(which)
    assert p.max_overlap < 5e-3
    f, err = union_density(p)
    assert abs(f - p.eta_target) < 0.01 * p.eta_target + 3 * err
    c = p.container
    if c.height is None:
        assert np.all(np.linalg.norm(p.x, axis=1) + p.r <= c.radius * (1 + 1e-12))
    else:
        assert np.all(np.linalg.norm(p.x[:, :2], axis=1) + p.r <= c.radius * (1 + 1e-12))
        assert np.all(np.abs(p.x[:, 2]) + p.r <= 0.5 * c.height * (1 + 1e-12))


@pytest.mark.parametrize(
    "container, r1, r2, a",
    [
        (bpm.Container(3e-3, 6e-3), 0.25e-3, 0.25e-3, 1.0),  # the seed's cylinder, scaled
        (bpm.Container(3e-3), 0.3e-3, 0.15e-3, 0.5),  # bidisperse sphere, unequal radii
    ],
)
def test_cut_packing_reaches_the_seed_density(
    container: bpm.Container, r1: float, r2: float, a: float
) -> None:
    """0.63 (seed 004 §3), beyond a walled packing: count density and the bulk union density within 1 %."""
    p = bpm.cut_packing(container, 0.63, r1, r2, a, seed=1)
    assert p.max_overlap < 5e-3
    assert p.packing_density == pytest.approx(0.63, rel=0.01)
    # independent: Monte-Carlo coverage of the container shrunk by the largest diameter (no rough surface)
    shrink = 4 * max(r1, r2)
    inner = bpm.Container(
        container.radius - shrink, None if container.height is None else container.height - shrink
    )
    f, err = union_density(bpm.Packing(p.x, p.r, inner, 0, 0.0, 0.63))
    assert abs(f - 0.63) < 0.01 * 0.63 + 3 * err
    # bonds from it as from a walled packing: connected, binder within 1 %
    net = bpm.bond_network(p, 0.1, kb=0.5, seed=1)
    n = len(p.r)
    graph = coo_matrix((np.ones(len(net.pairs)), (net.pairs[:, 0], net.pairs[:, 1])), shape=(n, n))
    assert connected_components(graph, directed=False)[0] == 1
    assert net.volume.sum() / np.sum(4 / 3 * math.pi * p.r**3) == pytest.approx(0.1, rel=0.01)


@pytest.mark.parametrize("b", [0.05, 0.1])
def test_bonds_connected_binder_volume_and_radius(sphere_packing: bpm.Packing, b: float) -> None:
    net = bpm.bond_network(sphere_packing, b, kb=0.4, material_fraction=0.3, seed=4)
    n = len(sphere_packing.r)
    graph = coo_matrix((np.ones(len(net.pairs)), (net.pairs[:, 0], net.pairs[:, 1])), shape=(n, n))
    assert connected_components(graph, directed=False)[0] == 1
    vp = float(np.sum(4 / 3 * math.pi * sphere_packing.r**3))
    assert net.volume.sum() / vp == pytest.approx(b, rel=0.01)
    r = sphere_packing.r
    assert np.allclose(net.radius, 0.4 * np.minimum(r[net.pairs[:, 0]], r[net.pairs[:, 1]]))
    # every pair within the threshold is bonded (Eq. 1: d = 0)
    gaps = np.linalg.norm(sphere_packing.x[net.pairs[:, 1]] - sphere_packing.x[net.pairs[:, 0]], axis=1)
    assert np.allclose(gaps, net.length)
    tree = cKDTree(sphere_packing.x)
    close = tree.query_pairs(2 * R1 + net.threshold, output_type="ndarray")
    gap = (
        np.linalg.norm(sphere_packing.x[close[:, 1]] - sphere_packing.x[close[:, 0]], axis=1)
        - r[close[:, 0]]
        - r[close[:, 1]]
    )
    must = {tuple(pq) for pq in close[gap <= net.threshold]}
    have = {tuple(sorted(pq)) for pq in net.pairs}
    assert must <= have
    # materials at random by fraction
    assert abs(np.mean(net.material == 2) - 0.3) < 4 * math.sqrt(0.3 * 0.7 / len(net.material))


def test_threshold_zero_gives_contacts_plus_spanning_tree(sphere_packing: bpm.Packing) -> None:
    # the smallest binder fraction a threshold can reach is that of l = 0
    with pytest.raises(ValueError, match="binder_fraction = 1e-06 is not allowed"):
        bpm.bond_network(sphere_packing, 1e-6, kb=0.4)
    with pytest.raises(ValueError, match="binder_fraction = 5.0 is not allowed"):
        bpm.bond_network(sphere_packing, 5.0, kb=0.4)


def _outside_area(x: float, r1: float, r2: float, rb: float, dist: float) -> float:
    """Cross-section of the bond cylinder outside both spheres at distance x from sphere 1's centre."""
    inner = 0.0
    for centre, rk in ((0.0, r1), (dist, r2)):
        dx = abs(x - centre)
        if dx < rk:
            inner = max(inner, min(rb * rb, rk * rk - dx * dx))
    return math.pi * (rb * rb - inner)


@pytest.mark.parametrize(
    "r1, r2, rb, gap", [(R1, R1, 0.2e-3, 0.05e-3), (R1, R2, 0.1e-3, 0.0), (R1, R2, 0.08e-3, 0.12e-3)]
)
def test_bond_volume_against_numerical_integral(r1: float, r2: float, rb: float, gap: float) -> None:
    dist = r1 + r2 + gap
    exact, _ = quad(_outside_area, 0.0, dist, args=(r1, r2, rb, dist), limit=200, points=[r1, dist - r2])
    assert float(bpm.bond_volume(dist, r1, r2, rb)) == pytest.approx(exact, rel=1e-8)


@pytest.mark.parametrize("a", [0.2, 0.5, 0.8])
def test_mean_radius_follows_eq10(a: float) -> None:
    rng = np.random.default_rng(int(a * 10))
    r = bpm.bidisperse_radii(2e-4, 0.6, 2 * R2, R2, a, rng)
    p = a * R2**3 / (a * R2**3 + (1 - a) * (2 * R2) ** 3)
    se = R2 * math.sqrt(p * (1 - p) / len(r))
    assert abs(r.mean() - bpm.mean_radius_eq10(a, R2)) < 4 * se


@pytest.mark.parametrize(
    "call, word",
    [
        (lambda: bpm.bidisperse_radii(1e-8, 0.6, R1, R2, 1.5, np.random.default_rng(1)), "mixing = 1.5"),
        (lambda: bpm.bidisperse_radii(1e-8, 0.6, -R1, R2, 0.5, np.random.default_rng(1)), "r1 = -0.0005"),
        (lambda: bpm.force_biased_packing(np.full(100, 1e-4), bpm.Container(5e-4)), "packing density"),
        (lambda: bpm.cut_packing(bpm.Container(3e-3), 0.7, R1, R2, 0.5), "eta = 0.7"),
        (lambda: bpm.cut_packing(bpm.Container(1e-3), 0.6, R1, R2, 0.5), "at least 8 radii"),
    ],
)
def test_generator_bad_input(call, word: str) -> None:
    with pytest.raises(ValueError, match=word.replace(".", r"\.")):
        call()


def test_bond_bad_input(sphere_packing: bpm.Packing) -> None:
    with pytest.raises(ValueError, match="binder_fraction = 0"):
        bpm.bond_network(sphere_packing, 0, kb=0.4)
    with pytest.raises(ValueError, match="kb = 1.5"):
        bpm.bond_network(sphere_packing, 0.1, kb=1.5)
    with pytest.raises(ValueError, match="material_fraction = -0.1"):
        bpm.bond_network(sphere_packing, 0.1, kb=0.4, material_fraction=-0.1)


# ---------------------------------------------------------------- breakage analysis


def _curve(k: float, fb: float, n: int = 400):  # noqa: ANN202 - a pandas.DataFrame
    import pandas as pd

    s_b = fb / k
    s = np.linspace(0, 2 * s_b, n)
    # linear up to s_b, then a drop to 40 % and a slow rise (post-breakage)
    f = np.where(s <= s_b, k * s, 0.4 * fb + 0.1 * k * (s - s_b))
    return pd.DataFrame({"displacement": s, "force": f, "broken": np.where(s <= s_b, 0, 50)})


def test_breakage_summary_of_a_known_curve() -> None:
    from agglo.observables import breakage

    k, fb = 2.0e5, 215.0  # N/m, N
    curve = _curve(k, fb)
    row = breakage.summarize(curve, height=20e-3, mass=1e-3, bonds_total=1000).iloc[0]
    s_b = fb / k
    step = 2 * s_b / 399
    assert row["breakage_force"] == pytest.approx(fb, abs=k * step)
    assert row["stiffness"] == pytest.approx(k, rel=1e-9)
    assert row["breakage_energy"] == pytest.approx(0.5 * fb * s_b, rel=0.01)
    assert row["breakage_energy_per_mass"] == pytest.approx(row["breakage_energy"] / 1e-3)
    assert row["breakage_strain"] == pytest.approx(row["breakage_displacement"] / 20e-3)
    assert row["broken_fraction_at_breakage"] == 0.0


def test_breakage_point_skips_noise_below_the_drop() -> None:
    import pandas as pd
    from agglo.observables import breakage

    s = np.linspace(0, 1, 11)
    f = np.array([0, 1, 2, 1.95, 3, 4, 5, 2, 1, 1, 1], dtype=float)  # a 2.5 % dip is no breakage
    k = breakage.breakage_point(pd.DataFrame({"displacement": s, "force": f}))
    assert k == 6


def test_breakage_point_skips_the_start_up_spike() -> None:
    """A plate started at full speed: a spike of 3 % of F_b, a dip to 1 %, then the real loading."""
    import pandas as pd
    from agglo.observables import breakage

    k, fb = 3.0e5, 75.0
    curve = _curve(k, fb)
    f = curve["force"].to_numpy().copy()
    f[1], f[2], f[3] = 0.03 * fb, 0.01 * fb, 0.01 * fb
    spiky = pd.DataFrame({"displacement": curve["displacement"], "force": f})
    row = breakage.summarize(spiky, height=20e-3, mass=1e-3).iloc[0]
    assert row["breakage_force"] == pytest.approx(fb, abs=k * 2 * (fb / k) / 399)
    assert row["stiffness"] == pytest.approx(k, rel=1e-9)
    # the old rule (no floor) takes the spike
    assert breakage.breakage_point(spiky, floor=0.0) == 1


def test_fragments_over_intact_bonds() -> None:
    from agglo.observables import breakage

    pairs = np.array([(0, 1), (1, 2), (3, 4)])
    table = breakage.fragments(6, pairs, weights=np.array([1, 1, 1, 5, 5, 1.0]))
    assert list(table["particles"]) == [2, 3, 1]
    assert list(table["weight"]) == [10.0, 3.0, 1.0]


# ---------------------------------------------------------------- particles in contact, distance-threshold bonds


@pytest.fixture(scope="module")
def contact_cylinder() -> bpm.Packing:
    """The seed's cylinder (§3: radius 10 mm, height 20 mm, r 0.5 mm, 0.63), 8 radii across instead
    of 40 (about 500 spheres), ending at a residual overlap of 0.5 % of r."""
    return bpm.cut_packing(bpm.Container(2e-3, 4e-3), 0.63, 0.25e-3, 0.25e-3, 1.0, seed=1, overlap=5e-3)


def test_contact_packing_ends_at_the_residual_overlap(contact_cylinder: bpm.Packing) -> None:
    """MUSEN's stop rule (seed 004 §1.1): the largest overlap just below the target, density 0.63."""
    p = contact_cylinder
    info = p.info
    assert 0.99 * 5e-3 <= info["cell_max_overlap"] < 5e-3
    assert p.max_overlap <= info["cell_max_overlap"] * (1 + 1e-12)
    assert p.packing_density == pytest.approx(0.63, rel=0.01)
    # independent of the generator's own tally: the overlaps recomputed from the kept spheres
    tree = cKDTree(p.x)
    pairs = tree.query_pairs(2 * 0.25e-3, output_type="ndarray")
    ov = (5e-4 - np.linalg.norm(p.x[pairs[:, 1]] - p.x[pairs[:, 0]], axis=1)) / 0.25e-3
    assert info["mean_overlap"] == pytest.approx(ov[ov > 0].mean(), rel=1e-9)
    # in contact: more touching neighbours than the D + 1 = 4 a frictional sphere packing needs to be
    # rigid (in the periodic cell; the cut piece's surface spheres lost their outer neighbours)
    assert info["cell_contacts_per_particle"] > 4.0
    # the default schedule (outer spheres shrunk slowly) leaves most spheres apart
    apart = bpm.cut_packing(bpm.Container(2e-3, 4e-3), 0.63, 0.25e-3, 0.25e-3, 1.0, seed=1)
    assert apart.info["cell_contacts_per_particle"] < 2.0


def test_contact_packing_with_walls() -> None:
    """Walls (the seed's generation domain), equal spheres, 10 radii across (about 870 spheres)."""
    c = bpm.Container(2.5e-3, 5e-3)
    r = bpm.bidisperse_radii(c.volume, 0.58, R2, R2, 1.0, np.random.default_rng(2))
    p = bpm.force_biased_packing(r, c, seed=2, overlap=1e-2)
    assert 0.99e-2 <= p.max_overlap < 1e-2
    assert np.all(np.linalg.norm(p.x[:, :2], axis=1) + p.r <= c.radius * (1 + 1e-12))
    assert p.info["contacts_per_particle"] > 4.0


@pytest.mark.parametrize("target, material_fraction", [(4.02, 0.0), (3.0, 0.5)])
def test_threshold_bonds_per_particle_and_connected(
    contact_cylinder: bpm.Packing, target: float, material_fraction: float
) -> None:
    p = contact_cylinder
    net = bpm.threshold_bond_network(
        p, kb=0.5, bonds_per_particle=target, material_fraction=material_fraction, seed=3
    )
    n = len(p.r)
    assert len(net.pairs) / n == pytest.approx(target, rel=0.02)
    graph = coo_matrix((np.ones(len(net.pairs)), (net.pairs[:, 0], net.pairs[:, 1])), shape=(n, n))
    assert connected_components(graph, directed=False)[0] == 1
    # every pair whose surfaces are within the threshold is bonded, at its centre distance
    close = cKDTree(p.x).query_pairs(5e-4 + net.threshold, output_type="ndarray")
    gap = np.linalg.norm(p.x[close[:, 1]] - p.x[close[:, 0]], axis=1) - 5e-4
    must = {tuple(pq) for pq in close[gap <= net.threshold]}
    have = {tuple(sorted(pq)) for pq in net.pairs}
    assert must <= have
    # the rest are the spanning-tree edges that connect what the threshold leaves apart
    assert len(have - must) < 0.01 * len(have)
    assert np.allclose(net.length, np.linalg.norm(p.x[net.pairs[:, 1]] - p.x[net.pairs[:, 0]], axis=1))
    assert np.allclose(net.radius, 0.5 * 0.25e-3)
    assert abs(np.mean(net.material == 2) - material_fraction) < 4 * math.sqrt(0.25 / len(net.material))
    # the same threshold given directly gives the same bonds
    again = bpm.threshold_bond_network(
        p, kb=0.5, threshold=net.threshold, material_fraction=material_fraction, seed=3
    )
    assert {tuple(sorted(pq)) for pq in again.pairs} == have


@pytest.mark.parametrize(
    "kwargs, word",
    [
        ({"bonds_per_particle": 4.0, "threshold": 1e-5}, "exactly one of"),
        ({}, "exactly one of"),
        ({"threshold": -1e-6}, "threshold = -1e-06 is not allowed"),
        ({"bonds_per_particle": 0.0}, "bonds_per_particle = 0.0 is not allowed"),
        ({"bonds_per_particle": 40.0}, "bonds_per_particle = 40.0 is not allowed for this packing"),
        ({"bonds_per_particle": 0.5}, "bonds_per_particle = 0.5 is not allowed for this packing"),
    ],
)
def test_threshold_bonds_bad_input(contact_cylinder: bpm.Packing, kwargs: dict, word: str) -> None:
    with pytest.raises(ValueError, match=word):
        bpm.threshold_bond_network(contact_cylinder, kb=0.5, **kwargs)


@pytest.mark.parametrize("overlap", [0.0, -1e-3, 1.0, 2.0])
def test_residual_overlap_bad_input(overlap: float) -> None:
    with pytest.raises(ValueError, match=f"overlap = {overlap!r} is not allowed"):
        bpm.cut_packing(bpm.Container(3e-3, 6e-3), 0.63, R2, R2, 1.0, overlap=overlap)
    with pytest.raises(ValueError, match=f"overlap = {overlap!r} is not allowed"):
        bpm.force_biased_packing(np.full(50, R2), bpm.Container(3e-3), overlap=overlap)


def test_breakage_summary_says_whether_it_broke() -> None:
    from agglo.observables import breakage

    assert bool(breakage.summarize(_curve(2.0e5, 215.0), height=20e-3, mass=1e-3).iloc[0]["broke"])
    s = np.linspace(0, 1e-3, 200)
    rising = breakage.summarize(pd.DataFrame({"displacement": s, "force": 1e5 * s}), height=20e-3, mass=1e-3)
    assert not bool(rising.iloc[0]["broke"])
    assert rising.iloc[0]["breakage_force"] == pytest.approx(100.0)


def test_reproduction_table_recovers_a_constructed_power_law() -> None:
    """Runs built on K = c E^0.6 and strain = d E^-0.5 with 5 % scatter: the table's exponents
    within their errors of the construction, the point ratios against the seed's numbers."""
    from agglo.scenes import compression

    rng = np.random.default_rng(5)
    rows = []
    for e in np.geomspace(2e5, 8e7, 6):
        for seed in (1, 2, 3):
            k = 40.0 * e**0.6 * (1 + 0.05 * rng.standard_normal())
            eps = 3.0 * e**-0.5 * (1 + 0.05 * rng.standard_normal())
            rows.append(
                {
                    "Eb1": e,
                    "seed": seed,
                    "stiffness": k,
                    "breakage_strain": eps,
                    "breakage_displacement": eps * 20e-3,
                    "breakage_force": 100.0,
                    "particles": 7200,
                    "bonds": 28944,
                    "broke": True,
                }
            )
    rows.append({**rows[-1], "Eb1": 2e7, "stiffness": 40.0 * 2e7**0.6, "breakage_strain": 3.0 * 2e7**-0.5})
    rows[-1]["breakage_displacement"] = rows[-1]["breakage_strain"] * 20e-3
    table = compression.reproduction_table(pd.DataFrame(rows)).set_index("quantity")
    k_exp = table.loc["exponent of K over E_D"]
    assert abs(k_exp["measured"] - 0.6) < 3 * k_exp["sd"] and k_exp["sd"] < 0.02
    e_exp = table.loc["exponent of the strain over E_D"]
    assert abs(e_exp["measured"] + 0.5) < 3 * e_exp["sd"]
    assert e_exp["ratio"] == pytest.approx(e_exp["measured"] / -0.789)
    fb = table.loc["breakage force F_b [N]"]
    assert fb["measured"] == pytest.approx(100.0) and fb["ratio"] == pytest.approx(100.0 / 215.0)
    assert fb["n"] == 1
    k = table.loc["stiffness K [N/m]"]
    assert k["seed"] == pytest.approx(15.721 * 2e7**0.729) and k["ratio"] == pytest.approx(
        40.0 * 2e7**0.6 / k["seed"]
    )
    bpp = table.loc["bonds per particle"]
    assert bpp["measured"] == pytest.approx(28944 / 7200) and bpp["ratio"] == pytest.approx(
        28944 / 7200 / 4.02
    )


def test_breakage_point_skips_a_drop_without_broken_bonds() -> None:
    """The start-up oscillation of a plate at the seed's scale (soft bonds): a maximum of 30 % of
    the largest force and a 40 % dip with no bond broken is not breakage; the later one is."""
    from agglo.observables import breakage

    s = np.linspace(0, 1e-3, 500)
    f = 1e5 * s + 12.0 * np.exp(-(((s - 5e-5) / 2e-5) ** 2))  # spike at 50 um on the rising curve
    broken = np.zeros_like(s)
    f[s > 8e-4] = 80.0 - 2e5 * (s[s > 8e-4] - 8e-4)  # breakage at 0.8 mm: the force falls ...
    broken[s > 8e-4] = 1e6 * (s[s > 8e-4] - 8e-4)  # ... as bonds break
    curve = pd.DataFrame({"displacement": s, "force": f, "broken": broken})
    k = breakage.breakage_point(curve)
    assert s[k] == pytest.approx(8e-4, abs=3e-6)
    assert breakage.breakage_point(curve.drop(columns="broken")) < 100  # without the column: the spike
    row = breakage.summarize(curve, height=20e-3, mass=1e-3).iloc[0]
    assert bool(row["broke"]) and row["breakage_force"] == pytest.approx(80.0, rel=0.01)
    elastic = breakage.summarize(curve.assign(broken=0.0), height=20e-3, mass=1e-3).iloc[0]
    assert not bool(elastic["broke"])


def test_unbroken_soft_curve_reads_its_end_not_the_start_up_spike() -> None:
    """Seed scale, E_D = 0.2 MPa: the plate's start-up spike (8.6 N) stays above the agglomerate's
    force (2.8 N at the end of the travel, no bond broken): the fallback is the loaded end."""
    from agglo.observables import breakage

    s = np.linspace(0, 5e-4, 400)
    f = 5.6e3 * s + 8.6 * np.exp(-(((s - 1e-6) / 3e-6) ** 2))
    row = breakage.summarize(pd.DataFrame({"displacement": s, "force": f, "broken": 0.0}), 20e-3, 1e-2).iloc[
        0
    ]
    assert not bool(row["broke"])
    assert row["breakage_force"] == pytest.approx(2.8, rel=1e-3)
    assert row["stiffness"] == pytest.approx(5.6e3, rel=0.01)
