"""The optional abilities a wireless branching rule may ask of its validator.

``WirelessValidator`` (types.py) is the base: ``validate(paths)`` and nothing else, enough for the
paper's rule. Some rules and repairs (``planning.branching``, ``planning.reservation``) ask more of
the validator: a second culprit, the run of failed slots, a per-slot verdict, the per-node gains.
Each ability is one small ``runtime_checkable`` Protocol, named in ``ABILITIES``; a rule lists
the abilities it cannot work without in ``BranchingRule.needs`` and those it uses when present in
``BranchingRule.uses``. The solver checks ``needs`` once, at construction (``check_validator``), so
a custom validator that lacks one fails there with one ``LucidInputError`` line naming the rule
and the missing ability, never mid-search. ``DiagnosingValidator`` is all of them together:
what ``RrmSlotValidator`` implements, and what a validator must offer to run every rule.

Units: rates are bit/s, one per robot; node ids index ``graph.positions``; gains are linear |h|^2.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.planning.types import WirelessFailure, WirelessValidator


@runtime_checkable
class ExplainsSecond(Protocol):
    def explain_second(self, paths: list[list[int]], fail: WirelessFailure) -> int | None:
        """The next most involved robot of a failure that ``validate`` returned, or None."""


@runtime_checkable
class ReportsFailedRun(Protocol):
    def failed_run(self, paths: list[list[int]], fail: WirelessFailure) -> int:
        """Last slot t_end >= t* such that [t*, t_end] all fail with the culprit at its t* node."""


@runtime_checkable
class ChecksSlot(Protocol):
    def check_slot(self, nodes: np.ndarray, rates: np.ndarray) -> tuple[bool, str | None, int | None]:
        """(feasible, failure mode, culprit index into ``nodes``) of one slot."""


@runtime_checkable
class DecidesSlot(Protocol):
    def feasible(self, nodes: np.ndarray, rates: np.ndarray) -> bool:
        """The verdict of ``check_slot`` without a diagnosis."""


@runtime_checkable
class CertifiesSlots(Protocol):
    def certify(self, slots: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """bool [S] for slots [S, I]: True only where the slot is surely feasible (False = unknown)."""


@runtime_checkable
class DecidesSlots(Protocol):
    def feasible_slots(self, slots: np.ndarray, rates: np.ndarray) -> np.ndarray:
        """bool [S] for slots [S, I]: the exact verdict of every slot."""


@runtime_checkable
class KnowsRates(Protocol):
    def rates_for(self, n_robots: int) -> np.ndarray:
        """R_i in bit/s for ``n_robots`` robots ([n_robots])."""


@runtime_checkable
class KnowsNodeGains(Protocol):
    node_gains: np.ndarray
    """[N, B] linear gains from every nav node to every BS."""


ABILITIES: dict[str, type] = {
    "explain_second": ExplainsSecond,
    "failed_run": ReportsFailedRun,
    "check_slot": ChecksSlot,
    "feasible": DecidesSlot,
    "certify": CertifiesSlots,
    "feasible_slots": DecidesSlots,
    "rates_for": KnowsRates,
    "node_gains": KnowsNodeGains,
}
"""Ability name (the attribute a rule uses) -> its Protocol."""

RESERVATION_ABILITIES = ("check_slot", "feasible", "certify", "rates_for", "node_gains")
"""What ``planning.reservation.plan_with_reservations`` uses of its validator."""


@runtime_checkable
class DiagnosingValidator(WirelessValidator, ExplainsSecond, ReportsFailedRun, ChecksSlot, DecidesSlot,
                          CertifiesSlots, DecidesSlots, KnowsRates, KnowsNodeGains, Protocol):
    """A ``WirelessValidator`` with every optional ability: enough for every registered rule."""


def has_ability(validator, name: str) -> bool:
    """Whether ``validator`` offers the ability ``name`` (a key of ``ABILITIES``)."""
    return isinstance(validator, ABILITIES[name])


def check_validator(rule, validator) -> None:
    """Raise ``LucidInputError("branching", ...)`` when ``validator`` lacks an ability in
    ``rule.needs``; a validator of None (plain CBS/ECBS) never meets a Type-II conflict."""
    if validator is None:
        return
    if not isinstance(validator, WirelessValidator):
        raise LucidInputError("validator", f"{type(validator).__name__} has no validate(paths)")
    missing = [n for n in rule.needs if not has_ability(validator, n)]
    if missing:
        raise LucidInputError("branching", f"rule {rule.name!r} needs a validator with {', '.join(missing)}; "
                              f"{type(validator).__name__} has not (see planning.validator_protocol)")
