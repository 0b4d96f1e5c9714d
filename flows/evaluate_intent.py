"""``evaluate_intent``: operator request -> guarded intent -> operating-point search on a twin,
every evaluation verified by wireless CBS + the RRM validator -> ``intents`` and ``evaluations``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config, radio_map_id_of
from flows._errors import fails_cleanly


@flow(name="evaluate_intent", log_prints=True)
@fails_cleanly
def evaluate_intent(
    request: str,
    radio_map_id: str,
    state: Optional[dict] = None,
    backend: Optional[str] = None,
    seed: Optional[int] = None,
    config: Optional[str] = None,
    sets: Optional[list[str]] = None,
) -> dict:
    """Parse ``request`` against ``state`` under the guards, search the operating point it asks for
    and archive the intent and every evaluation. Returns the verdict, the search result and the
    new state.

    Publishes every point the search evaluated as a table artifact and the chosen point's radio
    map with the trajectories as a figure.

    Args:
        request: the operator's request in plain words, e.g. "Fix 8 robots and give them the highest uplink rate".
        radio_map_id: the twin's radio map: twin name, radio-map id or unique id prefix (see `lucid twin list`), or synthetic:CAPACITY_MBPS (docs/agent.md).
        state: the fleet's current state {robots, rate_mbps, scene}; empty: from `[problem]`.
        backend: intent parser backend: embedded, openai or anthropic; empty: `agent.backend`.
        seed: seed of the starts and goals of every evaluated point; empty: `problem.seed`.
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from flows._artifacts import publish_evaluation_figure, publish_table
    from tasks.intent import interpret_intent, search_intent
    from tasks.lake import upsert_rows

    log = get_run_logger()
    cfg = flow_config(config, list(sets or []) + ([f"agent.backend={backend}"] if backend else []))
    radio_map_id = radio_map_id_of(cfg, radio_map_id)  # a name or prefix -> the full id
    log.info("intent: parsing %r with the %s backend", request, cfg.agent.backend)
    it = interpret_intent(cfg, request, radio_map_id, state)
    upsert_rows(cfg, "intents", [it["row"]])
    log.info("intent %s: %s (%s)", it["intent_id"][:12], it["verdict"]["verdict"], it["verdict"]["reason"])
    if not it["accepted"]:
        return {"intent_id": it["intent_id"], "verdict": it["verdict"], "search": None, "state": it["state"]}
    log.info("intent %s: searching the operating point on radio map %s", it["intent_id"][:12], radio_map_id)
    out = search_intent(cfg, it["search_state"], it["state"], radio_map_id, it["intent_id"], seed)
    if out["rows"]:
        upsert_rows(cfg, "evaluations", out["rows"])
        log.info("lake: %d evaluations archived", len(out["rows"]))
    res = out["search"]
    log.info("intent %s: %s after %d evaluations", it["intent_id"][:12],
             f"{res['robots']} robots at {res['rate_mbps']} Mbit/s" if res["feasible"] else "infeasible",
             res["n_evaluations"])
    rows = out["rows"] if len(out["rows"]) == len(res["evaluations"]) else [{}] * len(res["evaluations"])
    table = [{"stage": e["stage"], "robots": e["robots"], "rate_mbps": e["rate_mbps"], "feasible": e["feasible"],
              "failure_mode": e["failure_mode"], "rrm_infeasible_slots": r.get("rrm_infeasible_slots"),
              "power_psd_sum": r.get("power_psd_sum"), "distance_m": r.get("distance_m"),
              "evaluation_id": r.get("evaluation_id")} for e, r in zip(res["evaluations"], rows)]
    publish_table("evaluate-intent", table, f"{request!r} on {radio_map_id}: "
                  + (f"{res['robots']} robots at {res['rate_mbps']} Mbit/s" if res["feasible"] else "infeasible"))
    chosen = [r for r in out["rows"] if r["feasible"] and r["n_robots"] == res["robots"]
              and r["rate_mbps"] == res["rate_mbps"]]
    if res["feasible"] and chosen:
        publish_evaluation_figure(cfg, chosen[-1]["evaluation_id"])
    return {"intent_id": it["intent_id"], "verdict": it["verdict"], "search": res, "state": out["state"]}
