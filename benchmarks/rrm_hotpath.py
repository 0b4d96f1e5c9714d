"""Hot-path timing of ``solve_slot(..., validate=False)``: best of 5 passes over fixed slots; then
the batched least power (``rrm.least_power_batch``) in its two callers: the planner's certificate
(``RrmSlotValidator.certify``) and the surrogate's ``_least_power_ratio`` feature.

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
    batched(rng)


def _best_of(fn, reps: int = 300) -> float:
    """Fastest of ``reps`` single calls (s): on a shared machine the minimum is the call that no
    other process interrupted."""
    best = np.inf
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def batched(rng: np.random.Generator, n_slots: int = 64) -> None:
    """Certificate and surrogate feature over ``n_slots`` slots of random indoor instances."""
    from types import SimpleNamespace

    from lucid_core.config.rrm import RrmConfig
    from lucid_core.planning.wireless import RrmSlotValidator
    from lucid_core.surrogate.features import _least_power_ratio

    print()
    print(f"| I x B | certify ms / {n_slots} slots | certified | feature ms / {n_slots} slots |")
    print("|---|---|---|---|")
    cfg = RrmConfig(bandwidth_hz=KW["bandwidth_hz"], rho_max=KW["rho_max"], noise_psd=KW["noise_psd"])
    for I, B in ((4, 2), (8, 4), (16, 4)):
        inst = [random_instance(rng, I, B) for _ in range(n_slots)]
        G = np.stack([g for g, _ in inst])                  # [S, I, B]
        rates = inst[0][1]
        v = RrmSlotValidator(None, None, rates, cfg, node_gains=G.reshape(n_slots * I, B))
        slots = np.arange(n_slots * I).reshape(n_slots, I)
        ok = v.certify(slots, rates)
        t_cert = _best_of(lambda: v.certify(slots, rates))
        g = G.transpose(1, 0, 2)                            # [I, T, B] as the features hold it
        a = g.argmax(axis=2)
        onehot = np.eye(B)[a]
        own = np.take_along_axis(g, a[..., None], 2)[..., 0]
        w = rates[:, None] / np.log2(1.0 + own * cfg.rho_max / cfg.noise_psd)
        cand = SimpleNamespace(rates_bps=rates, bandwidth_hz=cfg.bandwidth_hz, noise_psd=cfg.noise_psd,
                               rho_max=cfg.rho_max)
        t_feat = _best_of(lambda: _least_power_ratio(g, a, w, onehot, cand))
        print(f"| {I}x{B} | {t_cert * 1e3:.3f} | {int(ok.sum())}/{n_slots} | {t_feat * 1e3:.3f} |")


if __name__ == "__main__":
    main()
