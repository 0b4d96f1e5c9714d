"""Maximum achievable uplink rate per robot against the robot count (paper Sec. VI).

    .venv/bin/python benchmarks/max_rate.py [--robots 4,8,12,16,20] [--seeds 1-3] [--time-limit 5]
        [--methods cbs,ecbs,wcbs,wecbs,wcbs-lns] [--twin RADIO_MAP_ID]

For each instance and method, the largest rate on a 0.5 Mbit/s grid in [0.5, 30] with a verified
plan: a plan that the RRM validator accepts at every slot (for CBS/ECBS, their radio-blind plan
checked afterwards). Found by bisection, which assumes that feasibility falls with the rate (true
of the RRM, nearly so of the planners within a time limit). 0 = not even 0.5 Mbit/s. Environment:
MovingAI warehouse-10-20-10-2-1 with the analytic channel, or a twin with ``--twin``. Prints the
median over seeds.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from benchmarks.rescue import movingai_env, movingai_instances, random_instances, twin_env  # noqa: E402
from lucid_core.config import load_config  # noqa: E402
from lucid_core.planning import RrmSlotValidator, plan  # noqa: E402

METHODS = {"cbs": ("cbs", "paper"), "ecbs": ("ecbs", "paper"), "wcbs": ("wcbs", "paper"),
           "wecbs": ("wecbs", "paper"), "wcbs-lns": ("wcbs", "lns"), "wcbs-window": ("wcbs", "window"),
           "wcbs-staged": ("wcbs", "staged"), "wecbs-staged": ("wecbs", "staged")}


def verified(g, ch, G, st, go, rate, method, cfg, d_min, limit) -> bool:
    meth, br = METHODS[method]
    v = RrmSlotValidator(g, ch, rate * 1e6, cfg.rrm, node_gains=G)
    r = plan(g, st, go, meth, w=cfg.planner.w, validator=v if meth.startswith("w") else None, d_min_m=d_min,
             time_limit_s=limit, branching=br, wireless_window=cfg.planner.wireless_window)
    if not r.solved:
        return False
    return v.validate(r.paths) is None


def max_rate(g, ch, G, st, go, method, cfg, d_min, limit) -> float:
    lo, hi = 0, 60  # grid index: rate = 0.5 * k Mbit/s
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if verified(g, ch, G, st, go, 0.5 * mid, method, cfg, d_min, limit):
            lo = mid
        else:
            hi = mid - 1
    return 0.5 * lo


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", default="4,8,12,16,20")
    ap.add_argument("--seeds", default="1-3")
    ap.add_argument("--time-limit", type=float, default=5.0)
    ap.add_argument("--methods", default="cbs,ecbs,wcbs,wecbs,wcbs-lns")
    ap.add_argument("--twin", default=None)
    ap.add_argument("--set", dest="sets", action="append", default=[])
    a = ap.parse_args()
    cfg = load_config(None, a.sets)
    lo, _, hi = a.seeds.partition("-")
    seeds = list(range(int(lo), int(hi or lo) + 1))
    methods = a.methods.split(",")
    name, g, ch, d_min = twin_env(cfg, a.twin) if a.twin else movingai_env(cfg)
    G = ch.gains(g.positions)
    print(f"\n### Maximum achievable rate per robot (Mbit/s, median over seeds {a.seeds}) on {name}, "
          f"time limit {a.time_limit:g} s per plan\n")
    print("| robots | " + " | ".join(methods) + " |")
    print("|---|" + "---|" * len(methods))
    for k in [int(x) for x in a.robots.split(",")]:
        inst = list(random_instances(g, k, seeds, d_min) if a.twin else movingai_instances(g, k, seeds))
        cells = []
        for m in methods:
            xs = [max_rate(g, ch, G, st, go, m, cfg, d_min, a.time_limit) for _, (st, go) in inst]
            print(f"{k} {m}: {xs}", file=sys.stderr, flush=True)
            cells.append(f"{statistics.median(xs):g}")
        print(f"| {k} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
