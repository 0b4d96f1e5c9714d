"""Evaluation tasks: one operating point on one environment -> an ``evaluations`` row."""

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
    """Sample (or take) starts and goals, solve P[env, cfg(u)], store (A, B, P) beside the table.

    Returns ``{"row": <evaluations row>, "metrics": <EvalMetrics dict>}``; nothing is committed to
    the lake here (the flow upserts the rows once every evaluation it needs has succeeded).
    """
    from lucid_core.eval import metrics
    from lucid_core.lake import evaluation_record
    from lucid_core.problem import OperatingPoint, evaluate, sample_starts_goals
    from tasks.twin import load_environment

    env = load_environment(cfg, radio_map_id)
    if starts is None or goals is None:
        starts, goals = sample_starts_goals(env.graph, int(robots), seed=int(seed), d_min_m=cfg.nav.d_min_m)
    op = OperatingPoint.from_config(cfg, starts, goals, rate_mbps=rate_mbps)
    op.validate(graph=env.graph, n_bs=int(env.channel.n_bs))
    ev = evaluate(env, op, planner=planner, planner_cfg=cfg.planner, rrm_cfg=cfg.rrm)
    lake = lake_of(cfg)
    solver = {"planner": cfg.planner, "rrm": cfg.rrm, "seed": seed}
    row = evaluation_record(lake, ev, op, env, source=source, intent_id=intent_id, solver=solver)
    return {"row": row, "metrics": metrics(ev, op).to_dict()}
