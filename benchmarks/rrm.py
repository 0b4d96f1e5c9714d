"""RRM validator benchmark: per-slot latency and agreement with the exhaustive oracle.

    .venv/bin/python benchmarks/rrm.py [--slots 100] [--small 200] [--results [DIR]]

Latency: median wall time of ``solve_slot(..., validate=False)`` (the planner's hot call) on
random indoor slots (lucid_core.rrm.synthetic: 5.8 GHz, log-distance + walls, 3-15 Mbit/s),
for both methods. Agreement: on ``--small`` random slots with I in 3..8, B in 2..4 (rates scaled
x1/x2/x4 for a feasible/infeasible mix), the share of oracle-feasible slots the search also
solves, and the median/max relative sum-PSD gap on those. ``--results``: also write the agreement
table as the result file ``rrm_oracle`` (docs/results/ by default) for ``lucid report``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from lucid_core.rrm import oracle, solve_slot
from lucid_core.rrm.synthetic import random_instance

KW = dict(bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20)


def latency(n_slots: int) -> None:
    print("| I | B | method | median ms | p90 ms | feasible | median ms feasible | median ms infeasible |")
    print("|---|---|---|---|---|---|---|---|")
    for n in (4, 8, 16, 20, 32):
        for b in (2, 4, 8):
            rng = np.random.default_rng(1000 * n + b)
            slots = [random_instance(rng, n, b) for _ in range(n_slots)]
            for method in ("alternating", "paper"):
                ts, ok = [], []
                for g, r in slots:
                    t0 = time.perf_counter()
                    res = solve_slot(g, r, method=method, validate=False, **KW)
                    ts.append(time.perf_counter() - t0)
                    ok.append(res.feasible)
                ts, ok = np.array(ts) * 1e3, np.array(ok)
                mf = f"{np.median(ts[ok]):.3f}" if ok.any() else "-"
                mi = f"{np.median(ts[~ok]):.3f}" if (~ok).any() else "-"
                print(f"| {n} | {b} | {method} | {np.median(ts):.3f} | {np.percentile(ts, 90):.3f}"
                      f" | {ok.mean():.0%} | {mf} | {mi} |")


def agreement(n_small: int) -> list[dict]:
    rng = np.random.default_rng(42)
    slots = []
    for _ in range(n_small):
        n, b = int(rng.integers(3, 9)), int(rng.integers(2, 5))
        slots.append(random_instance(rng, n, b, rate_scale=float(rng.choice([1, 2, 4]))))
    t0 = time.perf_counter()
    oracles = [oracle(g, r, validate=False, **KW) for g, r in slots]
    t_or = (time.perf_counter() - t0) / n_small
    n_feas = sum(o.feasible for o in oracles)
    print(f"\n{n_small} small slots (I 3-8, B 2-4): oracle feasible on {n_feas}, "
          f"mean oracle time {t_or * 1e3:.1f} ms")
    print("| method | found feasible / oracle feasible | share | median gap | p90 gap | max gap |"
          " false feasible |")
    print("|---|---|---|---|---|---|---|")
    rows = []
    for method in ("alternating", "paper"):
        found, gaps, false_feas = 0, [], 0
        for (g, r), o in zip(slots, oracles):
            ls = solve_slot(g, r, method=method, validate=False, **KW)
            if o.feasible and ls.feasible:
                found += 1
                gaps.append(ls.objective / o.objective - 1)
            false_feas += ls.feasible and not o.feasible
        gaps = np.array(gaps)
        print(f"| {method} | {found}/{n_feas} | {found / max(n_feas, 1):.1%} | "
              f"{np.median(gaps):.2%} | {np.percentile(gaps, 90):.2%} | {gaps.max():.2%} | "
              f"{false_feas} |")
        rows.append({"method": method, "slots": n_small, "oracle_feasible": n_feas, "found_feasible": found,
                     "share_found": found / max(n_feas, 1), "median_gap": float(np.median(gaps)),
                     "p90_gap": float(np.percentile(gaps, 90)), "max_gap": float(gaps.max()),
                     "false_feasible": false_feas, "oracle_mean_ms": t_or * 1e3})
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--slots", type=int, default=100, help="random slots per (I, B) cell")
    ap.add_argument("--small", type=int, default=200, help="small slots for the oracle")
    ap.add_argument("--results", nargs="?", const="", default=None, metavar="DIR",
                    help="write the agreement table as result file rrm_oracle (default folder docs/results)")
    args = ap.parse_args()
    solve_slot(*random_instance(np.random.default_rng(0), 4, 2), **KW)  # compile / load cache
    oracle(*random_instance(np.random.default_rng(0), 3, 2), **KW)
    latency(args.slots)
    rows = agreement(args.small)
    if args.results is not None:
        sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
        from lucid_core.eval.results import write_result

        path = write_result(
            "rrm_oracle", rows, title="RRM association search against the exhaustive oracle (small slots)",
            command=" ".join(["python", "benchmarks/rrm.py", *sys.argv[1:]]), out_dir=args.results or None,
            paper={"claim": "the RRM association search is compared with a small-instance exhaustive oracle "
                            "(Sec. VI); the paper gives no number"},
            notes=f"{args.small} random slots, I 3-8 robots, B 2-4 BSs, rates x1/x2/x4; gap = sum-PSD objective "
                  "of the search / oracle - 1 on slots both solve")
        print(f"\nresult file: {path}")


if __name__ == "__main__":
    main()
