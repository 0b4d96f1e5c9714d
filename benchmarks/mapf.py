"""MAPF benchmarks: CBS / ECBS on MovingAI warehouse-10-20-10-2-1, and the paper's wireless table.

    .venv/bin/python benchmarks/mapf.py --table mapf [--quick]
    .venv/bin/python benchmarks/mapf.py --table wireless [--quick]

Table 1 (mapf): random scenarios 1-5, agents in {10, 25, 50, 100, 150, 200}; success within the
time limit (60 s), median runtime and sum of costs of the solved, for CBS and ECBS (w = 1.2, 1.5).
A method that solves none of the instances at k agents is not run at larger k (marked "-").
Table 2 (wireless): 4..20 robots, 3..15 Mbit/s, 4 BSs, analytic channel with the [planner]
analytic_* parameters and the [rrm] defaults, 0.5 m cells; per cell: success of CBS, ECBS, wireless
CBS (paper, culprit-pair and window branching) and wireless ECBS (paper and penalty), median runtimes, and the share
of CBS / ECBS plans the RRM validator rejects. "Success" for CBS/ECBS means a plan that also passes
the validator. Prints markdown; medians over the instances of one run.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from lucid_core.channel import AnalyticChannel, grid_bs_layout  # noqa: E402
from lucid_core.config import load_config  # noqa: E402
from lucid_core.nav import NavGraph, load_movingai_map, load_movingai_scen, scenario_nodes  # noqa: E402
from lucid_core.planning import RrmSlotValidator, plan  # noqa: E402
import numpy as np  # noqa: E402

DATA = REPO.parent / "shared" / "benchmarks" / "movingai"
MAP = "warehouse-10-20-10-2-1"
SCENS = None
ROBOTS = None


def med(xs):
    return statistics.median(xs) if xs else float("nan")


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def mapf_table(quick: bool, time_limit: float):
    m = load_movingai_map(DATA / f"{MAP}.map")
    g = NavGraph.from_grid(m.free, 1.0)
    ks = [10, 25, 50, 100] if quick else [10, 25, 50, 100, 150, 200]
    scens = [1, 2] if quick else [1, 2, 3, 4, 5]
    methods = [("CBS", "cbs", 1.0), ("ECBS w=1.2", "ecbs", 1.2), ("ECBS w=1.5", "ecbs", 1.5)]
    print(f"\n### CBS / ECBS on {MAP} (time limit {time_limit:.0f} s, scenarios {scens})\n")
    print("| agents | method | solved | median runtime s | max runtime s | median SoC | SoC / LB |")
    print("|---|---|---|---|---|---|---|")
    dead = set()
    for k in ks:
        for name, meth, w in methods:
            if name in dead:
                print(f"| {k} | {name} | - | - | - | - | - |")
                continue
            rt, soc, ratio, ok = [], [], [], 0
            for sc in scens:
                st, go = scenario_nodes(g, load_movingai_scen(DATA / f"{MAP}-random-{sc}.scen", k))
                r = plan(g, st, go, meth, w=w, time_limit_s=time_limit)
                log(f"{k} {name} scen {sc}: {r.solved} {r.reason} {r.runtime_s:.2f}s soc={r.sum_of_costs}")
                if r.solved:
                    ok += 1
                    rt.append(r.runtime_s)
                    soc.append(r.sum_of_costs)
                    ratio.append(r.sum_of_costs / max(r.lower_bound, 1))
            if ok == 0:
                dead.add(name)
            print(f"| {k} | {name} | {ok}/{len(scens)} | {med(rt):.3f} | {max(rt) if rt else float('nan'):.3f} "
                  f"| {med(soc):.0f} | {med(ratio):.4f} |", flush=True)


def wireless_table(quick: bool, time_limit: float):
    cfg = load_config(None, [])
    pc = cfg.planner
    cs = cfg.nav.cell_size_m
    m = load_movingai_map(DATA / f"{MAP}.map")
    g = NavGraph.from_grid(m.free, cs)
    bs = grid_bs_layout(m.width * cs, m.height * cs, pc.analytic_n_bs)
    ch = AnalyticChannel(bs, exponent=pc.analytic_exponent, ref_loss_db=pc.analytic_ref_loss_db,
                         wall_loss_db=pc.analytic_wall_loss_db, blocked=~m.free, cell_size=cs, dz_m=pc.analytic_dz_m)
    G = ch.gains(g.positions)  # per-node gains, shared by every validator below
    robots = ROBOTS or [4, 8, 12, 16, 20]
    rates = [3, 9, 15] if quick else [3, 6, 9, 12, 15]
    scens = SCENS or ([1, 2, 3] if quick else [1, 2, 3, 4, 5])
    print(f"\n### Wireless planners on {MAP} ({cs} m cells, {len(bs)} BSs, n={pc.analytic_exponent}, "
          f"wall {pc.analytic_wall_loss_db} dB, PL0 {pc.analytic_ref_loss_db} dB, B={cfg.rrm.bandwidth_hz/1e6:.0f} MHz, "
          f"rho_max={cfg.rrm.rho_max:g} W/Hz, N0={cfg.rrm.noise_psd:g} W/Hz; time limit {time_limit:.0f} s; "
          f"scenarios {scens})\n")
    W = [("wcbs", "wcbs", "paper", "WCBS"), ("wpair", "wcbs", "culprit_pair", "WCBS-pair"),
         ("wwin", "wcbs", "window", "WCBS-window"), ("wecbs", "wecbs", "paper", "WECBS"),
         ("wepen", "wecbs", "penalty", "WECBS-penalty")]
    keys = ["cbs", "ecbs"] + [x[0] for x in W]
    names = ["CBS", "ECBS"] + [x[3] for x in W]
    print("| robots | Mbps | ends feasible | CBS ok (rej.) | ECBS ok (rej.) | " + " | ".join(f"{x[3]} ok" for x in W)
          + " | med. ms " + " / ".join(names) + " |")
    print("|---|---|---|---|---|" + "---|" * len(W) + "---|")
    per_robot, per_robot_ends = {}, {}
    for k in robots:
        inst = [scenario_nodes(g, load_movingai_scen(DATA / f"{MAP}-random-{sc}.scen", k)) for sc in scens]
        for R in rates:
            rate = R * 1e6
            cnt = {x: 0 for x in ["ends", "rc", "re"] + keys}
            rts = {x: [] for x in keys}
            for st, go in inst:
                v0 = RrmSlotValidator(g, ch, rate, cfg.rrm, node_gains=G)
                rr = np.full(k, rate)
                ends = v0.check_slot(np.asarray(st), rr)[0] and v0.check_slot(np.asarray(go), rr)[0]
                cnt["ends"] += ends
                for key, meth, w in (("cbs", "cbs", 1.0), ("ecbs", "ecbs", 1.5)):
                    r = plan(g, st, go, meth, w=w, time_limit_s=time_limit)
                    rej = r.solved and RrmSlotValidator(g, ch, rate, cfg.rrm, node_gains=G).validate(r.paths) is not None
                    rts[key].append(r.runtime_s)  # planning only; the check is not part of CBS/ECBS
                    cnt[key] += r.solved and not rej
                    cnt["rc" if key == "cbs" else "re"] += rej
                for key, meth, br, _ in W:
                    v = RrmSlotValidator(g, ch, rate, cfg.rrm, node_gains=G)
                    r = plan(g, st, go, meth, w=1.5, validator=v, time_limit_s=time_limit, branching=br,
                             wireless_window=pc.wireless_window)
                    rts[key].append(r.runtime_s)
                    cnt[key] += r.solved
                    if ends:
                        per_robot_ends.setdefault(k, {x: [] for x in keys}).setdefault(key, []).append(r.runtime_s)
                    log(f"{k} robots {R} Mbps {key}: {r.solved} {r.reason} {r.runtime_s:.3f}s calls={r.validator_calls}")
            n = len(inst)
            per_robot.setdefault(k, {x: [] for x in rts})
            for x in rts:
                per_robot[k][x] += rts[x]
            ms = " / ".join(f"{1e3 * med(rts[x]):.0f}" for x in keys)
            print(f"| {k} | {R} | {cnt['ends']}/{n} | {cnt['cbs']}/{n} ({cnt['rc']}) | {cnt['ecbs']}/{n} ({cnt['re']}) | "
                  + " | ".join(f"{cnt[x[0]]}/{n}" for x in W) + f" | {ms} |", flush=True)
    print("\nMedian runtime per robot count over all rates and scenarios (ms):\n")
    print("| robots | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for k, d in per_robot.items():
        print(f"| {k} | " + " | ".join(f"{1e3 * med(d[x]):.0f}" for x in keys) + " |")
    print("\nWireless planners only on instances whose start and goal configurations are radio-feasible "
          "(median ms, n instances):\n")
    print("| robots | n | " + " | ".join(x[3] for x in W) + " |")
    print("|---|---|" + "---|" * len(W))
    for k, d in per_robot_ends.items():
        print(f"| {k} | {len(d[W[0][0]])} | " + " | ".join(f"{1e3 * med(d[x[0]]):.0f}" for x in W) + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", choices=["mapf", "wireless", "both"], default="both")
    ap.add_argument("--quick", action="store_true", help="fewer sizes and scenarios")
    ap.add_argument("--scenarios", type=str, default=None, help="comma-separated scenario ids (overrides)")
    ap.add_argument("--time-limit", type=float, default=None,
                    help="seconds per instance (default 60 for mapf, 10 for wireless)")
    ap.add_argument("--robots", type=str, default=None, help="comma-separated robot counts of the wireless table")
    a = ap.parse_args()
    global SCENS, ROBOTS
    ROBOTS = [int(x) for x in a.robots.split(",")] if a.robots else None
    SCENS = [int(x) for x in a.scenarios.split(",")] if a.scenarios else None
    if a.table in ("mapf", "both"):
        mapf_table(a.quick, a.time_limit or 60.0)
    if a.table in ("wireless", "both"):
        wireless_table(a.quick, a.time_limit or 10.0)


if __name__ == "__main__":
    main()
