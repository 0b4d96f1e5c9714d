"""What a flow run publishes in the Prefect UI: its evaluated points as a table artifact, the
figure of an evaluation, and a markdown summary of a conversion or twin build.

Artifacts are a view of the result; the lake rows are the result. Publishing therefore never
fails a run: an error here is logged as a warning and the run goes on.

The figure is embedded in the markdown artifact as a small base64 PNG thumbnail, and the path
of the full-size PNG (under ``pipeline.data_dir/figures/evaluations``) is given beside it. Why
not only a ``file://`` link: the UI is usually opened from another machine than the one that
wrote the file, and browsers refuse to follow ``file://`` links from an ``http://`` page; the
embedded thumbnail (~20-40 kB) is seen wherever the UI is.
"""

from __future__ import annotations

import base64
import io
import math
import re
from pathlib import Path
from typing import Any, Iterable, Optional

# The columns of the evaluated-points table, in the order an operator reads them.
POINT_COLUMNS = ("planner", "robots", "rate_mbps", "verified", "outcome", "failure_mode", "rrm_infeasible_slots",
                 "n_slots", "mean_power_dbm", "distance_m", "runtime_s", "evaluation_id")


def artifact_key(*parts: Any) -> str:
    """A Prefect artifact key (lowercase letters, digits and dashes) built from ``parts``."""
    return re.sub(r"[^a-z0-9-]+", "-", "-".join(str(p) for p in parts).lower()).strip("-")[:100]


def _cell(v: Any) -> Any:
    # JSON has no NaN/inf: the UI table shows an empty cell for None.
    if isinstance(v, float):
        return None if not math.isfinite(v) else round(v, 3)
    return v


def point_rows(metrics: Iterable[dict]) -> list[dict]:
    """One table row per evaluated point (``EvalMetrics`` dicts with their ``evaluation_id``)."""
    return [{c: _cell(m.get(c)) for c in POINT_COLUMNS} for m in metrics]


def _logger():
    from prefect import get_run_logger

    return get_run_logger()


def publish_table(key: str, rows: list[dict], description: str) -> Optional[str]:
    """A table artifact under ``key``; returns its id (None when it could not be published)."""
    try:
        from prefect.artifacts import create_table_artifact

        return str(create_table_artifact(key=artifact_key(key), table=[{k: _cell(v) for k, v in r.items()}
                                                                     for r in rows], description=description))
    except Exception as e:  # a view, never the reason a run fails
        _logger().warning("no table artifact %s: %s", key, e)
        return None


def publish_points(key: str, metrics: Iterable[dict], description: str) -> Optional[str]:
    """The evaluated points of a run (feasible, failure mode, rate, power, ...) as a table artifact."""
    return publish_table(key, point_rows(metrics), description)


def publish_markdown(key: str, markdown: str, description: str) -> Optional[str]:
    try:
        from prefect.artifacts import create_markdown_artifact

        return str(create_markdown_artifact(key=artifact_key(key), markdown=markdown, description=description))
    except Exception as e:
        _logger().warning("no markdown artifact %s: %s", key, e)
        return None


def summary_markdown(title: str, fields: dict) -> str:
    """A two-column markdown table of ``fields`` under a heading (ids in full: they are what the
    other flows and commands accept)."""
    lines = [f"### {title}", "", "| | |", "|---|---|"]
    lines += [f"| {k} | `{v}` |" if isinstance(v, str) else f"| {k} | {v} |" for k, v in fields.items()]
    return "\n".join(lines) + "\n"


def _thumbnail_b64(png: Path, width_px: int = 480) -> str:
    from PIL import Image

    with Image.open(png) as im:
        im.thumbnail((width_px, width_px))
        buf = io.BytesIO()
        im.convert("RGB").save(buf, format="PNG", optimize=True)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def publish_evaluation_figure(cfg: Any, evaluation_id: str, title: Optional[str] = None) -> Optional[Path]:
    """Draw the evaluation's radio map with trajectories (``lucid_core.eval.figures.plot_evaluation``)
    under ``pipeline.data_dir/figures/evaluations/`` and publish it as a markdown artifact.
    Returns the PNG's path (None when it could not be drawn)."""
    from lucid_core.eval.figures import plot_evaluation
    from lucid_core.lake import Lake

    log = _logger()
    try:
        png = Path(cfg.pipeline.data_dir, "figures", "evaluations", f"{evaluation_id}.png").resolve()
        # The id is a content hash of the evaluation's inputs: a figure already drawn for it (a
        # cached rerun, the demo's second run) is the same figure, so it is not drawn again.
        if title is not None or not png.is_file():
            png = plot_evaluation(Lake.from_config(cfg), evaluation_id, png, title=title)
        md = (f"### Radio map with trajectories\n\nevaluation `{evaluation_id}`\n\n"
              f"![radio map with trajectories](data:image/png;base64,{_thumbnail_b64(png)})\n\n"
              f"full size: [{png}]({png.as_uri()}) (on the machine that ran the flow)\n")
    except Exception as e:
        log.warning("no figure for evaluation %s: %s", evaluation_id[:12], e)
        return None
    publish_markdown(f"evaluation-figure-{evaluation_id[:12]}", md, f"radio map + trajectories of {evaluation_id[:12]}")
    log.info("figure of evaluation %s: %s", evaluation_id[:12], png)
    return png


def report_markdown(index: str, manifest: dict) -> str:
    """The report run's artifact: a link to the page (a ``file://`` link works on the machine that
    built it; the path is given beside it) and one line per empty section with its reason."""
    p = Path(index)
    lines = ["### LUCID report", "", f"[{p}]({p.resolve().as_uri()}) (on the machine that ran the flow)", "",
             f"built {manifest.get('built_utc')} from git rev `{manifest.get('git_rev')}`, lake `{manifest.get('lake')}`, "
             f"{manifest.get('evaluations')} evaluations", ""]
    empty = [s for s in manifest.get("sections", []) if s.get("empty")]
    lines.append(f"{len(manifest.get('sections', []))} sections, {len(empty)} empty" + (":" if empty else ""))
    lines += [f"- **{s['title']}**: {s['empty']}" for s in empty]
    return "\n".join(lines) + "\n"
