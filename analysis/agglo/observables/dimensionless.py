"""Dimensionless numbers of the seed papers, in one place.

Symbols and units (SI): shear or impact rate ``gdot`` [1/s], mean particle
diameter ``d`` [m], particle density ``rho`` [kg/m^3], confining stress
``sigma_p`` [Pa], surface tension ``gamma`` [N/m], contact angle ``theta``
[rad], liquid viscosity ``eta`` [Pa s].  All functions are numpy-vectorised.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def inertial_number(gdot: ArrayLike, d: ArrayLike, rho: ArrayLike, sigma_p: ArrayLike) -> np.ndarray:
    """Inertial number ``I = gdot <d> sqrt(rho / sigma_p)`` (the erosion paper Eq. 12)."""
    return np.asarray(gdot) * np.asarray(d) * np.sqrt(np.asarray(rho) / np.asarray(sigma_p))


def stokes_number(rho: ArrayLike, gdot: ArrayLike, d: ArrayLike, eta: ArrayLike) -> np.ndarray:
    """Stokes number ``St = rho gdot <d>^2 / eta`` (the erosion paper Eq. 13, the impact paper Sect. 4)."""
    return np.asarray(rho) * np.asarray(gdot) * np.asarray(d) ** 2 / np.asarray(eta)


def cohesion_index(gamma: ArrayLike, theta: ArrayLike, sigma_p: ArrayLike, d: ArrayLike) -> np.ndarray:
    """Cohesion index ``xi = pi gamma cos(theta) / (sigma_p <d>)`` (the erosion paper Eq. 8)."""
    return np.pi * np.asarray(gamma) * np.cos(theta) / (np.asarray(sigma_p) * np.asarray(d))


def confining_stress(xi: ArrayLike, gamma: ArrayLike, d: ArrayLike, theta: ArrayLike = 0.0) -> np.ndarray:
    """The confining stress that gives cohesion index ``xi`` at surface tension ``gamma``: Eq. 8
    of the erosion paper solved for ``sigma_p = pi gamma cos(theta) / (xi <d>)``."""
    return np.pi * np.asarray(gamma) * np.cos(theta) / (np.asarray(xi) * np.asarray(d))


def capillary_number(eta: ArrayLike, gdot: ArrayLike, d: ArrayLike, gamma: ArrayLike) -> np.ndarray:
    """Capillary number ``Ca = eta gdot <d> / gamma`` (the impact paper Sect. 4)."""
    return np.asarray(eta) * np.asarray(gdot) * np.asarray(d) / np.asarray(gamma)


def modified_inertial_number(i: ArrayLike, st: ArrayLike, xi: ArrayLike, beta: float) -> np.ndarray:
    """Erosion control parameter ``I_m = I^(1/4) / ((1 + beta/St) xi)`` (the erosion paper)."""
    return np.asarray(i) ** 0.25 / ((1.0 + beta / np.asarray(st)) * np.asarray(xi))


def capillary_stokes_number(ca: ArrayLike, st: ArrayLike) -> np.ndarray:
    """Capillary-Stokes inertial number ``I_CS = (Ca St)^(1/2)`` (the impact paper Eq. 13).

    Note ``Ca St = rho <d>^3 gdot^2 / gamma``: the viscosity cancels.
    """
    return np.sqrt(np.asarray(ca) * np.asarray(st))


def fragmentation_number(eta: ArrayLike, a: ArrayLike, gdot: ArrayLike, f_max: ArrayLike) -> np.ndarray:
    """Fragmentation number ``Fa = 6 pi eta a^2 gdot / F_max`` (the shear-fragmentation paper).

    ``a``: primary-particle radius [m]; ``F_max = A a / (12 h0^2)`` [N].
    """
    return 6.0 * np.pi * np.asarray(eta) * np.asarray(a) ** 2 * np.asarray(gdot) / np.asarray(f_max)


def cohesive_stress(gamma: ArrayLike, d: ArrayLike) -> np.ndarray:
    """Cohesive stress ``sigma_c = gamma / <d>`` used by the impact paper to scale sigma_p."""
    return np.asarray(gamma) / np.asarray(d)
