"""The problem template P[env, cfg(u)] (paper Sec. II): operating points, evaluation, sampling.

    env = Environment(graph, channel, env_id=radio_map_id)
    starts, goals = sample_starts_goals(graph, 8, seed=0, d_min_m=cfg.nav.d_min_m)
    op = OperatingPoint.from_config(cfg, starts, goals, rate_mbps=6.0)
    ev = evaluate(env, op, planner="wcbs", planner_cfg=cfg.planner, rrm_cfg=cfg.rrm)

The operating-point search over these evaluations lives in ``lucid_core.problem.search``.
"""

from lucid_core.problem.evaluate import GEOMETRIC, PLANNERS, WIRELESS, Evaluation, evaluate
from lucid_core.problem.operating_point import Environment, OperatingPoint
from lucid_core.problem.sampling import largest_component, sample_starts_goals

__all__ = [
    "GEOMETRIC", "PLANNERS", "WIRELESS", "Environment", "Evaluation", "OperatingPoint", "evaluate",
    "largest_component", "sample_starts_goals",
]
