"""Metrics of one evaluation (paper Sec. VI, "Comparison with Separated TP/RRM").

rrm_infeasible_share: RRM-infeasible slots / slots of the executed plan.
mean_power_psd: mean transmit PSD per robot and slot, W/Hz; mean_power_dbm: that PSD spread over
the robot's allocated band in feasible slots (or over B in failed ones), in dBm.
distance_m: total travel distance sum_{i,t} ||x_i(t+1) - x_i(t)||, metres; per robot as well.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class EvalMetrics:
    planner: str
    robots: int
    rate_mbps: float
    verified: bool
    outcome: str
    failure_mode: str | None
    n_slots: int
    rrm_infeasible_slots: int
    rrm_infeasible_share: float
    mean_power_psd: float
    mean_power_dbm: float
    distance_m: float
    distance_per_robot_m: float
    objective: float | None
    runtime_s: float
    validator_calls: int
    planner_reason: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


def metrics(ev, op) -> EvalMetrics:
    """Metrics of ``ev`` (an ``Evaluation``) for operating point ``op``."""
    P = np.asarray(ev.power_psd, float)
    Bw = np.asarray(ev.bandwidth_hz, float)
    if P.size:
        band = np.where(Bw > 0, Bw, op.bandwidth_hz)
        watts = P * band
        mean_w = float(watts.mean())
        mean_psd = float(P.mean())
        dbm = 10 * np.log10(mean_w * 1e3) if mean_w > 0 else float("-inf")
    else:
        mean_psd, dbm = float("nan"), float("nan")
    return EvalMetrics(
        planner=ev.planner,
        robots=op.robots,
        rate_mbps=op.rate_mbps,
        verified=bool(ev.feasible),
        outcome=ev.outcome,
        failure_mode=ev.failure_mode,
        n_slots=ev.n_slots,
        rrm_infeasible_slots=ev.rrm_infeasible_slots,
        rrm_infeasible_share=ev.rrm_infeasible_share if ev.n_slots else float("nan"),
        mean_power_psd=mean_psd,
        mean_power_dbm=float(dbm),
        distance_m=ev.distance_m,
        distance_per_robot_m=ev.distance_m / op.robots if ev.n_slots else float("nan"),
        objective=ev.objective,
        runtime_s=ev.runtime_s,
        validator_calls=ev.validator_calls,
        planner_reason=ev.planner_reason,
    )
