"""Operating-point defaults cfg(u) (paper Sec. II): robots, rates, slots, objective weight."""

from typing import Annotated, Optional

from pydantic import Field

from lucid_core.config.base import Section, none_for


class ProblemConfig(Section):
    robots: int = Field(8, ge=1)
    rate_mbps: float = Field(6.0, gt=0)
    slots: Annotated[Optional[int], none_for(0)] = Field(
        None, ge=1, description="horizon T in slots; None (unset; 0 in an old file means the same) = as long as "
                                "the plan needs")
    lambda_power: float = Field(1e6, ge=0, description="lambda: weight of sum PSD (W/Hz) against metres")
    seed: int = 0
    rate_grid_mbps: float = Field(0.5, gt=0, description="rate search resolution")
    rate_min_mbps: float = Field(0.5, gt=0)
    rate_max_mbps: float = Field(30.0, gt=0)
