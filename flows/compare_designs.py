"""``compare_designs``: LUCID against Separated TP/RRM in closed-loop execution on one twin
(seeds x robot counts x rates), every trial in the lake's ``trials`` table, the summary as a
Prefect table artifact. The same stage as ``lucid eval compare``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger
from pydantic import Field
from typing_extensions import Annotated

from flows._config import flow_config, radio_map_id_of
from flows._errors import fails_cleanly


@flow(name="compare_designs", log_prints=True)
@fails_cleanly
def compare_designs(
    radio_map_id: Annotated[str, Field(description="the twin's radio map: twin name, radio-map id or unique id "
                                                   "prefix (see `lucid twin list`)")],
    robots: Annotated[list[int], Field(description="robot counts, e.g. [8, 16]")] = [8, 16],  # noqa: B006
    rates_mbps: Annotated[list[float], Field(description="required uplink rates per robot, Mbit/s")] = [3.0, 6.0, 9.0, 12.0, 15.0],  # noqa: B006
    seeds: Annotated[int, Field(description="seeds per (robots, rate): 1..N", ge=1)] = 5,
    designs: Annotated[list[str], Field(description="designs: separated, lucid")] = ["separated", "lucid"],  # noqa: B006
    first_seed: Annotated[int, Field(description="the first seed (starts and goals); seeds run from it", ge=0)] = 1,
    config: Annotated[Optional[str], Field(description="path of a LUCID TOML config (internal)")] = None,
    sets: Annotated[Optional[list[str]], Field(description="config overrides section.key=value (internal)")] = None,
) -> list[dict]:
    """Run every closed-loop trial as a cached task, upsert all rows once they ran, publish the
    summary (one row per design, robot count and rate) as a table artifact."""
    import json

    from flows._artifacts import publish_table
    from flows._runners import parallel
    from lucid_core.eval.compare import Trial, check_request, summarize
    from tasks.compare import run_trial_task
    from tasks.lake import upsert_rows
    from tasks.twin import load_environment

    log = get_run_logger()
    cfg = flow_config(config, sets)
    radio_map_id = radio_map_id_of(cfg, radio_map_id)  # a name or prefix -> the full id
    check_request(load_environment(cfg, radio_map_id), designs, robots, rates_mbps, seeds, cfg.nav.d_min_m)
    log.info("compare_designs: %s x robots %s x rates %s x %d seed(s) on radio map %s", designs, robots, rates_mbps,
             seeds, radio_map_id)
    with parallel(cfg) as pool:  # pipeline.task_runner: threads, sequential or Dask (flows._runners)
        futures = [pool.submit(run_trial_task, cfg, radio_map_id, d, int(k), float(r), int(s))
                   for k in robots for r in rates_mbps for s in range(int(first_seed), int(first_seed) + int(seeds))
                   for d in designs]
        rows = [f.result() for f in futures]
    log.info("compare_designs: %d trials executed", len(rows))
    upsert_rows(cfg, "trials", rows)
    log.info("lake: %d trials archived", len(rows))
    trials = [Trial(r["design"], r["robots"], r["rate_mbps"], r["seed"], [], [], committed=r["committed"],
                    outcome=r["outcome"], metrics=json.loads(r["metrics_json"])) for r in rows]
    summary = summarize(trials)
    publish_table("compare-designs", summary, f"LUCID vs Separated TP/RRM on {radio_map_id}")
    return summary
