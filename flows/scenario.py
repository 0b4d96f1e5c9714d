"""``scenario``: a sweep on one twin (planners x robot counts x rates), the paper's comparison of
LUCID (wireless CBS) with Separated TP/RRM (CBS then RRM), archived in ``evaluations``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config


@flow(name="scenario", log_prints=True)
def scenario(
    radio_map_id: str,
    planners: list[str] = ["cbs", "wcbs"],  # noqa: B006 (Prefect parameters must be JSON defaults)
    robots: list[int] = [8],  # noqa: B006
    rates_mbps: list[float] = [3.0, 6.0, 9.0, 12.0, 15.0],  # noqa: B006
    seed: Optional[int] = None,
    source: str = "scenario",
    config: Optional[str] = None,
    sets: Optional[list[str]] = None,
) -> list[dict]:
    """Evaluate every (planner, robots, rate) with the same seeded starts/goals per robot count;
    all rows are committed in one upsert after every evaluation succeeded. Returns the metrics."""
    from tasks.evaluate import evaluate_point
    from tasks.lake import upsert_rows

    cfg = flow_config(config, sets)
    s = cfg.problem.seed if seed is None else int(seed)
    futures = [
        evaluate_point.submit(cfg, radio_map_id, robots=int(n), rate_mbps=float(r), planner=p, seed=s, source=source)
        for n in robots for r in rates_mbps for p in planners
    ]
    outs = [f.result() for f in futures]
    upsert_rows(cfg, "evaluations", [o["row"] for o in outs])
    get_run_logger().info("scenario: %d evaluations on %s", len(outs), radio_map_id[:12])
    return [dict(o["metrics"], evaluation_id=o["row"]["evaluation_id"]) for o in outs]
