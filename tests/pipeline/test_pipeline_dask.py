"""Flows on prefect-dask's ``DaskTaskRunner`` (``pipeline.task_runner = "dask"``), on a real
``LocalCluster`` of spawned worker processes, against the analytic grid twin (no Sionna).

- ``generate_samples`` on 2 Dask workers writes the same ``evaluations`` rows as the sequential run;
- a Dask worker killed (SIGKILL) while it labels leaves the lake consistent: Dask reruns the lost
  tasks on the other worker and the flow still writes every row once;
- an unreachable scheduler fails within ``pipeline.dask_timeout_s`` with one line naming it, and
  writes nothing.
"""

from __future__ import annotations

import logging
import os
import signal
import socket
import threading
import time
from pathlib import Path

import pytest
from ui_fixtures import write_grid_radio_map

from lucid_core.errors import LucidInputError
from lucid_core.lake import Lake

# Columns that depend on when and how fast a point ran, not on what was computed.
TIMING = {"created_at", "row_hash", "runtime_s", "plan_runtime_s", "rrm_runtime_s"}


def _sets(root: Path, *extra: str) -> list[str]:
    return [f"pipeline.data_dir={root / 'data'}", f"pipeline.lake_root={root / 'lake'}",
            "surrogate.samples.robots_min=2", "surrogate.samples.robots_max=4", "surrogate.samples.planner=wcbs",
            "surrogate.samples.time_limit_s=20", "surrogate.samples.batch=2", *extra]


def _forget_cached(task_prefix: str) -> None:
    """Delete the persisted results of ``task_prefix`` tasks, so the next run executes them
    (their cache keys do not hold the lake: without this a second lake would be served cached)."""
    from prefect.settings import get_current_settings

    store = Path(get_current_settings().results.local_storage_path)
    for f in store.glob(f"{task_prefix}-*"):
        f.unlink()


def _rows(root: Path) -> list[dict]:
    rows = Lake(str(root / "lake")).read("evaluations").to_pylist()
    return sorted(({k: v for k, v in r.items() if k not in TIMING and not k.endswith("_uri")} for r in rows),
                  key=lambda r: r["evaluation_id"])


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_dask_two_workers_write_the_same_rows_as_sequential(prefect_harness, tmp_path):
    from flows._states import run_flow
    from flows.generate_samples import generate_samples

    seq, dsk = tmp_path / "seq", tmp_path / "dask"
    rid = write_grid_radio_map(str(seq / "lake"))
    assert write_grid_radio_map(str(dsk / "lake")) == rid
    out_s, states_s, _ = run_flow(generate_samples, radio_map_ids=[rid], n=8, seed=3,
                                  sets=_sets(seq, "pipeline.task_runner=sequential"))
    _forget_cached("evaluate-points")
    out_d, states_d, _ = run_flow(generate_samples, radio_map_ids=[rid], n=8, seed=3,
                                  sets=_sets(dsk, "pipeline.task_runner=dask", "pipeline.dask_workers=2",
                                             "pipeline.dask_timeout_s=60"))
    # both runs labelled every point themselves (none served from the other's cache)
    assert states_s.get("Completed", 0) >= 4 and states_d.get("Completed", 0) >= 4, (states_s, states_d)
    assert out_s == out_d and out_d["samples"] == 8
    rows_s, rows_d = _rows(seq), _rows(dsk)
    assert len(rows_d) == 8 and len({r["evaluation_id"] for r in rows_d}) == 8
    assert rows_s == rows_d


def test_dask_worker_killed_mid_task_leaves_the_lake_consistent(prefect_harness, tmp_path):
    """Our own LocalCluster (pipeline.dask_address): one worker is SIGKILLed while tasks run."""
    from distributed import Client, LocalCluster

    from flows.generate_samples import generate_samples

    _forget_cached("evaluate-points")
    rid = write_grid_radio_map(str(tmp_path / "lake"), n=12)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        sets = _sets(tmp_path, f"pipeline.dask_address={cluster.scheduler_address}", "pipeline.task_runner=dask",
                     "surrogate.samples.robots_min=4", "surrogate.samples.robots_max=6")
        box: dict = {}
        t = threading.Thread(target=lambda: box.update(out=generate_samples(radio_map_ids=[rid], n=20, seed=5,
                                                                              sets=sets)))
        t.start()
        killed = None
        end = time.monotonic() + 120
        while killed is None and time.monotonic() < end and t.is_alive():
            busy = [w for w, ts in client.processing().items() if ts]
            if busy:  # a worker holds a task right now: kill its process, no clean shutdown
                pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
                os.kill(pid, signal.SIGKILL)
                killed = busy[0]
            time.sleep(0.05)
        t.join(300)
    assert killed is not None, "no worker was busy while the flow ran"
    assert box["out"]["samples"] == 20
    lake = Lake(str(tmp_path / "lake"))
    ids = [r["evaluation_id"] for r in lake.read("evaluations", columns=["evaluation_id"]).to_pylist()]
    assert len(ids) == 20 and len(set(ids)) == 20


def test_dask_unreachable_scheduler_fails_fast_and_writes_nothing(prefect_harness, tmp_path):
    from flows.generate_samples import generate_samples

    rid = write_grid_radio_map(str(tmp_path / "lake"))
    addr = f"tcp://127.0.0.1:{_free_port()}"
    t0 = time.monotonic()
    with pytest.raises(LucidInputError, match=rf"pipeline.dask_address: no Dask scheduler reachable at {addr}"):
        generate_samples(radio_map_ids=[rid], n=3, sets=_sets(tmp_path, "pipeline.task_runner=dask",
                                                               f"pipeline.dask_address={addr}",
                                                               "pipeline.dask_timeout_s=2"))
    assert time.monotonic() - t0 < 30
    assert Lake(str(tmp_path / "lake")).count("evaluations") == 0
