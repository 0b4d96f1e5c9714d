"""Multi-robot planner parameters (CBS, ECBS, wireless CBS/ECBS)."""

from typing import Literal

from pydantic import Field

from lucid_core.config.base import Section


class PlannerConfig(Section):
    method: Literal["cbs", "ecbs", "wcbs", "wecbs"] = "wcbs"
    w: float = Field(1.5, ge=1.0, description="ECBS suboptimality bound")
    time_limit_s: float = Field(60.0, gt=0)
    node_limit: int = Field(200_000, gt=0, description="high-level CT node limit")
    branching: Literal["paper", "culprit_pair"] = Field(
        "paper", description="wireless conflict branching: paper = culprit constraint only"
    )
