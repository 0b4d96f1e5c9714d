"""The decimator's lossless pre-pass (issue 18, ``scene.lossless_prepass``) and the guard that no
material group vanishes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.scene.decimate import decimate
from lucid_core.scene.decimate.lossless import check_error, simplify_chunk
from lucid_core.scene.generator import catalogue as C
from lucid_core.scene.generator import geometry as g
from lucid_core.scene.usd_io import triangulate


def _tris(m: g.Mesh) -> tuple[np.ndarray, np.ndarray]:
    faces, _ = triangulate(m.counts, m.indices, m.points)
    return m.points.astype(np.float64), np.asarray(faces, dtype=np.int64)


def _area(v: np.ndarray, f: np.ndarray) -> float:
    return 0.5 * float(np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum())



def _grid_sheet(n: int, size_m: float) -> tuple[np.ndarray, np.ndarray]:
    """An open flat square sheet in z = 0, ``size_m`` metres a side, ``n`` x ``n`` cells of two
    triangles: (vertices [(n+1)^2, 3], faces [2 n^2, 3])."""
    x, y = np.meshgrid(np.linspace(0, size_m, n + 1), np.linspace(0, size_m, n + 1))
    v = np.c_[x.ravel(), y.ravel(), np.zeros(x.size)]
    a = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    return v, np.concatenate([np.c_[a, a + 1, a + n + 2], np.c_[a, a + n + 2, a + n + 1]])

def test_prepass_keeps_render_assets_bbox_area_and_materials():
    from lucid_core.scene.generator.layout import make_layout
    from lucid_core.scene.generator.warehouse import _geo

    with g.render_detail(True):
        lib = C.build_library("small", np.random.default_rng(0), _geo(make_layout("small", None)))
    area_in: dict[str, float] = {}
    area_out: dict[str, float] = {}
    f_in = f_out = 0
    for spec in lib.all:
        v, f = _tris(spec.mesh)
        sv, sf = simplify_chunk(v, f, 0.001)
        assert sf.shape[0] > 0, spec.path  # no asset (and so no material) vanishes
        lo, hi = v.min(0), v.max(0)
        ext = np.maximum(hi - lo, 1e-9)
        assert np.abs(np.stack([sv.min(0), sv.max(0)]) - np.stack([lo, hi])).max(axis=0).__le__(0.01 * ext).all(), spec.path
        area_in[spec.material] = area_in.get(spec.material, 0.0) + _area(v, f)
        area_out[spec.material] = area_out.get(spec.material, 0.0) + _area(sv, sf)
        f_in += f.shape[0]
        f_out += sf.shape[0]
    assert set(area_out) == set(area_in)
    for m in area_in:
        assert abs(area_out[m] / area_in[m] - 1.0) <= 0.01, m
    assert f_out < 0.6 * f_in  # it does remove the render tessellation (measured: 0.31 of the faces kept)


def test_prepass_removes_a_subdivided_panel():
    with g.render_detail(True):
        panel = g.box((0.0, 0.0, 0.0), (3.0, 2.0, 0.05))  # flat faces split into <= 0.5 m cells, rounded edges
    v, f = _tris(panel)
    sv, sf = simplify_chunk(v, f, 0.001)
    assert sf.shape[0] <= 0.35 * f.shape[0], (f.shape[0], sf.shape[0])  # >= 65 % removed (measured: 288 -> 72, 75 %)
    assert abs(_area(sv, sf) / _area(v, f) - 1.0) <= 0.01
    np.testing.assert_allclose(np.stack([sv.min(0), sv.max(0)]), np.stack([v.min(0), v.max(0)]), atol=1e-6)


def test_prepass_keeps_an_open_sheet_outline():
    # an open grid sheet: its border is locked, so the outline and the area stay exactly
    v, f = _grid_sheet(10, 1.0)
    sv, sf = simplify_chunk(v, f, 0.001)
    assert sf.shape[0] < f.shape[0] / 2
    assert _area(sv, sf) == pytest.approx(1.0, rel=1e-9)


@pytest.mark.parametrize("bad", [0.0, -0.001, math.nan, math.inf, 0.02, "x"])
def test_bad_error_is_input_error(bad):
    with pytest.raises(LucidInputError):
        check_error(bad)
    v, f = _tris(g.box((0, 0, 0), (1, 1, 1)))
    with pytest.raises(LucidInputError):
        decimate(lambda: [("metal", v, f, None)], retain=0.5, lossless_error_m=bad)


def test_budget_counts_input_faces():
    with g.render_detail(True):
        parts = [g.box((i * 2.0, 0.0, 0.0), (i * 2.0 + 1.5, 1.0, 0.04)) for i in range(6)]
    chunks = [("wood", *_tris(p), None) for p in parts]
    n_in = sum(c[2].shape[0] for c in chunks)
    # 20 %: 10 % of these 792 faces is 79, under what six boxes can keep without merging (6 x 12)
    res = decimate(lambda: chunks, retain=0.2, lossless_error_m=0.002)
    assert res.input_faces == n_in and res.prepass["input_faces"] == n_in
    assert res.prepass["output_faces"] < n_in
    assert res.output_faces <= 0.2 * 1.05 * n_in  # retain = output / INPUT faces, as without the pre-pass
    assert decimate(lambda: chunks, retain=1.0, lossless_error_m=0.001).prepass is None  # 100 %: untouched


def test_no_material_vanishes_without_a_voxel_ceiling():
    # a fine floor grid (most faces) and 40 one-centimetre cubes: a 2 % target needs a voxel far
    # above 1 cm, which merges every cube into a point unless the cubes' group is re-clustered
    fv, ff = _grid_sheet(60, 10.0)
    rng = np.random.default_rng(0)
    cubes = []
    for p in rng.uniform(0.5, 9.5, size=(40, 2)):
        cubes.append(("glass", *_tris(g.box((p[0], p[1], 1.0), (p[0] + 0.01, p[1] + 0.01, 1.01))), None))
    chunks = [("concrete", fv, ff, None), *cubes]
    res = decimate(lambda: chunks, retain=0.02, max_voxel_m=None)
    assert set(res.meshes) == {"concrete", "glass"}
    assert res.meshes["glass"].n_faces >= 0.25 * 0.02 * 40 * 12
    assert "glass" in res.rescued
