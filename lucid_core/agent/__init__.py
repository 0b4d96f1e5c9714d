"""Intent agent (paper Sec. II, VI): operator request -> guarded ``ParsedIntent`` -> search state.

Backends implement ``IntentParser``; every answer goes through ``guards.interpret`` and only an
accepted verdict's ``guarded.search_state()`` reaches ``lucid_core.problem.search``.
"""

from lucid_core.agent.base import BackendError, IntentParser, RepairRequest
from lucid_core.agent.guards import (GuardedIntent, PhysicalLimits, Verdict, check, check_request_text,
                                     interpret, limits_from_config, max_link_rate_mbps)
from lucid_core.agent.schema import ParsedIntent, intent_json_schema, llm_json_schema
from lucid_core.agent.state import OperatingState


def make_parser(cfg_agent) -> IntentParser:
    """The backend named by ``cfg.agent.backend`` (``AgentConfig``)."""
    if cfg_agent.backend == "embedded":
        from lucid_core.agent.embedded import EmbeddedParser

        return EmbeddedParser()
    if cfg_agent.backend == "openai":
        from lucid_core.agent.openai_backend import OpenAIParser

        return OpenAIParser.from_config(cfg_agent)
    if cfg_agent.backend == "anthropic":
        from lucid_core.agent.anthropic_backend import AnthropicParser

        return AnthropicParser.from_config(cfg_agent)
    raise ValueError(f"agent.backend: unknown {cfg_agent.backend!r}")


__all__ = ["BackendError", "GuardedIntent", "IntentParser", "OperatingState", "ParsedIntent", "PhysicalLimits",
           "RepairRequest", "Verdict", "check", "check_request_text", "intent_json_schema", "interpret",
           "limits_from_config", "llm_json_schema", "make_parser", "max_link_rate_mbps"]
