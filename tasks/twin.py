"""Digital-twin tasks: radio maps (Sionna RT) and the nav graph of a twin + BS layout, and the
loader that turns a ``radio_maps`` row back into an ``Environment`` for evaluation.

Cache key of the build: the twin id (a content hash of its XML/PLY bytes), the scene bbox, the
BS layout (config) and every ``radio`` and ``nav`` parameter. The radio-map tensor and the nav
graph are stored as files beside the ``radio_maps`` table (URI + SHA-256).
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.lake import content_hash, dumps
from tasks._common import data_path, lake_of, lucid_task


def _twin_key(p: dict) -> Any:
    from lucid_core.radio.bs_layout import twin_access_points

    cfg = p["cfg"]
    # the scene's own APs (report.json) are used when radio.bs_positions is empty
    return [p["twin_id"], p["twin_uri"], p["bbox"], cfg.radio, cfg.nav, twin_access_points(p["twin_uri"])]


@lucid_task(name="build-radio-maps-nav", key=_twin_key, retries=1, retry_delay_s=1.0,
            code=("lucid_core.radio", "lucid_core.nav"))
def build_radio_maps(cfg: Any, twin_id: str, twin_uri: str, bbox: list[list[float]], scene_id: str | None = None) -> dict:
    """Height map -> nav graph, then one Sionna RT path-gain map per BS; both as lake files.
    BSs: ``radio.bs_positions``, else the scene's own access points, else 4 automatic ceiling APs.

    Returns the ``radio_maps`` row (not yet committed). Retried once: Dr.Jit's first JIT compile
    can fail transiently when another process is writing the same kernel cache.
    """
    from lucid_core.nav.from_twin import build_nav_graph
    from lucid_core.nav.heightmap import trace_height_map
    from lucid_core.radio import bs_layout
    from lucid_core.radio.bs_layout import choose_bs_positions
    from lucid_core.radio.solver import setup_drjit, solve_radio_maps

    twin_dir = Path(twin_uri)
    if not (twin_dir / "scene.xml").is_file():
        raise LucidInputError("twin_id", f"twin {twin_id[:12]}: no scene.xml in {twin_dir}; convert the scene again")
    bb = np.asarray(bbox, dtype=np.float64)
    setup_drjit(cfg.radio)
    hm = trace_height_map(twin_dir / "scene.xml", cfg.radio, cfg.nav, bbox=bb)
    graph = build_nav_graph(hm, cfg.nav)
    positions, source = choose_bs_positions(None, cfg.radio.bs_positions, twin_dir)
    bs = bs_layout(positions, bb, height_m=cfg.radio.bs_height_m, floor_z=hm.floor_z, field=source)
    rm = solve_radio_maps(twin_dir, bs, cfg.radio, cache_dir=data_path(cfg, "cache", "radio_maps"), bbox=bb,
                          floor_z=hm.floor_z, twin_id=twin_id)
    lake = lake_of(cfg)
    tensor = lake.write_arrays("radio_maps", {
        "path_gain": rm.path_gain, "gain_db": rm.path_gain_db(cfg.radio.gain_floor_db).astype(np.float32),
        "bs_positions": rm.bs_positions, "extent_m": np.asarray(rm.extent()),
        "grid": np.asarray([rm.x0, rm.y0, rm.cell_size, rm.z_m]),
    })
    nav = lake.write_arrays("radio_maps", {
        "positions": graph.positions, "indptr": graph.indptr, "indices": graph.indices, "lengths": graph.lengths,
        "height": hm.height, "height_grid": np.asarray([hm.x0, hm.y0, hm.cell_size, hm.floor_z]),
    })
    radio_map_id = content_hash("radio_map", rm.key, tensor.sha256, nav.sha256, length=32)
    return {
        "radio_map_id": radio_map_id, "twin_id": twin_id, "scene_id": scene_id,
        "bs_positions_m": rm.bs_positions.tolist(), "frequency_hz": float(rm.frequency_hz),
        "cell_size_m": float(rm.cell_size), "shape": list(rm.path_gain.shape),
        "tensor_uri": tensor.uri, "tensor_sha256": tensor.sha256,
        "nav_graph_uri": nav.uri, "nav_graph_sha256": nav.sha256,
        "n_nodes": int(graph.n_nodes), "n_edges": int(graph.n_edges),
        "params_json": dumps({"radio": cfg.radio.model_dump(mode="json"), "nav": cfg.nav.model_dump(mode="json"),
                              "radio_map_key": rm.key, "z_m": rm.z_m, "x0": rm.x0, "y0": rm.y0,
                              "tx_power_dbm": rm.tx_power_dbm, "coverage": rm.coverage().tolist()}),
    }


def radio_files_exist(row: dict) -> bool:
    return Path(row["tensor_uri"]).is_file() and Path(row["nav_graph_uri"]).is_file() \
        if "://" not in row["tensor_uri"] else True


_ENV_CACHE: dict[tuple[str, str], Any] = {}
_ENV_LOCK = threading.Lock()


def load_environment(cfg: Any, radio_map_id: str):
    """The ``Environment`` (NavGraph + SionnaChannel) of a ``radio_maps`` row; cached per process.

    Raises ``LucidInputError`` for an unknown id or files that do not match their hashes.
    """
    from lucid_core.eval.environment import environment_from_row

    lake = lake_of(cfg)
    key = (lake.root, radio_map_id)
    with _ENV_LOCK:
        env = _ENV_CACHE.get(key)
        if env is not None:
            return env
        row = lake.get("radio_maps", radio_map_id=radio_map_id)
        if row is None:
            raise LucidInputError("radio_map_id", f"no radio map {radio_map_id!r} in the lake at {lake.root}; "
                                  "run build_twin first")
        env = environment_from_row(cfg, lake, row)
        _ENV_CACHE[key] = env
        return env
