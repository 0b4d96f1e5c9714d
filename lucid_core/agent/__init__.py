"""Intent agent (paper Sec. II, VI): operator request -> guarded ``ParsedIntent`` -> search state.

Backends implement ``IntentParser`` and are named in one registry (``lucid_core.agent.backends``);
every answer goes through ``guards.interpret`` and only an accepted verdict's
``guarded.search_state()`` reaches ``lucid_core.problem.search``.

The names below are imported on first access (PEP 562), so that importing the light registry
``lucid_core.agent.backends`` (the CLI does at start-up, for ``--backend``'s help) does not import
pydantic models, numpy and the guards.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "lucid_core.agent.backends": ("BACKENDS", "Backend", "backend_names", "make_parser", "register"),
    "lucid_core.agent.base": ("BackendError", "IntentParser", "RepairRequest"),
    "lucid_core.agent.guards": ("GuardedIntent", "PhysicalLimits", "Verdict", "check", "check_request_text",
                                "interpret", "limits_from_config", "max_link_rate_mbps"),
    "lucid_core.agent.schema": ("ParsedIntent", "intent_json_schema", "llm_json_schema"),
    "lucid_core.agent.state": ("OperatingState",),
}
_WHERE = {name: mod for mod, names in _EXPORTS.items() for name in names}

__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    mod = _WHERE.get(name)
    if mod is None:
        raise AttributeError(f"module 'lucid_core.agent' has no attribute {name!r}")
    value = getattr(importlib.import_module(mod), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))
