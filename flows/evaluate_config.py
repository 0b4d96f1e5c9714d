"""``evaluate_config``: one operating point cfg(u) on a twin -> wireless CBS + RRM -> ``evaluations``."""

from __future__ import annotations

from typing import Optional

from prefect import flow

from flows._config import flow_config


@flow(name="evaluate_config", log_prints=True)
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
    """Evaluate one cfg(u) (defaults from ``[problem]`` and ``[planner]``); returns its metrics
    and ``evaluation_id``. Robots' starts/goals are sampled from ``seed`` unless given."""
    from tasks.evaluate import evaluate_point
    from tasks.lake import upsert_rows

    cfg = flow_config(config, sets)
    out = evaluate_point(
        cfg, radio_map_id,
        robots=cfg.problem.robots if robots is None else int(robots),
        rate_mbps=cfg.problem.rate_mbps if rate_mbps is None else float(rate_mbps),
        planner=planner or cfg.planner.method,
        seed=cfg.problem.seed if seed is None else int(seed),
        starts=starts, goals=goals, source=source, intent_id=intent_id,
    )
    upsert_rows(cfg, "evaluations", [out["row"]])
    return {"evaluation_id": out["row"]["evaluation_id"], **out["metrics"]}
