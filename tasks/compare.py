"""Comparison task: one (design, robots, rate, seed) closed-loop trial -> a ``trials`` row."""

from __future__ import annotations

from typing import Any

from tasks._common import lucid_task


def _trial_key(p: dict) -> Any:
    cfg = p["cfg"]
    # radio_map_id is a content hash of the twin + BS layout: an unchanged trial is never rerun
    return [p["radio_map_id"], p["design"], p["robots"], p["rate_mbps"], p["seed"], cfg.planner, cfg.rrm,
            cfg.nav, cfg.eval]


@lucid_task(name="compare-trial", key=_trial_key)
def run_trial_task(cfg: Any, radio_map_id: str, design: str, robots: int, rate_mbps: float, seed: int) -> dict:
    """``lucid_core.eval.compare.run_trial`` on the radio map's environment; returns the lake row
    (the flow upserts every row once all trials have run)."""
    from lucid_core.eval.compare import run_trial, trial_record
    from tasks.twin import load_environment

    env = load_environment(cfg, radio_map_id)
    return trial_record(run_trial(env, cfg, design, int(robots), float(rate_mbps), int(seed)), cfg)
