"""Pipeline benchmark: lake upsert/read throughput and evaluate() per planner (medians of 5).

    .venv/bin/python benchmarks/pipeline.py
"""

from __future__ import annotations

import statistics
import tempfile
import time

from lucid_core.config import LucidConfig
from lucid_core.lake import Lake
from lucid_core.problem import OperatingPoint, evaluate, sample_starts_goals


def _rows(n: int, tag: str) -> list[dict]:
    return [{"evaluation_id": f"{tag}{i:06d}", "planner": "wcbs", "n_robots": 8, "rate_mbps": 6.0,
             "starts": list(range(8)), "goals": list(range(8, 16)), "feasible": True, "outcome": "verified",
             "paths": [[j, j + 8] for j in range(8)], "objective": float(i)} for i in range(n)]


def _median(fn, reps: int = 5) -> float:
    ts = []
    for r in range(reps):
        t = time.perf_counter()
        fn(r)
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def main() -> None:
    lake = Lake(tempfile.mkdtemp() + "/lake")
    n = 1000
    t_new = _median(lambda r: lake.upsert("evaluations", _rows(n, f"r{r}-")))
    t_same = _median(lambda r: lake.upsert("evaluations", _rows(n, "r0-")))
    t_read = _median(lambda r: lake.read("evaluations"))
    print(f"{'lake operation':<40} {'median s':>9} {'rows/s':>9}")
    print(f"{'upsert 1000 new rows (1 commit)':<40} {t_new:9.3f} {n / t_new:9.0f}")
    print(f"{'re-upsert 1000 identical rows (no commit)':<40} {t_same:9.3f} {n / t_same:9.0f}")
    print(f"{'read table (' + str(lake.count('evaluations')) + ' rows)':<40} {t_read:9.3f}")

    from lucid_core.surrogate.synthetic import grid_twin

    cfg = LucidConfig()
    env, _ = grid_twin("bench", shape=(10, 14), n_bs=2)
    print(f"\n{'evaluate() 8 robots, 10x14 grid, 2 BSs':<40} {'rate':>5} {'median s':>9} {'outcome':>15}")
    for rate in (20.0, 38.0):
        s, g = sample_starts_goals(env.graph, 8, seed=0, d_min_m=cfg.nav.d_min_m)
        op = OperatingPoint.from_config(cfg, s, g, rate_mbps=rate)
        for p in ("cbs", "wcbs"):
            evaluate(env, op, p, planner_cfg=cfg.planner, rrm_cfg=cfg.rrm)  # JIT warm-up
            out = {}
            t = _median(lambda r: out.setdefault("ev", evaluate(env, op, p, planner_cfg=cfg.planner, rrm_cfg=cfg.rrm)))
            print(f"{p:<40} {rate:5.0f} {t:9.3f} {out['ev'].outcome:>15}")


if __name__ == "__main__":
    main()
