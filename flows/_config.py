"""How a flow gets its config: a TOML path and ``section.key=value`` overrides as plain strings,
so every flow parameter is JSON (the Prefect UI's Run form and ``lucid run --param`` can set it)."""

from __future__ import annotations

from typing import Optional


def flow_config(config: Optional[str] = None, sets: Optional[list[str]] = None):
    """The validated ``LucidConfig`` of a flow run (``LucidInputError`` on a bad file or key)."""
    from lucid_core.config import load_config

    return load_config(config, list(sets or []))
