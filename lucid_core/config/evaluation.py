"""Closed-loop execution and design comparison (``lucid eval compare``, docs/evaluation.md)."""

from typing import Annotated, Optional

from pydantic import Field

from lucid_core.config.base import Section, none_for


class EvalConfig(Section):
    deadlock_slots: int = Field(10, ge=1, description="K: a trial is deadlocked when no robot advances for K slots")
    horizon_factor: float = Field(3.0, ge=1.0, description="c: execution stops after c x the plan's makespan")
    plan_time_limit_s: float = Field(10.0, gt=0, description="planner time limit per attempt in a trial, s")
    max_drops: Annotated[Optional[int], none_for(-1)] = Field(
        None, ge=0, description="LUCID's relaxation: at most this many robots left uncommitted; None (unset; -1 in "
                                "an old file means the same) = as many as it takes, down to one robot")
