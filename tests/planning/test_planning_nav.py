"""NavGraph construction and MovingAI I/O, including bad input with file line numbers."""

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.nav import NavGraph, load_movingai_map, load_movingai_scen, scenario_nodes


def test_grid_graph_is_4_connected_csr(assets):
    m = load_movingai_map(assets / "small5x4.map")
    assert (m.width, m.height) == (5, 4)
    g = NavGraph.from_grid(m.free, cell_size=0.5)
    assert g.n_nodes == int(m.free.sum()) == 17
    # every CSR edge joins 4-neighbouring free cells, lengths are the cell size
    cells = g.grid.cells
    for v in range(g.n_nodes):
        for k in range(g.indptr[v], g.indptr[v + 1]):
            u = g.indices[k]
            assert np.abs(cells[u] - cells[v]).sum() == 1
            assert g.lengths[k] == pytest.approx(0.5)
            assert v in g.neighbors(u)
    v = g.node_at_cell(2, 0)
    assert np.allclose(g.positions[v], [0.25, 1.25])
    assert g.node_at_cell(1, 1) == -1  # obstacle
    assert g.distances_to(g.node_at_cell(0, 0))[g.node_at_cell(3, 4)] == 7


def test_from_edges_general_graph():
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [3.0, 1.0]])
    g = NavGraph.from_edges(pos, [(0, 1), (1, 2), (2, 3), (1, 0)])
    assert g.n_edges == 3 and g.grid is None
    assert sorted(g.neighbors(1).tolist()) == [0, 2]
    assert g.lengths[g.indptr[3]] == pytest.approx(2.0)
    assert g.nodes_within(1.5)[0] == [1, 2]
    with pytest.raises(LucidInputError, match=r"edges\[1\]"):
        NavGraph.from_edges(pos, [(0, 1), (2, 2)])
    with pytest.raises(LucidInputError, match="out of range"):
        NavGraph.from_edges(pos, [(0, 9)])


def test_malformed_maps_name_the_line(assets, tmp_path):
    with pytest.raises(LucidInputError, match="line 6: unknown terrain 'x'"):
        load_movingai_map(assets / "bad_char.map")
    with pytest.raises(LucidInputError, match="line 6: row has 2 characters"):
        load_movingai_map(assets / "bad_width.map")
    p = tmp_path / "short.map"
    p.write_text("type octile\nheight 3\nwidth 2\nmap\n..\n")
    with pytest.raises(LucidInputError, match="expected 3 grid rows"):
        load_movingai_map(p)


def test_scenario_errors(assets, tmp_path):
    sc = load_movingai_scen(assets / "warehouse_small.scen", 5)
    assert len(sc.starts) == 5 and sc.map_name == "warehouse_small.map"
    with pytest.raises(LucidInputError, match="only 12 agents, 13 requested"):
        load_movingai_scen(assets / "warehouse_small.scen", 13)
    m = load_movingai_map(assets / "small5x4.map")
    g = NavGraph.from_grid(m.free)
    p = tmp_path / "s.scen"
    p.write_text("version 1\n0\tsmall5x4.map\t5\t4\t0\t0\t4\t3\t7\n0\tsmall5x4.map\t5\t4\t1\t1\t4\t0\t4\n")
    with pytest.raises(LucidInputError, match=r"starts\[1\].*obstacle"):
        scenario_nodes(g, load_movingai_scen(p, 2))
