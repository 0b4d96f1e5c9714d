"""What a material tagger sees and answers (paper Sec. V: asset path text + 256x256 thumbnail)."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional, Protocol, runtime_checkable

import numpy as np


@dataclass
class AssetQuery:
    """One asset as the tagger sees it: ``path_text`` (the asset path as referenced) and its
    thumbnail (RGB uint8 [256, 256, 3] plus the PNG bytes). Nothing else: no ground truth."""

    path_text: str
    thumbnail: Optional[np.ndarray] = None
    png: Optional[bytes] = None


@dataclass
class TagResult:
    """``material``: ITU id valid at the frequency; ``confidence`` in [0, 1]; ``backend``;
    ``raw_answer``: backend text before canonicalisation; ``top3``: [(id, score)]."""

    material: str
    confidence: float
    backend: str
    raw_answer: str = ""
    top3: list[tuple[str, float]] = field(default_factory=list)
    low_confidence: bool = False


@runtime_checkable
class MaterialTagger(Protocol):
    """Asset path text + thumbnail -> one ITU material."""

    name: str

    def cache_id(self) -> str:
        """Identifies backend + model + candidate set: part of every cache key."""
        ...

    def tag_many(self, queries: list[AssetQuery]) -> list[TagResult]:
        """Tag a batch (same order). Never raises for a single bad asset; never hangs."""
        ...


_CAMEL = re.compile(r"(?<=[a-z])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])|(?<=[A-Za-z])(?=[0-9])|(?<=[0-9])(?=[A-Za-z])")
_NOISE = {"usd", "usda", "usdc", "usdz", "nvd", "pr", "v", "sm", "a", "b", "c", "d", "e", "f", "x", "cm", "mm", "m",
          "l", "kg", "assets", "asset", "nvidia", "isaac", "omniverse", "props", "prop", "geo", "geom", "mesh",
          "lod", "inst", "instance", "default", "root", "model", "models", "simready", "digitaltwin", "digital", "twin",
          "ipe", "hdri", "mdl", "usdcache", "n", "s", "k"}


def _singular(w: str) -> str:
    """Plural -> singular for matching ("pallets" -> "pallet", "boxes" -> "box", "shelves" ->
    "shelf"); words such as "glass" or "gas" stay."""
    if len(w) > 4 and w.endswith("ves"):
        return w[:-3] + "f"
    if len(w) > 4 and w.endswith("ies"):
        return w[:-3] + "y"
    if len(w) > 3 and w.endswith("xes"):
        return w[:-2]
    if len(w) > 3 and w.endswith("s") and not w.endswith(("ss", "us", "is")):
        return w[:-1]
    return w


def path_tokens(path: str) -> list[list[str]]:
    """Split an asset path into word tokens per path component (file name last), lower-case,
    without extensions, variant codes, dimensions and boilerplate (NVD, PR, SM_, sizes)."""
    parts = [p for p in re.split(r"[\\/]+", path.strip()) if p]
    if parts:
        parts[-1] = re.sub(r"\.(usd[acz]?|mdl)$", "", parts[-1], flags=re.I)
    out = []
    for comp in parts:
        comp = re.sub(r"\d+(\.\d+)?x\d+(\.\d+)?(x\d+(\.\d+)?)?(cm|mm|m)?", " ", comp, flags=re.I)
        words = []
        for chunk in re.split(r"[_\-\.\s\[\]:]+", comp):
            for w in _CAMEL.split(chunk):
                w = w.lower()
                if not w or w.isdigit() or w in _NOISE or len(w) == 1:
                    continue
                words.append(_singular(w))
        if words:
            out.append(words)
    return out


def path_sentence(path: str, components: int = 5) -> str:
    """The last ``components`` path components as a plain phrase for the sentence embedder."""
    toks = path_tokens(path)[-components:]
    seen, words = set(), []
    for comp in toks:
        for w in comp:
            if w not in seen:
                words.append(w)
                seen.add(w)
    return " ".join(words)
