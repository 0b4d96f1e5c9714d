"""Load ``conf/lucid.toml`` into ``LucidConfig`` and apply ``section.key=value`` overrides."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, Iterable

from pydantic import ValidationError

from lucid_core.config.models import LucidConfig
from lucid_core.errors import LucidInputError
from lucid_core.io_text import read_user_text

DEFAULT_CONFIG_PATH = Path(__file__).resolve().parents[2] / "conf" / "lucid.toml"


def _parse_value(text: str) -> Any:
    """Parse an override value as a TOML value; bare words fall back to strings."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def apply_overrides(data: dict[str, Any], overrides: Iterable[str]) -> dict[str, Any]:
    """Return a copy of ``data`` with each ``a.b.c=value`` override set (nested keys allowed)."""
    out = _deep_copy(data)
    for item in overrides:
        if "=" not in item:
            raise LucidInputError("--set", f"expected section.key=value, got {item!r}")
        key, value = item.split("=", 1)
        parts = [p for p in key.strip().split(".") if p]
        if len(parts) < 2:
            raise LucidInputError("--set", f"key must be section.key, got {key!r}")
        node = out
        for p in parts[:-1]:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise LucidInputError("--set", f"{key!r}: {p!r} is not a section")
        node[parts[-1]] = _parse_value(value.strip())
    return out


def _deep_copy(d: dict[str, Any]) -> dict[str, Any]:
    return {k: _deep_copy(v) if isinstance(v, dict) else v for k, v in d.items()}


def load_config(path: str | Path | None = None, overrides: Iterable[str] = ()) -> LucidConfig:
    """Read the TOML at ``path`` (default ``conf/lucid.toml``), apply overrides, validate.

    Raises ``LucidInputError`` naming the file or the field on any problem.
    """
    p = Path(path) if path is not None else DEFAULT_CONFIG_PATH
    if not p.is_file():
        raise LucidInputError("--config", f"no such file: {p}")
    try:
        data = tomllib.loads(read_user_text(p, "--config", "TOML"))
    except tomllib.TOMLDecodeError as e:
        raise LucidInputError("--config", f"{p}: invalid TOML: {e}") from e
    data = apply_overrides(data, overrides)
    try:
        return LucidConfig.model_validate(data)
    except ValidationError as e:
        first = e.errors()[0]
        loc = ".".join(str(x) for x in first["loc"])
        # a validator's own message needs no "Value error, " prefix on the one line the CLI prints
        msg = str(first["msg"]).removeprefix("Value error, ")
        raise LucidInputError(loc or "config", f"{msg} ({len(e.errors())} error(s))") from e
