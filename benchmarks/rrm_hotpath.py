"""Hot-path timing of ``solve_slot(..., validate=False)``: best of 5 passes over fixed slots.

    .venv/bin/python benchmarks/rrm_hotpath.py
    PYTHONPATH=/path/to/other/tree .venv/bin/python benchmarks/rrm_hotpath.py   # before/after

Best-of-5 per cell (mean ms per slot over the cell's slots) is less sensitive to a shared, loaded
machine than a median of single calls; run both trees back to back, twice, and compare.
"""

from __future__ import annotations

import time

import numpy as np

from lucid_core.rrm import solve_slot
from lucid_core.rrm.synthetic import random_instance

KW = dict(bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20)


def main() -> None:
    rng = np.random.default_rng(5)
    cells = {"4x2": [random_instance(rng, 4, 2) for _ in range(50)],
             "8x4": [random_instance(rng, 8, 4) for _ in range(30)],
             "16x4": [random_instance(rng, 16, 4) for _ in range(20)]}
    for g, r in cells["4x2"][:2]:  # compile / load the cache
        for m in ("alternating", "paper"):
            solve_slot(g, r, validate=False, method=m, **KW)
    print("| I x B | method | best-of-5 mean ms/slot | feasible |")
    print("|---|---|---|---|")
    for name, slots in cells.items():
        for m in ("alternating", "paper"):
            best, feas = np.inf, 0
            for _ in range(5):
                t0 = time.perf_counter()
                res = [solve_slot(g, r, validate=False, method=m, **KW) for g, r in slots]
                best = min(best, (time.perf_counter() - t0) / len(slots) * 1e3)
                feas = sum(x.feasible for x in res)
            print(f"| {name} | {m} | {best:.4f} | {feas}/{len(slots)} |")


if __name__ == "__main__":
    main()
