"""Channel statistics over the nav graph (``lucid_core.radio.coverage``, ``lucid twin stats``) on
hand-made gains with hand-computed answers, and the nav height map's horizontal wall probes."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.errors import LucidInputError
from lucid_core.radio.coverage import coverage_stats, noise_limited_gain_db

# 4 nodes x 2 APs, dB. best: -60, -80, -65, -120; others: -70, -80, -100, -125
G_DB = np.array([[-60.0, -70.0], [-80.0, -80.0], [-100.0, -65.0], [-120.0, -125.0]])


def test_percentiles_sir_and_deep_shadow_by_hand():
    st = coverage_stats(10 ** (G_DB / 10))
    assert st.best_bs.tolist() == [0, 0, 1, 0]
    np.testing.assert_allclose(st.gain_db, [-60, -80, -65, -120])
    np.testing.assert_allclose(st.sir_db, [10, 0, 35, 5], atol=1e-9)
    # sorted gains [-120, -80, -65, -60], linear interpolation at (N-1) q = 3 q
    p = st.gain_percentiles()
    assert p[5] == pytest.approx(-120 + 0.15 * 40)     # -114
    assert p[25] == pytest.approx(-120 + 0.75 * 40)    # -90
    assert p[50] == pytest.approx(-72.5)
    assert p[75] == pytest.approx(-65 + 0.25 * 5)      # -63.75
    assert p[95] == pytest.approx(-65 + 0.85 * 5)      # -60.75
    # sorted SIR [0, 5, 10, 35]
    s = st.sir_percentiles()
    assert s[50] == pytest.approx(7.5) and s[25] == pytest.approx(3.75) and s[95] == pytest.approx(10 + 0.85 * 25)
    # deep shadow: below median - 20 dB = -92.5 dB -> only the -120 dB node
    assert st.shadow_threshold_db == pytest.approx(-92.5)
    assert st.deep_shadow.tolist() == [False, False, False, True] and st.deep_shadow_share == 0.25
    assert st.gain_span_db == pytest.approx(60.0)
    summ = st.summary()
    assert summ["best_server_share"] == [0.75, 0.25] and summ["gain_db"]["p50"] == -72.5


def test_one_ap_has_infinite_sir_and_margin_moves_the_threshold():
    st = coverage_stats(10 ** (G_DB[:, :1] / 10), shadow_margin_db=10.0)
    assert np.isinf(st.sir_db).all() and st.sir_percentiles()[50] == float("inf")
    assert st.summary()["sir_db"]["p50"] is None  # JSON: None = +inf
    # gains [-60, -80, -100, -120]: median -90, threshold -100 -> only -120 is below
    assert st.shadow_threshold_db == pytest.approx(-100.0) and st.deep_shadow.sum() == 1


def test_noise_limited_threshold_by_hand():
    # 15 Mbit/s on 7.5 MHz / 2 robots: 2^(15/3.75) - 1 = 15; 2e-20 * 15 / 1e-8 = 3e-11 -> -105.23 dB
    t = noise_limited_gain_db(15e6, 7.5e6, 1e-8, 2e-20, share=2)
    assert t == pytest.approx(10 * np.log10(3e-11))
    st = coverage_stats(10 ** (G_DB / 10), rate_bps=15e6, bandwidth_hz=7.5e6, rho_max=1e-8, noise_psd=2e-20, share=2)
    assert st.noise_limited.tolist() == [False, False, False, True]


def test_bad_gains_are_input_errors():
    with pytest.raises(LucidInputError, match="gains"):
        coverage_stats(np.ones(3))
    with pytest.raises(LucidInputError, match="gains"):
        coverage_stats(-np.ones((2, 2)))
    with pytest.raises(LucidInputError, match="no AP"):
        coverage_stats(np.zeros((2, 2)))
    with pytest.raises(LucidInputError, match="rate_bps"):
        noise_limited_gain_db(0.0, 1e6, 1e-8, 2e-20)


def test_twin_stats_cli_on_a_hand_made_twin(tmp_path):
    """Nodes at the centres of a 4 x 1 radio map: the channel returns the cell values exactly."""
    from lucid_core.nav.from_twin import save_nav_graph
    from lucid_core.nav.graph import NavGraph
    from lucid_core.radio.radio_map import RadioMap

    pg = (10 ** (G_DB.T / 10)).reshape(2, 1, 4).astype(np.float32)  # [B, ny=1, nx=4]
    RadioMap(path_gain=pg, x0=0.0, y0=0.0, cell_size=1.0, z_m=0.5,
             bs_positions=np.array([[0.5, 0.5, 5.0], [3.5, 0.5, 5.0]])).save(tmp_path / "radio_map.npz")
    pos = np.array([[0.5, 0.5], [1.5, 0.5], [2.5, 0.5], [3.5, 0.5]])
    save_nav_graph(NavGraph.from_edges(pos, [(0, 1), (1, 2), (2, 3)]), tmp_path / "nav_graph.npz")
    r = CliRunner().invoke(app, ["twin", "stats", str(tmp_path), "--json", "--rate-mbps", "15", "--robots", "4",
                                 "--set", "rrm.bandwidth_hz=7.5e6"])
    assert r.exit_code == 0, r.output
    s = json.loads(r.stdout)
    assert s["nodes"] == 4 and s["gain_db"]["p50"] == pytest.approx(-72.5, abs=1e-3)
    assert s["sir_db"]["p50"] == pytest.approx(7.5, abs=1e-3) and s["deep_shadow_share"] == 0.25
    assert s["noise_limited_share"] == 0.25 and (tmp_path / "figures" / "coverage.png").stat().st_size > 10_000
    assert json.loads((tmp_path / "coverage.json").read_text())["nodes"] == 4
    r = CliRunner().invoke(app, ["twin", "stats", str(tmp_path / "missing")])
    assert r.exit_code == 2 and "error: TWIN:" in r.output
    r = CliRunner().invoke(app, ["twin", "stats", str(tmp_path), "--rate-mbps", "0"])
    assert r.exit_code == 2 and "error: --rate-mbps:" in r.output


def _box_sides(lo, hi):
    """The four vertical faces of a box (no top, no bottom): what decimation leaves of a wall
    thinner than its voxel. Triangles, outward normals."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    quads = [([x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]), ([x1, y1, z0], [x0, y1, z0], [x0, y1, z1], [x1, y1, z1]),
             ([x0, y1, z0], [x0, y0, z0], [x0, y0, z1], [x0, y1, z1]), ([x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1])]
    v = np.array([p for q in quads for p in q], float)
    f = np.array([[4 * i, 4 * i + 1, 4 * i + 2] for i in range(4)] + [[4 * i, 4 * i + 2, 4 * i + 3] for i in range(4)])
    return v, f


def test_wall_probe_finds_a_wall_without_top_faces(tmp_path, twin_cfg):
    from lucid_core.nav.from_twin import build_nav_graph
    from lucid_core.nav.heightmap import trace_height_map
    from lucid_core.scene.mitsuba_export import export_scene

    floor_v = np.array([[0, 0, 0], [10, 0, 0], [10, 6, 0], [0, 6, 0]], float)
    floor = SimpleNamespace(vertices=floor_v, faces=np.array([[0, 1, 2], [0, 2, 3]]), normals=None)
    wv, wf = _box_sides((4.9, 0.0, 0.0), (5.1, 6.0, 8.0))  # a 0.2 m wall across the hall, 8 m tall
    wall = SimpleNamespace(vertices=wv, faces=wf, normals=None)
    export_scene({"concrete": floor, "metal": wall}, tmp_path)
    bbox = np.array([[0, 0, 0], [10, 6, 8.0]])
    for probe, crosses in ((None, True), (1.0, False)):  # None = no wall probe
        nav = twin_cfg.nav.model_copy(update={"wall_probe_m": probe, "heightmap_cell_m": 0.1,
                                              "min_component_nodes": 1})
        g = build_nav_graph(trace_height_map(tmp_path / "scene.xml", twin_cfg.radio, nav, bbox=bbox), nav)
        src = np.repeat(np.arange(g.n_nodes), np.diff(g.indptr))
        x = g.positions[:, 0]
        crossing = ((x[src] < 5.0) & (x[g.indices] > 5.0)).any()
        assert crossing == crosses, probe
