"""``evaluate_config``: one operating point cfg(u) on a twin -> wireless CBS + RRM -> ``evaluations``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config, radio_map_id_of
from flows._errors import fails_cleanly


@flow(name="evaluate_config", log_prints=True)
@fails_cleanly
def evaluate_config(
    radio_map_id: str,
    robots: Optional[int] = None,
    rate_mbps: Optional[float] = None,
    planner: Optional[str] = None,
    seed: Optional[int] = None,
    starts: Optional[list[int]] = None,
    goals: Optional[list[int]] = None,
    source: str = "evaluate_config",
    intent_id: Optional[str] = None,
    config: Optional[str] = None,
    sets: Optional[list[str]] = None,
) -> dict:
    """Evaluate one operating point (robots, rate) on a twin: plan, verify every slot with the RRM
    validator, archive the evaluation; returns its metrics and ``evaluation_id``.

    Publishes the point as a table artifact and its radio map with the trajectories as a figure.

    Args:
        radio_map_id: the twin's radio map: twin name, radio-map id or unique id prefix (see `lucid twin list`).
        robots: number of robots; empty: `problem.robots` of the config.
        rate_mbps: required uplink rate per robot, Mbit/s; empty: `problem.rate_mbps`.
        planner: cbs or ecbs (CBS then RRM, Separated TP/RRM), wcbs or wecbs (wireless, LUCID); empty: `planner.method`.
        seed: seed of the sampled starts and goals; empty: `problem.seed`.
        starts: start node ids, one per robot; empty: sampled from the seed.
        goals: goal node ids, one per robot; empty: sampled from the seed.
        source: provenance tag stored with the row (set by other flows).
        intent_id: the intent this evaluation belongs to (set by evaluate_intent).
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from flows._artifacts import publish_evaluation_figure, publish_points
    from tasks.evaluate import evaluate_point
    from tasks.lake import upsert_rows

    log = get_run_logger()
    cfg = flow_config(config, sets)
    radio_map_id = radio_map_id_of(cfg, radio_map_id)  # a name or prefix -> the full id
    n = cfg.problem.robots if robots is None else int(robots)
    r = cfg.problem.rate_mbps if rate_mbps is None else float(rate_mbps)
    p = planner or cfg.planner.method
    log.info("evaluate: %d robots at %g Mbit/s with %s on radio map %s", n, r, p, radio_map_id)
    out = evaluate_point(cfg, radio_map_id, robots=n, rate_mbps=r, planner=p,
                         seed=cfg.problem.seed if seed is None else int(seed),
                         starts=starts, goals=goals, source=source, intent_id=intent_id)
    eid = out["row"]["evaluation_id"]
    m = out["metrics"]
    log.info("evaluated: %s (%s), %d/%d RRM-infeasible slots, runtime %.2f s", "verified" if m["verified"]
             else "not verified", m["failure_mode"] or m["outcome"], m["rrm_infeasible_slots"], m["n_slots"],
             m["runtime_s"])
    upsert_rows(cfg, "evaluations", [out["row"]])
    log.info("lake: evaluation %s archived", eid)
    publish_points("evaluate-config", [dict(m, evaluation_id=eid)],
                   f"{n} robots at {r:g} Mbit/s with {p} on {radio_map_id}")
    publish_evaluation_figure(cfg, eid)
    return {"evaluation_id": eid, **m}
