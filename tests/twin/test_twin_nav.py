"""Navigation graph from the twin (paper Sec. III-B): height map by Mitsuba rays, mask, clearance,
Bresenham edges, component pruning."""

from __future__ import annotations

import numpy as np
import pytest

from lucid_core.config.nav import NavConfig
from lucid_core.errors import LucidInputError
from lucid_core.nav.from_twin import (bresenham_clear, build_nav_graph, load_nav_graph, navigable_mask,
                                      save_nav_graph)
from lucid_core.nav.heightmap import HeightMap, height_map_from_hits, trace_height_map
from lucid_core.scene.mitsuba_export import twin_bbox


def _hm(height, cs=0.1):
    return HeightMap(height=np.asarray(height, np.float32), floor_z=0.0, x0=0.0, y0=0.0, cell_size=cs)


def test_heights_from_hits():
    nan = np.nan
    hit_z = np.array([
        [8.0, 0.0, nan],   # roof (above scan height) then floor: free
        [8.0, 0.5, 0.0],   # roof, box top at 0.5 m, floor
        [8.0, 1.0, 0.0],   # roof, a downward-facing overhang at 1 m (shelf bottom): blocked
        [nan, nan, nan],   # nothing: no floor here
        [0.0, nan, nan],
    ])
    hit_nz = np.array([[-1, 1, 0], [-1, 1, 1], [-1, -1, 1], [0, 0, 0], [1, 0, 0]], float)
    h, floor = height_map_from_hits(hit_z, hit_nz, scan_height_m=2.0)
    assert floor == 0.0
    assert h[0] == 0.0 and h[1] == pytest.approx(0.5) and np.isinf(h[2]) and np.isinf(h[3]) and h[4] == 0.0


def test_no_floor_is_an_error():
    hit_z = np.full((10, 2), np.nan)
    with pytest.raises(LucidInputError, match="no floor"):
        height_map_from_hits(hit_z, np.zeros((10, 2)), scan_height_m=2.0)


def test_graph_avoids_obstacles_and_prunes_components():
    h = np.zeros((100, 120), np.float32)  # 10 m x 12 m at 0.1 m
    h[:, 60:63] = 1.0  # a wall across the map ...
    h[40:60, 60:63] = 0.0  # ... with a 2 m door
    h[5:15, 100:110] = 0.1  # a low step below the threshold: free
    h[80:, 90:] = np.inf  # a closed-off corner with a tiny pocket
    h[85:88, 100:103] = 0.0
    cfg = NavConfig(d_min_m=0.3, node_spacing_m=0.5, v_max_mps=0.8, slot_s=1.0, height_threshold_m=0.15,
                    min_component_nodes=5)
    g = build_nav_graph(_hm(h), cfg)
    rc = np.floor(g.positions / 0.1).astype(int)[:, ::-1]
    free = navigable_mask(_hm(h), 0.15)
    assert free[rc[:, 0], rc[:, 1]].all()
    # clearance: no node within d_min of the wall
    x, y = g.positions[:, 0], g.positions[:, 1]
    away = np.abs(y - 5.0) > 1.0 + 0.3  # beside the wall, not in the door
    assert np.all((x[away] <= 6.0 - 0.3 + 0.05) | (x[away] >= 6.3 + 0.3 - 0.05))
    # every edge within v_max * dt and not through the wall (crossings only through the door)
    src = np.repeat(np.arange(g.n_nodes), np.diff(g.indptr))
    p, q = g.positions[src], g.positions[g.indices]
    assert np.linalg.norm(p - q, axis=1).max() <= 0.8 + 1e-9
    cross = (p[:, 0] - 6.15) * (q[:, 0] - 6.15) < 0
    assert cross.any()
    ymid = 0.5 * (p[cross, 1] + q[cross, 1])
    assert np.all((ymid > 4.0) & (ymid < 6.0))
    # one connected component (the pocket is pruned)
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    n_comp, _ = connected_components(csr_matrix((np.ones_like(g.indices), g.indices, g.indptr)), directed=False)
    assert n_comp == 1
    assert not np.any((g.positions[:, 0] > 9.0) & (g.positions[:, 1] > 8.0))


def test_bresenham_rejects_blocked_line():
    clear = np.ones((10, 10), bool)
    clear[5, :] = False
    ok = bresenham_clear(clear, np.array([[0, 0], [0, 0]]), np.array([[9, 9], [4, 9]]))
    assert ok.tolist() == [False, True]


def test_no_free_space_is_an_error():
    with pytest.raises(LucidInputError, match="no free space"):
        build_nav_graph(_hm(np.full((20, 20), np.inf)), NavConfig())


def test_nav_graph_from_real_twin(small_twin, twin_cfg, tmp_path):
    twin, _ = small_twin
    hm = trace_height_map(twin / "scene.xml", twin_cfg.radio, twin_cfg.nav, bbox=twin_bbox(twin))
    assert hm.floor_z == pytest.approx(0.0, abs=0.02)
    g = build_nav_graph(hm, twin_cfg.nav)
    assert g.n_nodes > 50
    # no node inside a rack: racks of twin_meshgen stand at x0 = 2 + 4 i, y0 = 2 + 8/3 j (2.8 m x 1 m)
    for i in range(4):
        for j in range(3):
            x0, y0 = 2 + 4 * i, 2 + 8 / 3 * j
            inside = ((g.positions[:, 0] > x0) & (g.positions[:, 0] < x0 + 2.8)
                      & (g.positions[:, 1] > y0) & (g.positions[:, 1] < y0 + 1.0))
            assert not inside.any()
    save_nav_graph(g, tmp_path / "g.npz")
    back = load_nav_graph(tmp_path / "g.npz")
    assert back.n_nodes == g.n_nodes and back.n_edges == g.n_edges
