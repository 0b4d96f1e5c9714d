"""Conformance of SimBridge's USD ingestion on the features third-party scenes use (issue 20).

One small stage per feature, built here with pxr. Every expectation (face count, world bbox,
faces per asset/material group) is computed independently in the test: quaternions, instance
placement and gprim extents by hand with numpy, from the USD schema definitions, never from the
converter's output.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.scene.usd_io import ingest_stage

pxr = pytest.importorskip("pxr")
from pxr import Gf, Sdf, Usd, UsdGeom, UsdUtils, Vt  # noqa: E402

# ---------------------------------------------------------------------------- helpers

BOX_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def _box_corners(lo, hi) -> np.ndarray:
    return np.array([[x, y, z] for z in (lo[2], hi[2]) for y in (lo[1], hi[1]) for x in (lo[0], hi[0])], float)


def _box_mesh(stage, path: str, lo=(0, 0, 0), hi=(1, 1, 1)):
    m = UsdGeom.Mesh.Define(stage, path)
    m.CreatePointsAttr([Gf.Vec3f(*map(float, p)) for p in _box_corners(lo, hi)])
    m.CreateFaceVertexCountsAttr([4] * 6)
    m.CreateFaceVertexIndicesAttr([i for q in BOX_QUADS for i in q])
    m.CreateSubdivisionSchemeAttr("none")
    return m


def _new_stage(path: Path, up: str = "Z", mpu: float = 1.0):
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, up)
    UsdGeom.SetStageMetersPerUnit(stage, mpu)
    return stage


def _box_file(path: Path, lo=(0, 0, 0), hi=(1, 1, 1)) -> Path:
    s = _new_stage(path)
    root = UsdGeom.Xform.Define(s, "/Box")
    s.SetDefaultPrim(root.GetPrim())
    _box_mesh(s, "/Box/Geom", lo, hi)
    s.GetRootLayer().Save()
    return path


def _quat_rows(q: np.ndarray) -> np.ndarray:
    """Row-vector rotation matrices [N,3,3] of unit quaternions (w, x, y, z): v' = v @ R."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    col = np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], 1)
    return np.transpose(col, (0, 2, 1))


def _bbox(points: np.ndarray) -> np.ndarray:
    return np.stack([points.min(0), points.max(0)])


def _segments(r_world: float, edge: float) -> int:
    # the documented rule (lucid_core/scene/gprims.py), restated here
    n = max(8, min(256, math.ceil(2 * math.pi * r_world / edge)))
    return 4 * math.ceil(n / 4)


# ---------------------------------------------------------------------------- point instancer

def test_point_instancer_3_prototypes_1000_instances(tmp_path):
    """Prototypes: a referenced box file with its own xform on the prototype root, an in-stage
    slab mesh and a Cube gprim; 1000 instances with positions, orientations, scales; some hidden
    by invisibleIds, some by inactiveIds."""
    rng = np.random.default_rng(7)
    crate = _box_file(tmp_path / "lib" / "crate.usda", (0, 0, 0), (1, 1, 1))
    s = _new_stage(tmp_path / "pi.usda")
    UsdGeom.Xform.Define(s, "/World")
    pi = UsdGeom.PointInstancer.Define(s, "/World/PI")
    UsdGeom.Xformable(pi.GetPrim()).AddTranslateOp().Set(Gf.Vec3d(100, 0, 0))
    p0 = UsdGeom.Xform.Define(s, "/World/PI/Protos/Crate")
    p0.GetPrim().GetReferences().AddReference("./lib/crate.usda")
    p0.AddTranslateOp().Set(Gf.Vec3d(0, 0, 0.5))  # the prototype root's own xform applies per instance
    _box_mesh(s, "/World/PI/Protos/Slab", (-1, -0.5, 0), (1, 0.5, 0.2))
    UsdGeom.Cube.Define(s, "/World/PI/Protos/Cube").CreateSizeAttr(0.5)
    pi.CreatePrototypesRel().SetTargets([Sdf.Path("/World/PI/Protos/Crate"), Sdf.Path("/World/PI/Protos/Slab"),
                                         Sdf.Path("/World/PI/Protos/Cube")])
    n = 1000
    idx = rng.integers(0, 3, n)
    pos = rng.uniform(-50, 50, (n, 3))
    quat = rng.normal(size=(n, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    scl = rng.uniform(0.5, 2.0, (n, 3))
    pi.CreateProtoIndicesAttr(Vt.IntArray([int(i) for i in idx]))
    pi.CreatePositionsAttr(Vt.Vec3fArray([Gf.Vec3f(*map(float, p)) for p in pos]))
    pi.CreateOrientationsAttr(Vt.QuathArray([Gf.Quath(*map(float, q)) for q in quat]))
    pi.CreateScalesAttr(Vt.Vec3fArray([Gf.Vec3f(*map(float, c)) for c in scl]))
    invisible = [3, 10, 500]
    inactive = [4, 11, 999]
    pi.CreateInvisibleIdsAttr(Vt.Int64Array(invisible))
    for i in inactive:
        pi.DeactivateId(i)
    s.GetRootLayer().Save()

    sc = ingest_stage(tmp_path / "pi.usda")
    keep = np.ones(n, bool)
    keep[invisible + inactive] = False
    faces_of = np.array([12, 12, 12])
    assert sc.counts.point_instances == int(keep.sum()) == 994
    assert sc.counts.faces == int(faces_of[idx[keep]].sum())
    assert sc.counts.meshes == int(np.sum(keep & (idx < 2))) and sc.counts.gprims == {"Cube": int(np.sum(keep & (idx == 2)))}
    # independent world bbox: proto corners -> (proto xform) -> scale -> rotate -> translate -> instancer
    proto_corners = [_box_corners((0, 0, 0.5), (1, 1, 1.5)), _box_corners((-1, -0.5, 0), (1, 0.5, 0.2)),
                     _box_corners((-0.25,) * 3, (0.25,) * 3)]
    qh = quat.astype(np.float16).astype(np.float64)  # as stored (half precision)
    scl32, pos32 = scl.astype(np.float32).astype(float), pos.astype(np.float32).astype(float)
    R = _quat_rows(qh)
    pts = []
    for i in np.nonzero(keep)[0]:
        c = proto_corners[idx[i]] * scl32[i]
        pts.append(c @ R[i] + pos32[i] + np.array([100.0, 0, 0]))
    np.testing.assert_allclose(sc.bbox, _bbox(np.concatenate(pts)), atol=1e-3)
    # material groups: one asset per prototype, faces = 12 per visible instance of it
    per = {a.key: a.faces for a in sc.assets.values()}
    assert per == {"lib/crate.usda": 12 * int(np.sum(keep & (idx == 0))),
                   "/World/PI/Protos/Slab": 12 * int(np.sum(keep & (idx == 1))),
                   "/World/PI/Protos/Cube": 12 * int(np.sum(keep & (idx == 2)))}
    assert sc.assets["lib/crate.usda"].prims == int(np.sum(keep & (idx == 0)))
    # the streamed world meshes carry exactly those faces, inside the bbox
    tot, lo, hi = 0, np.full(3, np.inf), np.full(3, -np.inf)
    for wm in sc.iter_world_meshes():
        tot += wm.n_faces
        lo, hi = np.minimum(lo, wm.vertices.min(0)), np.maximum(hi, wm.vertices.max(0))
    assert tot == sc.counts.faces
    np.testing.assert_allclose(np.stack([lo, hi]), sc.bbox, atol=1e-9)


def test_point_instancer_material_groups_through_convert(tmp_path):
    """The instanced prototypes reach the twin as their own material groups (overrides give each
    prototype file a material, so no tagger model runs)."""
    from lucid_core.config import load_config
    from lucid_core.scene.convert import convert_stage

    _box_file(tmp_path / "lib" / "crate.usda")
    _box_file(tmp_path / "lib" / "pallet.usda", (0, 0, 0), (1.2, 0.8, 0.15))
    s = _new_stage(tmp_path / "pi.usda")
    pi = UsdGeom.PointInstancer.Define(s, "/PI")
    for k, name in enumerate(("crate", "pallet")):
        UsdGeom.Xform.Define(s, f"/PI/P/{name}").GetPrim().GetReferences().AddReference(f"./lib/{name}.usda")
    pi.CreatePrototypesRel().SetTargets([Sdf.Path("/PI/P/crate"), Sdf.Path("/PI/P/pallet")])
    idx = [0, 1, 1, 0, 1, 1, 1]
    pi.CreateProtoIndicesAttr(idx)
    pi.CreatePositionsAttr([Gf.Vec3f(3 * i, 0, 0) for i in range(len(idx))])
    s.GetRootLayer().Save()
    ov = tmp_path / "ov.toml"
    ov.write_text('"crate.usda" = "wood"\n"lib/pallet*" = "metal"\n')
    cfg = load_config(None, ["scene.retain=1.0", f'scene.tag_overrides="{ov}"'])
    res = convert_stage(tmp_path / "pi.usda", tmp_path / "twin", cfg, tag_cache_dir=None)
    assert {m: res.decimation.meshes[m].input_faces for m in res.decimation.meshes} == {"wood": 12 * 2, "metal": 12 * 5}
    assert {k: (t.material, t.backend, t.source.endswith(p)) for k, t, p in
            [(k, t, "crate.usda" if "crate" in k else "lib/pallet*") for k, t in res.tags.items()]} == {
        "lib/crate.usda": ("wood", "override", True), "lib/pallet.usda": ("metal", "override", True)}
    assert res.report["ingest"]["point_instances"] == 7 and res.report["needs_review"] == []


def test_nested_point_instancer(tmp_path):
    """Outer instancer: 2 instances of a prototype holding an inner instancer of 3 boxes."""
    s = _new_stage(tmp_path / "nested.usda")
    outer = UsdGeom.PointInstancer.Define(s, "/Outer")
    row = UsdGeom.Xform.Define(s, "/Outer/P/Row")
    inner = UsdGeom.PointInstancer.Define(s, "/Outer/P/Row/Inner")
    UsdGeom.Xformable(inner.GetPrim()).AddTranslateOp().Set(Gf.Vec3d(0, 0, 1))
    _box_mesh(s, "/Outer/P/Row/Inner/P/Box", (0, 0, 0), (0.5, 0.5, 0.5))
    inner.CreatePrototypesRel().SetTargets([Sdf.Path("/Outer/P/Row/Inner/P/Box")])
    inner.CreateProtoIndicesAttr([0, 0, 0])
    inner.CreatePositionsAttr([Gf.Vec3f(i, 0, 0) for i in range(3)])
    outer.CreatePrototypesRel().SetTargets([row.GetPath()])
    outer.CreateProtoIndicesAttr([0, 0])
    outer.CreatePositionsAttr([Gf.Vec3f(0, 0, 0), Gf.Vec3f(0, 10, 0)])
    outer.CreateScalesAttr([Gf.Vec3f(1, 1, 1), Gf.Vec3f(2, 2, 2)])
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "nested.usda")
    assert sc.counts.faces == 6 * 12 and sc.counts.point_instances == 2 + 6 and sc.counts.instancers == 2
    pts = []
    for j, (off, k) in enumerate(((np.zeros(3), 1.0), (np.array([0, 10.0, 0]), 2.0))):
        for i in range(3):
            pts.append((_box_corners((0, 0, 0), (0.5, 0.5, 0.5)) + [i, 0, 1]) * k + off)
    np.testing.assert_allclose(sc.bbox, _bbox(np.concatenate(pts)), atol=1e-9)


def test_instancer_inside_scene_graph_instances(tmp_path):
    """An asset file holding a point instancer, referenced twice as instanceable prims."""
    a = _new_stage(tmp_path / "lib" / "shelf.usda")
    root = UsdGeom.Xform.Define(a, "/Shelf")
    a.SetDefaultPrim(root.GetPrim())
    pi = UsdGeom.PointInstancer.Define(a, "/Shelf/Items")
    _box_mesh(a, "/Shelf/Items/P/Box", (0, 0, 0), (0.4, 0.4, 0.4))
    pi.CreatePrototypesRel().SetTargets([Sdf.Path("/Shelf/Items/P/Box")])
    pi.CreateProtoIndicesAttr([0] * 4)
    pi.CreatePositionsAttr([Gf.Vec3f(0.5 * i, 0, 0) for i in range(4)])
    a.GetRootLayer().Save()
    s = _new_stage(tmp_path / "scene.usda")
    for k in range(2):
        p = UsdGeom.Xform.Define(s, f"/W/Shelf{k}")
        p.GetPrim().GetReferences().AddReference("./lib/shelf.usda")
        p.GetPrim().SetInstanceable(True)
        p.AddTranslateOp().Set(Gf.Vec3d(0, 5 * k, 0))
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "scene.usda")
    assert sc.counts.faces == 8 * 12 and sc.counts.point_instances == 8
    assert {a.key: a.faces for a in sc.assets.values()} == {"lib/shelf.usda": 96}
    np.testing.assert_allclose(sc.bbox, [[0, 0, 0], [1.5 + 0.4, 5.4, 0.4]], atol=1e-6)


# ---------------------------------------------------------------------------- implicit gprims

def _analytic_extent(kind: str, p: dict) -> np.ndarray:
    """Half extents (x, y, z) of the schema's shape, axis aligned, from the UsdGeom definitions."""
    ax = p.get("axis", "Z")
    if kind == "Cube":
        return np.full(3, p["size"] / 2)
    if kind == "Sphere":
        return np.full(3, p["radius"])
    if kind == "Plane":
        w, ln = p["width"] / 2, p["length"] / 2
        return {"Z": np.array([w, ln, 0]), "Y": np.array([w, 0, ln]), "X": np.array([0, ln, w])}[ax]
    r = p["radius"]
    along = p["height"] / 2 + (r if kind == "Capsule" else 0.0)
    e = np.full(3, r)
    e["XYZ".index(ax)] = along
    return e


def _faces(kind: str, n: int) -> int:
    return {"Cube": 12, "Plane": 2, "Sphere": 2 * n * (n // 2 - 1), "Cylinder": 4 * n, "Cone": 2 * n,
            "Capsule": 2 * n * (n // 2 - 1) + 2 * n}[kind]


GPRIMS = [
    ("Cube", {"size": 3.0}),
    ("Sphere", {"radius": 1.0}),
    ("Cylinder", {"radius": 0.3, "height": 4.0, "axis": "X"}),
    ("Capsule", {"radius": 0.5, "height": 2.0, "axis": "Y"}),
    ("Cone", {"radius": 2.0, "height": 1.0, "axis": "Z"}),
    ("Plane", {"width": 4.0, "length": 6.0, "axis": "Y"}),
]


@pytest.mark.parametrize("kind,params", GPRIMS, ids=[g[0] for g in GPRIMS])
def test_implicit_gprim(tmp_path, kind, params):
    """Each implicit gprim under translate + 90 deg rotation about Z + non-uniform scale, in a
    centimetre stage; resolution from scene.gprim_edge_m."""
    s = _new_stage(tmp_path / "g.usda", mpu=0.01)
    g = getattr(UsdGeom, kind).Define(s, "/G")
    for k, v in params.items():
        g.GetPrim().GetAttribute(k).Set(v)
    x = UsdGeom.Xformable(g.GetPrim())
    t, sc3 = np.array([100.0, -50.0, 20.0]), np.array([2.0, 1.0, 3.0])
    x.AddTranslateOp().Set(Gf.Vec3d(*t))
    x.AddRotateZOp().Set(90.0)
    x.AddScaleOp().Set(Gf.Vec3f(*sc3))
    s.GetRootLayer().Save()
    edge = 0.05  # m
    sc = ingest_stage(tmp_path / "g.usda", gprim_edge_m=edge)
    r = params.get("radius", 0.0)
    n = _segments(r * sc3.max() * 0.01, edge) if kind not in ("Cube", "Plane") else 0
    assert sc.counts.faces == _faces(kind, n)
    assert sc.counts.gprims == {kind: 1} and sc.counts.meshes == 0
    # scale, then rotate (x, y) -> (-y, x), then translate; cm -> m
    e = _analytic_extent(kind, params) * sc3
    e = np.array([e[1], e[0], e[2]])
    np.testing.assert_allclose(sc.bbox, np.stack([t - e, t + e]) * 0.01, atol=1e-9)
    assert list(sc.assets) == ["/G"]


def test_gprim_defaults_and_resolution_follow_radio_cell(tmp_path):
    """Schema fallbacks (Sphere radius 1, Cylinder radius 1 height 2) and the cell rule."""
    s = _new_stage(tmp_path / "d.usda")
    UsdGeom.Sphere.Define(s, "/S")
    c = UsdGeom.Cylinder.Define(s, "/C")
    c.AddTranslateOp().Set(Gf.Vec3d(10, 0, 0))
    s.GetRootLayer().Save()
    for edge in (0.5, 0.1):
        sc = ingest_stage(tmp_path / "d.usda", gprim_edge_m=edge)
        n = _segments(1.0, edge)
        assert sc.counts.faces == 2 * n * (n // 2 - 1) + 4 * n
    np.testing.assert_allclose(sc.bbox, [[-1, -1, -1], [11, 1, 1]], atol=1e-9)


def test_negative_gprim_size_is_an_error(tmp_path):
    s = _new_stage(tmp_path / "neg.usda")
    UsdGeom.Cylinder.Define(s, "/W/Col").CreateRadiusAttr(-0.2)
    s.GetRootLayer().Save()
    with pytest.raises(LucidInputError, match=r"/W/Col: Cylinder has a negative radius \(-0.2\)"):
        ingest_stage(tmp_path / "neg.usda")


# ---------------------------------------------------------------------------- composition

def test_variants_use_the_selected_variant(tmp_path):
    s = _new_stage(tmp_path / "v.usda")
    prim = UsdGeom.Xform.Define(s, "/Asset").GetPrim()
    vs = prim.GetVariantSets().AddVariantSet("size")
    for name, hi in (("small", (1, 1, 1)), ("large", (3, 2, 1))):
        vs.AddVariant(name)
        vs.SetVariantSelection(name)
        with vs.GetVariantEditContext():
            _box_mesh(s, f"/Asset/{name.title()}", (0, 0, 0), hi)
    vs.SetVariantSelection("large")
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "v.usda")
    assert sc.counts.faces == 12 and sc.counts.meshes == 1
    np.testing.assert_allclose(sc.bbox, [[0, 0, 0], [3, 2, 1]])
    vs.SetVariantSelection("small")
    s.GetRootLayer().Save()
    np.testing.assert_allclose(ingest_stage(tmp_path / "v.usda").bbox, [[0, 0, 0], [1, 1, 1]])


def test_payloads_load_by_default_and_not_with_no_payloads(tmp_path):
    _box_file(tmp_path / "lib" / "heavy.usda", (0, 0, 0), (4, 4, 4))
    s = _new_stage(tmp_path / "p.usda")
    UsdGeom.Xform.Define(s, "/W/Heavy").GetPrim().GetPayloads().AddPayload("./lib/heavy.usda")
    _box_mesh(s, "/W/Floor", (-1, -1, -0.1), (1, 1, 0))
    s.GetRootLayer().Save()
    full = ingest_stage(tmp_path / "p.usda")
    assert full.counts.faces == 24 and set(full.assets) == {"lib/heavy.usda", "/W/Floor"} and full.payloads_loaded
    np.testing.assert_allclose(full.bbox, [[-1, -1, -0.1], [4, 4, 4]])
    light = ingest_stage(tmp_path / "p.usda", load_payloads=False)
    assert light.counts.faces == 12 and set(light.assets) == {"/W/Floor"} and not light.payloads_loaded
    np.testing.assert_allclose(light.bbox, [[-1, -1, -0.1], [1, 1, 0]])


def test_purpose_guide_and_proxy_excluded_render_and_default_kept(tmp_path):
    s = _new_stage(tmp_path / "pur.usda")
    boxes = {"default": 0, "render": 1, "proxy": 2, "guide": 3}
    for purpose, i in boxes.items():
        m = _box_mesh(s, f"/W/{purpose.title()}", (3 * i, 0, 0), (3 * i + 1, 1, 1))
        if purpose != "default":
            m.CreatePurposeAttr(purpose)
    g = UsdGeom.Xform.Define(s, "/W/Helpers")  # purpose is inherited by the mesh below
    g.CreatePurposeAttr("guide")
    _box_mesh(s, "/W/Helpers/Arrow", (0, 10, 0), (1, 11, 1))
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "pur.usda")
    assert sc.counts.faces == 24 and set(sc.assets) == {"/W/Default", "/W/Render"}
    np.testing.assert_allclose(sc.bbox, [[0, 0, 0], [4, 1, 1]])
    alt = ingest_stage(tmp_path / "pur.usda", purposes=("default", "proxy"))
    assert set(alt.assets) == {"/W/Default", "/W/Proxy"}
    np.testing.assert_allclose(alt.bbox, [[0, 0, 0], [7, 1, 1]])


def test_invisible_prims_are_excluded(tmp_path):
    s = _new_stage(tmp_path / "vis.usda")
    _box_mesh(s, "/W/Seen", (0, 0, 0), (1, 1, 1))
    hidden = UsdGeom.Xform.Define(s, "/W/Hidden")
    hidden.CreateVisibilityAttr("invisible")
    _box_mesh(s, "/W/Hidden/Box", (5, 5, 5), (6, 6, 6))
    _box_mesh(s, "/W/Off", (-5, 0, 0), (-4, 1, 1)).CreateVisibilityAttr("invisible")
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "vis.usda")
    assert sc.counts.faces == 12 and set(sc.assets) == {"/W/Seen"}
    np.testing.assert_allclose(sc.bbox, [[0, 0, 0], [1, 1, 1]])
    assert {k.prim_path for k in sc.skipped if "invisible" in k.reason} == {"/W/Hidden", "/W/Off"}


def test_time_sampled_transforms(tmp_path):
    s = _new_stage(tmp_path / "t.usda")
    m = _box_mesh(s, "/W/Cart", (0, 0, 0), (1, 1, 1))
    op = m.AddTranslateOp()
    op.Set(Gf.Vec3d(-5, 0, 0))  # default value
    op.Set(Gf.Vec3d(0, 0, 0), 0.0)
    op.Set(Gf.Vec3d(10, 0, 0), 10.0)
    s.GetRootLayer().Save()
    for tc, x in ((None, -5.0), ("default", -5.0), (10, 10.0), ("5", 5.0), ("earliest", 0.0)):
        sc = ingest_stage(tmp_path / "t.usda", time_code=tc)
        np.testing.assert_allclose(sc.bbox, [[x, 0, 0], [x + 1, 1, 1]], err_msg=str(tc))
    with pytest.raises(LucidInputError, match="scene.time_code"):
        ingest_stage(tmp_path / "t.usda", time_code="noon")


def test_usdz_opens_directly(tmp_path):
    _box_file(tmp_path / "pkg" / "lib" / "box.usda", (0, 0, 0), (2, 1, 1))
    s = _new_stage(tmp_path / "pkg" / "root.usda", up="Y", mpu=0.5)
    for k in range(2):
        p = UsdGeom.Xform.Define(s, f"/W/B{k}")
        p.GetPrim().GetReferences().AddReference("./lib/box.usda")
        p.AddTranslateOp().Set(Gf.Vec3d(0, 0, 4 * k))
    s.GetRootLayer().Save()
    z = tmp_path / "scene.usdz"
    assert UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(tmp_path / "pkg" / "root.usda")), str(z))
    sc = ingest_stage(z)
    assert sc.counts.faces == 24 and sc.counts.meshes == 2
    # Y up -> Z up: (x, y, z) -> (x, -z, y); metres = 0.5 x units
    pts = np.concatenate([_box_corners((0, 0, 4 * k), (2, 1, 4 * k + 1)) for k in range(2)])
    pts = np.stack([pts[:, 0], -pts[:, 2], pts[:, 1]], 1) * 0.5
    np.testing.assert_allclose(sc.bbox, _bbox(pts), atol=1e-9)
    (key,) = sc.assets
    assert ".usdz[" in key and key.endswith("box.usda]") and sc.assets[key].prims == 2


def test_subdivision_surfaces_use_the_control_cage(tmp_path):
    from lucid_core.config import load_config
    from lucid_core.scene.convert import ingest_report

    s = _new_stage(tmp_path / "sd.usda")
    _box_mesh(s, "/W/Smooth").CreateSubdivisionSchemeAttr("catmullClark")
    _box_mesh(s, "/W/Hard", (2, 0, 0), (3, 1, 1))
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "sd.usda")
    assert sc.counts.faces == 24  # the cage's 6 quads each, not a refined surface
    rep = ingest_report(sc, load_config(None))
    assert rep["subdivision"]["meshes"] == 1 and "control cage" in rep["subdivision"]["treated_as"]


# ---------------------------------------------------------------------------- bad input

def _instancer(tmp_path, **kw) -> Path:
    s = _new_stage(tmp_path / "bad.usda")
    pi = UsdGeom.PointInstancer.Define(s, "/W/PI")
    _box_mesh(s, "/W/PI/P/Box")
    pi.CreatePrototypesRel().SetTargets([Sdf.Path("/W/PI/P/Box")])
    pi.CreateProtoIndicesAttr(kw.get("idx", [0, 0, 0]))
    pi.CreatePositionsAttr([Gf.Vec3f(i, 0, 0) for i in range(kw.get("npos", 3))])
    if "nscale" in kw:
        pi.CreateScalesAttr([Gf.Vec3f(1, 1, 1)] * kw["nscale"])
    s.GetRootLayer().Save()
    return tmp_path / "bad.usda"


@pytest.mark.parametrize("kw,msg", [
    ({"npos": 2}, r"/W/PI: PointInstancer arrays disagree in length: 3 protoIndices but 2 positions"),
    ({"nscale": 5}, r"/W/PI: PointInstancer arrays disagree in length: 3 protoIndices but 5 scales"),
    ({"idx": [0, 1, 0]}, r"/W/PI: PointInstancer proto index 1 out of range \[0, 1\)"),
    ({"idx": [0, -1, 0]}, r"proto index -1 out of range"),
])
def test_bad_instancer_arrays(tmp_path, kw, msg):
    with pytest.raises(LucidInputError, match=msg):
        ingest_stage(_instancer(tmp_path, **kw))


def test_prototype_outside_an_instanced_instancer(tmp_path):
    """Inside a scene-graph instance an instancer may only use prototypes below it."""
    a = _new_stage(tmp_path / "lib" / "a.usda")
    root = UsdGeom.Xform.Define(a, "/A")
    a.SetDefaultPrim(root.GetPrim())
    _box_mesh(a, "/A/Protos/Box")
    pi = UsdGeom.PointInstancer.Define(a, "/A/PI")
    pi.CreatePrototypesRel().SetTargets([Sdf.Path("/A/Protos/Box")])
    pi.CreateProtoIndicesAttr([0])
    pi.CreatePositionsAttr([Gf.Vec3f(0, 0, 0)])
    a.GetRootLayer().Save()
    s = _new_stage(tmp_path / "s.usda")
    p = UsdGeom.Xform.Define(s, "/W/A0").GetPrim()
    p.GetReferences().AddReference("./lib/a.usda")
    p.SetInstanceable(True)
    s.GetRootLayer().Save()
    with pytest.raises(LucidInputError, match=r"/W/A0/PI: PointInstancer inside an instance targets prototype "
                                              r"/W/A0/Protos/Box, which is not a descendant of the instancer"):
        ingest_stage(tmp_path / "s.usda")
    p.SetInstanceable(False)  # not instanced: USD allows prototypes anywhere
    s.GetRootLayer().Save()
    sc = ingest_stage(tmp_path / "s.usda")
    assert sc.counts.point_instances == 1 and sc.counts.faces == 24  # the instance + the prototype in place


def test_overrides_naming_an_unknown_material(tmp_path):
    from lucid_core.scene.tagging import load_overrides

    f = tmp_path / "ov.toml"
    f.write_text('"lib/pawn.usda" = "marble"\n"**/king*" = "unobtainium"\n')
    with pytest.raises(LucidInputError, match=r"'\*\*/king\*' names unknown ITU material 'unobtainium'"):
        load_overrides(f, 5.8e9)
    f.write_text('"lib/pawn.usda" = 3\n')
    with pytest.raises(LucidInputError, match="must map to an ITU material name"):
        load_overrides(f, 5.8e9)


def test_time_sampled_only_arrays_are_reported_not_dropped(tmp_path):
    """A DCC export that writes the instancer and mesh arrays as time samples only: at the default
    time there is nothing, and the skip says which knob reads them; at 'earliest' they are read."""
    s = _new_stage(tmp_path / "ts.usda")
    pi = UsdGeom.PointInstancer.Define(s, "/PI")
    _box_mesh(s, "/PI/P/Box")
    pi.CreatePrototypesRel().SetTargets([Sdf.Path("/PI/P/Box")])
    pi.CreateProtoIndicesAttr().Set([0, 0], 1.0)
    pi.CreatePositionsAttr().Set([Gf.Vec3f(0, 0, 0), Gf.Vec3f(3, 0, 0)], 1.0)
    m = UsdGeom.Mesh.Define(s, "/Anim")
    _box_mesh(s, "/Anim")
    pts = m.GetPointsAttr().Get()
    m.GetPointsAttr().Clear()
    m.GetPointsAttr().Set(pts, 1.0)
    s.GetRootLayer().Save()
    with pytest.raises(LucidInputError, match=r"no usable Mesh.*only time-sampled.*scene.time_code"):
        ingest_stage(tmp_path / "ts.usda")
    sc = ingest_stage(tmp_path / "ts.usda", time_code="earliest")
    assert sc.counts.faces == 3 * 12 and sc.counts.point_instances == 2
    np.testing.assert_allclose(sc.bbox, [[0, 0, 0], [4, 1, 1]])


def test_runaway_nesting_is_refused(tmp_path, monkeypatch):
    import lucid_core.scene.usd_io as usd_io

    monkeypatch.setattr(usd_io, "MAX_POINT_INSTANCES", 5)
    with pytest.raises(LucidInputError, match="more than 5 point instances"):
        ingest_stage(_instancer(tmp_path, idx=[0] * 6, npos=6))
