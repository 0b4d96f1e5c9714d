"""Run a flow and report what its tasks did (ran vs. served from cache), from the Prefect API."""

from __future__ import annotations

import asyncio
from collections import Counter
from typing import Any, Callable


async def _task_states(flow_run_id: Any) -> list[tuple[str, str]]:
    from prefect.client.orchestration import get_client
    from prefect.client.schemas.filters import FlowRunFilter, FlowRunFilterId, FlowRunFilterParentFlowRunId

    async with get_client() as client:
        # The run and its subflow runs (recursively): a parent flow's work happens in its subflows.
        ids, frontier = [flow_run_id], [flow_run_id]
        while frontier:
            kids = await client.read_flow_runs(
                flow_run_filter=FlowRunFilter(parent_flow_run_id=FlowRunFilterParentFlowRunId(any_=frontier)))
            frontier = [k.id for k in kids if k.id not in ids]
            ids.extend(frontier)
        trs = await client.read_task_runs(flow_run_filter=FlowRunFilter(id=FlowRunFilterId(any_=ids)))
        return [(t.name, t.state.name if t.state else "?") for t in trs]


_FINAL = {"Completed", "Cached", "Failed", "Crashed", "Cancelled", "TimedOut", "NotReady", "Paused"}


def task_states(flow_run_id: Any, settle_s: float = 15.0) -> list[tuple[str, str]]:
    """(task-run name, state name) of a flow run and its subflows ("Cached", "Completed", ...).

    Prefect 3 reports task states to the API asynchronously (events), so right after a flow
    returns some task runs can still read "Running": poll until every state is final.
    """
    import time

    end = time.monotonic() + settle_s
    while True:
        states = asyncio.run(_task_states(flow_run_id))
        if all(s in _FINAL for _, s in states) or time.monotonic() > end:
            return states
        time.sleep(0.25)


def run_flow(fl: Callable, **params: Any) -> tuple[Any, Counter, Any]:
    """Run ``fl``; return (result, Counter of task state names, flow run id). Failures re-raise."""
    state = fl(return_state=True, **params)
    fr_id = state.state_details.flow_run_id
    result = state.result()  # raises the flow's exception on failure
    return result, Counter(s for _, s in task_states(fr_id)), fr_id
