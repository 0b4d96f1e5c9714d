"""Material overrides: a person's answer for the assets a tagger cannot know (paper Sec. V leaves
the tagger's mistakes to the user; this is the place to correct them).

File format (TOML), asset path or glob -> ITU material id, top-level or under ``[materials]``::

    "lib/chess/pawn.usda" = "marble"
    "**/board*.usd*" = "wood"

A key matches an asset when it equals the asset key (as ``lucid scene tag`` prints it), or when
it matches as a glob (``fnmatch``: ``*`` also crosses ``/``), or when the asset key ends with
``/KEY`` (so a file name alone matches that file wherever it lies). When several keys match, the
first in the file wins (a file is read top to bottom, as a person writes it). Overrides win over
every backend: the tag gets confidence 1.0, backend ``override`` and its source
``FILE:KEY``, and never needs review.
"""

from __future__ import annotations

import fnmatch
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from lucid_core.errors import LucidInputError


@dataclass
class TagOverrides:
    """Ordered (pattern, ITU id) rules read from ``source``."""

    source: str
    rules: list[tuple[str, str]] = field(default_factory=list)

    def match(self, asset_key: str) -> Optional[tuple[str, str]]:
        """(pattern, material) of the first rule that matches ``asset_key``, or None."""
        for pat, mat in self.rules:
            if asset_key == pat or asset_key.endswith("/" + pat) or fnmatch.fnmatchcase(asset_key, pat):
                return pat, mat
        return None


def load_overrides(path: Path | str, frequency_hz: float) -> TagOverrides:
    """Read and validate an overrides file. Raises ``LucidInputError`` (field ``--overrides``) for
    a missing, non-UTF-8 or invalid TOML file, a value that is not a string, or a material that is
    not an ITU id valid at ``frequency_hz`` (Hz)."""
    from lucid_core.scene.materials import itu_catalogue

    p = Path(path)
    if not p.is_file():
        raise LucidInputError("--overrides", f"no such file: {p}")
    try:
        data = tomllib.loads(p.read_bytes().decode("utf-8"))
    except UnicodeDecodeError:
        raise LucidInputError("--overrides", f"{p}: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as e:
        raise LucidInputError("--overrides", f"{p}: invalid TOML: {' '.join(str(e).split())}") from None
    table = data.get("materials", data) if isinstance(data.get("materials"), dict) else data
    valid = itu_catalogue(frequency_hz)
    rules: list[tuple[str, str]] = []
    for k, v in table.items():
        if isinstance(v, dict):
            raise LucidInputError("--overrides", f"{p}: [{k}] is a table; write \"ASSET_OR_GLOB\" = \"ITU material\"")
        if not isinstance(v, str):
            raise LucidInputError("--overrides", f"{p}: {k!r} must map to an ITU material name, got {v!r}")
        mat = v.strip()
        if mat not in valid:
            raise LucidInputError("--overrides", f"{p}: {k!r} names unknown ITU material {mat!r} at "
                                  f"{frequency_hz / 1e9:g} GHz (known: {', '.join(valid)})")
        if not str(k).strip():
            raise LucidInputError("--overrides", f"{p}: empty asset pattern")
        rules.append((str(k).strip(), mat))
    return TagOverrides(str(p), rules)
