"""``build_twin``: a converted twin + the BS layout -> Sionna RT radio maps + nav graph -> ``radio_maps``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config


@flow(name="build_twin", log_prints=True)
def build_twin(twin_id: str, config: Optional[str] = None, sets: Optional[list[str]] = None) -> dict:
    """Radio maps for every BS of ``radio.bs_positions`` (empty: the scene's own APs, else 4 ceiling
    APs) and the nav graph
    of twin ``twin_id`` (from the ``twins`` table). Returns ``{radio_map_id, n_nodes, ...}``.
    Cached on the twin's content hash, BS layout and radio/nav parameters: never traced twice."""
    from lucid_core.errors import LucidInputError
    from tasks._common import lake_of, run_cached
    from tasks.lake import upsert_rows
    from tasks.twin import build_radio_maps, radio_files_exist

    cfg = flow_config(config, sets)
    lake = lake_of(cfg)
    twin = lake.get("twins", twin_id=twin_id)
    if twin is None:
        raise LucidInputError("twin_id", f"no twin {twin_id!r} in the lake at {lake.root}; run convert_scene first")
    scene = lake.get("scenes", scene_id=twin["scene_id"]) if twin["scene_id"] else None
    if scene is None or not scene["bbox_min_m"]:
        raise LucidInputError("twin_id", f"twin {twin_id[:12]} has no scene bounding box in the lake")
    bbox = [list(scene["bbox_min_m"]), list(scene["bbox_max_m"])]
    row = run_cached(build_radio_maps, cfg, twin_id, twin["twin_uri"], bbox, scene_id=twin["scene_id"],
                     valid=radio_files_exist)
    upsert_rows(cfg, "radio_maps", [row])
    get_run_logger().info("twin %s -> radio maps %s (%d BSs, %d nav nodes)", twin_id[:12], row["radio_map_id"][:12],
                          len(row["bs_positions_m"]), row["n_nodes"])
    return {k: row[k] for k in ("radio_map_id", "twin_id", "scene_id", "bs_positions_m", "n_nodes", "n_edges", "shape")}
