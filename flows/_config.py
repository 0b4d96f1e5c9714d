"""How a flow gets its config: a TOML path and ``section.key=value`` overrides as plain strings,
so every flow parameter is JSON (the Prefect UI's Run form and ``lucid run --param`` can set it)."""

from __future__ import annotations

from typing import Optional


def flow_config(config: Optional[str] = None, sets: Optional[list[str]] = None):
    """The validated ``LucidConfig`` of a flow run (``LucidInputError`` on a bad file or key)."""
    from lucid_core.config import load_config

    return load_config(config, list(sets or []))


def radio_map_id_of(cfg, ref: str, field: str = "radio_map_id") -> str:
    """The full ``radio_maps`` id of ``ref`` (a twin name, an id or a unique id prefix;
    ``synthetic:...`` passes through). Flows resolve once, up front: task cache keys hold full ids."""
    from lucid_core.lake import Lake
    from lucid_core.lake.names import resolve_radio_map

    if str(ref).startswith("synthetic:"):
        return str(ref)
    return resolve_radio_map(Lake.from_config(cfg), ref, field)["radio_map_id"]
