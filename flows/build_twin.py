"""``build_twin``: a converted twin + the BS layout -> Sionna RT radio maps + nav graph -> ``radio_maps``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config
from flows._errors import fails_cleanly


@flow(name="build_twin", log_prints=True)
@fails_cleanly
def build_twin(twin_id: str, config: Optional[str] = None, sets: Optional[list[str]] = None) -> dict:
    """Sionna RT radio maps for every BS and the nav graph of a converted twin; returns
    ``{radio_map_id, n_nodes, ...}``. BSs: ``radio.bs_positions``, else the scene's own APs, else
    4 ceiling APs. Cached on the twin's content hash, BS layout and radio/nav parameters: never
    traced twice. Publishes a markdown summary (ids, BSs, nav graph size).

    Args:
        twin_id: twin name, id or unique id prefix (see `lucid twin list`).
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from lucid_core.lake.names import resolve_twin
    from tasks._common import lake_of, run_cached
    from tasks.lake import upsert_rows
    from tasks.twin import build_radio_maps, radio_files_exist

    from flows._artifacts import publish_markdown, summary_markdown

    log = get_run_logger()
    cfg = flow_config(config, sets)
    lake = lake_of(cfg)
    twin = resolve_twin(lake, twin_id, field="twin_id")
    twin_id = twin["twin_id"]
    log.info("twin %s (%s): radio maps and nav graph (%s)", twin.get("name") or twin_id[:12], twin_id[:12],
             twin["twin_uri"])
    row = run_cached(build_radio_maps, cfg, twin_id, twin["twin_uri"], scene_id=twin["scene_id"],
                     valid=radio_files_exist)
    upsert_rows(cfg, "radio_maps", [row])
    log.info("twin %s -> radio maps %s (%d BSs, %d nav nodes)", twin_id[:12], row["radio_map_id"][:12],
             len(row["bs_positions_m"]), row["n_nodes"])
    publish_markdown("build-twin", summary_markdown("Twin built", {
        "twin_id": twin_id, "name": twin.get("name") or "", "scene_id": twin["scene_id"] or "",
        "radio_map_id": row["radio_map_id"], "BSs": len(row["bs_positions_m"]), "nav nodes": row["n_nodes"],
        "nav edges": row["n_edges"], "radio-map shape [B, ny, nx]": str(row["shape"])}),
        f"radio maps {row['radio_map_id'][:12]} of twin {twin_id[:12]}")
    return {k: row[k] for k in ("radio_map_id", "twin_id", "scene_id", "bs_positions_m", "n_nodes", "n_edges", "shape")}
