"""Stage 4: one operating point cfg(u) on a radio map -> an ``evaluations`` row
(the ``evaluate_config`` flow, every point of ``lucid intent`` / ``lucid agent`` and the search)."""

from __future__ import annotations

from typing import Any, Optional


def evaluate_point(cfg: Any, lake: Any, radio_map: str, robots: int, rate_mbps: float, planner: str, seed: int,
                   starts: Optional[list[int]] = None, goals: Optional[list[int]] = None, source: str = "",
                   intent_id: Optional[str] = None, field: str = "radio_map_id") -> dict:
    """Sample (or take) starts and goals, solve P[env, cfg(u)] with ``planner`` and the RRM
    validator, store (A, B, P) beside the ``evaluations`` table.

    ``radio_map``: anything ``lucid_core.lake.names.resolve_radio_map`` accepts (a twin name, an id
    or a unique id prefix). ``rate_mbps``: per-robot uplink rate, Mbit/s. Returns ``{"row": the
    evaluations row (not yet committed), "metrics": EvalMetrics dict}``.
    """
    from lucid_core.eval import metrics
    from lucid_core.eval.environment import cached_environment
    from lucid_core.lake import evaluation_record
    from lucid_core.problem import OperatingPoint, evaluate, sample_starts_goals

    env = cached_environment(cfg, lake, radio_map, field=field)
    if starts is None or goals is None:
        starts, goals = sample_starts_goals(env.graph, int(robots), seed=int(seed), d_min_m=cfg.nav.d_min_m)
    op = OperatingPoint.from_config(cfg, starts, goals, rate_mbps=rate_mbps)
    op.validate(graph=env.graph, n_bs=int(env.channel.n_bs))
    ev = evaluate(env, op, planner=planner, planner_cfg=cfg.planner, rrm_cfg=cfg.rrm)
    solver = {"planner": cfg.planner, "rrm": cfg.rrm, "seed": seed}
    row = evaluation_record(lake, ev, op, env, source=source, intent_id=intent_id, solver=solver)
    return {"row": row, "metrics": metrics(ev, op).to_dict()}
