"""``report``: the lake and the result files -> one static HTML page (``lucid report``), nightly on
``pipeline.report_cron`` so the page stays current. The run publishes a markdown artifact with the
page's path and which sections are empty, and why."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger
from pydantic import Field
from typing_extensions import Annotated

from flows._config import flow_config
from flows._errors import fails_cleanly


@flow(name="report", log_prints=True)
@fails_cleanly
def report(
    out_dir: Annotated[Optional[str], Field(description="report folder (empty: <pipeline.data_dir>/report); a "
                                                       "previous report there is replaced whole")] = None,
    results_dir: Annotated[Optional[str], Field(description="folder of result files (empty: docs/results of the "
                                                           "checkout)")] = None,
    config: Annotated[Optional[str], Field(description="path of a LUCID TOML config (internal)")] = None,
    sets: Annotated[Optional[list[str]], Field(description="config overrides section.key=value (internal)")] = None,
) -> dict:
    """Build the report and publish its path and its empty sections as a markdown artifact."""
    from flows._artifacts import publish_markdown, report_markdown
    from tasks.report import build_report_task

    cfg = flow_config(config, sets)
    res = build_report_task(cfg, out_dir, results_dir)
    sections = res["manifest"]["sections"]
    get_run_logger().info("report: %s (%d sections, %d empty)", res["index"], len(sections),
                          sum(bool(s["empty"]) for s in sections))
    publish_markdown("report", report_markdown(res["index"], res["manifest"]), "the LUCID report")
    return {"index": res["index"], "sections": len(sections), "empty": [s["title"] for s in sections if s["empty"]]}
