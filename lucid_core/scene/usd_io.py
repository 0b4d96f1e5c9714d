"""Open any USD stage and ingest its meshes in world space (metres, Z up), grouped by asset file.

``ingest_stage(path)`` traverses with instance proxies, evaluates world transforms
(``UsdGeom.XformCache``), honours the stage's ``upAxis`` and ``metersPerUnit`` (USD's own
fallbacks, Y and 0.01, apply when they are not authored, and that is reported), fan-triangulates
polygons, and groups meshes by the asset file whose layer *defines* the mesh prim (the weakest
``def`` spec of its prim stack: the referenced or payloaded file), else by the defining spec's prim
path for geometry authored in the stage itself. Geometry shared by instances (same prototype) or by
non-instanced copies (same authored specs) is read once.

Nothing is dropped silently: prims that cannot be used are in ``IngestedScene.skipped`` with
their path and reason, partial repairs (degenerate faces removed, non-planar polygons
fan-triangulated) in ``IngestedScene.issues``.

Memory: ingestion keeps per mesh only a 4x4 transform and a geometry key, and per unique geometry
a few counts and its convex-hull points (for the exact world bbox). ``iter_world_meshes`` re-reads
geometry through a small LRU cache, so peak memory is bounded by the largest assets, not the scene.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Iterator, Optional

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.types import IngestedScene, SceneAsset, SceneCounts, SkippedPrim, WorldMesh

_USD_SUFFIXES = {".usd", ".usda", ".usdc", ".usdz"}
NONPLANAR_TOL = 1e-3  # relative out-of-plane deviation that counts a polygon as non-planar


@dataclass
class MeshGeometry:
    """Triangulated local geometry of one mesh prim. points float64 [V,3] (stage units, local);
    faces int64 [F,3]; normals float32 [V,3] or None (only vertex/varying-interpolated normals)."""

    points: np.ndarray
    faces: np.ndarray
    normals: Optional[np.ndarray]
    issues: list[str]


@dataclass
class _GeomStats:
    n_vertices: int
    n_faces: int
    hull: np.ndarray  # [H, 3] local points whose transformed bbox equals the mesh's


@dataclass
class _Record:
    asset: str
    prim_path: str
    geom_key: tuple
    matrix: np.ndarray  # 4x4 local-to-world (row-vector convention, stage units)


class MeshError(ValueError):
    """A mesh prim that cannot be used (reason in the message)."""


def conversion_matrix(up_axis: str, meters_per_unit: float) -> np.ndarray:
    """3x3 C with p_out = C p (column vectors): scale to metres and rotate Y-up to Z-up
    (+90 deg about X: y -> z, z -> -y)."""
    R = np.eye(3)
    if up_axis.upper() == "Y":
        R = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
    return meters_per_unit * R


def triangulate(counts: np.ndarray, indices: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """Fan-triangulate polygons (``faceVertexCounts``/``faceVertexIndices``) -> int64 [F, 3].

    Polygons with fewer than 3 vertices and zero-area triangles are removed; polygons whose vertices
    leave their best-fit plane by more than ``NONPLANAR_TOL`` of their size are still fanned, and
    counted. Returns (faces, issue messages). Raises ``MeshError`` on inconsistent topology.
    """
    counts = np.asarray(counts, np.int64)
    indices = np.asarray(indices, np.int64)
    issues: list[str] = []
    if counts.size == 0:
        raise MeshError("no faces (empty faceVertexCounts)")
    if np.any(counts < 0):
        raise MeshError("negative faceVertexCounts")
    if int(counts.sum()) != indices.size:
        raise MeshError(f"faceVertexCounts sum {int(counts.sum())} != {indices.size} faceVertexIndices")
    if indices.size and (indices.min() < 0 or indices.max() >= len(points)):
        raise MeshError(f"faceVertexIndices out of range [0, {len(points)})")
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    bad = counts < 3
    if bad.any():
        issues.append(f"{int(bad.sum())} polygons with < 3 vertices removed")
    ok = ~bad
    c, s = counts[ok], starts[ok]
    ntri = c - 2
    if ntri.sum() == 0:
        raise MeshError("no polygon with >= 3 vertices")
    poly = np.repeat(np.arange(c.size), ntri)
    first = np.cumsum(np.concatenate([[0], ntri[:-1]]))
    k = np.arange(ntri.sum()) - np.repeat(first, ntri)  # k-th triangle of its polygon
    base = s[poly]
    faces = np.stack([indices[base], indices[base + k + 1], indices[base + k + 2]], 1)
    # non-planar polygons (>= 4 vertices): max distance of the fan's vertices to the first
    # triangle's plane, relative to the polygon's extent
    big = c >= 4
    if big.any():
        P = points
        tri0 = faces[first[big]]
        n = np.cross(P[tri0[:, 1]] - P[tri0[:, 0]], P[tri0[:, 2]] - P[tri0[:, 0]])
        nn = np.linalg.norm(n, axis=1)
        sel = np.repeat(big, ntri)
        fpoly = poly[sel]
        remap = -np.ones(c.size, np.int64)
        remap[np.nonzero(big)[0]] = np.arange(big.sum())
        j = remap[fpoly]
        vv = P[faces[sel][:, 2]] - P[tri0[j, 0]]
        with np.errstate(invalid="ignore", divide="ignore"):
            d = np.abs(np.einsum("ij,ij->i", vv, n[j])) / np.maximum(nn[j], 1e-300)
            ext = np.linalg.norm(P[tri0[j, 1]] - P[tri0[j, 0]], axis=1) + 1e-300
            dev = np.zeros(big.sum())
            np.maximum.at(dev, j, d / ext)
        nonplanar = int(np.sum((dev > NONPLANAR_TOL) & (nn > 0)))
        if nonplanar:
            issues.append(f"{nonplanar} non-planar polygons fan-triangulated")
    a = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    area2 = np.linalg.norm(a, axis=1)
    scale = float(np.ptp(points, axis=0).max()) if len(points) else 0.0
    degen = area2 <= (1e-12 * scale * scale)
    if degen.any():
        issues.append(f"{int(degen.sum())} degenerate (zero-area) triangles removed")
        faces = faces[~degen]
    if faces.shape[0] == 0:
        raise MeshError("all triangles degenerate")
    return faces, issues


def read_mesh_geometry(prim) -> MeshGeometry:
    """Read and triangulate one ``UsdGeom.Mesh`` prim (default time). Raises ``MeshError``."""
    from pxr import UsdGeom

    mesh = UsdGeom.Mesh(prim)
    pts = mesh.GetPointsAttr().Get()
    if pts is None or len(pts) == 0:
        raise MeshError("no points")
    points = np.asarray(pts, dtype=np.float64).reshape(-1, 3)
    if not np.all(np.isfinite(points)):
        raise MeshError(f"{int((~np.isfinite(points)).any(1).sum())} NaN/inf points")
    counts = mesh.GetFaceVertexCountsAttr().Get()
    indices = mesh.GetFaceVertexIndicesAttr().Get()
    if counts is None or indices is None:
        raise MeshError("no faceVertexCounts/faceVertexIndices")
    faces, issues = triangulate(np.asarray(counts), np.asarray(indices), points)
    normals = None
    pv = UsdGeom.PrimvarsAPI(prim).GetPrimvar("normals")
    if pv and pv.HasAuthoredValue():
        vals, interp = pv.ComputeFlattened(), pv.GetInterpolation()
    else:
        vals, interp = mesh.GetNormalsAttr().Get(), mesh.GetNormalsInterpolation()
    if vals is not None and len(vals) == len(points) and interp in ("vertex", "varying"):
        nrm = np.asarray(vals, dtype=np.float32).reshape(-1, 3)
        if np.all(np.isfinite(nrm)):
            normals = nrm
    return MeshGeometry(points, faces, normals, issues)


def _hull_points(points: np.ndarray) -> np.ndarray:
    if len(points) <= 64:
        return points.copy()
    try:
        from scipy.spatial import ConvexHull

        return points[ConvexHull(points).vertices]
    except Exception:  # flat or degenerate point sets: keep the unique points
        return np.unique(points, axis=0)


def _open_stage(path: Path):
    from pxr import Tf, Usd

    p = Path(path)
    if not p.exists():
        raise LucidInputError("SRC", f"no such file: {p}")
    if p.is_dir():
        cand = p / "warehouse.usda"
        if not cand.exists():
            raise LucidInputError("SRC", f"{p} is a folder without warehouse.usda")
        p = cand
    if p.suffix.lower() not in _USD_SUFFIXES:
        raise LucidInputError("SRC", f"{p}: not a USD file (expected one of {sorted(_USD_SUFFIXES)})")
    try:
        stage = Usd.Stage.Open(str(p), Usd.Stage.LoadAll)
    except Tf.ErrorException as e:
        msg = str(e).strip().splitlines()
        raise LucidInputError("SRC", f"cannot open {p}: {msg[-1].strip() if msg else 'invalid USD'}") from None
    if stage is None:
        raise LucidInputError("SRC", f"cannot open {p}: invalid or corrupted USD")
    return stage, p


#: root-layer ``customLayerData`` key under which a stage may declare its access points:
#: ``double3[]`` in stage units and up axis (the ``highbay`` generator writes it).
ACCESS_POINTS_KEY = "lucid:accessPoints"


def stage_access_points(scene: "IngestedScene") -> Optional[list[list[float]]]:
    """The access points the ingested stage declares (``customLayerData[ACCESS_POINTS_KEY]`` of
    its root layer), converted like the geometry to metres, Z up: [[x, y, z], ...]; None when the
    stage declares none. A malformed entry raises ``LucidInputError`` naming it."""
    stage = scene._stage
    if stage is None:
        return None
    data = stage.GetRootLayer().customLayerData
    if ACCESS_POINTS_KEY not in data:
        return None
    try:
        p = np.asarray([[float(c) for c in v] for v in data[ACCESS_POINTS_KEY]], dtype=np.float64).reshape(-1, 3)
    except (TypeError, ValueError):
        raise LucidInputError("SRC", f"customLayerData[{ACCESS_POINTS_KEY!r}] must be double3[] positions") from None
    if not np.isfinite(p).all():
        raise LucidInputError("SRC", f"customLayerData[{ACCESS_POINTS_KEY!r}] has a non-finite position")
    return (p @ conversion_matrix(scene.up_axis, scene.meters_per_unit).T).tolist()


def asset_key_for_layer(layer_path: str, stage_dir: Path) -> str:
    """Spell an asset file as ``ground_truth.json`` does: relative to the stage folder when below
    it (forward slashes), else the absolute path."""
    lp = Path(layer_path).resolve()
    try:
        return lp.relative_to(stage_dir.resolve()).as_posix()
    except ValueError:
        return lp.as_posix()


def ingest_stage(path: Path | str, *, progress: Optional[Callable[[int], None]] = None) -> IngestedScene:
    """Ingest a USD stage (usda/usdc/usdz/usd; a folder means its ``warehouse.usda``).

    Returns an ``IngestedScene``: counts (prims traversed incl. instance proxies, meshes, world
    vertices and triangles), bbox in metres Z up, assets keyed by file (see module doc), skipped
    prims with reasons. Raises ``LucidInputError`` for a missing/corrupt file or a stage without
    any usable mesh. ``progress(n_prims)`` is called every 2000 prims.
    """
    from pxr import Sdf, Usd, UsdGeom

    stage, p = _open_stage(Path(path))
    stage_dir = p.parent
    up = UsdGeom.GetStageUpAxis(stage)
    mpu = float(UsdGeom.GetStageMetersPerUnit(stage))
    issues: list[tuple[str, str]] = []
    if not stage.HasAuthoredMetadata("upAxis"):
        issues.append(("/", f"upAxis not authored; USD fallback {up} used"))
    if not UsdGeom.StageHasAuthoredMetersPerUnit(stage):
        issues.append(("/", f"metersPerUnit not authored; USD fallback {mpu} used"))
    if not mpu > 0:
        raise LucidInputError("SRC", f"metersPerUnit must be > 0, got {mpu}")
    C = conversion_matrix(up, mpu)
    skipped: list[SkippedPrim] = []
    for err in stage.GetCompositionErrors():
        skipped.append(SkippedPrim(_error_site(err), f"composition error: {str(err).strip().splitlines()[0]}"))

    root_stack = {lay.identifier for lay in stage.GetLayerStack(includeSessionLayers=True)}
    xf = UsdGeom.XformCache(Usd.TimeCode.Default())
    geom_stats: dict[tuple, _GeomStats | MeshError] = {}
    geom_issues: dict[tuple, list[str]] = {}
    asset_of_proto: dict[str, tuple[str, Optional[str], int]] = {}
    records: list[_Record] = []
    assets: dict[str, SceneAsset] = {}
    n_prims = 0
    it = iter(Usd.PrimRange.Stage(stage, Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate)))
    for prim in it:
        n_prims += 1
        if progress and n_prims % 2000 == 0:
            progress(n_prims)
        if not prim.IsA(UsdGeom.Gprim):
            continue
        ppath = str(prim.GetPath())
        if not prim.IsA(UsdGeom.Mesh):
            skipped.append(SkippedPrim(ppath, f"{prim.GetTypeName()} is not a Mesh (only Mesh prims are ingested)"))
            continue
        img = UsdGeom.Imageable(prim)
        purpose = img.ComputePurpose()
        if purpose in (UsdGeom.Tokens.guide, UsdGeom.Tokens.proxy):
            skipped.append(SkippedPrim(ppath, f"purpose '{purpose}' (not render geometry)"))
            continue
        if img.ComputeVisibility() == UsdGeom.Tokens.invisible:
            skipped.append(SkippedPrim(ppath, "invisible"))
            continue
        # --- which geometry, which asset
        src = prim.GetPrimInPrototype() if prim.IsInstanceProxy() else prim
        if prim.IsInstanceProxy():
            gkey = ("proto", str(src.GetPath()))
        else:
            gkey = ("specs",) + tuple(_strongest_spec(prim.GetAttribute(n)) for n in
                                      ("points", "faceVertexCounts", "faceVertexIndices"))
        if gkey not in geom_stats:
            try:
                g = read_mesh_geometry(prim)
                geom_stats[gkey] = _GeomStats(len(g.points), len(g.faces), _hull_points(g.points))
                geom_issues[gkey] = g.issues
            except MeshError as e:
                geom_stats[gkey] = e
        st = geom_stats[gkey]
        if isinstance(st, MeshError):
            skipped.append(SkippedPrim(ppath, f"unusable mesh: {st}"))
            continue
        for msg in geom_issues.get(gkey, []):
            issues.append((ppath, msg))
        pk = str(src.GetPath()) if prim.IsInstanceProxy() else None
        if pk is not None and pk in asset_of_proto:
            key, fpath, up_levels = asset_of_proto[pk]
        else:
            key, fpath, up_levels = _asset_of(prim, root_stack, stage_dir)
            if pk is not None:
                asset_of_proto[pk] = (key, fpath, up_levels)
        site = prim
        for _ in range(up_levels):
            site = site.GetParent()
        M = np.array(xf.GetLocalToWorldTransform(prim), dtype=np.float64)
        records.append(_Record(key, ppath, gkey, M))
        a = assets.get(key)
        if a is None:
            a = assets[key] = SceneAsset(key=key, file=Path(fpath) if fpath else None)
            a._sites = set()  # type: ignore[attr-defined]
        sp = str(site.GetPath())
        if sp not in a._sites:  # type: ignore[attr-defined]
            a._sites.add(sp)  # type: ignore[attr-defined]
            a.prim_paths.append(sp)
        a.mesh_paths.append(ppath)
        a.vertices += st.n_vertices
        a.faces += st.n_faces
    for a in assets.values():
        del a._sites  # type: ignore[attr-defined]
    if not records:
        detail = f"; {len(skipped)} prims skipped, first: {skipped[0].prim_path}: {skipped[0].reason}" if skipped else ""
        raise LucidInputError("SRC", f"{p}: stage has no usable Mesh prims{detail}")
    # exact world bbox from each geometry's hull points under all of its transforms
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    by_key: dict[tuple, list[np.ndarray]] = {}
    for r in records:
        by_key.setdefault(r.geom_key, []).append(r.matrix)
    for gk, mats in by_key.items():
        h = geom_stats[gk].hull  # type: ignore[union-attr]
        Ms = np.stack(mats)  # [K, 4, 4]
        w = np.einsum("hj,kji->khi", h, Ms[:, :3, :3]) + Ms[:, None, 3, :3]
        w = w.reshape(-1, 3) @ C.T
        lo = np.minimum(lo, w.min(0))
        hi = np.maximum(hi, w.max(0))
    counts = SceneCounts(
        prims=n_prims,
        meshes=len(records),
        vertices=int(sum(geom_stats[r.geom_key].n_vertices for r in records)),  # type: ignore[union-attr]
        faces=int(sum(geom_stats[r.geom_key].n_faces for r in records)),  # type: ignore[union-attr]
    )
    scene = IngestedScene(path=p, counts=counts, bbox=np.stack([lo, hi]), assets=assets, skipped=skipped,
                          meters_per_unit=mpu, up_axis=up)
    scene.issues = _summarise(issues)
    scene._mesh_source = _make_source(stage, records, C)
    scene._stage = stage
    return scene


def _summarise(issues: list[tuple[str, str]], limit: int = 200) -> list[SkippedPrim]:
    out = [SkippedPrim(p, m) for p, m in issues[:limit]]
    if len(issues) > limit:
        out.append(SkippedPrim("/", f"... and {len(issues) - limit} more issues"))
    return out


def _error_site(err) -> str:
    for attr in ("rootSite", "site"):
        s = getattr(err, attr, None)
        if s is not None:
            path = getattr(s, "path", None)
            if path is not None:
                return str(path)
    text = str(err)
    import re

    m = re.search(r"<(/[^>]*)>", text)
    return m.group(1) if m else "/"


def _strongest_spec(attr) -> tuple:
    if not attr:
        return ("none",)
    stack = attr.GetPropertyStack()
    if not stack:
        return ("none",)
    s = stack[0]
    return (s.layer.identifier, str(s.path))


def _asset_of(prim, root_stack: set, stage_dir: Path) -> tuple[str, Optional[str], int]:
    """(asset key, file path or None, levels from the mesh up to its placement prim). ``prim`` is
    the stage-namespace prim (an instance proxy for instanced geometry), so the walk up reaches
    the instance prim that holds the reference arc."""
    from pxr import Sdf

    stack = prim.GetPrimStack()
    defining = None
    for spec in reversed(stack):  # weakest first
        if spec.specifier == Sdf.SpecifierDef:
            defining = spec
            break
    if defining is None:
        defining = stack[-1] if stack else None
    if defining is None:
        return str(prim.GetPath()), None, 0
    layer = defining.layer
    if layer.identifier in root_stack or layer.anonymous:
        return str(defining.path), None, 0
    real = layer.realPath or layer.identifier
    if ".usdz[" in real or real.endswith("]"):
        key = real
    else:
        key = asset_key_for_layer(real, stage_dir)
    # walk up while the parent still has a spec in the asset's layer: the top-most one is the
    # reference/payload site (the placement the material propagates to)
    levels = 0
    cur = prim
    while True:
        par = cur.GetParent()
        if not par or par.IsPseudoRoot():
            break
        if not any(s.layer == layer for s in par.GetPrimStack()):
            break
        cur = par
        levels += 1
    return key, real, levels


def _make_source(stage, records: list[_Record], C: np.ndarray, cache_size: int = 16):
    order: dict[str, list[int]] = {}
    for i, r in enumerate(records):
        order.setdefault(r.asset, []).append(i)

    def source(assets: Optional[Iterable[str]] = None) -> Iterator[WorldMesh]:
        keys = list(order) if assets is None else list(assets)
        unknown = [k for k in keys if k not in order]
        if unknown:
            raise LucidInputError("assets", f"not in the scene: {unknown[:3]}")
        lru: OrderedDict = OrderedDict()
        for k in keys:
            for i in order[k]:
                r = records[i]
                g = lru.get(r.geom_key)
                if g is None:
                    g = read_mesh_geometry(stage.GetPrimAtPath(r.prim_path))
                    lru[r.geom_key] = g
                    if len(lru) > cache_size:
                        lru.popitem(last=False)
                else:
                    lru.move_to_end(r.geom_key)
                yield world_mesh(r.asset, r.prim_path, g, r.matrix, C)

    return source


def world_mesh(asset: str, prim_path: str, g: MeshGeometry, M: np.ndarray, C: np.ndarray) -> WorldMesh:
    """Apply the 4x4 local-to-world ``M`` (row vectors) and the unit/up-axis conversion ``C``."""
    A = M[:3, :3] @ C.T
    v = g.points @ A + (M[3, :3] @ C.T)
    faces = g.faces
    if np.linalg.det(A) < 0:  # mirrored transform: keep outward winding
        faces = faces[:, ::-1]
    normals = None
    if g.normals is not None:
        n = g.normals.astype(np.float64) @ np.linalg.inv(A).T
        ln = np.linalg.norm(n, axis=1, keepdims=True)
        normals = (n / np.where(ln > 0, ln, 1.0)).astype(np.float32)
    return WorldMesh(asset=asset, prim_path=prim_path, vertices=v, faces=np.ascontiguousarray(faces, np.int64),
                     normals=normals)
