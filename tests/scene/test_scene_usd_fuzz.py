"""Property-based fuzzing of USD mesh ingestion (issue 13, item 6): generated stages with random
topology, degenerate faces, out-of-range and negative indices, huge coordinates, non-finite
points, odd units, and PointInstancers with random arrays.

The property: ``ingest_stage`` returns a scene or raises ``LucidInputError`` (one line), never
another exception; a returned scene streams exactly the faces it counts, with finite vertices
and in-range indices, and the decimation of what it streams returns a result or a
``LucidInputError``. Bounded for CI: explicit ``max_examples``, no deadline (pxr's first open
of a stage is slow on a loaded machine); about 15 s together on 2 cores.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lucid_core.errors import LucidInputError

MESH_EXAMPLES = 80
INSTANCER_EXAMPLES = 40

coord = st.one_of(
    st.floats(-10, 10, allow_nan=False),
    st.sampled_from([0.0, -0.0, 1e-30, 1e6, -1e7, 3e38, 1e300, float("nan"), float("inf"), float("-inf")]),
)
point = st.tuples(coord, coord, coord)


@st.composite
def meshes(draw):
    pts = draw(st.lists(point, min_size=0, max_size=10))
    counts = draw(st.lists(st.integers(-1, 6), min_size=0, max_size=6))
    total = max(sum(counts), 0)
    if draw(st.booleans()):  # consistent length (the common case), indices maybe out of range
        idx = draw(st.lists(st.integers(-2, 12), min_size=total, max_size=total))
    else:
        idx = draw(st.lists(st.integers(-2, 12), min_size=0, max_size=20))
    return pts, counts, idx


def _write(d: Path, meshes_, mpu: float, up: str, extra_valid: bool) -> Path:
    from pxr import Gf, Usd, UsdGeom, Vt

    p = d / "f.usda"
    stage = Usd.Stage.CreateInMemory()
    UsdGeom.SetStageMetersPerUnit(stage, mpu)
    UsdGeom.SetStageUpAxis(stage, up)
    for i, (pts, counts, idx) in enumerate(meshes_):
        m = UsdGeom.Mesh.Define(stage, f"/W/M{i}")
        with np.errstate(over="ignore"):  # 1e300 is inf in point3f: one more non-finite case
            m.CreatePointsAttr(Vt.Vec3fArray([Gf.Vec3f(*(float(np.float32(c)) for c in q)) for q in pts]))
        m.CreateFaceVertexCountsAttr(Vt.IntArray(counts))
        m.CreateFaceVertexIndicesAttr(Vt.IntArray(idx))
    if extra_valid:
        m = UsdGeom.Mesh.Define(stage, "/W/Ok")
        m.CreatePointsAttr([Gf.Vec3f(0, 0, 0), Gf.Vec3f(1, 0, 0), Gf.Vec3f(0, 1, 0)])
        m.CreateFaceVertexCountsAttr([3])
        m.CreateFaceVertexIndicesAttr([0, 1, 2])
    stage.GetRootLayer().Export(str(p))
    return p


def _check(p: Path) -> str:
    """Ingest + stream + decimate; returns 'ok' or 'error' (a LucidInputError), fails otherwise."""
    from lucid_core.scene.decimate import decimate
    from lucid_core.scene.usd_io import ingest_stage

    try:
        sc = ingest_stage(p)
    except LucidInputError as e:
        assert "\n" not in str(e)
        return "error"
    assert np.all(np.isfinite(sc.bbox))
    chunks, n = [], 0
    for wm in sc.iter_world_meshes():
        assert np.all(np.isfinite(wm.vertices))
        assert wm.faces.size == 0 or (wm.faces.min() >= 0 and wm.faces.max() < len(wm.vertices))
        n += wm.n_faces
        chunks.append(("metal", wm.vertices, wm.faces, wm.normals))
    assert n == sc.counts.faces
    try:
        dec = decimate(lambda: iter(chunks), retain=0.5)
        assert dec.output_faces <= n
    except LucidInputError as e:
        assert "\n" not in str(e)
    return "ok"


@settings(max_examples=MESH_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ms=st.lists(meshes(), min_size=1, max_size=3),
       mpu=st.sampled_from([1.0, 0.01, 1e-6, 1e3]), up=st.sampled_from(["Z", "Y"]), extra=st.booleans())
def test_random_meshes_never_crash(ms, mpu, up, extra):
    with tempfile.TemporaryDirectory() as d:
        _check(_write(Path(d), ms, mpu, up, extra))


@settings(max_examples=INSTANCER_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(n_idx=st.integers(0, 6), n_pos=st.integers(0, 6), idx_hi=st.integers(-1, 3),
       scale=st.one_of(st.none(), st.sampled_from([0.0, -1.0, 1e30, float("nan")])),
       n_scale=st.integers(0, 6), size=st.sampled_from([1.0, 0.0, -2.0, float("inf")]), same=st.booleans())
def test_random_point_instancers_never_crash(n_idx, n_pos, idx_hi, scale, n_scale, size, same):
    from pxr import Gf, Sdf, Usd, UsdGeom

    if same:  # consistent arrays (the common case): then sizes, indices and values decide
        n_pos = n_scale = n_idx
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "pi.usda"
        stage = Usd.Stage.CreateInMemory()
        UsdGeom.SetStageUpAxis(stage, "Z")
        pi = UsdGeom.PointInstancer.Define(stage, "/PI")
        UsdGeom.Cube.Define(stage, "/PI/P/C").CreateSizeAttr(size)
        UsdGeom.Sphere.Define(stage, "/PI/P/S")
        pi.CreatePrototypesRel().SetTargets([Sdf.Path("/PI/P/C"), Sdf.Path("/PI/P/S")])
        pi.CreateProtoIndicesAttr([max(min(i, idx_hi), -1) if idx_hi < 2 else i % (idx_hi + 1) for i in range(n_idx)])
        pi.CreatePositionsAttr([Gf.Vec3f(i, 0, 0) for i in range(n_pos)])
        if scale is not None:
            pi.CreateScalesAttr([Gf.Vec3f(scale, 1, 1)] * n_scale)
        stage.GetRootLayer().Export(str(p))
        _check(p)
