"""Where a flow runs its independent tasks: threads in the flow process, one at a time, or on Dask.

``pipeline.task_runner`` picks it (``threads`` | ``sequential`` | ``dask``). A flow's task runner
is fixed when its ``@flow`` is decorated, but the choice belongs to the run's config (a flow
parameter), so the parallel part of a flow enters ``parallel(cfg)`` and submits its tasks there::

    with parallel(cfg) as pool:
        futures = [pool.submit(evaluate_point, cfg, rid, ...) for ...]
        outs = [f.result() for f in futures]

``pool.submit`` is ``Task.submit`` on that runner: the task runs keep their parent flow run, cache
keys, retries and persisted results, whichever runner runs them. Dask runs use prefect-dask's
``DaskTaskRunner``: with ``pipeline.dask_address`` it connects to that scheduler; otherwise it
starts a ``LocalCluster`` of ``pipeline.dask_workers`` worker processes with one thread each.

Why worker *processes* started by ``spawn``: the labelling and trial tasks are pure-Python/numba
CPU work that holds the GIL, so threads would not scale; and a child *forked* from a process that
used deltalake panics in delta-rs's runtime, so the workers must not be forks. ``spawn`` is
distributed's default (``distributed.worker.multiprocessing-method``); ``dask_runner`` sets it
explicitly so that a user's dask config cannot switch it to fork.

Idempotence: the tasks submitted here return rows and never write the lake; the flow upserts
(merge on the primary key) once every future resolved. A task that Dask re-runs after a worker
died, or a duplicated run, therefore writes nothing twice, and a flow killed midway has written
nothing (its finished tasks are cached, so the rerun completes only the rest).
"""

from __future__ import annotations

import contextlib
import logging
import os
from typing import Any, Iterator

from prefect.utilities.callables import get_call_parameters


class Pool:
    """``submit(task, *args, **kwargs)`` -> ``PrefectFuture`` on an entered task runner."""

    def __init__(self, runner: Any, kind: str, workers: int | None):
        self.runner, self.kind, self.workers = runner, kind, workers

    def submit(self, task: Any, *args: Any, **kwargs: Any) -> Any:
        """Submit ``task(*args, **kwargs)``; what ``Task.submit`` does, on this pool's runner."""
        return self.runner.submit(task, get_call_parameters(task.fn, args, kwargs))


def _worker_env() -> dict[str, str]:
    """Environment of spawned Dask workers: the API this flow run reports to (also when it is the
    temporary server of a run without ``PREFECT_API_URL``: a worker must not start its own), the
    result storage, and the import path of the code."""
    from prefect.context import get_run_context
    from prefect.settings import get_current_settings

    s = get_current_settings()
    env = {"PREFECT_LOCAL_STORAGE_PATH": str(s.results.local_storage_path), "PREFECT_HOME": str(s.home)}
    api = s.api.url
    if not api:
        with contextlib.suppress(Exception):
            api = str(get_run_context().client.api_url)
    if api:
        env["PREFECT_API_URL"] = str(api).rstrip("/")
    for k in ("PYTHONPATH", "DRJIT_LIBLLVM_PATH", "DRJIT_CACHE_DIR", "DO_NOT_TRACK",
              "PREFECT_SERVER_ANALYTICS_ENABLED", "MLFLOW_DISABLE_TELEMETRY"):
        if os.environ.get(k):
            env[k] = os.environ[k]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # holds flows/, tasks/, lucid_core/
    env["PYTHONPATH"] = os.pathsep.join(p for p in (root, env.get("PYTHONPATH")) if p)
    return env


def dask_runner(cfg: Any):
    """prefect-dask's ``DaskTaskRunner`` of ``cfg.pipeline`` (not started)."""
    import dask
    from prefect_dask import DaskTaskRunner

    p = cfg.pipeline
    client_kwargs = {"timeout": f"{p.dask_timeout_s}s"}
    if p.dask_address:
        return DaskTaskRunner(address=p.dask_address, client_kwargs=client_kwargs)
    dask.config.set({"distributed.worker.multiprocessing-method": "spawn",
                     "distributed.deploy.lost-worker-timeout": "5s"})
    return DaskTaskRunner(
        cluster_class="distributed.LocalCluster",
        cluster_kwargs={"n_workers": p.dask_workers, "threads_per_worker": 1, "processes": True,
                        "host": "127.0.0.1", "dashboard_address": "127.0.0.1:0", "env": _worker_env(),
                        "timeout": f"{p.dask_timeout_s}s", "silence_logs": logging.ERROR},
        client_kwargs=client_kwargs)


def task_runner(cfg: Any) -> tuple[Any, int | None]:
    """(the task runner of ``cfg.pipeline.task_runner``, its worker count or None if unknown)."""
    from prefect.task_runners import ThreadPoolTaskRunner

    p = cfg.pipeline
    if p.task_runner == "dask":
        return dask_runner(cfg), None if p.dask_address else p.dask_workers
    n = 1 if p.task_runner == "sequential" else p.threads
    return ThreadPoolTaskRunner(max_workers=n), n


@contextlib.contextmanager
def parallel(cfg: Any) -> Iterator[Pool]:
    """Enter the task runner of ``cfg`` (a Dask cluster starts or is connected here) and yield a
    ``Pool``; leaving waits for nothing and shuts a LocalCluster down.

    Raises ``LucidInputError("pipeline.dask_address")`` naming the endpoint when the scheduler
    cannot be reached within ``pipeline.dask_timeout_s``, before any task ran (nothing written).
    """
    from lucid_core.errors import LucidInputError

    runner, n = task_runner(cfg)
    p = cfg.pipeline
    try:
        runner.__enter__()
        if p.task_runner == "dask":
            _ = runner.client  # prefect-dask connects lazily, on the first submit: fail here, before any task
    except (OSError, TimeoutError) as e:
        runner.__exit__(None, None, None)
        if p.task_runner == "dask" and p.dask_address:
            raise LucidInputError("pipeline.dask_address", f"no Dask scheduler reachable at {p.dask_address} "
                                  f"within {p.dask_timeout_s:g} s ({type(e).__name__})") from None
        raise LucidInputError("pipeline.dask_workers", f"the Dask LocalCluster of {p.dask_workers} worker(s) "
                              f"did not start within {p.dask_timeout_s:g} s ({e})") from None
    try:
        yield Pool(runner, p.task_runner, n)
    finally:
        runner.__exit__(None, None, None)
