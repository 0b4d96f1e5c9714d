"""Intent agent parameters (paper Sec. II, VI-Table I): backend and its endpoint, guards.

The guards' physical limits are derived from these values plus the rrm/radio sections and the
node count of the navigation graph in use (see ``lucid_core.agent.guards.limits_from_config``).
"""

from typing import Annotated, Literal, Optional

from pydantic import Field, field_validator

from lucid_core.config.base import Section, none_for, registered_name


class AgentConfig(Section):
    backend: str = Field("embedded", description="intent backend, a name in lucid_core.agent.backends.BACKENDS: "
                                                 "embedded (offline, default: rules + learned second opinion) | openai | anthropic | rules (the rules alone)")
    endpoint: str = Field(
        "http://127.0.0.1:8000/v1",
        description="base URL: OpenAI-compatible '.../v1' (vLLM, Ollama, llama.cpp, hosted) or Anthropic",
    )
    model: str = "gpt-4.1-mini"
    api_key: Annotated[Optional[str], none_for("")] = Field(
        None, description="API key sent to the endpoint; None (unset; \"\" in an old file means the same) = the "
        "CLI falls back to the backend's environment variable (OPENAI_API_KEY / ANTHROPIC_API_KEY), else none is sent")
    anthropic_version: str = "2023-06-01"
    structured_output: Literal["json_schema", "json_object", "none"] = Field(
        "json_schema",
        description="openai backend: response_format sent (json_schema = schema-constrained decoding "
        "where the endpoint supports it); the anthropic backend always forces a schema'd tool call",
    )
    temperature: float = Field(0.0, ge=0, le=2)
    max_tokens: int = Field(1024, ge=64)
    timeout_s: float = Field(30.0, gt=0, description="per HTTP request (connect + read), s")
    repair: bool = Field(True, description="one re-ask with the guard errors before rejecting")
    max_request_chars: int = Field(4000, gt=0)
    max_robots: int = Field(64, ge=1, description="fleet cap; the nav graph's node count caps it further")
    max_rate_mbps: Annotated[Optional[float], none_for(0)] = Field(
        None, gt=0, description="rate cap for the guards, Mbit/s; None (unset; 0 in an old file means the same) = "
        "derive from B, rho_max and the best free-space link (robot right under a ceiling AP)"
    )

    @field_validator("backend")
    @classmethod
    def _known_backend(cls, v: str) -> str:
        from lucid_core.agent.backends import BACKENDS  # lazy: the registry imports no backend module

        return registered_name(v, BACKENDS, "backend")
