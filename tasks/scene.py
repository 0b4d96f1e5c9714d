"""SimBridge tasks: generate a warehouse, convert a USD stage into a wireless-ready twin; thin
wrappers over ``lucid_core.stages.generate_scene`` / ``convert_scene`` with content-hash caching.

Cache keys: generation on (profile, size, seed, layout, detail, folder); conversion on the USD
file's SHA-256 (plus the bytes of every asset layer next to it, so editing a referenced asset
invalidates the key), the ``scene`` config section, the carrier frequency and the name. Outputs
live under ``data/``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

from lucid_core.lake import content_hash
from lucid_core.stages.convert import scene_content_hash, tag_overrides_hash  # noqa: F401  (flows import it from here)
from tasks._common import data_path, lucid_task


def _gen_key(p: dict) -> Any:
    s = p["cfg"].scene
    return [s.profile, p["size"], p["seed"], s.layout, s.detail, str(Path(p["out_dir"]).resolve())]


@lucid_task(name="generate-warehouse", key=_gen_key)
def generate_scene(cfg: Any, size: str, seed: int, out_dir: str) -> dict:
    """``lucid_core.stages.generate_scene`` into ``out_dir`` (its own cache folder, so replaced
    whole); returns the stage path, the placement and face counts."""
    from lucid_core.stages.generate import generate_scene as generate

    gt = generate(cfg, out_dir, size=size, seed=int(seed), force=True)
    return {"stage": gt["stage"], "placements": gt["placements"], "faces": gt.get("faces")}


def _convert_key(p: dict) -> Any:
    cfg = p["cfg"]
    # the overrides file's bytes too: editing it must re-tag, though its path stays the same
    return [scene_content_hash(p["scene"]), cfg.scene, cfg.radio.frequency_hz, tag_overrides_hash(cfg.scene),
            p.get("name")]


def twin_files_exist(out: dict) -> bool:
    """A cached conversion is valid only if its twin folder is still there."""
    return (Path(out["twin_row"]["twin_uri"]) / "scene.xml").is_file()


@lucid_task(name="convert-usd", key=_convert_key)
def convert_usd(cfg: Any, scene: str, name: Optional[str] = None) -> dict:
    """``lucid_core.stages.convert_scene`` into ``data/twins/<key>``.

    Returns the ids, the name, the ``scenes`` row, the ``assets`` rows and the ``twins`` row (not
    yet committed).
    """
    from lucid_core.stages.convert import convert_scene

    key = content_hash(scene_content_hash(scene), cfg.scene, cfg.radio.frequency_hz, length=24)
    # atomic (lucid_core.io_atomic): a crash leaves the old twin folder or none; the folder is
    # this task's own cache entry, so a rerun replaces it whole
    conv = convert_scene(cfg, scene, data_path(cfg, "twins") / key, name=name, force=True)
    return {**conv.summary(), "scene_row": conv.rows["scenes"][0], "asset_rows": conv.rows["assets"],
            "twin_row": conv.rows["twins"][0]}
