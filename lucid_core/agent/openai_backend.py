"""OpenAI chat-completions backend: any OpenAI-compatible endpoint (vLLM, Ollama, llama.cpp, hosted).

Instructions go in the system message; the request travels as a JSON value in the user message.
With ``structured_output = "json_schema"`` the call asks for schema-constrained decoding
(``response_format: {type: json_schema, strict: true}``), which vLLM, llama.cpp and OpenAI honour.
"""

from __future__ import annotations

from typing import Any

from lucid_core.agent.base import BackendError, RepairRequest, instructions
from lucid_core.agent.http_common import parse_model_json, post_json, user_payload
from lucid_core.agent.schema import llm_json_schema
from lucid_core.agent.state import OperatingState


class OpenAIParser:
    """``IntentParser`` over ``POST {endpoint}/chat/completions``."""

    name = "openai"

    def __init__(self, endpoint: str, model: str, *, api_key: str | None = None, timeout_s: float = 30.0,
                 structured_output: str = "json_schema", temperature: float = 0.0, max_tokens: int = 1024):
        self.url = endpoint.rstrip("/") + "/chat/completions"
        self.model, self.api_key, self.timeout_s = model, api_key, timeout_s
        self.structured_output, self.temperature, self.max_tokens = structured_output, temperature, max_tokens

    @classmethod
    def from_config(cls, a: Any) -> "OpenAIParser":
        return cls(a.endpoint, a.model, api_key=a.api_key, timeout_s=a.timeout_s,
                   structured_output=a.structured_output, temperature=a.temperature, max_tokens=a.max_tokens)

    def request_body(self, text: str, state: OperatingState, repair: RepairRequest | None = None) -> dict[str, Any]:
        body: dict[str, Any] = {
            "model": self.model,
            "messages": [{"role": "system", "content": instructions()},
                         {"role": "user", "content": user_payload(text, state, repair)}],
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
        }
        if self.structured_output == "json_schema":
            body["response_format"] = {"type": "json_schema", "json_schema": {
                "name": "ParsedIntent", "strict": True, "schema": llm_json_schema()}}
        elif self.structured_output == "json_object":
            body["response_format"] = {"type": "json_object"}
        return body

    def parse(self, text: str, state: OperatingState, repair: RepairRequest | None = None) -> Any:
        headers = {"Authorization": f"Bearer {self.api_key}"} if self.api_key else {}
        data = post_json(self.url, self.request_body(text, state, repair), headers, self.timeout_s)
        try:
            msg = data["choices"][0]["message"]
        except (KeyError, IndexError, TypeError):
            raise BackendError(f"{self.url}: no choices[0].message in the answer") from None
        if not isinstance(msg, dict):
            raise BackendError(f"{self.url}: choices[0].message is not an object")
        if msg.get("refusal"):
            raise BackendError(f"{self.url}: model refused: {str(msg['refusal'])[:120]}")
        content = msg.get("content")
        if content is None:
            raise BackendError(f"{self.url}: empty message content")
        return parse_model_json(content, self.url)
