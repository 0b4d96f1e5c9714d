"""Decimation invariants (paper Sec. V): materials never merge, the face ratio is hit, unit normals,
no degenerate/duplicate/non-manifold faces, bounding boxes move by at most one voxel diagonal."""

from __future__ import annotations

import numpy as np
import pytest
from twin_meshgen import grid_box, warehouse_chunks

from lucid_core.errors import LucidInputError
from lucid_core.scene.decimate import cluster_at_voxel, decimate


@pytest.fixture(scope="module")
def chunks():
    return warehouse_chunks(n_x=4, n_y=3, n=24)


def _bbox_by_material(chunks):
    out = {}
    for m, v, f, n in chunks:
        lo, hi = v.min(0), v.max(0)
        if m in out:
            lo, hi = np.minimum(lo, out[m][0]), np.maximum(hi, out[m][1])
        out[m] = (lo, hi)
    return out


@pytest.mark.parametrize("retain", [0.1, 0.3, 0.6])
def test_invariants(chunks, retain):
    res = decimate(lambda: chunks, retain=retain, normal_bins_per_axis=6)
    assert abs(res.ratio / retain - 1) <= 0.05, (res.ratio, retain)
    assert res.input_faces == sum(c[2].shape[0] for c in chunks)
    assert set(res.meshes) == {"concrete", "metal", "wood"}
    diag = res.voxel_m * np.sqrt(3)
    in_bb = _bbox_by_material(chunks)
    for mat, m in res.meshes.items():
        v, f, n = m.vertices, m.faces, m.normals
        # unit normals, one per vertex
        assert n.shape == v.shape
        np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-5)
        # no degenerate faces: distinct corners and positive area
        assert np.all((f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2]))
        area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)
        assert area.min() > 0
        # no duplicate faces (either orientation)
        s = np.sort(f, axis=1)
        assert np.unique(s, axis=0).shape[0] == f.shape[0]
        # manifold edges: at most two faces per undirected edge
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        _, cnt = np.unique(e, axis=0, return_counts=True)
        assert cnt.max() <= 2
        # materials never merge, and the bbox moves by at most one voxel diagonal: every output
        # vertex of a material lies inside that material's own input bbox (clusters are means of
        # member vertices), and the bbox corners move by at most one voxel diagonal
        lo, hi = in_bb[mat]
        assert np.all(v.min(0) >= lo - 1e-9) and np.all(v.max(0) <= hi + 1e-9)
        assert np.linalg.norm(v.min(0) - lo) <= diag + 1e-9
        assert np.linalg.norm(v.max(0) - hi) <= diag + 1e-9


def test_no_face_mixes_materials():
    # two touching boxes of different materials share a face plane and corner positions: a
    # material-blind clustering would weld them; ours keeps every vertex in its own group
    a = ("metal", *grid_box((0, 0, 0), (1, 1, 1), 6))
    b = ("wood", *grid_box((1, 0, 0), (2, 1, 1), 6))
    res = decimate(lambda: [a, b], retain=0.3)
    assert np.all(res.meshes["metal"].vertices[:, 0] <= 1.0 + 1e-12)
    assert np.all(res.meshes["wood"].vertices[:, 0] >= 1.0 - 1e-12)


def test_chunked_merge_equals_whole(chunks):
    bbox = np.array([[0, 0, -0.2], [20, 12, 3]])
    whole = cluster_at_voxel(chunks, 0.15, bbox=bbox, chunk_faces=10_000_000)
    cut = cluster_at_voxel(chunks, 0.15, bbox=bbox, chunk_faces=997)
    for m in whole:
        assert whole[m].n_faces == cut[m].n_faces
        np.testing.assert_allclose(np.sort(whole[m].vertices, axis=0), np.sort(cut[m].vertices, axis=0))


def test_running_merges_are_geometric(monkeypatch):
    # 400 small instances welded (every vertex its own cluster, so the running result only grows):
    # merging the running clusters every time their total passed the compaction size re-merged the
    # whole result on every chunk (quadratic; 8 min a pass on a 7.5 M-face scene at 80 %)
    import lucid_core.scene.decimate.clusters as D

    calls = []
    real = D.merge_clusters
    monkeypatch.setattr(D, "merge_clusters", lambda parts: calls.append(len(parts)) or real(parts))
    ch = [("wood", *grid_box((i * 2.0, 0, 0), (i * 2.0 + 1, 1, 1), 2)) for i in range(400)]
    bbox = np.array([[-1.0, -1.0, -1.0], [801.0, 2.0, 2.0]])
    out = D.cluster_at_voxel(ch, 1e-3, bbox=bbox, chunk_faces=100)["wood"]
    assert out.n_faces == 400 * 48
    assert len(calls) <= 16, len(calls)  # ~log2(400 * 56 / 200) + the final merge, not ~400


def test_streamed_passes_hit_ratio(chunks):
    calls = []

    def src():
        calls.append(1)
        return iter(chunks)

    res = decimate(src, retain=0.2, sample_faces=20_000, in_memory_faces=10_000)
    assert abs(res.ratio / 0.2 - 1) <= 0.05
    assert len(calls) == 1 + res.passes  # pass 1 (counts + sample) then full streamed passes


def test_quadric_positions_keep_extents_the_mean_shrinks():
    # A finely tessellated box clustered with voxels of a third of its size: the mean of the vertices
    # in a corner voxel lies inside the box (every side shrinks), the quadric of the side's plane and
    # its two border edges pins the corner. Three boxes, offset so voxel boundaries cut them anywhere.
    for off in (0.0, 0.07, 0.19):
        lo, hi = np.array([off, 0.0, 0.0]), np.array([off + 0.9, 0.6, 0.45])
        ch = [("wood", *grid_box(lo, hi, 12))]
        bbox = np.array([[-1.0, -1.0, -1.0], [2.0, 2.0, 2.0]])
        q = cluster_at_voxel(ch, 0.3, bbox=bbox)["wood"]
        mean = cluster_at_voxel(ch, 0.3, bbox=bbox, positions="mean")["wood"]
        assert q.n_faces == mean.n_faces > 12
        def top_extent(m):  # in-plane extent of the top side (its own normal bin)
            t = m.vertices[np.abs(m.vertices[:, 2] - hi[2]) < 1e-9]
            return t[:, :2].min(0), t[:, :2].max(0)
        t_lo, t_hi = top_extent(q)
        np.testing.assert_allclose(t_lo, lo[:2], atol=1e-3)
        np.testing.assert_allclose(t_hi, hi[:2], atol=1e-3)
        m_lo, m_hi = top_extent(mean)
        assert np.all(m_hi - m_lo < (hi - lo)[:2] - 0.05)  # the mean shrinks the side
        # and the area (the attenuating surface a ray can cross) is kept
        def area(m):
            v, f = m.vertices, m.faces
            return 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
        box_area = 2 * (0.9 * 0.6 + 0.9 * 0.45 + 0.6 * 0.45)
        assert abs(area(q) / box_area - 1) < 0.01
        assert area(mean) / box_area < 0.8


def test_bad_positions(chunks):
    with pytest.raises(LucidInputError, match="quadric"):
        decimate(lambda: chunks, retain=0.3, positions="median")


def test_retain_one_is_a_weld():
    ch = [("metal", *grid_box((0, 0, 0), (1, 2, 3), 5))]
    res = decimate(lambda: ch, retain=1.0)
    assert res.output_faces == ch[0][2].shape[0]


def test_normals_none_are_computed():
    v, f, _ = grid_box((0, 0, 0), (2, 2, 2), 10)
    res = decimate(lambda: [("concrete", v, f, None)], retain=0.5)
    assert abs(res.ratio / 0.5 - 1) <= 0.05


@pytest.mark.parametrize("retain", [0.0, -0.1, 1.5, float("nan")])
def test_bad_ratio(chunks, retain):
    with pytest.raises(LucidInputError, match="scene.retain"):
        decimate(lambda: chunks, retain=retain)


def test_empty_material_group():
    with pytest.raises(LucidInputError, match="empty mesh in material group 'wood'"):
        decimate(lambda: [("wood", np.zeros((0, 3)), np.zeros((0, 3), np.int64), None)], retain=0.5)


def test_thin_cap_relaxed_when_ratio_unreachable():
    # 40 coarse thin metal beams (12 faces each, 5 cm thick: the thin-part cap keeps all their faces)
    # are ~29 % of the faces, above the 10 % target: the cap must be relaxed so that the ratio is
    # still met, instead of the voxel growing to the scene size and the floor collapsing.
    floor = grid_box((0.0, 0.0, -0.2), (20.0, 12.0, 0.0), 10)
    beams = []
    for k in range(40):
        x = 0.4 * k
        v, f, n = grid_box((x, 1.0, 1.0), (x + 0.05, 11.0, 1.1), 1)
        beams.append(("metal", v, f, n))
    chunks = [("concrete", *floor)] + beams
    metal_share = sum(b[2].shape[0] for b in beams) / sum(c[2].shape[0] for c in chunks)
    assert metal_share > 0.12, metal_share
    res = decimate(lambda: chunks, retain=0.1)
    # within 5 % once the beams' group is kept from vanishing (issue 18: under 10 % of its area at the
    # 2.4 m voxel, so it is re-clustered finer); the floor's face count then jumps 160 -> 112 at 2.67 m,
    # so the ratio ends at 0.107, the nearest reachable
    assert abs(res.ratio / 0.1 - 1) <= 0.08, (res.ratio, res.thin_fraction)
    assert "metal" in res.meshes and "metal" in res.rescued
    assert res.thin_fraction != 0.5  # relaxed (or switched off)
    assert res.voxel_m < 5.0  # the floor is not collapsed to a scene-sized voxel
    assert res.meshes["concrete"].n_faces >= 12


def test_max_voxel_keeps_a_coarse_scene_instead_of_collapsing_it():
    # A coarse scene: 200 plain 12-face boxes (0.4 m) on a 12-face slab. 10 % is only reachable by
    # erasing most boxes with metre-sized voxels; with a 0.5 m ceiling the result keeps the boxes,
    # retains more than asked and says so.
    chunks = [("concrete", *grid_box((0.0, 0.0, -0.2), (30.0, 20.0, 0.0), 1))]
    rng = np.random.default_rng(0)
    for k in range(200):
        x, y = rng.uniform(1, 28), rng.uniform(1, 18)
        chunks.append(("chipboard", *grid_box((x, y, 0.0), (x + 0.4, y + 0.4, 0.4), 1)))
    free = decimate(lambda: chunks, retain=0.1)  # unbounded: metre-sized voxels, boxes merged away
    res = decimate(lambda: chunks, retain=0.1, max_voxel_m=0.5)
    assert free.voxel_m > 0.5 and not free.voxel_limited
    assert res.voxel_limited and res.voxel_m <= 0.5 + 1e-12 and res.ratio > max(0.5, free.ratio)
    assert res.summary()["voxel_limited"] is True and res.summary()["max_voxel_m"] == 0.5
    # a reachable target is unaffected by the ceiling
    ok = decimate(lambda: chunks, retain=0.9, max_voxel_m=0.5)
    assert abs(ok.ratio / 0.9 - 1) <= 0.05 and not ok.voxel_limited
    with pytest.raises(LucidInputError, match="max_voxel_m"):
        decimate(lambda: chunks, retain=0.1, max_voxel_m=-1.0)
