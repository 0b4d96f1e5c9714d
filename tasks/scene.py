"""SimBridge tasks: generate a warehouse, convert a USD stage into a wireless-ready twin.

Cache keys: generation on (size, seed); conversion on the USD file's SHA-256 (plus the bytes of
every asset layer next to it, so editing a referenced asset invalidates the key), the ``scene``
config section and the carrier frequency. Outputs live under ``data/``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lucid_core.errors import LucidInputError
from lucid_core.lake import content_hash, conversion_records, file_hash
from tasks._common import data_path, lucid_task


def _gen_key(p: dict) -> Any:
    return [p["cfg"].scene.profile, p["size"], p["seed"], str(Path(p["out_dir"]).resolve())]


@lucid_task(name="generate-warehouse", key=_gen_key, code=("lucid_core.scene.generator",))
def generate_scene(cfg: Any, size: str, seed: int, out_dir: str) -> dict:
    """Generate the procedural warehouse of profile ``scene.profile`` (``lucid_core.scene.generator``);
    returns the stage path."""
    from lucid_core.scene.generator import STAGE_NAME, generate_warehouse

    gt = generate_warehouse(Path(out_dir), size=size, seed=int(seed), profile=cfg.scene.profile,
                            force=True)  # its own cache folder
    return {"stage": str(Path(out_dir) / STAGE_NAME), "placements": gt["placements"], "faces": gt.get("faces")}


def scene_content_hash(scene: str) -> str:
    """SHA-256 over the stage file and every USD layer under its folder (names and bytes)."""
    p = Path(scene)
    if not p.is_file():
        raise LucidInputError("scene", f"no such scene file: {p}")
    parts = {"stage": file_hash(p)}
    for q in sorted(p.parent.rglob("*.usd*")):
        if q != p and q.is_file():
            parts[str(q.relative_to(p.parent))] = file_hash(q)
    return content_hash(parts) if len(parts) > 1 else parts["stage"]


def _convert_key(p: dict) -> Any:
    cfg = p["cfg"]
    # the overrides file's bytes too: editing it must re-tag, though its path stays the same
    ov = cfg.scene.tag_overrides
    ov_hash = file_hash(Path(ov)) if ov and Path(ov).is_file() else None
    return [scene_content_hash(p["scene"]), cfg.scene, cfg.radio.frequency_hz, ov_hash]


def twin_files_exist(out: dict) -> bool:
    """A cached conversion is valid only if its twin folder is still there."""
    return (Path(out["twin_row"]["twin_uri"]) / "scene.xml").is_file()


@lucid_task(name="convert-usd", key=_convert_key, code=("lucid_core.scene", "lucid_core.lake.records"))
def convert_usd(cfg: Any, scene: str) -> dict:
    """USD -> ingest -> material tags -> material-preserving decimation -> Mitsuba XML/PLY
    (``lucid_core.scene.convert.convert_stage``), into ``data/twins/<key>``.

    Returns the ``scenes`` row, the ``assets`` rows and the ``twins`` row (not yet committed).
    """
    from lucid_core.scene.convert import convert_stage
    from lucid_core.scene.tagging import tag_cache_dir

    scene_id = scene_content_hash(scene)
    key = content_hash(scene_id, cfg.scene, cfg.radio.frequency_hz, length=24)
    final = data_path(cfg, "twins") / key
    # atomic (lucid_core.io_atomic): a crash leaves the old twin folder or none; the folder is
    # this task's own cache entry, so a rerun replaces it whole
    res = convert_stage(scene, final, cfg, tag_cache_dir=tag_cache_dir(cfg), force=True)
    rows = conversion_records(scene_id, scene, res, twin_uri=str(final.resolve()),
                              xml_sha256=file_hash(final / "scene.xml"),
                              scene_params=cfg.scene.model_dump(mode="json", exclude={"vlm_api_key"}),
                              frequency_hz=cfg.radio.frequency_hz)
    return {"scene_id": scene_id, "twin_id": res.twin_id, **rows}
