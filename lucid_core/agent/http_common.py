"""HTTP plumbing shared by the LLM backends: one POST with time-outs, JSON answer extraction."""

from __future__ import annotations

import json
import re
from typing import Any

import httpx

from lucid_core.agent.base import BackendError, RepairRequest
from lucid_core.agent.state import OperatingState


def user_payload(text: str, state: OperatingState, repair: RepairRequest | None) -> str:
    """The user turn: the request as a JSON *value*, beside the state (never inside instructions)."""
    data: dict[str, Any] = {"operator_request": text, "current_state": state.model_dump()}
    if repair is not None:
        data["previous_answer"] = repair.previous if _jsonable(repair.previous) else repr(repair.previous)[:2000]
        data["guard_errors"] = repair.errors
        data["task"] = "The previous answer failed these checks. Return a corrected JSON object."
    return json.dumps(data, ensure_ascii=False)


def _jsonable(v: Any) -> bool:
    try:
        json.dumps(v)
        return True
    except (TypeError, ValueError):
        return False


def post_json(url: str, body: dict[str, Any], headers: dict[str, str], timeout_s: float) -> dict[str, Any]:
    """POST ``body``; return the decoded JSON object. Every failure is a ``BackendError``."""
    try:
        with httpx.Client(timeout=httpx.Timeout(timeout_s), follow_redirects=False) as c:
            resp = c.post(url, json=body, headers=headers)
    except httpx.TimeoutException:
        raise BackendError(f"{url}: no answer within {timeout_s:g} s (agent.timeout_s)") from None
    except httpx.HTTPError as e:
        raise BackendError(f"{url}: endpoint unreachable ({type(e).__name__}: {e})") from None
    if resp.status_code != 200:
        snippet = resp.text[:200].replace("\n", " ")
        raise BackendError(f"{url}: HTTP {resp.status_code}: {snippet}")
    try:
        data = resp.json()
    except (json.JSONDecodeError, UnicodeDecodeError):
        raise BackendError(f"{url}: answer is not JSON: {resp.text[:120]!r}") from None
    if not isinstance(data, dict):
        raise BackendError(f"{url}: answer is JSON but not an object")
    return data


_FENCE = re.compile(r"^\s*```(?:json)?\s*(.*?)\s*```\s*$", re.S)


def parse_model_json(content: Any, where: str) -> Any:
    """Decode the model's text as JSON (code fences tolerated). Non-JSON is a ``BackendError``;
    a JSON value of the wrong shape is returned as is, for the guards to reject."""
    if isinstance(content, (dict, list)):
        return content
    if not isinstance(content, str):
        raise BackendError(f"{where}: model content is {type(content).__name__}, not text")
    m = _FENCE.match(content)
    body = m.group(1) if m else content
    try:
        return json.loads(body)
    except json.JSONDecodeError:
        raise BackendError(f"{where}: model output is not JSON: {content[:120]!r}") from None
