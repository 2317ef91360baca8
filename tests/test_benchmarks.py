"""The benchmark runner's table of benchmarks and the measuring helpers it relies on."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
sys.path.insert(0, str(BENCH))

import run_all  # noqa: E402
import wet_cost  # noqa: E402


def test_every_benchmark_of_run_all_has_its_script() -> None:
    missing = {
        name: run_all.script_of(name).name
        for name in run_all.BENCHMARKS
        if not run_all.script_of(name).exists()
    }
    assert not missing, f"run_all entries without a script in benchmarks/: {missing}"


# callgrind_annotate --inclusive=yes --show=Ir,ILmr,DLmr,DLmw, in its layout:
# a count and its share, "." for none, a bare 0
ANNOTATED = """\
--------------------------------------------------------------------------------
Ir                     ILmr            DLmr                DLmw
--------------------------------------------------------------------------------
706,656,049 (100.0%) 31,118 (100.0%) 1,698,986 (100.0%) 331,041 (100.0%)  PROGRAM TOTALS

--------------------------------------------------------------------------------
Ir                   ILmr           DLmr               DLmw                file:function
--------------------------------------------------------------------------------
650,000,000 (91.98%)    500 ( 1.61%)   1,000,000 (58.86%)  3,000 ( 0.91%)  ???:main [/x/liggghts]
124,879,304 (17.67%)    584 ( 1.88%)     3,169 ( 0.19%)     827 ( 0.25%)  ???:PMPI_Allreduce [/x/libmpi.so.40]
  1,314,435 ( 0.19%)     15 ( 0.05%)       113 ( 0.01%)      .           ???:PMPI_Sendrecv [/x/libmpi.so.40]
        364 ( 0.00%)      9 ( 0.03%)         0                2 ( 0.00%)  ???:PMPI_Comm_rank [/x/libmpi.so.40]
 60,000,000 ( 8.49%)    100 ( 0.32%)    50,000 ( 2.94%)    700 ( 0.21%)  ???:ompi_coll_base_allreduce [/x/libmpi.so.40]
"""


def test_work_outside_mpi_subtracts_the_mpi_calls_only() -> None:
    ir, misses = wet_cost.mpi_excluded(ANNOTATED)
    # the public MPI entry points include their internals (ompi_*): only they are subtracted
    assert ir == 706_656_049 - 124_879_304 - 1_314_435 - 364
    assert misses == (31_118 + 1_698_986 + 331_041) - (584 + 3_169 + 827) - (15 + 113) - (9 + 2)


def test_a_row_with_missing_events_is_refused() -> None:
    with pytest.raises(ValueError, match="4 events"):
        wet_cost.mpi_excluded("1,000 (100.0%) 5 (1.0%)  PROGRAM TOTALS\n")


def test_speedup_of_back_to_back_runs() -> None:
    loops = {(1, "a"): [10.0, 12.0, 11.0], (2, "a"): [5.0, 8.0, 5.5]}
    table = wet_cost.speedup_table(loops, [1, 2], ["a"])
    # best 10/5 = 2.00; ratios 2.0, 1.5, 2.0: median 2.00, range 1.50-2.00
    assert "| a | 2.00 | 2.00 (1.50-2.00) |" in table


def test_erosion_ladder_finds_every_arm_by_its_folder(tmp_path: Path) -> None:
    """The erosion ladder's tables gather every finished run under its folder: each arm's
    folder name gives back the settings it was made with, the base settings without suffix."""
    import erosion_height as eh

    settings = [
        (30.0, 1, eh.KN, eh.ETA, eh.XI, eh.DRUPT, eh.INERTIAL),
        (30.0, 1, 1.0e4, eh.ETA, eh.XI, eh.DRUPT, eh.INERTIAL),
        (45.0, 2, eh.KN, 3.0, eh.XI, eh.DRUPT, eh.INERTIAL),
        (30.0, 1, eh.KN, 0.03, 8.0, eh.DRUPT, eh.INERTIAL),
        (30.0, 2, eh.KN, eh.ETA, eh.XI, 0.075, eh.INERTIAL),
        (30.0, 1, eh.KN, eh.ETA, 4.0, eh.DRUPT, 0.3),
        (60.0, 2, 1.0e5, 0.3, 1.0, 0.175, 0.03),
    ]
    for gap, seed, kn, eta, xi, drupt, inertial in settings:
        folder = eh.run_folder(str(tmp_path), gap, seed, kn, eta, xi, drupt, inertial)
        folder.mkdir()
        (folder / "summary.csv").write_text("x\n1\n")
    (tmp_path / "gap60_s1").mkdir()  # a bed whose run has not finished
    assert eh.run_folder(str(tmp_path), 30.0, 1, eh.KN, eh.ETA, eh.XI).name == "gap30_s1"
    assert eh.run_folder(str(tmp_path), 30.0, 2, eh.KN, eh.ETA, eh.XI, 0.075).name == "gap30_s2_drupt0.075"
    assert eh.run_folder(str(tmp_path), 30.0, 1, eh.KN, eh.ETA, 4.0, inertial=0.3).name == "gap30_s1_xi4_I0.3"
    assert sorted(eh.finished_runs(str(tmp_path))) == sorted(settings)


def test_erosion_reproduction_table_recovers_the_published_law() -> None:
    """Rates made from the published Eq. 17 (A 0.045, I_0 0.05, alpha_e 1.45, beta 0.0026) at
    four cohesion indices and two inertial numbers give back its parameters (ratio 1); runs
    of an arm (another k_n) are left out of the fit."""
    import erosion_height as eh
    from agglo.observables import fitting

    pub = fitting.PUBLISHED["erosion"]
    rows = []
    for xi in (1.0, 2.0, 4.0, 8.0):
        for inertial in (0.13, 0.26):
            st = 100.0
            im = inertial**0.25 / ((1 + pub["beta"] / st) * xi)
            rate = pub["a"] * (im ** pub["alpha"] - pub["x0"] ** pub["alpha"])
            rows.append({"kn": eh.KN, "eta": eh.ETA, "drupt_over_dmin": eh.DRUPT, "xi": xi, "I": inertial})
            rows[-1].update({"St": st, "K_e_over_gdot": rate})
    rows.append({**rows[0], "kn": 1.0e4, "K_e_over_gdot": 10 * rows[0]["K_e_over_gdot"]})
    fit = eh.reproduction_table(pd.DataFrame(rows))
    assert (fit["runs"] == 8).all() and fit["fit"].nunique() == 2
    for _, one in fit.groupby("fit"):
        assert list(one["parameter"]) == ["a", "x0", "alpha"]
        assert np.allclose(one["ratio"], 1.0, rtol=1e-4)  # the fit's tolerance
    assert eh.reproduction_table(pd.DataFrame(rows[:3])) is None  # too few runs
