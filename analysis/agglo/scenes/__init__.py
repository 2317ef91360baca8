"""Scene drivers: the glue between the Snakemake rules, the decks and the analysis."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any


def require_positive(scene: str, params: Mapping[str, Any], keys: Iterable[str]) -> None:
    """Stop on the first of ``keys`` whose value is not > 0, naming it.

    Parameters
    ----------
    scene : str
        The scene's name, as its errors begin ("erosion", "raft", ...).
    params : Mapping
        The run's resolved parameters.
    keys : Iterable of str
        The parameters that must be > 0.

    Raises
    ------
    ValueError
        ``"<scene> run: <key> = <value> is not allowed (must be > 0)"``.
    """
    for key in keys:
        if not params[key] > 0:
            raise ValueError(f"{scene} run: {key} = {params[key]!r} is not allowed (must be > 0)")
