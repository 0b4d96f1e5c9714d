"""Baselines of the paper's experiments (Sec. VI).

Separated TP/RRM: "performs RRM after executing a vanilla CBS-based TP, adjusting the allocation
to meet the required QoS throughput": plan with CBS (no radio in the loop), then Alg. 1 on every
slot of the fixed trajectories. The same per-slot RRM is run on the wireless-CBS plan, so both
designs are measured identically (``lucid_core.problem.evaluate`` does both).
"""

from __future__ import annotations

from typing import Any

from lucid_core.problem import Environment, Evaluation, OperatingPoint, evaluate


def separated_tp_rrm(env: Environment, op: OperatingPoint, *, planner_cfg: Any = None,
                     rrm_cfg: Any = None, tp: str = "cbs") -> Evaluation:
    """CBS (or ECBS with ``tp="ecbs"``) then per-slot RRM; nothing is replanned."""
    return evaluate(env, op, planner=tp, planner_cfg=planner_cfg, rrm_cfg=rrm_cfg)


def lucid_wireless(env: Environment, op: OperatingPoint, *, planner_cfg: Any = None,
                   rrm_cfg: Any = None, tp: str = "wcbs") -> Evaluation:
    """LUCID's joint design: wireless CBS with the RRM validator in the loop."""
    return evaluate(env, op, planner=tp, planner_cfg=planner_cfg, rrm_cfg=rrm_cfg)


BASELINES = {"separated": separated_tp_rrm, "lucid": lucid_wireless}
