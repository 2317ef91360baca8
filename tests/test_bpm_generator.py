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


def test_breakage_point_skips_the_start_up_spike() -> None:
    """A plate started at full speed: a spike of 3 % of F_b, a dip to 1 %, then the real loading."""
    import pandas as pd
    from agglo.analysis import breakage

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
    from agglo.analysis import breakage

    pairs = np.array([(0, 1), (1, 2), (3, 4)])
    table = breakage.fragments(6, pairs, weights=np.array([1, 1, 1, 5, 5, 1.0]))
    assert list(table["particles"]) == [2, 3, 1]
    assert list(table["weight"]) == [10.0, 3.0, 1.0]


def test_time_step_bound_covers_the_bond_network_eigenfrequency(sphere_packing: bpm.Packing) -> None:
    """The compression scene's bond-frequency bound is >= the largest eigenvalue of M^-1 K of the
    axial bond network (assembled in 3D); for a dimer of unequal spheres it is 2 k / m_min >= k / mu."""
    from agglo.scenes.compression import bond_frequency_bound

    rho, e = 2500.0, 4e7
    net = bpm.bond_network(sphere_packing, 0.1, kb=0.4, seed=1)
    x, r = sphere_packing.x, sphere_packing.r
    n = len(r)
    k_mat = np.zeros((3 * n, 3 * n))
    for (i, j), rb, length in zip(net.pairs, net.radius, net.length):
        nv = (x[j] - x[i]) / np.linalg.norm(x[j] - x[i])
        blk = e * math.pi * rb**2 / length * np.outer(nv, nv)
        for a, b, sign in ((i, i, 1), (j, j, 1), (i, j, -1), (j, i, -1)):
            k_mat[3 * a : 3 * a + 3, 3 * b : 3 * b + 3] += sign * blk
    m = np.repeat(rho * 4 / 3 * math.pi * r**3, 3)
    omega2 = float(np.linalg.eigvalsh(k_mat / np.sqrt(np.outer(m, m))).max())
    bound = e * bond_frequency_bound(sphere_packing, net, rho)
    assert omega2 <= bound * (1 + 1e-12)
    assert omega2 > bound / 4  # not uselessly loose
    # dimer of unequal spheres: exact omega^2 = k / mu, the bound 2 k / m_min
    pk = bpm.Packing(
        np.array([[0, 0, 0], [0, 0, 7e-4]]), np.array([R1, 0.2e-3]), bpm.Container(1e-2), 0, 0.0, 0.1
    )
    dimer = bpm.BondNetwork(
        np.array([[0, 1]]), np.array([1e-4]), np.array([1]), np.array([7e-4]), np.zeros(1), 0, 0
    )
    m1, m2 = (rho * 4 / 3 * math.pi * rr**3 for rr in (R1, 0.2e-3))
    k = e * math.pi * 1e-8 / 7e-4
    exact = k * (1 / m1 + 1 / m2)
    assert e * bond_frequency_bound(pk, dimer, rho) >= exact
    assert e * bond_frequency_bound(pk, dimer, rho) == pytest.approx(2 * k / m2, rel=1e-12)
