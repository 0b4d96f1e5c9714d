"""SimBridge tasks: generate a warehouse, convert a USD stage into a wireless-ready twin.

Cache keys: generation on (size, seed); conversion on the USD file's SHA-256 (plus the bytes of
every asset layer next to it, so editing a referenced asset invalidates the key), the ``scene``
config section and the carrier frequency. Outputs live under ``data/``.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

from lucid_core.errors import LucidInputError
from lucid_core.lake import content_hash, dumps, file_hash
from tasks._common import data_path, lucid_task


def _gen_key(p: dict) -> Any:
    return [p["size"], p["seed"], str(Path(p["out_dir"]).resolve())]


@lucid_task(name="generate-warehouse", key=_gen_key, code=("lucid_core.scene.generator",))
def generate_scene(cfg: Any, size: str, seed: int, out_dir: str) -> dict:
    """Generate the procedural warehouse (``lucid_core.scene.generator``); returns the stage path."""
    from lucid_core.scene.generator import STAGE_NAME, generate_warehouse

    gt = generate_warehouse(Path(out_dir), size=size, seed=int(seed))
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
    return [scene_content_hash(p["scene"]), cfg.scene, cfg.radio.frequency_hz]


def twin_files_exist(out: dict) -> bool:
    """A cached conversion is valid only if its twin folder is still there."""
    return (Path(out["twin_row"]["twin_uri"]) / "scene.xml").is_file()


@lucid_task(name="convert-usd", key=_convert_key, code=("lucid_core.scene",))
def convert_usd(cfg: Any, scene: str) -> dict:
    """USD -> ingest -> material tags -> material-preserving decimation -> Mitsuba XML/PLY.

    Returns the ``scenes`` row, the ``assets`` rows and the ``twins`` row (not yet committed).
    """
    from lucid_core.scene.decimate import decimate, world_mesh_source
    from lucid_core.scene.mitsuba_export import export_scene
    from lucid_core.scene.tagging import make_tagger, tag_scene
    from lucid_core.scene.usd_io import ingest_stage

    scene_id = scene_content_hash(scene)
    sc = ingest_stage(scene)
    tags = tag_scene(sc, make_tagger(cfg), cache_dir=data_path(cfg, "cache", "tags"),
                     low_confidence=cfg.scene.low_confidence)
    dec = decimate(world_mesh_source(sc, tags), retain=cfg.scene.retain, normal_bins_per_axis=cfg.scene.normal_bins)
    key = content_hash(scene_id, cfg.scene, cfg.radio.frequency_hz, length=24)
    final = data_path(cfg, "twins") / key
    tmp = final.with_name(key + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    ex = export_scene(dec.meshes, tmp, frequency_hz=cfg.radio.frequency_hz)
    (tmp / "report.json").write_text(json.dumps({"decimation": dec.summary(), "export": ex.to_dict()}, default=str))
    shutil.rmtree(final, ignore_errors=True)
    tmp.rename(final)  # a crash before this line leaves no half-written twin folder
    counts = sc.counts.to_dict()
    scene_row = {
        "scene_id": scene_id, "source_uri": str(Path(scene).resolve()), "name": Path(scene).parent.name,
        "n_prims": counts.get("prims"), "n_meshes": counts.get("meshes"), "n_vertices": counts.get("vertices"),
        "n_faces": counts.get("faces"), "n_assets": len(sc.assets),
        "bbox_min_m": [float(v) for v in sc.bbox[0]], "bbox_max_m": [float(v) for v in sc.bbox[1]],
        "params_json": dumps({"meters_per_unit": sc.meters_per_unit, "up_axis": sc.up_axis}),
    }
    asset_rows = [
        {"scene_id": scene_id, "asset_path": t.asset, "n_prims": int(t.prims), "material": t.material,
         "confidence": float(t.confidence), "backend": t.backend, "raw_answer": t.raw_answer,
         "low_confidence": bool(t.low_confidence)}
        for t in sorted(tags.values(), key=lambda t: t.asset)
    ]
    twin_row = {
        "twin_id": ex.twin_id, "scene_id": scene_id, "twin_uri": str(final.resolve()),
        "xml_sha256": file_hash(final / "scene.xml"), "n_faces_in": int(dec.input_faces),
        "n_faces_out": int(dec.output_faces), "materials": sorted(dec.meshes),
        "params_json": dumps({"scene": cfg.scene.model_dump(mode="json", exclude={"vlm_api_key"}), "frequency_hz": cfg.radio.frequency_hz,
                              "voxel_m": dec.voxel_m}),
    }
    return {"scene_id": scene_id, "twin_id": ex.twin_id, "scene_row": scene_row, "asset_rows": asset_rows,
            "twin_row": twin_row}
