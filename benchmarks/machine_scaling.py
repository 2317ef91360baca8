"""What two processes at once get from this machine: the ceiling of a 2-rank speed-up.

Runs a compute-bound kernel (a small matrix product that fits in L1/L2) and a
memory-bound kernel (a copy of 256 MB arrays, the access pattern of a pair
loop over a large neighbour list and contact history) once alone and then as
two processes at the same time.  The speed-up two ranks can reach on a
perfectly divided problem is 2 x (throughput of each of two) / (throughput of
one alone); DEM pair loops sit between the two kernels.

    .venv/bin/python benchmarks/machine_scaling.py
"""

from __future__ import annotations

import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

SECONDS = 4.0


def compute_kernel(_: int) -> float:
    """Small matrix products in cache: operations per second."""
    a = np.random.default_rng(1).random((48, 48))
    b = a.copy()
    n = 0
    start = time.perf_counter()
    while time.perf_counter() - start < SECONDS:
        for _ in range(200):
            b = a @ b
            b /= np.abs(b).max()
        n += 200
    return n / (time.perf_counter() - start)


def memory_kernel(_: int) -> float:
    """Copies of 256 MB arrays: bytes moved per second."""
    src = np.ones(32 * 1024 * 1024)
    dst = np.empty_like(src)
    n = 0
    start = time.perf_counter()
    while time.perf_counter() - start < SECONDS:
        np.copyto(dst, src)
        n += 1
    return 2 * src.nbytes * n / (time.perf_counter() - start)


def main() -> None:
    print("| kernel | one process alone | each of two at once | 2-rank speed-up ceiling |")
    print("|---|---|---|---|")
    for name, kernel, unit in (
        ("compute (48x48 matrix products)", compute_kernel, "products/s"),
        ("memory (256 MB copies)", memory_kernel, "GB/s"),
    ):
        with ProcessPoolExecutor(max_workers=2) as pool:
            alone = list(pool.map(kernel, [0]))[0]
            pair = list(pool.map(kernel, [0, 1]))
        scale = 1e-9 if unit == "GB/s" else 1.0
        each = float(np.mean(pair))
        print(f"| {name} | {alone * scale:.3g} {unit} | {each * scale:.3g} {unit} | {2 * each / alone:.2f} |")
    print()


if __name__ == "__main__":
    main()
