"""Labelling throughput and comparison trials on 1 vs 2 Dask workers (issue 19, items 1 and 6).

    $PY benchmarks/scaling.py [--points 48] [--grid 16] [--trial-seeds 4] [--out /tmp/scaling]

Runs the real flows (``generate_samples``, ``compare_designs``) on prefect-dask's ``DaskTaskRunner``
with a ``LocalCluster`` of 1 and of 2 spawned worker processes (``pipeline.task_runner = "dask"``),
and, for reference, on one thread (``sequential``). The twin is the analytic grid twin of the
tests (``tests/pipeline/ui_fixtures.py``: an open GRID x GRID m floor, 2 BSs, log-distance gain), so
the work is the planner + RRM validator of each point, not Sionna.

Throughput counts the task runs only: points (or trials) / (last task end - first task start), from the task
runs' times in the Prefect API, so the cluster's start-up (spawning workers, importing LUCID) is
left out; the flow's wall time, with it, is printed too. Every run labels the same points: the
cached results of the previous run are deleted first. One run each; the load averages of the
machine are printed beside the numbers (other jobs on it depress the 2-worker ratio).
"""

from __future__ import annotations

import argparse
import asyncio
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "pipeline"))


async def _task_span(flow_run_id, name: str) -> tuple[int, float]:
    from prefect.client.orchestration import get_client
    from prefect.client.schemas.filters import FlowRunFilter, FlowRunFilterId

    async with get_client() as client:
        trs = await client.read_task_runs(flow_run_filter=FlowRunFilter(id=FlowRunFilterId(any_=[flow_run_id])))
    trs = [t for t in trs if t.name.startswith(name) and t.start_time and t.end_time]
    return len(trs), (max(t.end_time for t in trs) - min(t.start_time for t in trs)).total_seconds()


def _forget(prefix: str) -> None:
    from prefect.settings import get_current_settings

    for f in Path(get_current_settings().results.local_storage_path).glob(f"{prefix}-*"):
        f.unlink()


def _run(fl, task_name: str, **params):
    from flows._states import task_states

    _forget(task_name)
    t0 = time.perf_counter()
    state = fl(return_state=True, **params)
    wall = time.perf_counter() - t0
    state.result()
    fr = state.state_details.flow_run_id
    task_states(fr)  # wait until every task state is final in the API
    n, span = asyncio.run(_task_span(fr, task_name))
    return n, span, wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", type=int, default=48, help="labelled points per run")
    ap.add_argument("--grid", type=int, default=16, help="grid twin side (m)")
    ap.add_argument("--batch", type=int, default=4, help="points per labelling task (surrogate.samples.batch)")
    ap.add_argument("--trial-seeds", type=int, default=4, help="seeds per (design, robots, rate) in the trials")
    ap.add_argument("--out", default="/tmp/scaling", help="scratch folder for the runs' lakes; emptied first")
    args = ap.parse_args()
    out = Path(args.out)
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    os.environ.pop("PREFECT_API_URL", None)  # a temporary server on a temporary database
    home = Path(tempfile.mkdtemp(prefix="scaling-prefect-"))
    os.environ.update(PREFECT_HOME=str(home), PREFECT_LOCAL_STORAGE_PATH=str(home / "results"),
                      PREFECT_LOGGING_HANDLERS_CONSOLE_LEVEL="WARNING",
                      PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS="300")

    from ui_fixtures import write_grid_radio_map

    from flows.compare_designs import compare_designs
    from flows.generate_samples import generate_samples

    rid = write_grid_radio_map(str(out / "lake"), n=args.grid)
    base = [f"pipeline.data_dir={out / 'data'}", f"pipeline.lake_root={out / 'lake'}", "pipeline.dask_timeout_s=120",
            "surrogate.samples.robots_min=4", "surrogate.samples.robots_max=10", "surrogate.samples.planner=wcbs",
            "surrogate.samples.time_limit_s=10", "planner.time_limit_s=10",
            f"surrogate.samples.batch={args.batch}"]
    runners = [("sequential (1 thread)", ["pipeline.task_runner=sequential"]),
               ("dask, 1 worker", ["pipeline.task_runner=dask", "pipeline.dask_workers=1"]),
               ("dask, 2 workers", ["pipeline.task_runner=dask", "pipeline.dask_workers=2"])]
    res: dict = {}
    for label, sets in runners:
        load0 = os.getloadavg()
        n, span, wall = _run(generate_samples, "evaluate-points", radio_map_ids=[rid], n=args.points, seed=11,
                             sets=base + sets)
        res[("labelling", label)] = (args.points, span, wall, load0)
        n, span, wall = _run(compare_designs, "compare-trial", radio_map_id=rid, robots=[6], rates_mbps=[3.0, 9.0],
                             seeds=args.trial_seeds, sets=base + sets)
        res[("trials", label)] = (n, span, wall, load0)  # one trial per task
    print(f"# grid twin {args.grid} x {args.grid} m, 2 BSs; {args.points} labelled points (wcbs, 4-10 robots) "
          f"in tasks of {args.batch}; "
          f"trials: 2 designs x 6 robots x 2 rates x {args.trial_seeds} seeds; {os.cpu_count()} cores")
    print(f"{'work':10s} {'runner':22s} {'items':>6s} {'task span s':>12s} {'per s':>7s} {'flow wall s':>12s} "
          f"{'vs 1 worker':>12s} {'load 1/5/15 at start':>22s}")
    for work in ("labelling", "trials"):
        one = res[(work, "dask, 1 worker")]
        for label, _ in runners:
            n, span, wall, ld = res[(work, label)]
            ratio = (n / span) / (one[0] / one[1])
            print(f"{work:10s} {label:22s} {n:6d} {span:12.1f} {n / span:7.2f} {wall:12.1f} {ratio:11.2f}x "
                  f"{' '.join(f'{v:.1f}' for v in ld):>22s}")
    print(f"# load averages at the end: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")


if __name__ == "__main__":
    main()
