"""A tiny analytic twin in a lake, so flows that evaluate points run in a second, without Sionna.

``write_grid_radio_map`` writes a ``radio_maps`` row exactly as ``build_twin`` does (a path-gain
tensor and a nav graph as lake array files, URI + SHA-256), but over an open 8 m x 8 m grid with
two BSs and log-distance path gain (exponent 3, 47.7 dB at 1 m: the analytic channel's defaults).
"""

from __future__ import annotations

import numpy as np

from lucid_core.lake import Lake
from lucid_core.nav import NavGraph

RADIO_MAP_ID = "gridtwin00000000analytic00000000"  # 32 characters, as build_twin's ids


def write_grid_radio_map(lake_root: str, n: int = 8) -> str:
    """Write the grid twin's ``radio_maps`` row into the lake at ``lake_root``; returns its id."""
    lake = Lake(str(lake_root))
    graph = NavGraph.from_grid(np.ones((n, n), bool), 1.0)
    bs = np.array([[1.5, 1.5, 3.5], [n - 1.5, n - 1.5, 3.5]])
    c = np.arange(n) + 0.5
    xx, yy = np.meshgrid(c, c)  # [ny, nx]
    d = np.sqrt((xx[None] - bs[:, 0, None, None]) ** 2 + (yy[None] - bs[:, 1, None, None]) ** 2 + (3.5 - 1.0) ** 2)
    gain_db = -(47.7 + 30.0 * np.log10(d))
    tensor = lake.write_arrays("radio_maps", {
        "path_gain": (10 ** (gain_db / 10)).astype(np.float32), "gain_db": gain_db.astype(np.float32),
        "bs_positions": bs, "extent_m": np.array([0.0, n, 0.0, n]), "grid": np.array([0.0, 0.0, 1.0, 1.0]),
    })
    nav = lake.write_arrays("radio_maps", {"positions": graph.positions, "indptr": graph.indptr,
                                           "indices": graph.indices, "lengths": graph.lengths})
    lake.upsert("radio_maps", [{
        "radio_map_id": RADIO_MAP_ID, "twin_id": "gridtwin", "scene_id": "gridscene", "bs_positions_m": bs.tolist(),
        "frequency_hz": 5.8e9, "cell_size_m": 1.0, "shape": [2, n, n],
        "tensor_uri": tensor.uri, "tensor_sha256": tensor.sha256, "nav_graph_uri": nav.uri,
        "nav_graph_sha256": nav.sha256, "n_nodes": int(graph.n_nodes), "n_edges": int(graph.n_edges),
    }])
    return RADIO_MAP_ID
