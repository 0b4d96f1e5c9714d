"""Rescue benchmark: wireless planners on the instances where planning routes alone fails.

    .venv/bin/python benchmarks/rescue.py [--robots 8,16,20] [--rates 3,6,9,12,15] [--scenarios 1-10]
        [--time-limit 10] [--twin RADIO_MAP_ID_OR_NAME] [--results [DIR]]

An instance (scenario, robot count, rate) enters the table when its start and goal configurations
are radio-feasible (so a planner can help) and the CBS plan fails the RRM validator at some slot
(so planning the routes alone did not). Every wireless variant then gets ``--time-limit`` seconds;
"rescued" means a plan that the RRM validator accepted at every slot (re-checked here, with an
independent validator instance, and checked for Type-I conflicts). Environments: the MovingAI
warehouse-10-20-10-2-1 with the analytic channel ([planner] analytic_*), and, with ``--twin``, a
twin's radio map and nav graph from the lake (random distinct start/goal nodes per seed).
Prints markdown; medians over the rescued instances. ``--results``: also write the table as the
result file ``rescue_movingai`` / ``rescue_<radio map>`` (docs/results/ by default) for ``lucid report``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import numpy as np  # noqa: E402

from lucid_core.config import load_config  # noqa: E402
from lucid_core.planning import RrmSlotValidator, plan  # noqa: E402
from lucid_core.planning.conflicts import ConflictModel, pad_paths  # noqa: E402

VARIANTS = [("WCBS paper", "wcbs", "paper"), ("WCBS window", "wcbs", "window"), ("WCBS run", "wcbs", "run"),
            ("WCBS pair", "wcbs", "culprit_pair"), ("WECBS paper", "wecbs", "paper"),
            ("WECBS penalty", "wecbs", "penalty"), ("WCBS reserve", "wcbs", "reserve"),
            ("WECBS reserve", "wecbs", "reserve"), ("WCBS lns", "wcbs", "lns"), ("WECBS lns", "wecbs", "lns"),
            ("WECBS shadow", "wecbs", "shadow"), ("WCBS staged", "wcbs", "staged"), ("WECBS staged", "wecbs", "staged")]


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def med(xs):
    return statistics.median(xs) if xs else float("nan")


def movingai_env(cfg):
    from lucid_core.channel import AnalyticChannel, grid_bs_layout
    from lucid_core.nav import NavGraph, load_movingai_map

    pc, cs = cfg.planner, cfg.nav.cell_size_m
    m = load_movingai_map(REPO.parent / "shared/benchmarks/movingai/warehouse-10-20-10-2-1.map")
    g = NavGraph.from_grid(m.free, cs)
    ch = AnalyticChannel(grid_bs_layout(m.width * cs, m.height * cs, pc.analytic_n_bs),
                         exponent=pc.analytic_exponent, ref_loss_db=pc.analytic_ref_loss_db,
                         wall_loss_db=pc.analytic_wall_loss_db, blocked=~m.free, cell_size=cs, dz_m=pc.analytic_dz_m)
    return "MovingAI warehouse-10-20-10-2-1, analytic channel", g, ch, cfg.nav.d_min_m


def movingai_instances(g, k, seeds):
    from lucid_core.nav import load_movingai_scen, scenario_nodes

    d = REPO.parent / "shared/benchmarks/movingai"
    for sc in seeds:
        yield sc, scenario_nodes(g, load_movingai_scen(d / f"warehouse-10-20-10-2-1-random-{sc}.scen", k))


def twin_env(cfg, ref):
    from lucid_core.eval.environment import environment_from_lake

    env = environment_from_lake(cfg, ref)
    return f"twin {env.radio_map_id[:12]}", env.graph, env.channel, cfg.nav.d_min_m


def random_instances(g, k, seeds, d_min):
    from lucid_core.problem import sample_starts_goals

    for sc in seeds:
        yield sc, sample_starts_goals(g, k, seed=sc, d_min_m=d_min)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", default="8,16,20")
    ap.add_argument("--rates", default="3,6,9,12,15")
    ap.add_argument("--scenarios", default="1-10", help="scenario ids / seeds, e.g. 1-10 or 1,2,3")
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--twin", default=None, help="radio map id or name in the lake (default: MovingAI)")
    ap.add_argument("--variants", default=None, help="comma-separated names from the list (default: all)")
    ap.add_argument("--passing", action="store_true",
                    help="instead: the instances whose CBS plan passes the validator; runtime of each variant")
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--results", nargs="?", const="", default=None, metavar="DIR",
                    help="write the table as a result file rescue_<env> (default folder docs/results)")
    a = ap.parse_args()
    cfg = load_config(None, a.sets)
    robots = [int(x) for x in a.robots.split(",")]
    rates = [float(x) for x in a.rates.split(",")]
    if "-" in a.scenarios:
        lo, hi = a.scenarios.split("-")
        seeds = list(range(int(lo), int(hi) + 1))
    else:
        seeds = [int(x) for x in a.scenarios.split(",")]
    variants = VARIANTS if not a.variants else [v for v in VARIANTS if v[2] in a.variants.split(",") or v[0] in a.variants.split(",")]
    name, g, ch, d_min = twin_env(cfg, a.twin) if a.twin else movingai_env(cfg)
    G = ch.gains(g.positions)
    near = g.nodes_within(d_min) if d_min else None
    cm = ConflictModel(g.positions, near, d_min)
    print(f"\n### Rescue on {name}: robots {robots}, rates {rates} Mbit/s, seeds {a.scenarios}, "
          f"time limit {a.time_limit:g} s, d_min {d_min} m\n")
    rows = {}
    for k in robots:
        inst = list(random_instances(g, k, seeds, d_min) if a.twin else movingai_instances(g, k, seeds))
        for R in rates:
            rate = R * 1e6
            for sc, (st, go) in inst:
                v0 = RrmSlotValidator(g, ch, rate, cfg.rrm, node_gains=G)
                rr = np.full(k, rate)
                if not (v0.check_slot(np.asarray(st), rr)[0] and v0.check_slot(np.asarray(go), rr)[0]):
                    continue
                r = plan(g, st, go, "cbs", d_min_m=d_min, time_limit_s=60)
                if not r.solved or (v0.validate(r.paths) is None) != a.passing:
                    continue
                log(f"instance k={k} R={R} seed={sc}: CBS plan {'passes' if a.passing else 'rejected'}")
                for vname, meth, br in variants:
                    v = RrmSlotValidator(g, ch, rate, cfg.rrm, node_gains=G)
                    t = time.perf_counter()
                    res = plan(g, st, go, meth, w=cfg.planner.w, validator=v, d_min_m=d_min,
                               time_limit_s=a.time_limit, branching=br, wireless_window=cfg.planner.wireless_window)
                    dt = time.perf_counter() - t
                    ok = False
                    if res.solved:
                        P = pad_paths(res.paths)
                        check = RrmSlotValidator(g, ch, rate, cfg.rrm, node_gains=G, certificate=False)
                        ok = check.validate(P.tolist()) is None and not cm.all_conflicts(P)
                        if not ok:
                            log(f"  !! {vname} returned an unverified plan")
                    rows.setdefault((k, vname), []).append((ok, dt, res.sum_of_costs / max(r.sum_of_costs, 1) if ok else None))
                    log(f"  {vname}: {'rescued' if ok else res.reason} {dt:.2f}s")
    if a.passing:
        print("Instances whose CBS plan passes the RRM validator: wireless planning time\n")
    print("| robots | variant | instances | rescued | share | median s (rescued) | max s | median SoC / CBS SoC |")
    print("|---|---|---|---|---|---|---|---|")
    table = []
    for k in robots:
        for vname, _, _ in variants:
            xs = rows.get((k, vname), [])
            n = len(xs)
            ok = [x for x in xs if x[0]]
            ts = [x[1] for x in ok]
            print(f"| {k} | {vname} | {n} | {len(ok)} | {len(ok) / n if n else float('nan'):.0%} | "
                  f"{med(ts):.3f} | {max(ts) if ts else float('nan'):.3f} | {med([x[2] for x in ok]):.3f} |")
            table.append({"robots": k, "variant": vname, "instances": n, "rescued": len(ok),
                          "share": len(ok) / n if n else float("nan"), "median_s_rescued": med(ts),
                          "max_s": max(ts) if ts else float("nan"), "median_soc_over_cbs": med([x[2] for x in ok])})
    if a.results is not None:
        write_table(a, name, table)


def write_table(a, env_name: str, table: list[dict]) -> None:
    """The printed table as the result file ``rescue_<env>`` (lucid_core.eval.results)."""
    from lucid_core.eval.results import write_result

    tag = "movingai" if not a.twin else "twin_" + "".join(c for c in a.twin if c.isalnum())[:12]
    what = "passing CBS plans: wireless planning time" if a.passing else "rescue of rejected CBS plans"
    path = write_result(
        f"rescue_{tag}" + ("_passing" if a.passing else ""), table, title=f"Rescue on {env_name}: {what}",
        command=" ".join(["python", "benchmarks/rescue.py", *sys.argv[1:]]), out_dir=a.results or None,
        twin_ids=[a.twin] if a.twin else [],
        paper={"claim": "link-aware planners (wireless CBS/ECBS) route robots around Type-II wireless conflicts that "
                        "CBS then RRM cannot fix (Sec. V); the paper gives no rescue table"},
        notes=f"robots {a.robots}, rates {a.rates} Mbit/s, seeds {a.scenarios}, time limit {a.time_limit:g} s per "
              "variant; an instance enters when its starts and goals are radio-feasible and the CBS plan fails "
              "the RRM validator; rescued = verified at every slot by an independent validator")
    print(f"\nresult file: {path}")


if __name__ == "__main__":
    main()
