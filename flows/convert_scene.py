"""``convert_scene``: USD -> material tags -> decimation -> Mitsuba XML/PLY -> ``scenes``, ``assets``,
``twins``; ``convert_inbox``: the scheduled batch conversion of every USD dropped in the inbox."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config

USD_SUFFIXES = (".usd", ".usda", ".usdc", ".usdz")


@flow(name="convert_scene", log_prints=True)
def convert_scene(scene: str, name: Optional[str] = None, config: Optional[str] = None,
                  sets: Optional[list[str]] = None) -> dict:
    """Convert one USD stage into a wireless-ready twin; returns ``{scene_id, twin_id, twin_uri}``.

    Cached on the scene file's content hash and the ``scene`` config section: an unchanged scene
    is never converted twice. Lake rows are written only after the twin files exist.
    """
    from tasks.lake import upsert_rows
    from tasks._common import run_cached
    from tasks.scene import convert_usd, scene_content_hash, twin_files_exist

    cfg = flow_config(config, sets)
    scene_content_hash(scene)  # a missing scene fails the run here, with a clear message
    out = run_cached(convert_usd, cfg, scene, name=name, valid=twin_files_exist)
    upsert_rows(cfg, "scenes", [out["scene_row"]])
    upsert_rows(cfg, "assets", out["asset_rows"])
    upsert_rows(cfg, "twins", [out["twin_row"]])
    get_run_logger().info("scene %s -> twin %s", out["scene_id"][:12], out["twin_id"][:12])
    return {"scene_id": out["scene_id"], "twin_id": out["twin_id"], "name": out["twin_row"]["name"],
            "twin_uri": out["twin_row"]["twin_uri"]}


@flow(name="convert_inbox", log_prints=True)
def convert_inbox(config: Optional[str] = None, sets: Optional[list[str]] = None) -> list[dict]:
    """Convert every USD file in ``pipeline.inbox_dir`` (cached per file content, so re-running the
    schedule on an unchanged inbox converts nothing)."""
    cfg = flow_config(config, sets)
    inbox = Path(cfg.pipeline.inbox_dir)
    inbox.mkdir(parents=True, exist_ok=True)
    files = sorted(p for p in inbox.iterdir() if p.suffix.lower() in USD_SUFFIXES)
    get_run_logger().info("inbox %s: %d USD file(s)", inbox, len(files))
    return [convert_scene(str(p), config=config, sets=sets) for p in files]


@flow(name="generate_scene", log_prints=True)
def generate_scene(out_dir: str, size: Optional[str] = None, seed: Optional[int] = None,
                   config: Optional[str] = None, sets: Optional[list[str]] = None) -> dict:
    """Generate the procedural warehouse into ``out_dir`` (cached on size and seed)."""
    from tasks._common import run_cached
    from tasks.scene import generate_scene as generate_task

    cfg = flow_config(config, sets)
    return run_cached(generate_task, cfg, size or cfg.scene.size, cfg.scene.seed if seed is None else int(seed),
                      out_dir, valid=lambda o: Path(o["stage"]).is_file())
