"""``convert_scene``: USD -> material tags -> decimation -> Mitsuba XML/PLY -> ``scenes``, ``assets``,
``twins``; ``convert_inbox``: the scheduled batch conversion of every USD dropped in the inbox."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config
from flows._errors import fails_cleanly

USD_SUFFIXES = (".usd", ".usda", ".usdc", ".usdz")


@flow(name="convert_scene", log_prints=True)
@fails_cleanly
def convert_scene(scene: str, name: Optional[str] = None, config: Optional[str] = None,
                  sets: Optional[list[str]] = None) -> dict:
    """Convert one USD stage into a wireless-ready twin; returns ``{scene_id, twin_id, twin_uri}``.

    Cached on the scene file's content hash and the ``scene`` config section: an unchanged scene
    is never converted twice. Lake rows are written only after the twin files exist. Publishes a
    markdown summary (ids, name, counts).

    Args:
        scene: path of the USD stage (.usd, .usda, .usdc, .usdz) on the machine that runs the flow.
        name: human name of the scene and its twin (default: the stage file's stem); other flows and
            commands accept it wherever they take a twin id.
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from tasks.lake import upsert_rows
    from tasks._common import run_cached
    from tasks.scene import convert_usd, scene_content_hash, twin_files_exist

    from flows._artifacts import publish_markdown, summary_markdown

    log = get_run_logger()
    cfg = flow_config(config, sets)
    scene_content_hash(scene)  # a missing scene fails the run here, with a clear message
    log.info("convert: %s (tags, decimation, Mitsuba XML/PLY)", scene)
    out = run_cached(convert_usd, cfg, scene, name=name, valid=twin_files_exist)
    upsert_rows(cfg, "scenes", [out["scene_row"]])
    upsert_rows(cfg, "assets", out["asset_rows"])
    upsert_rows(cfg, "twins", [out["twin_row"]])
    log.info("scene %s -> twin %s (%s)", out["scene_id"][:12], out["twin_id"][:12], out["twin_row"]["twin_uri"])
    sr, tr = out["scene_row"], out["twin_row"]
    publish_markdown("convert-scene", summary_markdown("Scene converted", {
        "scene": scene, "name": sr.get("name") or "", "scene_id": out["scene_id"], "twin_id": out["twin_id"],
        "twin folder": tr["twin_uri"], "assets": len(out["asset_rows"]), "faces in": tr.get("n_faces_in"),
        "faces out": tr.get("n_faces_out"), "materials": ", ".join(tr.get("materials") or [])}),
        f"twin {out['twin_id'][:12]} of {Path(scene).name}")
    return {"scene_id": out["scene_id"], "twin_id": out["twin_id"], "name": tr["name"], "twin_uri": tr["twin_uri"]}


@flow(name="convert_inbox", log_prints=True)
@fails_cleanly
def convert_inbox(config: Optional[str] = None, sets: Optional[list[str]] = None) -> list[dict]:
    """Convert every USD file in ``pipeline.inbox_dir`` (cached per file content, so re-running the
    schedule on an unchanged inbox converts nothing).

    Args:
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    cfg = flow_config(config, sets)
    inbox = Path(cfg.pipeline.inbox_dir)
    inbox.mkdir(parents=True, exist_ok=True)
    files = sorted(p for p in inbox.iterdir() if p.suffix.lower() in USD_SUFFIXES)
    get_run_logger().info("inbox %s: %d USD file(s)", inbox, len(files))
    if cfg.pipeline.task_runner != "dask" or len(files) < 2:
        # one conversion at a time in this process: USD, numba and Mitsuba are not shared across threads
        return [convert_scene(str(p), config=config, sets=sets) for p in files]
    return _convert_on_dask(cfg, files)


def _convert_on_dask(cfg, files: list[Path]) -> list[dict]:
    """Every file's ``convert-usd`` task at once on the Dask cluster (one conversion per worker
    process); the lake rows are upserted once all conversions finished, so a failed or killed
    conversion leaves the lake as it was, and the rerun converts only what is not cached."""
    from flows._runners import parallel
    from tasks._common import run_cached
    from tasks.lake import upsert_rows
    from tasks.scene import convert_usd, scene_content_hash, twin_files_exist

    for p in files:
        scene_content_hash(p)
    with parallel(cfg) as pool:
        futures = [pool.submit(convert_usd, cfg, str(p)) for p in files]
        outs = [f.result() for f in futures]
    # a cached conversion whose twin folder was deleted since: converted again, here
    outs = [o if twin_files_exist(o) else run_cached(convert_usd, cfg, str(p), valid=twin_files_exist)
            for p, o in zip(files, outs)]
    upsert_rows(cfg, "scenes", [o["scene_row"] for o in outs])
    upsert_rows(cfg, "assets", [r for o in outs for r in o["asset_rows"]])
    upsert_rows(cfg, "twins", [o["twin_row"] for o in outs])
    get_run_logger().info("inbox: %d scene(s) converted on Dask", len(outs))
    return [{"scene_id": o["scene_id"], "twin_id": o["twin_id"], "name": o["twin_row"]["name"],
             "twin_uri": o["twin_row"]["twin_uri"]} for o in outs]


@flow(name="generate_scene", log_prints=True)
@fails_cleanly
def generate_scene(out_dir: str, size: Optional[str] = None, seed: Optional[int] = None,
                   config: Optional[str] = None, sets: Optional[list[str]] = None) -> dict:
    """Generate the procedural warehouse into ``out_dir`` (cached on size and seed).

    Args:
        out_dir: folder the USD stage is written to.
        size: warehouse size: small, medium or paper; empty: `scene.size`.
        seed: seed of the procedural layout; empty: `scene.seed`.
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from tasks._common import run_cached
    from tasks.scene import generate_scene as generate_task

    cfg = flow_config(config, sets)
    return run_cached(generate_task, cfg, size or cfg.scene.size, cfg.scene.seed if seed is None else int(seed),
                      out_dir, valid=lambda o: Path(o["stage"]).is_file())
