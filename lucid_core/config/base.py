"""Common base of every config section: unknown keys are errors, assignments are validated."""

from pydantic import BaseModel, ConfigDict


class Section(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_assignment=True, frozen=False)


def registered_name(value: str, registry, what: str) -> str:
    """``value`` if it names an entry of ``registry`` (any container of names), else ``ValueError``
    listing the names: the check of a config key that selects from a registry (branching rules,
    agent backends), run when the config is validated."""
    if value not in registry:
        raise ValueError(f"unknown {what} {value!r}; choose one of {', '.join(registry)}")
    return value
