"""The Sionna-twin data source without Sionna: twin specs, file round trip into (Environment,
SurrogateEnv), the changed-cell measure of an edit. The ray tracing itself runs in the benchmark
(and in tests/twin on a tiny scene)."""

from __future__ import annotations

import numpy as np
import pytest

from lucid_core.config import load_config
from lucid_core.errors import LucidInputError
from lucid_core.nav.from_twin import save_nav_graph
from lucid_core.nav.graph import NavGraph
from lucid_core.radio import RadioMap
from lucid_core.surrogate.features import Candidate, featurize
from lucid_core.surrogate.sionna_twins import (TwinSpec, bs_positions, changed_cell_fraction, load_env,
                                              nav_graph_file)


def _twin_files(tmp_path, cfg, gain_db, cell=0.5, x0=1.0, y0=2.0):
    """A twin folder as build_twin leaves it: radio map .npz + nav graph over its free cells."""
    B, ny, nx = gain_db.shape
    rm = RadioMap(path_gain=10.0 ** (gain_db / 10.0), x0=x0, y0=y0, cell_size=cell, z_m=0.5,
                  bs_positions=np.c_[np.linspace(x0, x0 + nx * cell, B), np.full(B, y0), np.full(B, 4.0)])
    rm_file = rm.save(tmp_path / "radio_map.npz")
    free = np.ones((ny, nx), bool)
    free[ny // 2, 1:-1] = False  # a rack row
    g = NavGraph.from_grid(free, cell)
    g = NavGraph(positions=g.positions + np.array([x0, y0]), indptr=g.indptr, indices=g.indices, lengths=g.lengths)
    save_nav_graph(g, nav_graph_file(tmp_path, cfg.nav))
    return rm_file, g


def test_scene_keys_name_seed_layout_and_edits():
    a = TwinSpec("A", seed=0)
    assert a.scene_key() == TwinSpec("other name", seed=0).scene_key()  # the name is a label, not content
    keys = {a.scene_key(), TwinSpec("A", seed=1).scene_key(), TwinSpec("A", layout={"rows": 4}).scene_key(),
            TwinSpec("A", edits=(("move_rack", 2, -5.0, 0.0),)).scene_key(),
            TwinSpec("A", edits=(("move_rack", 2, -2.5, 0.0),)).scene_key()}
    assert len(keys) == 5
    assert TwinSpec("A", bs_frac=((0.5, 0.5), (0.2, 0.2))).n_bs == 2


def test_bs_fractions_map_onto_the_footprint():
    bb = np.array([[10.0, -5.0, 0.0], [50.0, 20.0, 8.0]])
    xy = bs_positions(TwinSpec("A", bs_frac=((0.0, 0.0), (0.25, 0.8), (1.0, 1.0))), bb)
    np.testing.assert_allclose(xy, [[10.0, -5.0], [20.0, 15.0], [50.0, 20.0]])


def test_load_env_round_trip_solver_and_surrogate_see_the_same_gains(tmp_path):
    cfg = load_config(None, [])
    rng = np.random.default_rng(0)
    gain = rng.uniform(-110, -50, size=(3, 8, 12)).astype(np.float32)
    rm_file, g = _twin_files(tmp_path, cfg, gain)
    env, senv = load_env("T", tmp_path, rm_file, cfg)
    assert env.env_id == senv.env_id == "T" and senv.n_bs == 3
    assert senv.n_nodes == g.n_nodes == env.graph.n_nodes
    np.testing.assert_allclose(senv.gain_db, gain, atol=1e-4)
    # nodes sit at cell centres: the solver's bilinear lookup equals the surrogate's cell value
    np.testing.assert_allclose(env.channel.gains_db(env.graph.positions), senv.node_gain_db, atol=1e-3)
    c = Candidate("T", np.array([0, 5]), np.array([20, 30]), 5e6, 7.5e6, 1e-8, 2e-20, label=0.0)
    fs = featurize(senv, c)
    assert fs.maps.shape[0] == 3 and np.isfinite(fs.glob).all() and fs.node_x.shape[0] == g.n_nodes


def test_load_env_without_nav_graph_is_an_input_error(tmp_path):
    cfg = load_config(None, [])
    rm_file, _ = _twin_files(tmp_path, cfg, np.full((2, 6, 6), -80.0, np.float32))
    other = load_config(None, ["nav.node_spacing_m=2.0"])  # a spacing never built for this twin
    with pytest.raises(LucidInputError) as e:
        load_env("T", tmp_path, rm_file, other)
    assert e.value.field == "nav_graph"


def test_changed_cell_fraction_counts_best_server_and_any_bs(tmp_path):
    base = np.full((2, 10, 10), -90.0, np.float32)
    base[0, :, :5] = -60.0  # BS 0 serves the west half, BS 1 the east half
    base[1, :, 5:] = -60.0
    edit = base.copy()
    edit[1, 0:2, 0:5] -= 20.0  # a non-serving BS drops in 10 west cells: best server unchanged
    edit[0, 8:10, 0:5] -= 10.0  # the serving BS drops 10 dB in 10 west cells: best becomes -70 dB
    a = RadioMap(10.0 ** (base / 10), 0, 0, 1.0, 0.5, np.zeros((2, 3))).save(tmp_path / "a.npz")
    b = RadioMap(10.0 ** (edit / 10), 0, 0, 1.0, 0.5, np.zeros((2, 3))).save(tmp_path / "b.npz")
    f = changed_cell_fraction(a, b)
    assert f["cells"] == 100
    assert f["best_server"] == pytest.approx(0.10)
    assert f["any_bs"] == pytest.approx(0.20)
    assert changed_cell_fraction(a, a)["any_bs"] == 0.0
    c = RadioMap(np.ones((2, 9, 10), np.float32), 0, 0, 1.0, 0.5, np.zeros((2, 3))).save(tmp_path / "c.npz")
    with pytest.raises(LucidInputError):
        changed_cell_fraction(a, c)
