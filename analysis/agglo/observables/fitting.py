"""Fits of the master curves, each returning parameters with uncertainties.

Every ``fit_*`` function takes arrays (and optional standard deviations of y)
and returns a DataFrame with one row per parameter: ``parameter``,
``value``, ``stderr`` (one standard deviation from the covariance of the
least-squares fit, scaled by the reduced chi^2 unless ``absolute_sigma``).
The model functions are public so that figures can draw the fitted and the
published curves.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy.optimize import curve_fit

# ---- model functions ------------------------------------------------------


def jackknife_stderr(leave_one_out: ArrayLike) -> float:
    """The jackknife standard error of an estimate from its values with each of ``R`` independent
    groups (realizations) left out in turn: ``sqrt((R - 1)/R sum (theta_r - mean theta_r)^2)``."""
    values = np.asarray(leave_one_out, dtype=float)
    r = len(values)
    return float(np.sqrt((r - 1) / r * np.sum((values - values.mean()) ** 2)))


def power_law(x: ArrayLike, a: float, alpha: float) -> np.ndarray:
    """``A x^alpha``."""
    return a * np.asarray(x, dtype=float) ** alpha


def cutoff_power_law(x: ArrayLike, a: float, x0: float, alpha: float) -> np.ndarray:
    """``A (x^alpha - x0^alpha)`` (the erosion paper erosion master curve)."""
    x = np.asarray(x, dtype=float)
    return a * (x**alpha - x0**alpha)


def quadratic(x: ArrayLike, a: float, b: float, c: float) -> np.ndarray:
    """``a x^2 + b x + c`` (the impact paper Eq. 14, sigma_p/sigma_c against I_CS)."""
    x = np.asarray(x, dtype=float)
    return a * x**2 + b * x + c


def inverse_power(x: ArrayLike, d: float, n: float) -> np.ndarray:
    """``1 / (1 + d x^n)`` (the impact paper, D_stop/D_0 against I_CS)."""
    return 1.0 / (1.0 + d * np.asarray(x, dtype=float) ** n)


def exponential_tail(x: ArrayLike, a: float, xc: float) -> np.ndarray:
    """``A exp(-x / x_c)`` (the rafts paper cluster sizes, ``P(N) ~ exp(-N/N_c)``)."""
    return a * np.exp(-np.asarray(x, dtype=float) / xc)


# published curves of the seeds (README "Headline results")
PUBLISHED = {
    "erosion": {"beta": 0.0026, "a": 0.045, "x0": 0.05, "alpha": 1.45},
    "impact_strength": {"a": 95.0, "b": 8.10, "c": 0.17},
    "impact_deposit": {"d": 67.2, "n": 1.55},
    "raft_nc": {"beta": 0.68},
}

# ---- generic fit ---------------------------------------------------------


def _fit(
    model: Callable[..., np.ndarray],
    names: Sequence[str],
    x: ArrayLike,
    y: ArrayLike,
    p0: Sequence[float],
    sigma: ArrayLike | None = None,
    bounds: tuple[Sequence[float], Sequence[float]] | None = None,
) -> pd.DataFrame:
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(y) & np.all(np.isfinite(np.atleast_2d(x)), axis=0)
    if np.count_nonzero(ok) <= len(names):
        raise ValueError(
            f"need more than {len(names)} finite points to fit {', '.join(names)}; got {np.count_nonzero(ok)}"
        )
    s = None if sigma is None else np.asarray(sigma, dtype=float)[ok]
    xs = x[..., ok]
    popt, pcov = curve_fit(
        model,
        xs,
        y[ok],
        p0=list(p0),
        sigma=s,
        absolute_sigma=sigma is not None,
        bounds=bounds if bounds is not None else (-np.inf, np.inf),
        maxfev=20000,
    )
    err = np.sqrt(np.diag(pcov))
    resid = y[ok] - model(xs, *popt)
    dof = max(1, np.count_nonzero(ok) - len(names))
    chi2 = float(np.sum((resid / (s if s is not None else 1.0)) ** 2) / dof)
    return pd.DataFrame({"parameter": list(names), "value": popt, "stderr": err, "reduced_chi2": chi2})


def as_dict(params: pd.DataFrame) -> dict[str, float]:
    """``{parameter: value}`` of a fit table."""
    return dict(zip(params["parameter"], params["value"]))


def fit_power_law(x: ArrayLike, y: ArrayLike, sigma: ArrayLike | None = None) -> pd.DataFrame:
    """Fit ``y = A x^alpha`` (parameters ``a``, ``alpha``)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    pos = (x > 0) & (y > 0)
    slope, icpt = np.polyfit(np.log(x[pos]), np.log(y[pos]), 1)
    return _fit(power_law, ["a", "alpha"], x, y, [np.exp(icpt), slope], sigma)


def fit_cutoff_power_law(
    x: ArrayLike, y: ArrayLike, sigma: ArrayLike | None = None, p0: Sequence[float] = (0.05, 0.05, 1.5)
) -> pd.DataFrame:
    """Fit ``y = A (x^alpha - x0^alpha)`` (parameters ``a``, ``x0``, ``alpha``)."""
    return _fit(
        cutoff_power_law, ["a", "x0", "alpha"], x, y, p0, sigma, bounds=([0, 0, 0.05], [np.inf, np.inf, 10])
    )


def fit_quadratic(x: ArrayLike, y: ArrayLike, sigma: ArrayLike | None = None) -> pd.DataFrame:
    """Fit ``y = a x^2 + b x + c`` (the impact paper Eq. 14: ``a_s``, ``b_s``, ``c_s``)."""
    c2, c1, c0 = np.polyfit(np.asarray(x, float), np.asarray(y, float), 2)
    return _fit(quadratic, ["a", "b", "c"], x, y, [c2, c1, c0], sigma)


def fit_inverse_power(
    x: ArrayLike, y: ArrayLike, sigma: ArrayLike | None = None, p0: Sequence[float] = (50.0, 1.5)
) -> pd.DataFrame:
    """Fit ``y = 1/(1 + d x^n)`` (the impact paper deposit height: ``d``, ``n_d``)."""
    return _fit(inverse_power, ["d", "n"], x, y, p0, sigma, bounds=([0, 0.05], [np.inf, 10]))


def fit_exponential_tail(x: ArrayLike, p: ArrayLike, sigma: ArrayLike | None = None) -> pd.DataFrame:
    """Fit ``P = A exp(-x/x_c)`` (parameters ``a``, ``xc``)."""
    x = np.asarray(x, dtype=float)
    p = np.asarray(p, dtype=float)
    pos = p > 0
    slope, icpt = np.polyfit(x[pos], np.log(p[pos]), 1)
    return _fit(exponential_tail, ["a", "xc"], x, p, [np.exp(icpt), -1.0 / slope], sigma)


def im_collapse_model(data: np.ndarray, beta: float, a: float, x0: float, alpha: float) -> np.ndarray:
    """``K_e/gdot = A (I_m^alpha - I_0^alpha)``, ``I_m = I^(1/4)/((1+beta/St) xi)``.

    ``data`` is the stacked array ``[I, St, xi]`` (3, n).
    """
    i, st, xi = data
    im = i**0.25 / ((1.0 + beta / st) * xi)
    return a * (im**alpha - x0**alpha)


def fit_im_collapse(
    inertial: ArrayLike,
    stokes: ArrayLike,
    xi: ArrayLike,
    rate: ArrayLike,
    sigma: ArrayLike | None = None,
    p0: Sequence[float] = (0.003, 0.05, 0.05, 1.5),
    beta: float | None = None,
) -> pd.DataFrame:
    """The erosion paper collapse: find ``beta`` in I_m together with ``A``, ``I_0``, ``alpha_e``.

    Parameters
    ----------
    inertial, stokes, xi : array_like
        I, St and xi of each run.
    rate : array_like
        Erosion rate over shear rate, ``K_e / gdot``.
    sigma : array_like, optional
        Standard deviations of ``rate``.
    p0 : sequence of float
        Start values of ``beta, A, I_0, alpha_e``.
    beta : float, optional
        Keep beta fixed at this value (it is not identifiable when every run
        has ``St >> beta``); its row then has ``stderr`` NaN.

    Returns
    -------
    pandas.DataFrame
        Rows ``beta``, ``a``, ``x0`` (I_0), ``alpha``.
    """
    data = np.vstack([np.asarray(inertial, float), np.asarray(stokes, float), np.asarray(xi, float)])
    if beta is None:
        return _fit(
            im_collapse_model,
            ["beta", "a", "x0", "alpha"],
            data,
            rate,
            p0,
            sigma,
            bounds=([0, 0, 0, 0.05], [np.inf, np.inf, np.inf, 10]),
        )

    def fixed(d: np.ndarray, a: float, x0: float, alpha: float) -> np.ndarray:
        return im_collapse_model(d, beta, a, x0, alpha)

    res = _fit(
        fixed, ["a", "x0", "alpha"], data, rate, p0[1:], sigma, bounds=([0, 0, 0.05], [np.inf, np.inf, 10])
    )
    head = pd.DataFrame(
        {
            "parameter": ["beta"],
            "value": [beta],
            "stderr": [np.nan],
            "reduced_chi2": [res["reduced_chi2"].iloc[0]],
        }
    )
    return pd.concat([head, res], ignore_index=True)
