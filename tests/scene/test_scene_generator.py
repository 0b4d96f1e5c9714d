"""The procedural warehouse: files, determinism, counts and world positions checked independently."""

from __future__ import annotations

import json

import numpy as np
import pytest

from lucid_core.errors import LucidInputError


def _asset_faces_sdf(path):
    """Triangles and points of an asset file read with plain Sdf (independent of usd_io)."""
    from pxr import Sdf

    lay = Sdf.Layer.FindOrOpen(str(path))
    faces, pts = 0, []
    for spec in lay.rootPrims[0].nameChildren:
        c = np.array(spec.attributes["faceVertexCounts"].default)
        faces += int((c - 2).sum())
        pts.append(np.array(spec.attributes["points"].default, float))
    return faces, pts


def _placements(stage_path):
    from pxr import Sdf

    lay = Sdf.Layer.FindOrOpen(str(stage_path))
    out = []

    def walk(spec, parent_t, parent_rz):
        t = np.array(spec.attributes["xformOp:translate"].default) if "xformOp:translate" in spec.attributes else np.zeros(3)
        rz = float(spec.attributes["xformOp:rotateZ"].default) if "xformOp:rotateZ" in spec.attributes else 0.0
        # groups carry no rotation in generated scenes: world = parent_t + R(rz) local
        wt = parent_t + t
        refs = list(spec.referenceList.prependedItems)
        if refs:
            out.append((str(spec.path), refs[0].assetPath, wt, parent_rz + rz, spec.instanceable))
        for c in spec.nameChildren:
            walk(c, wt, parent_rz + rz)

    for r in lay.rootPrims:
        walk(r, np.zeros(3), 0.0)
    return out


def test_files_and_ground_truth(small_scene):
    gt = json.loads((small_scene / "ground_truth.json").read_text())
    assert (small_scene / "warehouse.usda").exists()
    assert len(gt["assets"]) >= 25
    mats = set(gt["assets"].values())
    assert {"concrete", "metal", "wood", "chipboard", "glass", "plasterboard", "ceiling_board"} <= mats
    for p in gt["assets"]:
        assert (small_scene / p).exists(), p
    assert gt["unused_assets"] == []
    # rack frame and its shelves are different files with different materials
    frames = [p for p in gt["assets"] if "RackFrame" in p]
    decks = [p for p in gt["assets"] if "Racks/Decking" in p]
    assert frames and decks and gt["assets"][frames[0]] == "metal" and gt["assets"][decks[0]] != "metal"


def test_counts_match_independent_sdf_computation(small_scene, small_ingested):
    pl = _placements(small_scene / "warehouse.usda")
    cache = {}
    faces = 0
    for _, ap, _, _, inst in pl:
        assert inst
        if ap not in cache:
            cache[ap] = _asset_faces_sdf(small_scene / ap.lstrip("./"))
        faces += cache[ap][0]
    s = small_ingested
    assert s.counts.faces == faces
    assert 20_000 <= faces <= 150_000  # "tens of thousands" for the small scene
    assert sum(a.prims for a in s.assets.values()) == len(pl)
    assert set(s.assets) == {ap[2:] for _, ap, _, _, _ in pl}
    assert not s.skipped


def test_size_and_bbox(small_ingested):
    lo, hi = small_ingested.bbox
    size = hi - lo
    assert 38 <= size[0] <= 43 and 23 <= size[1] <= 28 and 7.5 <= size[2] <= 9


def test_world_positions_of_a_rotated_placement(small_scene, small_ingested):
    pl = _placements(small_scene / "warehouse.usda")
    path, ap, t, rz, _ = next(p for p in pl if abs(p[3] - 90.0) < 1e-9 and "Wall" in p[0])
    _, pts = _asset_faces_sdf(small_scene / ap[2:])
    a = np.deg2rad(rz)
    R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    expected = pts[0] @ R.T + t
    key = ap[2:]
    got = [m for m in small_ingested.iter_world_meshes([key]) if m.prim_path.startswith(path + "/")]
    assert len(got) == 1
    np.testing.assert_allclose(got[0].vertices, expected, atol=1e-4)
    assert got[0].normals is not None and got[0].faces.dtype == np.int64


def test_aisles_are_walkable(small_scene):
    gt = json.loads((small_scene / "ground_truth.json").read_text())
    rows = sorted(gt["layout"]["rows"], key=lambda r: r["xy_min"][1])
    for a, b in zip(rows, rows[1:]):
        assert b["xy_min"][1] - a["xy_max"][1] >= 2.0
    W, D = gt["layout"]["building"]["width"], gt["layout"]["building"]["depth"]
    for r in rows:
        assert r["xy_min"][0] >= 2.0 and r["xy_max"][0] <= W - 2.0 and r["xy_max"][1] <= D - 2.0
    off = gt["layout"]["office"]
    assert rows[0]["xy_min"][0] - off["xy_max"][0] >= 2.0


def test_deterministic_per_seed(session_tmp, small_scene):
    from lucid_core.scene.generator import generate_warehouse

    a = session_tmp / "det_a"
    generate_warehouse(a, "small", seed=0)
    assert (a / "warehouse.usda").read_bytes() == (small_scene / "warehouse.usda").read_bytes()
    assert (a / "ground_truth.json").read_text() == (small_scene / "ground_truth.json").read_text()
    b = session_tmp / "det_b"
    generate_warehouse(b, "small", seed=1)
    assert (b / "warehouse.usda").read_bytes() != (small_scene / "warehouse.usda").read_bytes()


def test_layout_overrides_and_bad_layout(session_tmp):
    from lucid_core.scene.generator import make_layout

    assert make_layout("small", '{"aisle": 2.5}').aisle == 2.5
    with pytest.raises(LucidInputError, match="aisle"):
        make_layout("small", {"aisle": 1.5})
    with pytest.raises(LucidInputError, match="unknown layout key"):
        make_layout("small", {"nope": 1})
    with pytest.raises(LucidInputError, match="bays"):
        make_layout("small", {"bays": 30})


def test_edits(session_tmp, small_scene):
    from lucid_core.scene.generator.edits import move_rack_row, remove_boxes
    from lucid_core.scene.usd_io import ingest_stage

    gt = json.loads((small_scene / "ground_truth.json").read_text())
    blk = gt["layout"]["staging_blocks"][0]
    region = (blk["xy_min"][0] - 0.1, blk["xy_min"][1] - 0.1, blk["xy_max"][0] + 0.1, blk["xy_max"][1] + 0.1)
    res = remove_boxes(small_scene, region, session_tmp / "edit_rm")
    before = ingest_stage(small_scene)
    after = ingest_stage(session_tmp / "edit_rm")
    box_keys = [k for k in before.assets if "Cardboard_Boxes" in k]
    n_before = sum(before.assets[k].prims for k in box_keys)
    n_after = sum(after.assets[k].prims for k in box_keys if k in after.assets)
    assert res["removed"] > 0 and n_before - n_after == res["removed"]
    assert after.counts.meshes == before.counts.meshes - res["removed"]

    move_rack_row(small_scene, 2, -0.5, 0.0, session_tmp / "edit_mv")
    moved = ingest_stage(session_tmp / "edit_mv")
    frame = next(k for k in before.assets if "RackFrame" in k)
    p0 = {m.prim_path: m.vertices.mean(0) for m in before.iter_world_meshes([frame]) if "/Row_02/" in m.prim_path}
    p1 = {m.prim_path: m.vertices.mean(0) for m in moved.iter_world_meshes([frame]) if "/Row_02/" in m.prim_path}
    assert p0 and p0.keys() == p1.keys()
    for k in p0:
        np.testing.assert_allclose(p1[k] - p0[k], [-0.5, 0.0, 0.0], atol=1e-6)
    with pytest.raises(LucidInputError, match="aisle"):
        move_rack_row(small_scene, 1, 0.0, 2.0, session_tmp / "edit_bad")
    with pytest.raises(LucidInputError, match=r"row\[7\]"):
        move_rack_row(small_scene, 7, 0.0, 0.0, session_tmp / "edit_bad")
