"""Registry of intent backends: the one place that names them.

A backend is a class implementing ``lucid_core.agent.base.IntentParser`` with a classmethod
``from_config(cfg_agent)`` (``AgentConfig``). Adding one is one module and one ``register`` call;
the config validation of ``agent.backend``, the CLI's ``--backend`` choices and help, and
``make_parser`` all read this registry.

The target is a ``"module:Class"`` string, imported on first use, so that loading the config (every
CLI command does) does not import the backends (the embedded parser compiles a few hundred regular
expressions, the HTTP backends pull in their client code).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from lucid_core.errors import LucidInputError


@dataclass(frozen=True)
class Backend:
    """name: the value of ``agent.backend``; target: ``"module:Class"`` of the parser class;
    api_key_env: the environment variable the app shell (CLI) reads when ``agent.api_key`` is
    unset (None); "" = the backend needs no key; doc: one line for help texts."""

    name: str
    target: str
    api_key_env: str = ""
    doc: str = ""

    def parser_class(self) -> type:
        mod, _, cls = self.target.partition(":")
        return getattr(importlib.import_module(mod), cls)


BACKENDS: dict[str, Backend] = {}


def register(backend: Backend) -> Backend:
    """Add (or replace) ``backend`` under its name; returns it."""
    BACKENDS[backend.name] = backend
    return backend


def backend_names() -> list[str]:
    """The registered names, in registration order (the first is the default)."""
    return list(BACKENDS)


def get_backend(name: str, field: str = "agent.backend") -> Backend:
    """The backend registered as ``name``; ``LucidInputError(field)`` naming the known ones otherwise."""
    try:
        return BACKENDS[name]
    except KeyError:
        raise LucidInputError(field, f"unknown backend {name!r}; one of {', '.join(BACKENDS)}") from None


def make_parser(cfg_agent) -> "IntentParser":  # noqa: F821 (the Protocol, imported lazily)
    """The parser of the backend named by ``cfg_agent.backend`` (``AgentConfig``), configured from it."""
    return get_backend(cfg_agent.backend).parser_class().from_config(cfg_agent)


register(Backend("embedded", "lucid_core.agent.second_opinion:SecondOpinionParser",
                 doc="offline deterministic rule-based parser with a learned second opinion (default)"))
register(Backend("openai", "lucid_core.agent.openai_backend:OpenAIParser", api_key_env="OPENAI_API_KEY",
                 doc="any OpenAI-compatible chat endpoint (vLLM, Ollama, llama.cpp, hosted)"))
register(Backend("anthropic", "lucid_core.agent.anthropic_backend:AnthropicParser", api_key_env="ANTHROPIC_API_KEY",
                 doc="the Anthropic Messages API (forced schema'd tool call)"))
register(Backend("rules", "lucid_core.agent.embedded:EmbeddedParser",
                 doc="the embedded backend's rules alone, without the learned second opinion"))
