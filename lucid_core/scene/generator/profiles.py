"""Generator profiles: one registry entry per kind of warehouse the generator can build.

A profile is a function ``generate(out_dir, size, seed, layout, progress, detail) -> ground truth``
plus the sizes it defines. ``standard`` is the original procedural warehouse (8-12 m building,
3-4 m racks, 4 automatic APs); ``highbay`` is a high-bay distribution centre with 10 m racks just
under the roof, a fire wall between storage and dispatch and its own AP deployment
(``docs/twin_highbay.md``). Adding a profile is one decorated function::

    @register_profile("coldstore", sizes=("small",), description="...")
    def generate_coldstore(out_dir, size, seed, layout, progress, detail) -> dict: ...

Selected by ``scene.profile`` (config) or ``lucid scene generate --profile NAME``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from lucid_core.errors import LucidInputError

DEFAULT_PROFILE = "standard"


@dataclass(frozen=True)
class Profile:
    """One generator profile: ``generate`` writes the stage + ``ground_truth.json`` and returns the
    ground-truth dict; ``sizes`` are the size names it accepts (first = its smallest)."""

    name: str
    sizes: tuple[str, ...]
    description: str
    generate: Callable[..., dict]


_PROFILES: dict[str, Profile] = {}


def register_profile(name: str, *, sizes: tuple[str, ...], description: str):
    """Decorator: register ``fn(out_dir, size, seed, layout, progress, detail) -> dict`` as profile
    ``name``. Registering a name twice replaces the first (a test may override a profile)."""

    def deco(fn: Callable[..., dict]) -> Callable[..., dict]:
        _PROFILES[name] = Profile(name, tuple(sizes), description, fn)
        return fn

    return deco


def _builtins() -> None:
    # the built-in profiles register themselves when their modules are imported
    import lucid_core.scene.generator.highbay  # noqa: F401
    import lucid_core.scene.generator.warehouse  # noqa: F401


def profile_names() -> list[str]:
    _builtins()
    return sorted(_PROFILES)


def get_profile(name: str | None, field: str = "scene.profile") -> Profile:
    """The profile called ``name`` (None = ``standard``); unknown names raise ``LucidInputError``."""
    _builtins()
    name = DEFAULT_PROFILE if name in (None, "") else name
    if name not in _PROFILES:
        raise LucidInputError(field, f"unknown generator profile {name!r}; known: {', '.join(sorted(_PROFILES))}")
    return _PROFILES[name]
