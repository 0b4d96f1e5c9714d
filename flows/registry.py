"""The flows ``lucid run`` and ``lucid serve`` know, by name -> "module:function".

Flows owned by other issues (samples, surrogate, intents) are listed too; a flow whose module is
not there yet is reported as unavailable rather than breaking the others.
"""

from __future__ import annotations

import importlib
import importlib.util

FLOWS: dict[str, str] = {
    "generate_scene": "flows.convert_scene:generate_scene",
    "convert_scene": "flows.convert_scene:convert_scene",
    "convert_inbox": "flows.convert_scene:convert_inbox",
    "build_twin": "flows.build_twin:build_twin",
    "evaluate_config": "flows.evaluate_config:evaluate_config",
    "scenario": "flows.scenario:scenario",
    "compare_designs": "flows.compare_designs:compare_designs",
    "multi_phase": "flows.multi_phase:multi_phase",
    "evaluate_intent": "flows.evaluate_intent:evaluate_intent",
    "generate_samples": "flows.generate_samples:generate_samples",
    "retrain_surrogate": "flows.retrain_surrogate:retrain_surrogate",
    "report": "flows.report:report",
}


def available(name: str) -> bool:
    mod = FLOWS[name].split(":")[0]
    return importlib.util.find_spec(mod) is not None


def load_flow(name: str):
    """The Prefect flow object registered as ``name`` (``LucidInputError`` if unknown/absent)."""
    from lucid_core.errors import LucidInputError

    key = name.replace("-", "_")
    if key not in FLOWS:
        raise LucidInputError("FLOW", f"unknown flow {name!r}; one of {', '.join(FLOWS)}")
    if not available(key):
        raise LucidInputError("FLOW", f"flow {name!r} is not installed in this checkout yet")
    mod, fn = FLOWS[key].split(":")
    return getattr(importlib.import_module(mod), fn)
