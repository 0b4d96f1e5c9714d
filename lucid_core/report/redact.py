"""Secrets out of a page meant to be shared: API keys, storage options and URI credentials."""

from __future__ import annotations

import re
from typing import Any

SECRET_KEYS = ("api_key", "vlm_api_key")


def strip_userinfo(uri: str) -> str:
    """``scheme://user:password@host/...`` -> ``scheme://***@host/...``; other strings unchanged."""
    return re.sub(r"^([a-zA-Z][a-zA-Z0-9+.-]*://)[^/@\s]+@", r"\1***@", uri)


def redacted_config(cfg: Any) -> dict:
    """The effective configuration as JSON-able dict, secrets masked: API keys, storage options,
    and the user/password part of every URI (a database or tracking URL may carry them)."""
    data = cfg.model_dump(mode="json")
    for sec in data.values():
        if isinstance(sec, dict):
            for k in list(sec):
                if k in SECRET_KEYS and sec[k]:
                    sec[k] = "***"
                elif isinstance(sec[k], str):
                    sec[k] = strip_userinfo(sec[k])
    so = data.get("pipeline", {}).get("lake_storage_options")
    if so:
        data["pipeline"]["lake_storage_options"] = {k: "***" for k in so}
    return data
