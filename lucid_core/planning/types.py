"""Result and interface types shared by the planners."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol, runtime_checkable

Method = Literal["cbs", "ecbs", "wcbs", "wecbs"]
FailureMode = Literal["interference_burst", "power_cap", "rate_unreachable"]


@dataclass(frozen=True)
class WirelessFailure:
    """The earliest radio-infeasible slot of a candidate plan (paper Sec. III-B).

    slot: time step t*; culprit: robot i* named by the RRM diagnosis; mode: its failure mode;
    second: the next most involved robot (the culprit once i* is left out), when known.
    """

    slot: int
    culprit: int
    mode: str | None = None
    second: int | None = None


@runtime_checkable
class WirelessValidator(Protocol):
    """Per-slot radio check of a collision-free candidate.

    ``validate(paths)`` takes node ids per slot, one equal-length list per robot, and returns None
    when every slot admits a feasible allocation, else the earliest failed slot.
    """

    def validate(self, paths: list[list[int]]) -> WirelessFailure | None: ...


@dataclass
class PlanResult:
    """What a planner returns.

    paths: node ids per slot, one list per robot, all padded (robot waits at its goal) to
    ``makespan + 1`` entries; empty when not solved. sum_of_costs: sum over robots of the slot at
    which each reaches its goal for the last time. lower_bound: a proven lower bound on the optimal
    sum of costs (CBS: equal to it when solved). reason: None when solved, else why not
    ("time_limit", "node_limit", "no_solution", "wireless_infeasible_start", ...).
    """

    solved: bool
    reason: str | None
    paths: list[list[int]] = field(default_factory=list)
    sum_of_costs: int = 0
    makespan: int = 0
    expanded: int = 0
    generated: int = 0
    validator_calls: int = 0
    wireless_rejections: int = 0
    lower_bound: int = 0
    runtime_s: float = 0.0
    method: str = ""

    def to_dict(self) -> dict:
        return {
            "solved": self.solved,
            "reason": self.reason,
            "sum_of_costs": self.sum_of_costs,
            "makespan": self.makespan,
            "runtime_s": self.runtime_s,
            "expanded": self.expanded,
            "generated": self.generated,
            "validator_calls": self.validator_calls,
            "wireless_rejections": self.wireless_rejections,
            "lower_bound": self.lower_bound,
            "method": self.method,
        }
