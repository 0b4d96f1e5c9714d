"""Surrogate tasks: draw training points on a twin, retrain FastConfigNet (thin wrappers)."""

from __future__ import annotations

from typing import Any

from tasks._common import lake_of, lucid_task


def _points_key(p: dict) -> Any:
    cfg = p["cfg"]
    return [p["radio_map_id"], p["n"], p["seed"], cfg.surrogate.samples.robots_min,
            cfg.surrogate.samples.robots_max, cfg.surrogate.samples.rate_min_mbps, cfg.surrogate.samples.rate_max_mbps, cfg.nav.d_min_m]


@lucid_task(name="draw-sample-points", key=_points_key)
def draw_sample_points(cfg: Any, radio_map_id: str, n: int, seed: int) -> list[dict]:
    """``n`` seeded candidate points (robots, rate_mbps, starts, goals, seed) on a twin's nav graph."""
    from dataclasses import asdict

    from lucid_core.surrogate.samples import draw_points
    from tasks.twin import load_environment

    env = load_environment(cfg, radio_map_id)
    pts = draw_points(env.graph, cfg.surrogate.samples, int(n), seed=int(seed), d_min_m=cfg.nav.d_min_m)
    return [{**asdict(p), "starts": list(p.starts), "goals": list(p.goals)} for p in pts]


@lucid_task(name="retrain-surrogate", cache=False)
def retrain_model(cfg: Any) -> dict:
    """Train a challenger on the lake, log it to MLflow, promote it if it beats the champion."""
    from lucid_core.surrogate.retrain import retrain

    return retrain(cfg, lake_of(cfg))
