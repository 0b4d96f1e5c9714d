"""Common base of every config section: unknown keys are errors, assignments are validated.

``none_for`` maps the sentinel values older config files used for "none" / "derive" (``-1``,
``0``, ``""``) to ``None``, so that ``Optional`` keys read the same from an old TOML as before.
TOML has no null, so the sentinel (or, for a numeric key, the word ``none``) is also how a
``--set section.key=...`` override unsets a key whose default is not ``None``.
"""

from typing import Any

from pydantic import BaseModel, BeforeValidator, ConfigDict


class Section(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_assignment=True, frozen=False)


def registered_name(value: str, registry, what: str) -> str:
    """``value`` if it names an entry of ``registry`` (any container of names), else ``ValueError``
    listing the names: the check of a config key that selects from a registry (branching rules,
    agent backends), run when the config is validated."""
    if value not in registry:
        raise ValueError(f"unknown {what} {value!r}; choose one of {', '.join(registry)}")
    return value


def none_for(*sentinels: Any) -> BeforeValidator:
    """A ``BeforeValidator`` turning any of ``sentinels`` into ``None`` (use with ``Annotated``).

    Numbers compare by value (``0`` and ``0.0`` alike; booleans never match). A key with only
    numeric sentinels also accepts the string ``"none"`` (any case): a number can never be
    spelled that way, whereas a string key (a file name, an API key) could legitimately be.
    """
    numeric = all(isinstance(s, (int, float)) and not isinstance(s, bool) for s in sentinels)

    def to_none(v: Any) -> Any:
        if isinstance(v, bool):
            return v
        if isinstance(v, str):
            if numeric and v.strip().lower() == "none":
                return None
            return None if v in [s for s in sentinels if isinstance(s, str)] else v
        if isinstance(v, (int, float)) and numeric and any(v == s for s in sentinels):
            return None
        return v

    return BeforeValidator(to_none)
