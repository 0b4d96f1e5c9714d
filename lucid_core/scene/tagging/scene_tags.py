"""Tag every asset of an ingested scene, cache by content hash, propagate to every prim.

Cache key = sha256(asset content hash | asset path text | tagger.cache_id()): the content hash
is the file's bytes (geometry authored in the stage: its points and faces), the path text is
part of what the tagger sees, and the tagger id covers backend, model, frequency and candidates.
One small JSON file per key under ``cache_dir`` (safe to share between runs and scenes).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from lucid_core.lake.hashing import file_hash
from lucid_core.scene.tagging.base import AssetQuery, MaterialTagger
from lucid_core.scene.tagging.overrides import TagOverrides
from lucid_core.scene.thumbnails import thumbnail_for_asset, to_png
from lucid_core.scene.types import IngestedScene, MaterialTag

_FILE_HASH: dict[tuple[str, float, int], str] = {}


def asset_content_hash(scene: IngestedScene, key: str) -> str:
    """sha256 of the asset file's bytes, or of its first mesh's geometry for stage-authored assets."""
    a = scene.assets[key]
    h = hashlib.sha256()
    if a.file is not None and Path(str(a.file)).exists():
        p = Path(str(a.file))
        st = p.stat()
        ck = (str(p.resolve()), st.st_mtime, st.st_size)
        if ck not in _FILE_HASH:
            _FILE_HASH[ck] = file_hash(p)
        return _FILE_HASH[ck]
    for wm in scene.iter_world_meshes([key]):
        h.update(np.ascontiguousarray(wm.vertices - wm.vertices.min(0)).round(6).tobytes())
        h.update(np.ascontiguousarray(wm.faces).tobytes())
        break
    h.update(key.encode())
    return h.hexdigest()


def tag_scene(scene: IngestedScene, tagger: MaterialTagger, cache_dir: Optional[Path], *,
              low_confidence: float = 0.5, progress: Optional[Callable[[int, int], None]] = None,
              stats: Optional[dict] = None, thumbnails_dir: Optional[Path] = None,
              review_below: float = 0.0, overrides: Optional[TagOverrides] = None) -> dict[str, MaterialTag]:
    """Tag each asset once and propagate it to all its prims (``MaterialTag.prims``).

    ``cache_dir`` None disables the cache. ``stats`` (if given) receives cache hits/misses and
    totals. ``thumbnails_dir`` (if given) receives one PNG per tagged asset. A tag whose
    confidence is below ``review_below`` is marked ``needs_review``. ``overrides`` (see
    ``tagging.overrides``) settle the assets they match before any backend runs: those get the
    overridden material, confidence 1.0, backend ``override`` and their source; never cached.
    """
    keys = list(scene.assets)
    tags: dict[str, MaterialTag] = {}
    n_over = 0
    if overrides is not None:
        for k in keys:
            m = overrides.match(k)
            if m is not None:
                src = f"{overrides.source}:{m[0]}"
                tags[k] = MaterialTag(asset=k, material=m[1], confidence=1.0, backend="override", raw_answer=src,
                                      prims=scene.assets[k].prims, source=src)
                n_over += 1
    cache = Path(cache_dir) if cache_dir is not None else None
    if cache is not None:
        cache.mkdir(parents=True, exist_ok=True)
    tid = tagger.cache_id()
    todo: list[tuple[str, str]] = []
    hits = 0
    for k in keys:
        if k in tags:  # overridden
            continue
        ck = hashlib.sha256(f"{asset_content_hash(scene, k)}|{k}|{tid}".encode()).hexdigest()
        f = cache / f"{ck}.json" if cache is not None else None
        if f is not None and f.exists():
            try:
                t = MaterialTag.from_dict(json.loads(f.read_text()))
                t.asset, t.prims = k, scene.assets[k].prims
                t.low_confidence = t.confidence < low_confidence or t.low_confidence
                tags[k] = t
                hits += 1
                continue
            except (ValueError, KeyError):  # a corrupt cache entry is recomputed
                pass
        todo.append((k, ck))
    queries = []
    for i, (k, _) in enumerate(todo):
        img = thumbnail_for_asset(scene, k)
        png = to_png(img)
        if thumbnails_dir is not None:
            tp = Path(thumbnails_dir) / (k.strip("/").replace("/", "__") + ".png")
            tp.parent.mkdir(parents=True, exist_ok=True)
            tp.write_bytes(png)
        queries.append(AssetQuery(path_text=k, thumbnail=img, png=png))
        if progress:
            progress(i + 1, len(todo))
    results = tagger.tag_many(queries) if queries else []
    for (k, ck), r in zip(todo, results):
        t = MaterialTag(asset=k, material=r.material, confidence=float(r.confidence), backend=r.backend,
                        raw_answer=r.raw_answer, prims=scene.assets[k].prims,
                        low_confidence=bool(r.low_confidence or r.confidence < low_confidence), top3=list(r.top3))
        tags[k] = t
        if cache is not None:
            (cache / f"{ck}.json").write_text(json.dumps(t.to_dict()))
    for t in tags.values():
        t.needs_review = t.backend != "override" and t.confidence < review_below
    if stats is not None:
        stats.update(assets=len(keys), cache_hits=hits, tagged=len(todo),
                     prims_covered=sum(t.prims for t in tags.values()),
                     low_confidence=sum(t.low_confidence for t in tags.values()),
                     needs_review=sum(t.needs_review for t in tags.values()), overridden=n_over)
    return {k: tags[k] for k in keys}


def write_tag_layer(scene: IngestedScene, tags: dict[str, MaterialTag], out_path: Path) -> int:
    """An override layer that authors ``custom string lucid:radioMaterial`` (and confidence) on every
    placement prim; sublayer it over the stage to see the propagation in any USD tool. Returns the
    number of prims written (instance proxies cannot take overs and are skipped)."""
    from pxr import Sdf

    layer = Sdf.Layer.CreateNew(str(out_path)) if not Path(out_path).exists() else Sdf.Layer.FindOrOpen(str(out_path))
    layer.Clear()
    n = 0
    stage = getattr(scene, "_stage", None)
    with Sdf.ChangeBlock():
        for k, t in tags.items():
            for pp in scene.assets[k].prim_paths:
                if stage is not None:
                    pr = stage.GetPrimAtPath(pp)
                    if pr and pr.IsInstanceProxy():
                        continue
                spec = Sdf.CreatePrimInLayer(layer, pp)
                spec.specifier = Sdf.SpecifierOver
                a = Sdf.AttributeSpec(spec, "lucid:radioMaterial", Sdf.ValueTypeNames.String)
                a.custom = True
                a.default = t.material
                c = Sdf.AttributeSpec(spec, "lucid:radioMaterialConfidence", Sdf.ValueTypeNames.Float)
                c.custom = True
                c.default = float(t.confidence)
                n += 1
    layer.Save()
    return n
