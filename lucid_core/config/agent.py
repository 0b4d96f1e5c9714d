"""Intent agent parameters: backend and its endpoint, guards."""

from typing import Literal

from pydantic import Field

from lucid_core.config.base import Section


class AgentConfig(Section):
    backend: Literal["embedded", "openai", "anthropic"] = "embedded"
    endpoint: str = "http://127.0.0.1:8000/v1"
    model: str = "gpt-4.1-mini"
    api_key: str = ""
    timeout_s: float = Field(30.0, gt=0)
    max_request_chars: int = Field(4000, gt=0)
    max_robots: int = Field(64, ge=1)
