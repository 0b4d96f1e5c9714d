"""``evaluate_intent``: operator request -> guarded intent -> operating-point search on a twin,
every evaluation verified by wireless CBS + the RRM validator -> ``intents`` and ``evaluations``."""

from __future__ import annotations

import json
from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config


@flow(name="evaluate_intent", log_prints=True)
def evaluate_intent(
    request: str,
    radio_map_id: str,
    state: Optional[dict] = None,
    backend: Optional[str] = None,
    seed: Optional[int] = None,
    config: Optional[str] = None,
    sets: Optional[list[str]] = None,
) -> dict:
    """Parse ``request`` against ``state`` ({robots, rate_mbps, scene}; default from ``[problem]``)
    under the guards, search the operating point it asks for on ``radio_map_id`` and archive the
    intent and every evaluation. Returns the verdict, the search result and the new state."""
    from lucid_core.agent import OperatingState, interpret, limits_from_config, make_parser
    from lucid_core.lake.hashing import content_hash
    from lucid_core.problem.search import search
    from tasks.evaluate import evaluate_point
    from tasks.lake import upsert_rows
    from tasks.twin import load_environment

    cfg = flow_config(config, list(sets or []) + ([f"agent.backend={backend}"] if backend else []))
    st = (OperatingState.from_data(state) if state is not None else
          OperatingState(robots=cfg.problem.robots, rate_mbps=cfg.problem.rate_mbps, scene=radio_map_id))
    env = load_environment(cfg, radio_map_id)
    lim = limits_from_config(cfg, int(len(env.graph.positions)), known_scenes=[st.scene, radio_map_id])
    parser = make_parser(cfg.agent)
    v = interpret(request, st, parser, lim, max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
    parsed = v.to_json_dict()
    intent_id = content_hash(request, st.model_dump(), parsed, cfg.agent.backend, cfg.agent.model)
    upsert_rows(cfg, "intents", [{"intent_id": intent_id, "request": request, "parsed_json": json.dumps(parsed),
                                  "guard_verdict": v.status, "guard_reason": v.reason,
                                  "backend": cfg.agent.backend, "model": cfg.agent.model}])
    log = get_run_logger()
    if v.status != "accepted":
        log.info("intent %s: %s (%s)", intent_id[:12], v.status, v.reason)
        return {"intent_id": intent_id, "verdict": parsed, "search": None, "state": st.model_dump()}
    ss = v.guarded.search_state()
    planner = cfg.planner.method if ss.reroute_allowed else "cbs"
    s = cfg.problem.seed if seed is None else int(seed)
    rows: list[dict] = []

    class _Ev:  # what the search reads of one evaluation task's metrics
        def __init__(self, out: dict):
            row = out["row"]  # the evaluations row carries the verdict and the diagnosis
            self.feasible, self.failure_mode = bool(row.get("feasible")), row.get("failure_mode")
            self.culprit, self.slot = row.get("culprit"), row.get("slot")

    def point(n: int, r: float):
        out = evaluate_point(cfg, radio_map_id, robots=n, rate_mbps=r, planner=planner, seed=s,
                             source="evaluate_intent", intent_id=intent_id)
        rows.append(out["row"])
        return _Ev(out)

    res = search(ss, point)
    if rows:
        upsert_rows(cfg, "evaluations", rows)
    new = st.moved(robots=res.robots, rate_mbps=res.rate_mbps) if res.feasible else st
    log.info("intent %s: %s after %d evaluations", intent_id[:12],
             f"{res.robots} robots at {res.rate_mbps} Mbps" if res.feasible else "infeasible", res.n_evaluations)
    return {"intent_id": intent_id, "verdict": parsed, "search": res.to_dict(), "state": new.model_dump()}
