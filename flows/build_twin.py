"""``build_twin``: a converted twin + the BS layout -> Sionna RT radio maps + nav graph -> ``radio_maps``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config


@flow(name="build_twin", log_prints=True)
def build_twin(twin_id: str, config: Optional[str] = None, sets: Optional[list[str]] = None) -> dict:
    """Radio maps for every BS of ``radio.bs_positions`` (empty: the scene's own APs, else 4 ceiling
    APs) and the nav graph
    of twin ``twin_id`` (a name, an id or a unique id prefix in the ``twins`` table). Returns ``{radio_map_id, n_nodes, ...}``.
    Cached on the twin's content hash, BS layout and radio/nav parameters: never traced twice."""
    from lucid_core.lake.names import resolve_twin
    from tasks._common import lake_of, run_cached
    from tasks.lake import upsert_rows
    from tasks.twin import build_radio_maps, radio_files_exist

    cfg = flow_config(config, sets)
    lake = lake_of(cfg)
    twin = resolve_twin(lake, twin_id, field="twin_id")
    row = run_cached(build_radio_maps, cfg, twin["twin_id"], twin["twin_uri"], scene_id=twin["scene_id"],
                     valid=radio_files_exist)
    upsert_rows(cfg, "radio_maps", [row])
    get_run_logger().info("twin %s -> radio maps %s (%d BSs, %d nav nodes)", twin["twin_id"][:12], row["radio_map_id"][:12],
                          len(row["bs_positions_m"]), row["n_nodes"])
    return {k: row[k] for k in ("radio_map_id", "twin_id", "scene_id", "bs_positions_m", "n_nodes", "n_edges", "shape")}
