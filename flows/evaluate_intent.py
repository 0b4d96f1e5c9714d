"""``evaluate_intent``: operator request -> guarded intent -> operating-point search on a twin,
every evaluation verified by wireless CBS + the RRM validator -> ``intents`` and ``evaluations``."""

from __future__ import annotations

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
    under the guards, search the operating point it asks for on ``radio_map_id`` (a radio-map id,
    or ``synthetic:CAPACITY_MBPS``, the stand-in of docs/agent.md) and archive the intent and every
    evaluation. Returns the verdict, the search result and the new state."""
    from tasks.intent import interpret_intent, search_intent
    from tasks.lake import upsert_rows

    cfg = flow_config(config, list(sets or []) + ([f"agent.backend={backend}"] if backend else []))
    it = interpret_intent(cfg, request, radio_map_id, state)
    upsert_rows(cfg, "intents", [it["row"]])
    log = get_run_logger()
    if not it["accepted"]:
        log.info("intent %s: %s (%s)", it["intent_id"][:12], it["verdict"]["verdict"], it["verdict"]["reason"])
        return {"intent_id": it["intent_id"], "verdict": it["verdict"], "search": None, "state": it["state"]}
    out = search_intent(cfg, it["search_state"], it["state"], radio_map_id, it["intent_id"], seed)
    if out["rows"]:
        upsert_rows(cfg, "evaluations", out["rows"])
    res = out["search"]
    log.info("intent %s: %s after %d evaluations", it["intent_id"][:12],
             f"{res['robots']} robots at {res['rate_mbps']} Mbps" if res["feasible"] else "infeasible",
             res["n_evaluations"])
    return {"intent_id": it["intent_id"], "verdict": it["verdict"], "search": res, "state": out["state"]}
