"""LUCID vs Separated TP/RRM in closed-loop execution, beside the paper's numbers.

    .venv/bin/python benchmarks/compare.py [--robots 8,16] [--rates 3,6,9,12,15] [--seeds 5]
        [--twin RADIO_MAP_ID] [--figure out.png] [--results [DIR]] [--set key=value ...]

Without ``--twin``: the MovingAI warehouse-10-20-10-2-1 with the analytic channel ([planner]
analytic_*); with it, a twin's radio map from the lake (the same stage as ``lucid eval compare``).
Prints the summary (means over seeds, 95 % CI half-widths) and the paper's values. ``--results``:
also write the summary as the result file ``comparison_movingai`` / ``comparison_<twin>`` with its
figure (docs/results/ by default) for ``lucid report``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from lucid_core.config import load_config  # noqa: E402

PAPER = {8: "goal ratio 1.0 vs ~0.5; job throughput ~1.9x", 16: "goal ratio 1.0 vs ~0; job throughput >10x; "
         "failure rate 0.00-0.38 vs 0.88-0.95"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", default="8,16")
    ap.add_argument("--rates", default="3,6,9,12,15")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--twin", default=None)
    ap.add_argument("--figure", default=None)
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--results", nargs="?", const="", default=None, metavar="DIR",
                    help="write the summary and its figure as result file comparison_<env> (default docs/results)")
    a = ap.parse_args()
    from lucid_core.eval.results import DEFAULT_DIR

    tag = "movingai" if a.twin is None else "twin_" + "".join(c for c in a.twin if c.isalnum())[:12]
    results_dir = None if a.results is None else Path(a.results or DEFAULT_DIR)
    if results_dir is not None and a.figure is None:
        a.figure = str(results_dir / f"comparison_{tag}.png")
    cfg = load_config(None, a.sets)
    from lucid_core.eval.compare import run_comparison

    env = None
    if a.twin is None:
        from benchmarks.rescue import movingai_env
        from lucid_core.problem import Environment

        _, g, ch, _ = movingai_env(cfg)
        env = Environment(graph=g, channel=ch, env_id="movingai-warehouse-10-20-10-2-1-analytic")
    t0 = time.perf_counter()
    res = run_comparison(cfg, a.twin or "", ["separated", "lucid"], [int(x) for x in a.robots.split(",")],
                         [float(x) for x in a.rates.split(",")], a.seeds, figure_path=a.figure, record=a.twin is not None,
                         env=env, progress=lambda t: print(f"{t.design} {t.robots} {t.rate_mbps:g} s{t.seed}: {t.outcome}, "
                                                           f"committed {len(t.committed)}, plan {t.plan_runtime_s:.1f}s",
                                                           file=sys.stderr, flush=True))
    print(f"\n### {res['radio_map_id']}: {a.seeds} seeds, branching {cfg.planner.branching}, "
          f"plan time limit {cfg.eval.plan_time_limit_s:g} s, {time.perf_counter() - t0:.0f} s\n")
    print("| robots | Mbit/s | design | committed | goal ratio (requested) | job thr. | service Mbit/s | "
          "failure rate | tx dBm | distance m | deadlocks | timeouts | LUCID/Sep. job |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in res["summary"]:
        ratio = r.get("job_throughput_ratio")
        print(f"| {r['robots']} | {r['rate_mbps']:g} | {r['design']} | {r['committed_mean']:.1f} | "
              f"{r['goal_reaching_ratio']:.2f} +- {r['goal_reaching_ratio_ci95']:.2f} ({r['goal_reaching_ratio_requested']:.2f}) | "
              f"{r['qos_job_throughput']:.1f} | {r['qos_service_throughput_mbps']:.1f} | "
              f"{r['rrm_failure_rate']:.2f} | {r['transmit_power_dbm']:.1f} | {r['distance_travelled_m']:.1f} | "
              f"{r['deadlocks']} | {r['timeouts']} | {'-' if ratio is None else f'{ratio:.2f}x'} |")
    print("\nPaper (Sec. VI): " + "; ".join(f"{k} robots: {v}" for k, v in PAPER.items()))
    if results_dir is not None:
        from lucid_core.eval.results import write_result

        fig = Path(a.figure)
        path = write_result(
            f"comparison_{tag}", res["summary"], title=f"LUCID vs Separated TP/RRM on {res['radio_map_id']}",
            command=" ".join(["python", "benchmarks/compare.py", *sys.argv[1:]]), out_dir=results_dir,
            twin_ids=[a.twin] if a.twin else [], figures=[fig.name] if fig.parent.resolve() == results_dir.resolve() else [],
            paper={f"{k} robots": v for k, v in PAPER.items()},
            notes=f"{a.seeds} seeds, branching {cfg.planner.branching}, plan time limit {cfg.eval.plan_time_limit_s:g} s; "
                  "means over seeds, *_ci95 = 95 % t half-widths")
        print(f"\nresult file: {path}")


if __name__ == "__main__":
    main()
