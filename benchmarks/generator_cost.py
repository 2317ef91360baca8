"""Cost of the impact agglomerate's loose packing: placement tested in cells against all pairs.

``agglo.generators.packing.loose_packing`` (random sequential addition in a periodic
cube) tests a trial sphere against the placed spheres of the 27 cells around
it; the baseline, written out here, tests it against every placed sphere.
Both draw the same trials and accept the same ones: the script checks the
positions are identical and prints the time of each and their ratio for a
few sizes (the generator places about 4N spheres for an N-sphere
agglomerate).

    .venv/bin/python benchmarks/generator_cost.py --sizes 2000,4000,8000
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from agglo.generators import packing as gen


def all_pairs(d: np.ndarray, phi: float, seed: int, max_tries: int = 2000) -> np.ndarray:
    """The baseline: each trial against every placed sphere (periodic minimum image)."""
    box = (np.sum(np.pi / 6.0 * d**3) / phi) ** (1.0 / 3.0)
    rng = np.random.default_rng(seed)
    pos = np.zeros((len(d), 3))
    placed: list[int] = []
    for idx in np.argsort(-d):
        for _ in range(max_tries):
            trial = rng.uniform(0.0, box, 3)
            if placed:
                delta = pos[placed] - trial
                delta -= box * np.rint(delta / box)
                if np.any(np.sqrt((delta**2).sum(axis=1)) < 0.5 * (d[placed] + d[idx])):
                    continue
            pos[idx] = trial
            placed.append(idx)
            break
        else:
            raise RuntimeError("could not place a sphere")
    return pos


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="2000,4000,8000", help="spheres placed")
    args = parser.parse_args()
    print("| spheres placed | all pairs [s] | cells [s] | ratio | identical |\n|---|---|---|---|---|")
    for n in (int(s) for s in args.sizes.split(",")):
        d = gen.size_classes(6e-4, n)["d"].to_numpy()
        t0 = time.perf_counter()
        ref = all_pairs(d, 0.3, 1)
        t1 = time.perf_counter()
        pos, _ = gen.loose_packing(d, 0.3, seed=1)
        t2 = time.perf_counter()
        print(
            f"| {len(d)} | {t1 - t0:.2f} | {t2 - t1:.2f} | {(t1 - t0) / (t2 - t1):.1f} | {np.array_equal(ref, pos)} |"
        )


if __name__ == "__main__":
    main()
