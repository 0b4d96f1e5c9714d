"""Real Sionna RT on a small converted twin: load, radio maps per BS, cache, channel lookups."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.radio import RadioMap, SionnaChannel, bs_layout, parse_bs
from lucid_core.radio import solver as radio_solver
from lucid_core.scene.mitsuba_export import check_material, read_ply, twin_bbox, twin_hash

BS = np.array([[4.0, 3.0, 4.0], [16.0, 9.0, 4.0]])


@pytest.fixture(scope="module")
def radio_map(small_twin, twin_cfg):
    twin, _ = small_twin
    return radio_solver.solve_radio_maps(twin, BS, twin_cfg.radio, cache_dir=twin.parent / "rm_cache",
                                         bbox=twin_bbox(twin), floor_z=0.0)


def test_export_loads_in_sionna(small_twin, twin_cfg):
    twin, res = small_twin
    rt = radio_solver.import_sionna(twin_cfg.radio)
    scene = rt.load_scene(str(twin / "scene.xml"))
    assert {"itu_concrete", "itu_metal", "itu_wood"} <= set(scene.radio_materials)
    for mat, m in res.meshes.items():
        v, f = read_ply(twin / "meshes" / f"{mat}.ply")
        assert v.shape[0] == m.n_vertices and f.shape[0] == m.n_faces
        np.testing.assert_allclose(v, m.vertices, atol=1e-5)


def test_radio_map_per_bs(radio_map, twin_cfg):
    assert radio_map.path_gain.shape == (2, 24, 40)  # 0.5 m cells over 20 m x 12 m
    assert radio_map.z_m == pytest.approx(twin_cfg.radio.robot_antenna_height_m)
    assert np.all(radio_map.coverage() > 0.3)
    ch = SionnaChannel(radio_map, floor_db=twin_cfg.radio.gain_floor_db)
    g = ch.gains_db(np.array([[4.0, 1.0], [16.0, 11.0]]))
    # each BS is stronger at the point near it than the other BS there
    assert g[0, 0] > g[0, 1] and g[1, 1] > g[1, 0]
    assert -100 < g[0, 0] < -40


def test_cache_never_recomputes(radio_map, small_twin, twin_cfg, monkeypatch):
    twin, _ = small_twin

    def boom(*a, **k):
        raise AssertionError("traced again for the same key")

    monkeypatch.setattr(radio_solver, "trace_radio_map", boom)
    again = radio_solver.solve_radio_maps(twin, BS, twin_cfg.radio, cache_dir=twin.parent / "rm_cache",
                                          bbox=twin_bbox(twin), floor_z=0.0)
    assert again.key == radio_map.key
    np.testing.assert_array_equal(again.path_gain, radio_map.path_gain)
    # another layout or solver parameter is another key
    k1 = radio_solver.radio_map_key(twin_hash(twin), BS, twin_cfg.radio, z_m=0.5, area=(0, 0, 20, 12))
    k2 = radio_solver.radio_map_key(twin_hash(twin), BS + 0.5, twin_cfg.radio, z_m=0.5, area=(0, 0, 20, 12))
    k3 = radio_solver.radio_map_key(twin_hash(twin), BS, twin_cfg.radio.model_copy(update={"max_depth": 3}),
                                    z_m=0.5, area=(0, 0, 20, 12))
    assert len({radio_map.key, k1, k2, k3}) == 3 and k1 == radio_map.key
    k4 = radio_solver.radio_map_key(twin_hash(twin), BS, twin_cfg.radio.model_copy(update={"diffraction": True}),
                                    z_m=0.5, area=(0, 0, 20, 12))
    assert k4 != k1  # diffraction on is another map (off keeps the keys maps were cached under)


def test_diffraction_reaches_the_solver(small_twin, twin_cfg):
    # Sionna's wedge diffraction (radio.diffraction) bends energy around the racks' edges into
    # their geometric shadows: with it, shadowed cells gain and cells no ray reached get hit.
    twin, _ = small_twin
    kw = dict(bbox=twin_bbox(twin), z_m=0.5, seed=1, samples_per_tx=20000)
    off = radio_solver.trace_radio_map(twin / "scene.xml", BS, twin_cfg.radio, **kw)[0].path_gain
    on = radio_solver.trace_radio_map(twin / "scene.xml", BS, twin_cfg.radio.model_copy(update={"diffraction": True}),
                                      **kw)[0].path_gain
    assert (on > 0).sum() > 1.2 * (off > 0).sum()


def test_radio_map_save_load(radio_map, tmp_path):
    p = radio_map.save(tmp_path / "rm.npz")
    back = RadioMap.load(p)
    np.testing.assert_array_equal(back.path_gain, radio_map.path_gain)
    assert (back.x0, back.y0, back.cell_size, back.key) == (radio_map.x0, radio_map.y0, radio_map.cell_size,
                                                             radio_map.key)


def test_channel_interpolates_in_db_with_floor():
    pg = np.zeros((1, 2, 3), np.float32)
    pg[0, 0, 0] = 1e-6  # -60 dB
    pg[0, 0, 1] = 1e-8  # -80 dB; everything else: no ray -> floor
    rm = RadioMap(path_gain=pg, x0=0.0, y0=0.0, cell_size=1.0, z_m=0.5, bs_positions=[[0, 0, 3]])
    ch = SionnaChannel(rm, floor_db=-150.0)
    assert ch.n_bs == 1
    g = ch.gains_db(np.array([[0.5, 0.5], [1.0, 0.5], [2.5, 1.5], [-5.0, 0.5]]))
    np.testing.assert_allclose(g[:, 0], [-60.0, -70.0, -150.0, -60.0])  # centre, dB midpoint, floor, clamp
    np.testing.assert_allclose(ch.gains(np.array([[0.5, 0.5]])), [[1e-6]], rtol=1e-6)
    with pytest.raises(LucidInputError, match="positions"):
        ch.gains(np.array([[np.nan, 0.0]]))


def test_bs_layout_and_bad_bs():
    bbox = np.array([[0, 0, 0], [20, 12, 3]])
    auto = bs_layout([], bbox, height_m=4.0)
    assert auto.shape == (4, 3) and np.all(auto[:, 2] == 4.0)
    assert parse_bs("1,2,3; 4,5,6") == [[1, 2, 3], [4, 5, 6]]
    with pytest.raises(LucidInputError, match=r"--bs\[1\]"):
        parse_bs("1,2,3;4,5")
    with pytest.raises(LucidInputError, match=r"radio.bs_positions\[1\].*outside the scene footprint"):
        bs_layout([[1, 1, 4], [25, 1, 4]], bbox)
    with pytest.raises(LucidInputError, match="height"):
        bs_layout([[1, 1, -1]], bbox)


def test_material_undefined_at_frequency():
    with pytest.raises(LucidInputError, match="floorboard' is undefined at 5.8 GHz"):
        check_material("floorboard", 5.8e9)


def test_missing_llvm_is_a_clear_error(tmp_path):
    code = (
        "from lucid_core.config import load_config\n"
        "from lucid_core.radio.solver import setup_drjit\n"
        "from lucid_core.errors import LucidInputError\n"
        f"cfg = load_config(None, ['radio.llvm_path=/nonexistent/libLLVM.so', 'radio.drjit_cache_dir={tmp_path}'])\n"
        "try:\n    setup_drjit(cfg.radio)\nexcept LucidInputError as e:\n    print(e)\n"
        "import sys; print('drjit' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120).stdout
    assert "radio.llvm_path" in out and "libllvm19" in out
    assert out.strip().endswith("False")  # failed before importing Dr.Jit
