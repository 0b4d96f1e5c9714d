"""Evaluation task: one operating point on one environment -> an ``evaluations`` row
(``lucid_core.stages.evaluate_point`` with a content-hash cache key)."""

from __future__ import annotations

from typing import Any, Optional

from tasks._common import lake_of, lucid_task


def _eval_key(p: dict) -> Any:
    cfg = p["cfg"]
    # radio_map_id is itself a content hash (twin + BS layout + solver params): an unchanged twin
    # and cfg(u) are never re-evaluated.
    return [p["radio_map_id"], p["robots"], p["rate_mbps"], p["planner"], p["seed"], p.get("starts"),
            p.get("goals"), p.get("source"), p.get("intent_id"), cfg.planner, cfg.rrm, cfg.nav, cfg.problem]


@lucid_task(name="evaluate-point", key=_eval_key)
def evaluate_point(cfg: Any, radio_map_id: str, robots: int, rate_mbps: float, planner: str, seed: int,
                   starts: Optional[list[int]] = None, goals: Optional[list[int]] = None,
                   source: str = "", intent_id: Optional[str] = None) -> dict:
    """``lucid_core.stages.evaluate_point``; returns ``{"row", "metrics"}``. Nothing is committed
    here (the flow upserts the rows once every evaluation it needs has succeeded).

    ``radio_map_id`` must be a full id: it is part of the cache key (flows resolve names first).
    """
    from lucid_core.stages.evaluate import evaluate_point as evaluate

    return evaluate(cfg, lake_of(cfg), radio_map_id, robots, rate_mbps, planner, seed, starts=starts, goals=goals,
                    source=source, intent_id=intent_id)


def _points_key(p: dict) -> Any:
    cfg = p["cfg"]
    # the points themselves (robots, rate, seed, starts, goals): a batch of unchanged points on an
    # unchanged twin and cfg(u) is never re-evaluated
    return [p["radio_map_id"], p["points"], p["planner"], p.get("source"), cfg.planner, cfg.rrm, cfg.nav, cfg.problem]


@lucid_task(name="evaluate-points", key=_points_key)
def evaluate_points(cfg: Any, radio_map_id: str, points: list[dict], planner: str, source: str = "") -> list[dict]:
    """``evaluate_point`` for each of ``points`` (dicts with robots, rate_mbps, seed, starts, goals),
    in order, in one task run: labelling submits ``surrogate.samples.batch`` points per task, so
    the per-task cost of the orchestration (API calls, result files, scheduling) is paid once per
    batch instead of once per point. Nothing is committed here (the flow upserts)."""
    from lucid_core.stages.evaluate import evaluate_point as evaluate

    lake = lake_of(cfg)
    return [evaluate(cfg, lake, radio_map_id, p["robots"], p["rate_mbps"], planner, p["seed"], starts=p["starts"],
                     goals=p["goals"], source=source) for p in points]
