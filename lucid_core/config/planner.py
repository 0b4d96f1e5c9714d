"""Multi-robot planner parameters (CBS, ECBS, wireless CBS/ECBS) and the analytic channel.

The ``analytic_*`` fields parameterise ``lucid_core.channel.AnalyticChannel``, the channel the
wireless planners use on MovingAI grids and in benchmarks when no ray-traced radio map exists.
Defaults were tuned on warehouse-10-20-10-2-1 (0.5 m cells, 4 BSs) with the [rrm] defaults so that
CBS plans meet Type-II conflicts from ~12 robots at >= 6 Mbps (see docs/planning.md).
"""

from typing import Literal

from pydantic import Field, field_validator

from lucid_core.config.base import Section, registered_name


def _branching_schema(schema: dict) -> None:
    """The rule names, read from the registry when a schema is asked for (the registry is the one
    list; importing it lazily keeps lucid_core.config free of the planner at import time)."""
    from lucid_core.planning.branching import BRANCHING_RULES

    schema["enum"] = list(BRANCHING_RULES)
    schema["description"] = schema.get("description", "") + "; one of " + ", ".join(BRANCHING_RULES)


class PlannerConfig(Section):
    method: Literal["cbs", "ecbs", "wcbs", "wecbs"] = "wcbs"
    w: float = Field(1.5, ge=1.0, description="ECBS suboptimality bound")
    time_limit_s: float = Field(60.0, gt=0)
    node_limit: int = Field(200_000, gt=0, description="high-level CT node limit (expanded nodes)")
    branching: str = Field(
        "staged", description="wireless conflict branching, a name in lucid_core.planning.branching.BRANCHING_RULES: "
                              "staged (default, chosen by the rescue benchmark) stages the robots that break the radio "
                              "after the others; paper = the paper's culprit constraint only (docs/planning.md)",
        json_schema_extra=_branching_schema,
    )
    wireless_window: int = Field(
        2, ge=0, description="slots k either side of a Type-II failure for window/run/penalty branching"
    )
    @field_validator("branching")
    @classmethod
    def _known_branching(cls, v: str) -> str:
        from lucid_core.planning.branching import BRANCHING_RULES

        return registered_name(v, BRANCHING_RULES, "branching")

    analytic_exponent: float = Field(3.0, gt=0, description="path-loss exponent n of the analytic channel")
    analytic_ref_loss_db: float = Field(47.7, description="path loss at 1 m, dB (free space at 5.8 GHz)")
    analytic_wall_loss_db: float = Field(2.0, ge=0, description="penetration loss per wall (obstacle run), dB")
    analytic_dz_m: float = Field(3.5, ge=0, description="BS-robot antenna height difference, m")
    analytic_n_bs: int = Field(4, ge=1, description="BSs laid out automatically when none are given")
