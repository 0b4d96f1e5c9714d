"""Radio-material tagging of scene assets (paper Sec. V): backends, cache, propagation."""

from pathlib import Path

from lucid_core.scene.tagging.base import AssetQuery, MaterialTagger, TagResult, path_sentence, path_tokens
from lucid_core.scene.tagging.overrides import TagOverrides, load_overrides
from lucid_core.scene.tagging.scene_tags import asset_content_hash, tag_scene, write_tag_layer


def tag_cache_dir(cfg) -> Path:
    """The material-tag cache folder of ``cfg``: ``scene.tag_cache_dir``, or, when that is empty,
    ``<pipeline.data_dir>/cache/tags``. The one rule every caller (``lucid scene tag``,
    ``lucid scene convert``, the convert task) uses, so they share one cache. Creates nothing."""
    return Path(cfg.scene.tag_cache_dir or Path(cfg.pipeline.data_dir, "cache", "tags"))


def make_tagger(cfg, backend: str | None = None):
    """The tagger ``cfg.scene.tagger`` (or ``backend``) names, at ``cfg.radio.frequency_hz``."""
    from lucid_core.errors import LucidInputError
    from lucid_core.scene.tagging.embedded import EmbeddedTagger

    b = backend or cfg.scene.tagger
    f = cfg.radio.frequency_hz
    emb = EmbeddedTagger(frequency_hz=f, low_confidence=cfg.scene.low_confidence)
    if b == "embedded":
        return emb
    if b == "vlm":
        from lucid_core.scene.tagging.vlm import VlmTagger

        return VlmTagger(cfg.scene.vlm_endpoint, cfg.scene.vlm_model, timeout_s=cfg.scene.vlm_timeout_s,
                         api_key=cfg.scene.vlm_api_key, frequency_hz=f, low_confidence=cfg.scene.low_confidence,
                         fallback=emb, max_transport_failures=cfg.scene.vlm_max_transport_failures)
    raise LucidInputError("scene.tagger", f"unknown backend {b!r}; use embedded or vlm")


def tag_options(cfg, overrides: Path | str | None = None) -> dict:
    """The ``tag_scene`` keyword arguments ``cfg`` sets: the low-confidence flag, the review
    threshold and the overrides file (``overrides`` if given, else ``scene.tag_overrides``)."""
    src = overrides if overrides is not None else cfg.scene.tag_overrides
    return {"low_confidence": cfg.scene.low_confidence, "review_below": cfg.scene.tag_review_below,
            "overrides": None if src is None else load_overrides(src, cfg.radio.frequency_hz)}


__all__ = ["AssetQuery", "MaterialTagger", "TagOverrides", "TagResult", "asset_content_hash", "load_overrides",
           "make_tagger", "path_sentence", "tag_cache_dir", "tag_options", "path_tokens", "tag_scene", "write_tag_layer"]
