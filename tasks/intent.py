"""Intent tasks: guard an operator request (``lucid_core.agent.interpret``) and search the
operating point it asks for (``lucid_core.problem.search``), each evaluation an ``evaluate-point``
task (cached on content). Nothing is committed here; the flow upserts the rows.

``radio_map_id`` is a ``radio_maps`` id, or ``synthetic:CAPACITY_MBPS`` (docs/agent.md): the
stand-in evaluator, feasible iff robots x rate <= capacity, which writes no evaluations.
"""

from __future__ import annotations

from typing import Any, Optional

from tasks._common import lucid_task


def _interpret_key(p: dict) -> Any:
    cfg = p["cfg"]
    # same request, state, scene and parser settings -> same verdict (an LLM backend is read once)
    return [p["request"], p["radio_map_id"], p.get("state"), cfg.agent, cfg.problem.robots, cfg.problem.rate_mbps]


@lucid_task(name="interpret-intent", key=_interpret_key, code=("lucid_core.agent", "lucid_core.lake.records"))
def interpret_intent(cfg: Any, request: str, radio_map_id: str, state: Optional[dict] = None) -> dict:
    """Parse and guard ``request`` against ``state`` ({robots, rate_mbps, scene}; default from
    ``[problem]``) with the limits of the scene's nav graph.

    Returns ``{"intent_id", "accepted", "verdict" (dict), "state" (dict), "search_state"
    (``SearchState`` or None), "row" (the ``intents`` row)}``.
    """
    from lucid_core.agent import OperatingState, interpret, limits_from_config, make_parser
    from lucid_core.lake import intent_record
    from lucid_core.problem.outcome import synthetic_capacity

    st = (OperatingState.from_data(state) if state is not None else
          OperatingState(robots=cfg.problem.robots, rate_mbps=cfg.problem.rate_mbps, scene=radio_map_id))
    nodes = None
    if synthetic_capacity(radio_map_id, "radio_map_id") is None:
        from tasks.twin import load_environment

        nodes = int(len(load_environment(cfg, radio_map_id).graph.positions))
    lim = limits_from_config(cfg, nodes, known_scenes=[st.scene, radio_map_id])
    v = interpret(request, st, make_parser(cfg.agent), lim, max_chars=cfg.agent.max_request_chars,
                  repair=cfg.agent.repair)
    parsed = v.to_json_dict()
    row = intent_record(request, st.model_dump(), parsed, status=v.status, reason=v.reason,
                        backend=cfg.agent.backend, model=cfg.agent.model)
    accepted = v.status == "accepted"
    return {"intent_id": row["intent_id"], "accepted": accepted, "verdict": parsed, "state": st.model_dump(),
            "search_state": v.guarded.search_state() if accepted else None, "row": row}


@lucid_task(name="search-intent", cache=False)
def search_intent(cfg: Any, search_state: Any, state: dict, radio_map_id: str, intent_id: str,
                  seed: Optional[int] = None) -> dict:
    """Run the operating-point search of an accepted intent on ``radio_map_id``.

    Each point is an ``evaluate-point`` task (wireless CBS + RRM; plain CBS when the intent
    forbids rerouting) seeded with ``seed`` (default ``problem.seed``). Not cached itself: its
    evaluations are. Returns ``{"search": SearchResult dict, "rows": evaluations rows,
    "state": the state after (moved to the result when feasible)}``.
    """
    from lucid_core.agent import OperatingState
    from lucid_core.problem.search import search
    from lucid_core.problem.outcome import PointOutcome, synthetic_capacity
    from tasks.evaluate import evaluate_point

    planner = cfg.planner.method if search_state.reroute_allowed else "cbs"
    s = cfg.problem.seed if seed is None else int(seed)
    cap = synthetic_capacity(radio_map_id, "radio_map_id")
    rows: list[dict] = []

    def point(n: int, r: float) -> Any:
        if cap is not None:
            return PointOutcome.synthetic(n, r, cap)
        out = evaluate_point(cfg, radio_map_id, robots=n, rate_mbps=r, planner=planner, seed=s,
                             source="evaluate_intent", intent_id=intent_id)
        rows.append(out["row"])
        return PointOutcome.of_row(out["row"])  # the row carries the verdict and the diagnosis

    res = search(search_state, point)
    st = OperatingState.from_data(state)
    new = st.moved(robots=res.robots, rate_mbps=res.rate_mbps) if res.feasible else st
    return {"search": res.to_dict(), "rows": rows, "state": new.model_dump()}
