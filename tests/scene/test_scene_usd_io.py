"""Ingestion of hand-written, third-party-style stages: Y-up, centimetres, nested references,
non-instanced copies, usdc/usdz, bad input. Expected values are computed by hand here."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.scene.usd_io import ingest_stage, triangulate

CUBE = """
def Mesh "Cube"
{
    int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]
    int[] faceVertexIndices = [0, 1, 3, 2, 4, 6, 7, 5, 0, 4, 5, 1, 2, 3, 7, 6, 0, 2, 6, 4, 1, 5, 7, 3]
    point3f[] points = [(0, 0, 0), (100, 0, 0), (0, 100, 0), (100, 100, 0), (0, 0, 100), (100, 0, 100), (0, 100, 100), (100, 100, 100)]
}
"""


def _write(p: Path, text: str) -> Path:
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text("#usda 1.0\n" + text)
    return p


@pytest.fixture()
def cm_yup_stage(tmp_path):
    """A Y-up centimetre stage: a box asset (100 cm cube, as a nested reference: Shelf refers to
    Box), placed twice non-instanced and once instanced, plus an in-stage pentagon."""
    _write(tmp_path / "lib" / "box.usda", '(\n defaultPrim = "Box"\n upAxis = "Y"\n metersPerUnit = 0.01\n)\n'
           'def Xform "Box" {' + CUBE + "}\n")
    _write(tmp_path / "lib" / "shelf.usda", '(\n defaultPrim = "Shelf"\n)\n'
           'def Xform "Shelf" {\n def Xform "Item" (prepend references = @./box.usda@) {\n'
           ' double3 xformOp:translate = (0, 100, 0)\n uniform token[] xformOpOrder = ["xformOp:translate"]\n }\n}\n')
    stage = _write(tmp_path / "scene.usda", """(
    defaultPrim = "World"
    upAxis = "Y"
    metersPerUnit = 0.01
)
def Xform "World"
{
    def Xform "A" (prepend references = @./lib/box.usda@)
    {
        double3 xformOp:translate = (200, 0, -300)
        uniform token[] xformOpOrder = ["xformOp:translate"]
    }
    def Xform "B" (prepend references = @./lib/box.usda@)
    {
        double3 xformOp:translate = (0, 0, 0)
        float xformOp:rotateY = 90
        uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:rotateY"]
    }
    def Xform "C" (instanceable = true
                   prepend references = @./lib/shelf.usda@)
    {
        double3 xformOp:translate = (1000, 0, 0)
        double3 xformOp:scale = (2, 2, 2)
        uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:scale"]
    }
    def Mesh "Penta"
    {
        int[] faceVertexCounts = [5]
        int[] faceVertexIndices = [0, 1, 2, 3, 4]
        point3f[] points = [(0, 500, 0), (100, 500, 0), (130, 500, 80), (50, 500, 130), (-30, 500, 80)]
    }
}
""")
    return stage


def _yup_cm_to_zup_m(p):
    p = np.asarray(p, float) * 0.01
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], -1)


def test_yup_centimetres_nested_references(cm_yup_stage):
    s = ingest_stage(cm_yup_stage)
    assert s.up_axis == "Y" and s.meters_per_unit == pytest.approx(0.01)
    # 3 boxes (12 triangles each) + pentagon (3 triangles)
    assert s.counts.meshes == 4 and s.counts.faces == 3 * 12 + 3 and s.counts.vertices == 3 * 8 + 5
    assert set(s.assets) == {"lib/box.usda", "/World/Penta"}
    box = s.assets["lib/box.usda"]
    assert sorted(box.prim_paths) == ["/World/A", "/World/B", "/World/C/Item"] and box.prims == 3
    cube = np.array([[x, y, z] for z in (0, 100) for y in (0, 100) for x in (0, 100)], float)
    by = {m.prim_path: m for m in s.iter_world_meshes()}
    # A: translate (200, 0, -300) cm, Y-up -> Z-up metres
    vA = by["/World/A/Cube"].vertices
    np.testing.assert_allclose(np.sort(vA, 0), np.sort(_yup_cm_to_zup_m(cube + [200, 0, -300]), 0), atol=1e-9)
    # B: rotateY 90: (x, y, z) -> (z, y, -x)
    rb = np.stack([cube[:, 2], cube[:, 1], -cube[:, 0]], 1)
    np.testing.assert_allclose(np.sort(by["/World/B/Cube"].vertices, 0), np.sort(_yup_cm_to_zup_m(rb), 0), atol=1e-9)
    # C (instanced): translate 1000, scale 2 over Item translate (0, 100, 0)
    vc = (cube + [0, 100, 0]) * 2 + [1000, 0, 0]
    np.testing.assert_allclose(np.sort(by["/World/C/Item/Cube"].vertices, 0), np.sort(_yup_cm_to_zup_m(vc), 0), atol=1e-9)
    # bbox: Z up, metres; pentagon at y=500 cm -> z = 5 m; A's z range -300..-200 cm -> y = 2..3 m
    lo, hi = s.bbox
    np.testing.assert_allclose(hi[2], 5.0, atol=1e-9)
    np.testing.assert_allclose(hi[1], 3.0, atol=1e-9)
    np.testing.assert_allclose(hi[0], 12.0, atol=1e-9)


def test_usdc_and_usdz_copies(cm_yup_stage, tmp_path):
    from pxr import Sdf, UsdUtils

    lay = Sdf.Layer.FindOrOpen(str(tmp_path / "lib" / "box.usda"))
    lay.Export(str(tmp_path / "box.usdc"))
    s = ingest_stage(tmp_path / "box.usdc")
    assert s.counts.faces == 12
    z = tmp_path / "scene.usdz"
    assert UsdUtils.CreateNewUsdzPackage(str(cm_yup_stage), str(z))
    sz = ingest_stage(z)
    assert sz.counts.faces == 3 * 12 + 3 and sz.counts.meshes == 4


def test_triangulation_degenerate_and_nonplanar():
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5], [2, 0, 0], [0, 0, 0]], float)
    counts = np.array([4, 2, 3, 3])
    idx = np.array([0, 1, 2, 3, 0, 1, 0, 1, 4, 0, 5, 1])  # quad (non-planar), a 2-gon, collinear tri, zero-area tri
    faces, issues = triangulate(counts, idx, pts)
    assert faces.tolist() == [[0, 1, 2], [0, 2, 3]]
    text = " ".join(issues)
    assert "1 polygons with < 3 vertices" in text and "2 degenerate" in text and "1 non-planar" in text
    with pytest.raises(ValueError, match="out of range"):
        triangulate(np.array([3]), np.array([0, 1, 9]), pts)
    with pytest.raises(ValueError, match="sum"):
        triangulate(np.array([3]), np.array([0, 1]), pts)


def test_bad_meshes_are_reported_not_dropped(tmp_path):
    stage = _write(tmp_path / "bad.usda", """(
    upAxis = "Z"
    metersPerUnit = 1
)
def Xform "W" {
    def Mesh "Good" {
        int[] faceVertexCounts = [3]
        int[] faceVertexIndices = [0, 1, 2]
        point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    }
    def Mesh "NaN" {
        int[] faceVertexCounts = [3]
        int[] faceVertexIndices = [0, 1, 2]
        point3f[] points = [(0, 0, 0), (nan, 0, 0), (0, 1, 0)]
    }
    def Mesh "BadIndex" {
        int[] faceVertexCounts = [3]
        int[] faceVertexIndices = [0, 1, 7]
        point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    }
    def Cube "Prim" {}
    def Xform "Broken" (prepend references = @./does_not_exist.usda@) {}
}
""")
    with pytest.raises(LucidInputError, match="/W/Broken: referenced file not found: .*does_not_exist.usda"):
        ingest_stage(stage)
    s = ingest_stage(stage, allow_missing=True)
    # the implicit Cube is ingested too now (12 triangles), in its own category
    assert s.counts.meshes == 1 and s.counts.faces == 1 + 12 and s.counts.gprims == {"Cube": 1}
    reasons = {k.prim_path: k.reason for k in s.skipped}
    assert "NaN" in reasons["/W/NaN"]
    assert "out of range" in reasons["/W/BadIndex"]
    assert [(m["prim"], Path(m["path"]).name) for m in s.missing] == [("/W/Broken", "does_not_exist.usda")]


def test_bad_files(tmp_path):
    with pytest.raises(LucidInputError, match="no such file"):
        ingest_stage(tmp_path / "missing.usda")
    bad = tmp_path / "corrupt.usda"
    bad.write_text("#usda 1.0\ndef Xform \"A\" { this is not usd")
    with pytest.raises(LucidInputError, match="cannot open"):
        ingest_stage(bad)
    junk = tmp_path / "junk.usdc"
    junk.write_bytes(b"\x00\x01garbage" * 10)
    with pytest.raises(LucidInputError, match="cannot open"):
        ingest_stage(junk)
    empty = _write(tmp_path / "empty.usda", 'def Xform "W" {}\n')
    with pytest.raises(LucidInputError, match="no usable Mesh"):
        ingest_stage(empty)
    with pytest.raises(LucidInputError, match="not a USD"):
        ingest_stage(Path(__file__))


def test_unauthored_units_use_usd_fallbacks(tmp_path):
    stage = _write(tmp_path / "plain.usda", CUBE)
    s = ingest_stage(stage)
    assert s.meters_per_unit == pytest.approx(0.01)  # USD's fallback: centimetres
    assert any("metersPerUnit not authored" in i.reason for i in s.issues)
    np.testing.assert_allclose(s.bbox[1] - s.bbox[0], [1.0, 1.0, 1.0], atol=1e-9)
