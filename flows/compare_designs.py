"""``compare_designs``: LUCID against Separated TP/RRM in closed-loop execution on one twin
(seeds x robot counts x rates), every trial in the lake's ``trials`` table, the summary as a
Prefect table artifact. The same stage as ``lucid eval compare``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger
from pydantic import Field
from typing_extensions import Annotated

from flows._config import flow_config


@flow(name="compare_designs", log_prints=True)
def compare_designs(
    radio_map_id: Annotated[str, Field(description="radio map id of the twin (lucid twin build prints it)")],
    robots: Annotated[list[int], Field(description="robot counts, e.g. [8, 16]")] = [8, 16],  # noqa: B006
    rates_mbps: Annotated[list[float], Field(description="required uplink rates, Mbit/s")] = [3.0, 6.0, 9.0, 12.0, 15.0],  # noqa: B006
    seeds: Annotated[int, Field(description="seeds per (robots, rate): 1..N", ge=1)] = 5,
    designs: Annotated[list[str], Field(description="designs: separated, lucid")] = ["separated", "lucid"],  # noqa: B006
    first_seed: Annotated[int, Field(description="the first seed (starts and goals); seeds run from it", ge=0)] = 1,
    config: Optional[str] = None,
    sets: Optional[list[str]] = None,
) -> list[dict]:
    """Run every trial as a cached task, upsert all rows once they ran, publish the summary."""
    import json

    from lucid_core.eval.compare import Trial, check_request, summarize
    from tasks.compare import run_trial_task
    from tasks.lake import upsert_rows
    from tasks.twin import load_environment

    cfg = flow_config(config, sets)
    check_request(load_environment(cfg, radio_map_id), designs, robots, rates_mbps, seeds, cfg.nav.d_min_m)
    futures = [run_trial_task.submit(cfg, radio_map_id, d, int(k), float(r), int(s))
               for k in robots for r in rates_mbps for s in range(int(first_seed), int(first_seed) + int(seeds)) for d in designs]
    rows = [f.result() for f in futures]
    upsert_rows(cfg, "trials", rows)
    trials = [Trial(r["design"], r["robots"], r["rate_mbps"], r["seed"], [], [], committed=r["committed"],
                    outcome=r["outcome"], metrics=json.loads(r["metrics_json"])) for r in rows]
    summary = summarize(trials)
    try:
        from prefect.artifacts import create_table_artifact

        create_table_artifact(key="compare-designs", table=summary,
                              description=f"LUCID vs Separated TP/RRM on {radio_map_id[:12]}")
    except Exception as e:  # an artifact is a view; the lake rows are the result
        get_run_logger().warning("no summary artifact: %s", e)
    get_run_logger().info("compare_designs: %d trials on %s", len(rows), radio_map_id[:12])
    return summary
