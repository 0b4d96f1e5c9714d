"""What the operating-point search reads of one evaluation (``PointOutcome``), from an
``evaluations`` row or from the stand-in evaluator of the scene spec ``synthetic:CAPACITY_MBPS``
(docs/agent.md: a point is feasible iff robots x rate <= capacity), for trying the agent and the
intent flow without a twin."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from lucid_core.errors import LucidInputError

PREFIX = "synthetic:"


def synthetic_capacity(spec: str, field: str = "scene") -> Optional[float]:
    """The capacity (Mbit/s) of a ``synthetic:CAPACITY_MBPS`` spec; None for any other spec.
    Raises ``LucidInputError`` (naming ``field``) for a capacity that is not a positive number."""
    if not str(spec).startswith(PREFIX):
        return None
    try:
        cap = float(spec[len(PREFIX):])
    except ValueError:
        raise LucidInputError(field, f"synthetic capacity must be a number of Mbit/s, got {spec!r}") from None
    if not cap > 0:
        raise LucidInputError(field, f"synthetic capacity must be > 0 Mbit/s, got {spec!r}")
    return cap


@dataclass
class PointOutcome:
    """What ``lucid_core.problem.search`` reads of one evaluation: verdict and diagnosis."""

    feasible: bool
    failure_mode: Optional[str]
    culprit: Optional[int]
    slot: Optional[int]
    outcome: str

    @classmethod
    def of_row(cls, row: dict) -> "PointOutcome":
        """From an ``evaluations`` row (``lucid_core.lake.evaluation_record``)."""
        return cls(bool(row["feasible"]), row.get("failure_mode"), row.get("culprit"), row.get("slot"),
                   row.get("outcome", ""))

    @classmethod
    def synthetic(cls, robots: int, rate_mbps: float, capacity_mbps: float) -> "PointOutcome":
        """The stand-in for ``robots`` at ``rate_mbps`` (Mbit/s) against ``capacity_mbps``:
        infeasible points blame the last robot in slot 0."""
        ok = robots * rate_mbps <= capacity_mbps + 1e-9
        return cls(ok, None if ok else "capacity", None if ok else robots - 1, None if ok else 0,
                   "verified" if ok else "synthetic_infeasible")
