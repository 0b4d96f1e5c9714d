"""Anthropic messages backend (``POST {endpoint}/v1/messages``).

Instructions go in ``system``; the request travels as a JSON value in the user turn. The answer
is constrained to the ``ParsedIntent`` JSON Schema by forcing one tool call (``tool_choice``
names the tool whose ``input_schema`` is the schema), the messages API's schema-constrained mode.
"""

from __future__ import annotations

from typing import Any

from lucid_core.agent.base import BackendError, RepairRequest, instructions
from lucid_core.agent.http_common import parse_model_json, post_json, user_payload
from lucid_core.agent.schema import llm_json_schema
from lucid_core.agent.state import OperatingState

TOOL = "emit_parsed_intent"


class AnthropicParser:
    """``IntentParser`` over the Anthropic messages protocol."""

    name = "anthropic"

    def __init__(self, endpoint: str, model: str, *, api_key: str | None = None, timeout_s: float = 30.0,
                 version: str = "2023-06-01", temperature: float = 0.0, max_tokens: int = 1024):
        base = endpoint.rstrip("/")
        self.url = base + ("/messages" if base.endswith("/v1") else "/v1/messages")
        self.model, self.api_key, self.timeout_s, self.version = model, api_key, timeout_s, version
        self.temperature, self.max_tokens = temperature, max_tokens

    @classmethod
    def from_config(cls, a: Any) -> "AnthropicParser":
        return cls(a.endpoint, a.model, api_key=a.api_key, timeout_s=a.timeout_s, version=a.anthropic_version,
                   temperature=a.temperature, max_tokens=a.max_tokens)

    def request_body(self, text: str, state: OperatingState, repair: RepairRequest | None = None) -> dict[str, Any]:
        return {
            "model": self.model,
            "max_tokens": self.max_tokens,
            "temperature": self.temperature,
            "system": instructions(),
            "messages": [{"role": "user", "content": user_payload(text, state, repair)}],
            "tools": [{"name": TOOL, "description": "Return the parsed operator intent.",
                       "input_schema": llm_json_schema()}],
            "tool_choice": {"type": "tool", "name": TOOL},
        }

    def parse(self, text: str, state: OperatingState, repair: RepairRequest | None = None) -> Any:
        headers = {"anthropic-version": self.version}
        if self.api_key:
            headers["x-api-key"] = self.api_key
        data = post_json(self.url, self.request_body(text, state, repair), headers, self.timeout_s)
        if data.get("type") == "error":
            raise BackendError(f"{self.url}: {str(data.get('error'))[:160]}")
        blocks = data.get("content")
        if not isinstance(blocks, list):
            raise BackendError(f"{self.url}: answer has no content list")
        for b in blocks:
            if isinstance(b, dict) and b.get("type") == "tool_use" and b.get("name") == TOOL:
                return b.get("input")
        # an endpoint without tool support may answer in text; the guards judge what it says
        for b in blocks:
            if isinstance(b, dict) and b.get("type") == "text":
                return parse_model_json(b.get("text"), self.url)
        raise BackendError(f"{self.url}: no tool_use or text block in the answer")
