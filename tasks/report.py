"""Report task: ``lucid_core.report.build_report`` (never cached: the page must show the lake as it
is now, so a nightly run always rebuilds it)."""

from __future__ import annotations

from typing import Any, Optional

from tasks._common import lucid_task


@lucid_task(name="build-report", cache=False)
def build_report_task(cfg: Any, out_dir: Optional[str] = None, results_dir: Optional[str] = None) -> dict:
    """Build the report; returns {"index": path of index.html, "manifest": its report.json}."""
    import json
    from pathlib import Path

    from lucid_core.report import build_report, default_out_dir

    index = build_report(cfg, out_dir or default_out_dir(cfg), results_dir)
    return {"index": str(index), "manifest": json.loads((Path(index).parent / "report.json").read_text())}
