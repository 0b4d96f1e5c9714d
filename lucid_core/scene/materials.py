"""The ITU-R P.2040 radio-material catalogue as sionna-rt defines it, and answer canonicalisation.

The catalogue is read from sionna-rt's own table (``sionna/rt/radio_materials/itu.py``,
``ITU_MATERIALS_PROPERTIES``) so LUCID never drifts from what the ray tracer accepts. The table is
parsed from the installed source with ``ast`` rather than imported, because importing
``sionna.rt`` pulls in Mitsuba/Dr.Jit (seconds, and an LLVM backend) just to read a dict.

A material is *valid at f* when f (GHz) lies in one of its frequency ranges: at 5.8 GHz
``floorboard`` (50-100 GHz+) and ``clear_acrylic`` (110-330 GHz) are not, which is why the
canonicaliser maps e.g. acrylic/plastic answers onto the closest valid class.
"""

from __future__ import annotations

import ast
import difflib
import importlib.util
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Optional

from lucid_core.errors import LucidInputError
from lucid_core.scene.material_specs import LiveSet, LiveTable, fallbacks, non_taggable, synonyms

# Materials no asset is made of (``vacuum``: sionna-rt defines it for free space). They stay in the
# catalogue but are never offered to a tagger; ``MaterialSpec.taggable`` sets it.
NON_TAGGABLE = LiveSet(non_taggable)


@dataclass(frozen=True)
class ItuMaterial:
    """One ITU-R P.2040 material: ``ranges_ghz`` [(f_min, f_max)], ``params`` [(a, b, c, d)] with
    eta_r = a f^b and sigma = c f^d (S/m), f in GHz."""

    id: str
    ranges_ghz: tuple[tuple[float, float], ...]
    params: tuple[tuple[float, float, float, float], ...]

    def valid_at(self, frequency_hz: float) -> bool:
        f = frequency_hz / 1e9
        return any(lo <= f <= hi for lo, hi in self.ranges_ghz)

    def properties(self, frequency_hz: float) -> tuple[float, float]:
        """(relative permittivity eta_r, conductivity sigma in S/m) at ``frequency_hz``, from the
        first matching range, exactly as sionna-rt's ``itu_material`` evaluates it."""
        f = frequency_hz / 1e9
        for (lo, hi), (a, b, c, d) in zip(self.ranges_ghz, self.params):
            if lo <= f <= hi:
                return a * f**b, c * f**d
        raise LucidInputError("radio.frequency_hz", f"ITU material {self.id!r} undefined at {f:g} GHz")


def _sionna_itu_source() -> Path:
    spec = importlib.util.find_spec("sionna")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("sionna-rt is not installed; the ITU catalogue comes from it")
    return Path(list(spec.submodule_search_locations)[0]) / "rt" / "radio_materials" / "itu.py"


@lru_cache(maxsize=1)
def _all_materials() -> dict[str, ItuMaterial]:
    table = None
    src = _sionna_itu_source()
    if src.exists():
        tree = ast.parse(src.read_text())
        for node in tree.body:
            if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "ITU_MATERIALS_PROPERTIES" for t in node.targets
            ):
                table = ast.literal_eval(node.value)
    if table is None:  # a future layout of the package: fall back to importing it
        from sionna.rt.radio_materials.itu import ITU_MATERIALS_PROPERTIES as table  # type: ignore
    out = {}
    for name, ranges in table.items():
        out[name] = ItuMaterial(
            id=name,
            ranges_ghz=tuple((float(lo), float(hi)) for lo, hi in ranges.keys()),
            params=tuple(tuple(float(p) for p in v) for v in ranges.values()),
        )
    return out


def all_itu_materials() -> dict[str, ItuMaterial]:
    """Every ITU material sionna-rt defines, whatever the frequency."""
    return dict(_all_materials())


def itu_catalogue(frequency_hz: float, *, taggable_only: bool = True) -> list[str]:
    """ITU ids valid at ``frequency_hz`` (Hz), in sionna-rt's order; without ``vacuum`` unless
    ``taggable_only`` is False."""
    if not frequency_hz > 0:
        raise LucidInputError("radio.frequency_hz", f"must be > 0, got {frequency_hz}")
    ids = [m.id for m in _all_materials().values() if m.valid_at(frequency_hz)]
    if taggable_only:
        skip = non_taggable()
        ids = [i for i in ids if i not in skip]
    return ids


# The canonicaliser's vocabulary and fallbacks come from the material registry (one record per
# material); these names stay importable and always show the registry's current state.
SYNONYMS = LiveTable(synonyms)
_FALLBACK = LiveTable(fallbacks)

_WORD = re.compile(r"[a-z]+")


def _singular(w: str) -> str:
    if len(w) > 4 and w.endswith("ies"):
        return w[:-3] + "y"
    if len(w) > 3 and w.endswith("es") and w[-3] in "sxz":
        return w[:-2]
    if len(w) > 3 and w.endswith("s") and not w.endswith("ss") and w not in ("glass", "gas"):
        return w[:-1]
    return w


def canonicalize(text: str, frequency_hz: float = 5.8e9) -> Optional[str]:
    """Map a free-form material answer to an ITU id valid at ``frequency_hz``, or None (refusal).

    Accepts case, ``itu_`` / ``mat_`` prefixes, underscores/hyphens/spaces, plurals, synonyms
    ("steel", "drywall", "cardboard"), small typos (one or two edits on ids and synonyms), and a
    short sentence that names exactly one material ("The material is concrete."). Two different
    materials named, nothing recognisable, or an id undefined at the frequency with no fallback:
    None. Never raises on junk text.
    """
    if not isinstance(text, str):
        return None
    valid = set(itu_catalogue(frequency_hz, taggable_only=False))
    syn, fallback = synonyms(), fallbacks()
    s = text.strip().lower()
    if not s or len(s) > 400:
        return None
    s = re.sub(r"[`\"'*\[\]{}()<>]", " ", s)
    s = re.sub(r"\b(itu|mat|material|materials)[_\- :]+", " ", s)
    s = s.replace("_", " ").replace("-", " ")
    words = [_singular(w) for w in _WORD.findall(s)]
    if not words:
        return None

    def resolve(mid: Optional[str]) -> Optional[str]:
        if mid is None:
            return None
        if mid not in valid:
            mid = fallback.get(mid)
        return mid if mid in valid else None

    # 1) the whole answer is an id / synonym
    whole = " ".join(words)
    for cand in (whole, whole.replace(" ", "_")):
        if cand.replace(" ", "_") in _all_materials():
            return resolve(cand.replace(" ", "_"))
        if cand in syn:
            return resolve(syn[cand])
    # 2) phrases inside a sentence: longest n-grams first; exactly one distinct material allowed
    found: list[str] = []
    used = [False] * len(words)
    vocab = dict(syn)
    vocab.update({m.replace("_", " "): m for m in _all_materials()})
    for n in (3, 2, 1):
        for i in range(len(words) - n + 1):
            if any(used[i : i + n]):
                continue
            g = " ".join(words[i : i + n])
            if g in vocab:
                found.append(vocab[g])
                for j in range(i, i + n):
                    used[j] = True
    # 3) typos on single words that did not match (only for short answers: a sentence with a typo
    # somewhere is not evidence of a material)
    if not found and len(words) <= 3:
        keys = list(vocab.keys())
        for g in [" ".join(words)] + words:
            if len(g) < 4:
                continue
            m = difflib.get_close_matches(g, keys, n=1, cutoff=0.8)
            if m:
                found.append(vocab[m[0]])
                break
    distinct = {resolve(f) for f in found} - {None}
    if len(distinct) == 1:
        return distinct.pop()
    return None
