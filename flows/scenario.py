"""``scenario``: a sweep on one twin (planners x robot counts x rates), the paper's comparison of
LUCID (wireless CBS) with Separated TP/RRM (CBS then RRM), archived in ``evaluations``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config, radio_map_id_of
from flows._errors import fails_cleanly


@flow(name="scenario", log_prints=True)
@fails_cleanly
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
    all rows are committed in one upsert after every evaluation succeeded. Returns the metrics.

    Publishes every evaluated point as one table artifact.

    Args:
        radio_map_id: the twin's radio map: twin name, radio-map id or unique id prefix (see `lucid twin list`).
        planners: planners to compare: cbs, ecbs (Separated TP/RRM), wcbs, wecbs (LUCID).
        robots: robot counts, e.g. [8, 16].
        rates_mbps: required uplink rates per robot, Mbit/s.
        seed: seed of the starts and goals (the same for every planner and rate); empty: `problem.seed`.
        source: provenance tag stored with the rows (set by other flows).
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from flows._artifacts import publish_points
    from tasks.evaluate import evaluate_point
    from tasks.lake import upsert_rows

    log = get_run_logger()
    cfg = flow_config(config, sets)
    radio_map_id = radio_map_id_of(cfg, radio_map_id)  # a name or prefix -> the full id
    s = cfg.problem.seed if seed is None else int(seed)
    log.info("scenario: %d planner(s) x %d robot count(s) x %d rate(s) on radio map %s, seed %d",
             len(planners), len(robots), len(rates_mbps), radio_map_id, s)
    futures = [
        evaluate_point.submit(cfg, radio_map_id, robots=int(n), rate_mbps=float(r), planner=p, seed=s, source=source)
        for n in robots for r in rates_mbps for p in planners
    ]
    outs = [f.result() for f in futures]
    log.info("scenario: %d evaluations done, %d verified", len(outs), sum(bool(o["metrics"]["verified"]) for o in outs))
    upsert_rows(cfg, "evaluations", [o["row"] for o in outs])
    log.info("lake: %d evaluations archived", len(outs))
    res = [dict(o["metrics"], evaluation_id=o["row"]["evaluation_id"]) for o in outs]
    publish_points("scenario", res, f"scenario on {radio_map_id}: {len(res)} points")
    return res
