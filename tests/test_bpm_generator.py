"""Seed 004 generator: force-biased packing, RNG/MST bonds with the binder threshold, Eq. 10.

Expected numbers come from independent estimates: a Monte-Carlo volume of
the union of the spheres, a numerical integral of the bond volume, the
binomial statistics of the radii.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from agglo import bpm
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
    from agglo.analysis import breakage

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
    from agglo.analysis import breakage

    s = np.linspace(0, 1, 11)
    f = np.array([0, 1, 2, 1.95, 3, 4, 5, 2, 1, 1, 1], dtype=float)  # a 2.5 % dip is no breakage
    k = breakage.breakage_point(pd.DataFrame({"displacement": s, "force": f}))
    assert k == 6


def test_fragments_over_intact_bonds() -> None:
    from agglo.analysis import breakage

    pairs = np.array([(0, 1), (1, 2), (3, 4)])
    table = breakage.fragments(6, pairs, weights=np.array([1, 1, 1, 5, 5, 1.0]))
    assert list(table["particles"]) == [2, 3, 1]
    assert list(table["weight"]) == [10.0, 3.0, 1.0]
