"""Closed forms of the liquid-bridge law ``richefeu/capillary/viscous``.

An independent numpy implementation of the pair law of the erosion paper (Eqs. 4-11)
and the impact paper (Eqs. 4-10), used by the tests and by the analysis (e.g. to
convert the seeds' ``d_rupt/d_min`` into the bridge volume the LIGGGHTS model
takes).  SI units throughout; gaps are surface separations, negative when the
spheres overlap.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

DEFAULT_DECAY_PREFACTOR = 0.9


def _check_theta(theta: float) -> None:
    if not 0.0 <= theta < 0.5 * np.pi:
        raise ValueError(f"theta = {theta!r} rad is not allowed: it must be in [0, pi/2) (radians)")


def rupture_distance(vb: float, theta: float) -> float:
    """Rupture distance ``d_rupt = (1 + theta/2) V_b^(1/3)`` (the erosion paper Eq. 6).

    Parameters
    ----------
    vb : float
        Bridge liquid volume [m^3], > 0.
    theta : float
        Contact angle [rad], in [0, pi/2).

    Returns
    -------
    float
        Rupture distance [m].
    """
    if vb <= 0:
        raise ValueError(f"vb = {vb!r} m^3 is not allowed: the bridge volume must be > 0")
    _check_theta(theta)
    return (1.0 + 0.5 * theta) * vb ** (1.0 / 3.0)


def bridge_volume_from_rupture(d_rupt: float, theta: float) -> float:
    """Invert Eq. 6: the bridge volume that gives the rupture distance ``d_rupt``.

    The seeds quote the liquid content as ``d_rupt/d_min`` (the erosion paper: 0.075 to
    0.175); ``bridgeVolume = bridge_volume_from_rupture(ratio * d_min, theta)``.

    Parameters
    ----------
    d_rupt : float
        Rupture distance [m], > 0.
    theta : float
        Contact angle [rad].

    Returns
    -------
    float
        Bridge volume ``V_b = (d_rupt / (1 + theta/2))^3`` [m^3].
    """
    if d_rupt <= 0:
        raise ValueError(f"d_rupt = {d_rupt!r} m is not allowed: it must be > 0")
    _check_theta(theta)
    return (d_rupt / (1.0 + 0.5 * theta)) ** 3


def decay_length(ri: ArrayLike, rj: ArrayLike, vb: float, c: float = DEFAULT_DECAY_PREFACTOR) -> np.ndarray:
    """Decay length ``lambda = c r^(-1/2) (V_b/R')^(1/2)`` (the erosion paper Eq. 7).

    ``R' = 2 Ri Rj/(Ri+Rj)`` is the harmonic mean radius and
    ``r = max(Ri/Rj, Rj/Ri)`` the size ratio.
    """
    ri = np.asarray(ri, dtype=float)
    rj = np.asarray(rj, dtype=float)
    rprime = 2.0 * ri * rj / (ri + rj)
    ratio = np.maximum(ri / rj, rj / ri)
    return c * np.sqrt(vb / (ratio * rprime))


def capillary_force(
    gap: ArrayLike,
    ri: float,
    rj: float,
    gamma: float,
    theta: float,
    vb: float,
    c: float = DEFAULT_DECAY_PREFACTOR,
) -> np.ndarray:
    """Capillary force of an intact bridge, along the normal (< 0 attractive).

    ``-kappa R`` in overlap, ``-kappa R exp(-gap/lambda)`` up to ``d_rupt``,
    0 beyond; ``kappa = 2 pi gamma cos(theta)``, ``R = sqrt(Ri Rj)``.
    """
    gap = np.asarray(gap, dtype=float)
    kappa = 2.0 * np.pi * gamma * np.cos(theta)
    big_r = np.sqrt(ri * rj)
    lam = decay_length(ri, rj, vb, c)
    force = np.where(gap < 0.0, -kappa * big_r, -kappa * big_r * np.exp(-np.maximum(gap, 0.0) / lam))
    return np.where(gap > rupture_distance(vb, theta), 0.0, force)


def lubrication_prefactor(ri: float, rj: float, eta: float) -> float:
    """``c' = (3/2) pi R^2 eta`` with ``R^2 = Ri Rj`` (the erosion paper Eq. 9)."""
    return 1.5 * np.pi * ri * rj * eta


def lubrication_force(
    gap: ArrayLike, vclose: ArrayLike, ri: float, rj: float, eta: float, delta0: float
) -> np.ndarray:
    """Regularised lubrication force (the erosion paper Eqs. 10-11), > 0 repulsive.

    ``c' v_n / (gap + delta0)`` for gap > 0 and ``c' v_n / delta0`` otherwise;
    ``v_n > 0`` when the gap closes.
    """
    gap = np.asarray(gap, dtype=float)
    return lubrication_prefactor(ri, rj, eta) * np.asarray(vclose) / (np.maximum(gap, 0.0) + delta0)


def capillary_work(
    ri: float, rj: float, gamma: float, theta: float, vb: float, c: float = DEFAULT_DECAY_PREFACTOR
) -> float:
    """Work to pull a bridge from contact (gap 0) to rupture.

    ``W = kappa R lambda (1 - exp(-d_rupt/lambda))``.
    """
    kappa = 2.0 * np.pi * gamma * np.cos(theta)
    lam = float(decay_length(ri, rj, vb, c))
    return kappa * np.sqrt(ri * rj) * lam * (1.0 - np.exp(-rupture_distance(vb, theta) / lam))


def lubrication_potential(gap: ArrayLike, delta0: float) -> np.ndarray:
    """Potential of the regularised lubrication law, ``phi' = 1/(max(gap, 0) + delta0)``.

    ``phi = ln(gap + delta0)`` for ``gap > 0`` and ``ln(delta0) + gap/delta0`` for
    overlapping spheres; the impulse of the force over a displacement
    ``gap_0 -> gap_1`` is ``c' (phi(gap_0) - phi(gap_1))``.
    """
    gap = np.asarray(gap, dtype=float)
    return np.where(
        gap > 0, np.log(np.maximum(gap, 0.0) + delta0), math.log(delta0) + np.minimum(gap, 0.0) / delta0
    )


def lubrication_approach_velocity(
    gap: ArrayLike,
    v_start: float,
    gap_start: float,
    ri: float,
    rj: float,
    eta: float,
    delta0: float,
    meff: float,
) -> np.ndarray:
    """Closing velocity of a pair under lubrication alone, at any gap.

    ``v(gap) = v0 - (c'/m*) (phi(gap_start) - phi(gap))`` (see
    :func:`lubrication_potential`): the exact solution of
    ``m* dv/dt = -c' v/(max(gap, 0) + delta0)``, ``dgap/dt = -v``; for gaps > 0
    ``v0 - (c'/m*) ln((gap_start + delta0)/(gap + delta0))``.
    """
    cprime = lubrication_prefactor(ri, rj, eta)
    phi = lubrication_potential(gap, delta0)
    return v_start - cprime / meff * (lubrication_potential(gap_start, delta0) - phi)


def lubrication_rest_gap(
    v_start: float, gap_start: float, ri: float, rj: float, eta: float, delta0: float, meff: float
) -> float:
    """Gap at which lubrication alone brings a pair to rest (closing ``v_start > 0``).

    The zero of :func:`lubrication_approach_velocity`; negative (overlap) when
    the pair reaches contact with speed left.
    """
    target = float(lubrication_potential(gap_start, delta0)) - v_start * meff / lubrication_prefactor(
        ri, rj, eta
    )
    if target >= math.log(delta0):
        return math.exp(target) - delta0
    return delta0 * (target - math.log(delta0))


def explicit_lubrication_dt_limit(meff: float, ri: float, rj: float, eta: float, delta0: float) -> float:
    """Stability limit ``2 m*/c`` of the explicit lubrication force at contact.

    ``c = (3/2) pi R^2 eta / delta0`` is the largest damping coefficient of
    the law (gap <= 0).
    """
    return 2.0 * meff * delta0 / lubrication_prefactor(ri, rj, eta)
