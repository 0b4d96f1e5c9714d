"""Multi-robot planning on any ``NavGraph``: CBS, ECBS, wireless CBS and wireless ECBS.

``plan(graph, starts, goals, method, ...)`` is the entry point; ``RrmSlotValidator`` turns a
``ChannelModel`` and ``lucid_core.rrm`` into the ``WirelessValidator`` of wireless CBS/ECBS.
"""

from lucid_core.planning.api import METHODS, check_instance, plan
from lucid_core.planning.cbs import CBS
from lucid_core.planning.conflicts import Conflict, ConflictModel, pad_paths
from lucid_core.planning.constraints import AgentConstraints, Constraint
from lucid_core.planning.ecbs import ECBS
from lucid_core.planning.types import PlanResult, WirelessFailure, WirelessValidator


def __getattr__(name):
    # the RRM-backed validator imports lucid_core.rrm lazily: plain CBS/ECBS never need it
    if name == "RrmSlotValidator":
        from lucid_core.planning.wireless import RrmSlotValidator

        return RrmSlotValidator
    raise AttributeError(name)


__all__ = [
    "CBS",
    "ECBS",
    "METHODS",
    "AgentConstraints",
    "Conflict",
    "ConflictModel",
    "Constraint",
    "PlanResult",
    "RrmSlotValidator",
    "WirelessFailure",
    "WirelessValidator",
    "check_instance",
    "pad_paths",
    "plan",
]
