"""Navigation graph from the twin's height map (paper Sec. III-B, Fig. "collision avoidance").

1. navigable mask: cells whose height above the floor is at most ``nav.height_threshold_m``;
2. clearance: a cell is *clear* when the nearest blocked cell (or the map border) is at least
   ``nav.d_min_m`` away (Euclidean distance transform), so a robot there keeps d_min to obstacles;
3. nodes: a square lattice with ``nav.node_spacing_m`` spacing, kept where the mask is clear
   (spacing >= d_min, so robots on distinct nodes also keep d_min from each other);
4. edges: node pairs within ``v_max * dt`` (the per-slot displacement bound) whose Bresenham line
   over the grid stays on clear cells;
5. pruning: isolated nodes and components under ``nav.min_component_nodes`` are removed, and of the
   rest only the largest component is kept — the paper removes disconnected components, and a plan
   needs every start to reach every goal.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from lucid_core.errors import LucidInputError
from lucid_core.nav.graph import NavGraph
from lucid_core.nav.heightmap import HeightMap


def navigable_mask(height_map: HeightMap, height_threshold_m: float) -> np.ndarray:
    """bool [ny, nx]: floor cells whose surface is at most ``height_threshold_m`` above the floor."""
    return np.isfinite(height_map.height) & (height_map.height <= height_threshold_m)


def clearance_m(free: np.ndarray, cell_size: float) -> np.ndarray:
    """Distance (m) from each free cell centre to the nearest blocked cell or the map border."""
    padded = np.pad(free, 1, constant_values=False)
    d = ndimage.distance_transform_edt(padded) * cell_size
    return d[1:-1, 1:-1]


def bresenham_clear(clear: np.ndarray, rc0: np.ndarray, rc1: np.ndarray) -> np.ndarray:
    """bool [E]: the Bresenham line from cell rc0[e] to rc1[e] (both [E, 2] row/col) stays on
    ``clear`` cells. Vectorised: step k of n = max(|dr|, |dc|) visits round(rc0 + k/n * (rc1 - rc0)),
    which is the cell sequence of Bresenham's algorithm (major axis +1 per step, minor axis
    rounded)."""
    d = rc1 - rc0
    n = np.abs(d).max(axis=1)
    ok = np.ones(rc0.shape[0], dtype=bool)
    n_max = int(n.max()) if n.size else 0
    for k in range(n_max + 1):
        t = np.where(n > 0, np.minimum(k, n) / np.maximum(n, 1), 0.0)
        r = np.floor(rc0[:, 0] + t * d[:, 0] + 0.5).astype(np.int64)
        c = np.floor(rc0[:, 1] + t * d[:, 1] + 0.5).astype(np.int64)
        ok &= clear[r, c]
    return ok


def build_nav_graph(height_map: HeightMap, nav_cfg) -> NavGraph:
    """``NavGraph`` (positions in world metres) of the free space of ``height_map``.

    Raises ``LucidInputError`` when the mask has no free space, no node fits the clearance, the
    displacement bound cannot reach a neighbour, or no component is large enough.
    """
    cs = height_map.cell_size
    free = navigable_mask(height_map, nav_cfg.height_threshold_m)
    if not free.any():
        raise LucidInputError("nav.height_threshold_m", "the navigable mask has no free space: every cell "
                              f"is more than {nav_cfg.height_threshold_m} m above the floor or blocked; raise the "
                              "threshold or check the floor")
    if nav_cfg.node_spacing_m < nav_cfg.d_min_m:
        raise LucidInputError("nav.node_spacing_m", f"{nav_cfg.node_spacing_m} m is below d_min "
                              f"{nav_cfg.d_min_m} m: robots on neighbouring nodes would collide")
    reach = nav_cfg.v_max_mps * nav_cfg.slot_s
    if reach < nav_cfg.node_spacing_m - 1e-9:
        raise LucidInputError("nav.v_max_mps", f"v_max * dt = {reach} m is shorter than the node spacing "
                              f"{nav_cfg.node_spacing_m} m: no edge can be built")
    clear = free & (clearance_m(free, cs) >= nav_cfg.d_min_m - 1e-9)
    if not clear.any():
        raise LucidInputError("nav.d_min_m", f"no free cell keeps {nav_cfg.d_min_m} m clearance to obstacles")
    # node lattice: every `step` cells, anchored so the lattice is centred on the map
    ny, nx = clear.shape
    step = max(1, int(round(nav_cfg.node_spacing_m / cs)))
    r0 = (ny - 1 - ((ny - 1) // step) * step) // 2
    c0 = (nx - 1 - ((nx - 1) // step) * step) // 2
    rr, cc = np.meshgrid(np.arange(r0, ny, step), np.arange(c0, nx, step), indexing="ij")
    keep = clear[rr, cc]
    rows, cols = rr[keep], cc[keep]
    if rows.size == 0:
        raise LucidInputError("nav.node_spacing_m", "no lattice node falls on a clear cell; use a smaller spacing")
    xy = height_map.cell_xy(rows, cols)
    pairs = cKDTree(xy).query_pairs(reach + 1e-9, output_type="ndarray")
    if pairs.size:
        rc = np.stack([rows, cols], axis=1)
        pairs = pairs[bresenham_clear(clear, rc[pairs[:, 0]], rc[pairs[:, 1]])]
    n = rows.size
    adj = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n)) if len(pairs) else \
        coo_matrix((n, n))
    n_comp, label = connected_components(adj, directed=False)
    sizes = np.bincount(label, minlength=n_comp)
    big = np.flatnonzero(sizes >= nav_cfg.min_component_nodes)
    if big.size == 0:
        raise LucidInputError("nav.min_component_nodes", f"the largest connected component has {sizes.max()} "
                              f"nodes, fewer than {nav_cfg.min_component_nodes}")
    main = big[np.argmax(sizes[big])]
    kept = label == main
    new_id = np.cumsum(kept) - 1
    e = pairs[kept[pairs[:, 0]] & kept[pairs[:, 1]]] if len(pairs) else np.zeros((0, 2), np.int64)
    return NavGraph.from_edges(xy[kept], new_id[e])


def save_nav_graph(graph: NavGraph, path) -> None:
    """Write a ``NavGraph`` as .npz (positions m, undirected edges, lengths m), atomically."""
    from lucid_core.io_atomic import atomic_file

    src = np.repeat(np.arange(graph.n_nodes), np.diff(graph.indptr))
    dst = np.asarray(graph.indices)
    one = src < dst
    with atomic_file(path) as fh:
        np.savez_compressed(fh, positions=graph.positions, edges=np.stack([src[one], dst[one]], 1),
                            lengths=np.asarray(graph.lengths)[one])


def load_nav_graph(path) -> NavGraph:
    """Read a graph written by ``save_nav_graph``."""
    with np.load(path) as z:
        return NavGraph.from_edges(z["positions"], z["edges"], lengths=z["lengths"])
