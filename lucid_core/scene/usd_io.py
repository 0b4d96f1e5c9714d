"""Open any USD stage and ingest its surfaces in world space (metres, Z up), grouped by asset file.

``ingest_stage(path)`` traverses with instance proxies (``Usd.PrimRange`` + ``TraverseInstanceProxies``),
evaluates world transforms (``UsdGeom.XformCache``) at the configured time code, honours the stage's
``upAxis`` and ``metersPerUnit`` (USD's own fallbacks, Y and 0.01, apply when they are not authored,
and that is reported), and reads:

* ``Mesh`` prims, fan-triangulated; a subdivision surface is its control cage (not refined: the
  cage is what the asset's author modelled and refinement multiplies faces the decimation removes);
* implicit gprims (``Cube``, ``Sphere``, ``Cylinder``, ``Capsule``, ``Cone``, ``Plane`` and the
  ``_1`` variants), tessellated by ``lucid_core.scene.gprims`` at a chord length of the radio cell;
* ``PointInstancer`` instances (``lucid_core.scene.instancer``): every visible, active instance of
  every prototype, nested instancers and instancers inside scene-graph instances included. The
  prototype's geometry is read once and kept once; an instance is one 4x4 transform.

Composition is USD's own: selected variants, payloads (loaded unless ``load_payloads=False``),
references; invisible subtrees and prims whose computed purpose is not kept (guide, proxy) are
skipped. Meshes are grouped by the asset file whose layer *defines* the prim (the weakest ``def``
spec of its prim stack: the referenced or payloaded file), else by the defining spec's prim path
for geometry authored in the stage itself. Geometry shared by instances (same prototype) or by
non-instanced copies (same authored specs) is read once.

Nothing is dropped silently: prims that cannot be used are in ``IngestedScene.skipped`` with
their path and reason, partial repairs (degenerate faces removed, non-planar polygons
fan-triangulated) and pxr's warnings (captured, one line each) in ``IngestedScene.issues``,
referenced files that cannot be opened in ``IngestedScene.missing`` (an error unless allowed).

Memory: ingestion keeps per placement only a 4x4 transform and a geometry key, and per unique
geometry a few counts and its convex-hull points (for the exact world bbox). ``iter_world_meshes``
re-reads geometry through a small LRU cache and yields instances in batches, so peak memory is
bounded by the largest assets (and the batch size), not by the scene.
"""

from __future__ import annotations

import math
import os
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Iterator, Optional

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.types import IngestedScene, SceneAsset, SceneCounts, SkippedPrim, WorldMesh

_USD_SUFFIXES = {".usd", ".usda", ".usdc", ".usdz"}
NONPLANAR_TOL = 1e-3  # relative out-of-plane deviation that counts a polygon as non-planar
# Computed purposes kept: render geometry and default (unassigned) geometry is what a renderer
# shows; guide (helpers) and proxy (stand-ins for the render geometry) would double or fake it.
DEFAULT_PURPOSES = ("default", "render")
# A mesh whose points leave +-1000 km (after metersPerUnit) is not a building: its coordinates
# would also overflow the decimation's packed voxel keys and float32 PLY precision, so it is
# skipped with that reason rather than allowed to blow up the scene's bbox.
MAX_COORD_M = 1e6
# Expanded point instances per stage: 128 bytes of transform each, so 5 M is 640 MB; the paper's
# warehouse has 18.5 k placements. Beyond it (runaway nesting) the stage is refused, not swapped.
MAX_POINT_INSTANCES = 5_000_000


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
    radius: float = 0.0  # max |hull point|, stage units (bounds world coordinates cheaply)
    subdiv: Optional[bool] = None  # subdivisionScheme other than none (Mesh only; None = not asked yet)


@dataclass
class _Record:
    asset: str
    prim_path: str
    geom_key: tuple
    matrices: np.ndarray  # [K, 4, 4] local-to-world, one per placement (row vectors, stage units)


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


def read_mesh_geometry(prim, time=None) -> MeshGeometry:
    """Read and triangulate one ``UsdGeom.Mesh`` prim at ``time`` (default time when None). A
    subdivision surface is read as its control cage (the polygons as authored, not refined).
    Raises ``MeshError``."""
    from pxr import Usd, UsdGeom

    t = Usd.TimeCode.Default() if time is None else time
    mesh = UsdGeom.Mesh(prim)
    pts = mesh.GetPointsAttr().Get(t)
    if pts is None and t.IsDefault() and mesh.GetPointsAttr().GetNumTimeSamples() > 0:
        raise MeshError("points only time-sampled, none at the default time: set scene.time_code (earliest or a frame)")
    if pts is None or len(pts) == 0:
        raise MeshError("no points")
    points = np.asarray(pts, dtype=np.float64).reshape(-1, 3)
    if not np.all(np.isfinite(points)):
        raise MeshError(f"{int((~np.isfinite(points)).any(1).sum())} NaN/inf points")
    counts = mesh.GetFaceVertexCountsAttr().Get(t)
    indices = mesh.GetFaceVertexIndicesAttr().Get(t)
    if counts is None or indices is None:
        raise MeshError("no faceVertexCounts/faceVertexIndices")
    with np.errstate(over="ignore", invalid="ignore"):  # huge coordinates: judged by the caller
        faces, issues = triangulate(np.asarray(counts), np.asarray(indices), points)
    normals = None
    pv = UsdGeom.PrimvarsAPI(prim).GetPrimvar("normals")
    if pv and pv.HasAuthoredValue():
        vals, interp = pv.ComputeFlattened(t), pv.GetInterpolation()
    else:
        vals, interp = mesh.GetNormalsAttr().Get(t), mesh.GetNormalsInterpolation()
    if vals is not None and len(vals) == len(points) and interp in ("vertex", "varying"):
        nrm = np.asarray(vals, dtype=np.float32).reshape(-1, 3)
        if np.all(np.isfinite(nrm)):
            normals = nrm
    return MeshGeometry(points, faces, normals, issues)


def read_geometry(prim, time, geom_key: tuple) -> MeshGeometry:
    """The triangulated local geometry of a Mesh or implicit-gprim prim. ``geom_key`` is the key
    ingestion gave it: for an implicit gprim ``("gprim", kind, params, segments)``, so re-reads
    tessellate at the same resolution. Raises ``MeshError``."""
    if geom_key and geom_key[0] == "gprim":
        from lucid_core.scene.gprims import GprimError, tessellate

        _, kind, params, seg = geom_key
        try:
            points, faces = tessellate(kind, dict(params), seg)
        except GprimError as e:
            raise MeshError(str(e)) from None
        area2 = np.linalg.norm(np.cross(points[faces[:, 1]] - points[faces[:, 0]],
                                        points[faces[:, 2]] - points[faces[:, 0]]), axis=1)
        keep = area2 > 1e-12 * max(float(np.ptp(points, axis=0).max()), 1e-300) ** 2
        if not keep.any():
            raise MeshError("zero size")
        issues = [] if keep.all() else [f"{int((~keep).sum())} degenerate triangles of a zero-size dimension removed"]
        return MeshGeometry(points, faces[keep], None, issues)
    return read_mesh_geometry(prim, time)


def _hull_points(points: np.ndarray) -> np.ndarray:
    if len(points) <= 64:
        return points.copy()
    try:
        from scipy.spatial import ConvexHull

        return points[ConvexHull(points).vertices]
    except Exception:  # flat or degenerate point sets: keep the unique points
        return np.unique(points, axis=0)


def _open_stage(path: Path, load_payloads: bool = True):
    """(stage, resolved path, lines the native code printed on stderr while opening)."""
    from pxr import Tf, Usd

    from lucid_core.scene.usd_diag import one_line_error, stderr_to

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
    if not os.access(p, os.R_OK):
        raise LucidInputError("SRC", f"cannot open {p}: permission denied")
    load = Usd.Stage.LoadAll if load_payloads else Usd.Stage.LoadNone
    native: list[str] = []
    try:
        with stderr_to(native):  # C++ text that bypasses Tf diagnostics stays off the terminal
            stage = Usd.Stage.Open(str(p), load)
    except Tf.ErrorException as e:
        raise LucidInputError("SRC", one_line_error(p, str(e))) from None
    if stage is None:
        raise LucidInputError("SRC", f"cannot open {p}: not a readable USD file (invalid, truncated or corrupt)")
    return stage, p, native[:50]


def parse_time_code(value: str | float | None):
    """``Usd.TimeCode`` of a config value: ``"default"`` (or None) = the default time (what a
    renderer shows without animation), ``"earliest"`` = the first time sample, else a number."""
    from pxr import Usd

    if value is None or str(value).strip().lower() in ("", "default"):
        return Usd.TimeCode.Default()
    if str(value).strip().lower() == "earliest":
        return Usd.TimeCode.EarliestTime()
    try:
        t = float(value)
    except (TypeError, ValueError):
        raise LucidInputError("scene.time_code", f"must be 'default', 'earliest' or a number, got {value!r}") from None
    if not math.isfinite(t):
        raise LucidInputError("scene.time_code", f"must be finite, got {value!r}")
    return Usd.TimeCode(t)


def ingest_options(cfg) -> dict:
    """The ``ingest_stage`` keyword arguments that ``cfg`` (a ``LucidConfig``) sets: payloads,
    missing references, time code, purposes and the implicit-gprim edge length (``scene.gprim_edge_m``;
    None = the radio map's cell, ``radio.cell_size_m``)."""
    s = cfg.scene
    return {"load_payloads": bool(s.load_payloads), "allow_missing": bool(s.allow_missing),
            "time_code": s.time_code, "purposes": tuple(s.purposes),
            "gprim_edge_m": float(cfg.radio.cell_size_m if s.gprim_edge_m is None else s.gprim_edge_m)}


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


def ingest_stage(path: Path | str, *, progress: Optional[Callable[[int], None]] = None, load_payloads: bool = True,
                 allow_missing: bool = False, time_code: str | float | None = None,
                 purposes: Iterable[str] = DEFAULT_PURPOSES, gprim_edge_m: float = 0.5) -> IngestedScene:
    """Ingest a USD stage (usda/usdc/usdz/usd; a folder means its ``warehouse.usda``).

    Returns an ``IngestedScene``: counts (prims traversed incl. instance proxies, Mesh placements,
    implicit gprims by type, point instances, world vertices and triangles), bbox in metres Z up,
    assets keyed by file (see module doc), skipped prims with reasons, missing referenced files.

    ``load_payloads`` False opens the stage with ``InitialLoadSet.LoadNone`` (payload geometry is
    left out); ``allow_missing`` turns a referenced file that cannot be opened from an error into
    an entry of ``IngestedScene.missing`` (and a warning); ``time_code`` is read by
    ``parse_time_code`` (transforms, points, visibility and instancer arrays are evaluated at it);
    ``purposes`` are the computed purposes kept (guide and proxy are dropped by default);
    ``gprim_edge_m`` (m) is the longest chord of a tessellated implicit gprim (module
    ``gprims``). Raises ``LucidInputError`` for a missing/corrupt file, a missing referenced file
    (without ``allow_missing``), bad PointInstancer arrays, a negative gprim size, or a stage
    without any usable geometry. ``progress(n_prims)`` is called every 2000 prims.
    """
    from pxr import Tf, UsdGeom

    from lucid_core.scene.usd_diag import captured, missing_assets

    with captured() as diag:
        stage, p, native = _open_stage(Path(path), load_payloads)
        time = parse_time_code(time_code)
        missing = missing_assets(stage)
        if missing and not allow_missing:
            m = missing[0]
            more = f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""
            raise LucidInputError("SRC", f"{m['prim']}: referenced file not found: {m['path']}{more}; "
                                  "--allow-missing converts without it")
        up = UsdGeom.GetStageUpAxis(stage)
        mpu = float(UsdGeom.GetStageMetersPerUnit(stage))
        if not (mpu > 0 and math.isfinite(mpu)):
            raise LucidInputError("SRC", f"metersPerUnit must be a finite number > 0, got {mpu}")
        ing = _Ingest(stage, p, time, conversion_matrix(up, mpu), mpu, tuple(purposes), float(gprim_edge_m), progress)
        if not stage.HasAuthoredMetadata("upAxis"):
            ing.issues.append(("/", f"upAxis not authored; USD fallback {up} used"))
        if not UsdGeom.StageHasAuthoredMetersPerUnit(stage):
            ing.issues.append(("/", f"metersPerUnit not authored; USD fallback {mpu} used"))
        missing_paths = {m["path"] for m in missing}
        for err in stage.GetCompositionErrors():
            text = " ".join(str(err).split())
            if any(f"@{mp}@" in text for mp in missing_paths):
                continue  # reported in ``missing``
            ing.skipped.append(SkippedPrim(_error_site(err), f"composition error: {text[:300]}"))
        try:
            ing.run()
        except Tf.ErrorException as e:  # crate data is read lazily: corruption can surface here
            from lucid_core.scene.usd_diag import pxr_messages

            msg = (pxr_messages(str(e)) or ["invalid data"])[0][:200]
            raise LucidInputError("SRC", f"cannot read {p}: {msg}") from None
    for msg in native:
        ing.issues.append(("/", f"pxr (stderr): {msg[:300]}"))
    for msg in diag.messages:
        if "Could not open asset" not in msg:  # missing files are in ``missing`` already
            ing.issues.append(("/", f"pxr: {msg[:300]}"))
    scene = ing.result(up, mpu)
    scene.missing = missing
    scene.payloads_loaded = bool(load_payloads)
    scene.time_code = "default" if time.IsDefault() else float(time.GetValue())
    return scene


class _Ingest:
    """One traversal of a stage: the prims seen, the geometry records and the assets."""

    def __init__(self, stage, p: Path, time, C: np.ndarray, mpu: float, purposes: tuple, edge_m: float, progress):
        from pxr import UsdGeom

        self.stage, self.p, self.time, self.C, self.mpu = stage, p, time, C, mpu
        self.purposes = set(purposes)
        self.edge_m, self.progress = edge_m, progress
        self.stage_dir = p.parent
        self.root_stack = {lay.identifier for lay in stage.GetLayerStack(includeSessionLayers=True)}
        self.xf = UsdGeom.XformCache(time)
        self.geom_stats: dict[tuple, _GeomStats | MeshError] = {}
        self.geom_issues: dict[tuple, list[str]] = {}
        self.asset_of_proto: dict = {}  # Sdf.Path of the geometry's source prim -> (key, file, levels)
        self.records: list[_Record] = []
        self.assets: dict[str, SceneAsset] = {}
        self.sites: dict[str, set] = {}
        self.skipped: list[SkippedPrim] = []
        self.issues: list[tuple[str, str]] = []
        self.n_prims = 0
        self.meshes = 0
        self.gprims: dict[str, int] = {}
        self.point_instances = 0
        self.instancers = 0
        self.subdiv = 0
        self.depth = 0

    # ------------------------------------------------------------------ traversal
    def run(self) -> None:
        from pxr import Usd

        self.visit(Usd.PrimRange.Stage(self.stage, Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate)), None)

    def visit(self, rng, base: Optional[tuple]) -> None:
        """Walk ``rng``. ``base`` None: stage prims, world transform from the XformCache; else
        (prototype root R, T [K,4,4]): the prims of a prototype, placed at R-parent-space -> world
        transforms ``T`` (one per instance)."""
        from pxr import UsdGeom

        it = iter(rng)
        for prim in it:
            self.n_prims += 1
            if self.progress and self.n_prims % 2000 == 0:
                self.progress(self.n_prims)
            if not prim.IsA(UsdGeom.Imageable):
                continue
            vis = prim.GetAttribute("visibility").Get(self.time)  # (cheaper than the schema wrapper)
            if vis == UsdGeom.Tokens.invisible:
                self.skipped.append(SkippedPrim(str(prim.GetPath()), "invisible (with everything below it)"))
                it.PruneChildren()
                continue
            if prim.IsA(UsdGeom.PointInstancer):
                it.PruneChildren()  # prototypes below an instancer are drawn only through it
                self.instancer(prim, self.place(prim, base))
                continue
            if prim.IsA(UsdGeom.Gprim):
                self.gprim(prim, self.place(prim, base), point_instance=base is not None)

    def place(self, prim, base: Optional[tuple]) -> np.ndarray:
        """[K,4,4] local-to-world transforms of ``prim`` (stage units, row vectors)."""
        if base is None:
            return np.array(self.xf.GetLocalToWorldTransform(prim), dtype=np.float64)[None]
        root, T = base
        if prim == root:
            return T
        rel, _ = self.xf.ComputeRelativeTransform(prim, root)
        return np.einsum("ij,kjl->kil", np.array(rel, dtype=np.float64), T)

    def instancer(self, prim, W: np.ndarray) -> None:
        from pxr import Usd

        from lucid_core.scene.instancer import instance_transforms

        self.depth += 1
        try:
            if self.depth > 8:
                raise LucidInputError("SRC", f"{prim.GetPath()}: PointInstancers nested more than 8 deep")
            ex = instance_transforms(prim, self.time)
            self.instancers += 1
            if ex.note:
                self.skipped.append(SkippedPrim(str(prim.GetPath()), ex.note))
            if ex.masked:
                self.skipped.append(SkippedPrim(str(prim.GetPath()), f"{ex.masked} of {ex.total} point instances "
                                                "hidden by invisibleIds/inactiveIds"))
            pred = Usd.TraverseInstanceProxies(Usd.PrimIsActive & Usd.PrimIsLoaded)
            for proto, Tk in zip(ex.prototypes, ex.transforms):
                if len(Tk) == 0:
                    continue
                # instance k of this prototype, instancer-parent copy w: Tk[k] @ W[w]
                if len(Tk) * len(W) + self.point_instances > MAX_POINT_INSTANCES:
                    raise LucidInputError("SRC", f"{prim.GetPath()}: more than {MAX_POINT_INSTANCES:,} point instances "
                                          "(nested instancers multiply); not a warehouse this converter can hold")
                T = np.einsum("kij,wjl->wkil", Tk, W).reshape(-1, 4, 4)
                self.point_instances += len(T)
                self.visit(Usd.PrimRange(proto, pred), (proto, T))
        finally:
            self.depth -= 1

    def gprim(self, prim, mats: np.ndarray, point_instance: bool) -> None:
        from pxr import UsdGeom

        from lucid_core.scene.gprims import GPRIM_TYPES, check_size, gprim_params, max_scale, segments_for

        ppath = str(prim.GetPath())
        kind = str(prim.GetTypeName())
        is_mesh = prim.IsA(UsdGeom.Mesh)
        if not is_mesh and kind not in GPRIM_TYPES:
            self.skipped.append(SkippedPrim(ppath, f"{kind} is not a surface this reader ingests (Mesh or an implicit gprim)"))
            return
        purpose = UsdGeom.Imageable(prim).ComputePurpose()
        if purpose not in self.purposes:
            self.skipped.append(SkippedPrim(ppath, f"purpose '{purpose}' (kept: {', '.join(sorted(self.purposes))})"))
            return
        src = prim.GetPrimInPrototype() if prim.IsInstanceProxy() else prim
        if is_mesh:
            if prim.IsInstanceProxy():
                gkey: tuple = ("proto", str(src.GetPath()))
            else:
                gkey = ("specs",) + tuple(_strongest_spec(prim.GetAttribute(n)) for n in
                                          ("points", "faceVertexCounts", "faceVertexIndices"))
        else:
            kind, params, radius = gprim_params(prim, self.time)
            check_size(kind, params, ppath)
            scale = max(max_scale(M, self.mpu) for M in mats[: min(len(mats), 4096)])
            seg = segments_for(radius * scale, self.edge_m)
            gkey = ("gprim", kind, tuple(sorted(params.items())), seg)
        if gkey not in self.geom_stats:
            try:
                g = read_geometry(prim, self.time, gkey)
                hull = _hull_points(g.points)
                self.geom_stats[gkey] = _GeomStats(len(g.points), len(g.faces), hull,
                                                   float(np.sqrt((hull ** 2).sum(1)).max(initial=0.0)))
                self.geom_issues[gkey] = g.issues
            except MeshError as e:
                self.geom_stats[gkey] = e
        st = self.geom_stats[gkey]
        if isinstance(st, MeshError):
            self.skipped.append(SkippedPrim(ppath, f"unusable {'mesh' if is_mesh else kind}: {st}"))
            return
        # a bound on |world coordinate| without materialising K x H points: |t| + |h| ||A||_F
        if len(mats) == 1:  # the common case, in plain Python (numpy's per-call cost dominates 4x4s)
            m = mats[0].tolist()
            bound = max(abs(m[3][0]), abs(m[3][1]), abs(m[3][2])) + st.radius * math.sqrt(
                sum(v * v for r in m[:3] for v in r[:3]))
        else:
            bound = float(np.abs(mats[:, 3, :3]).max()) + st.radius * math.sqrt(
                float((mats[:, :3, :3] ** 2).sum(axis=(1, 2)).max()))
        if not math.isfinite(bound) or bound * self.mpu > MAX_COORD_M:
            self.skipped.append(SkippedPrim(ppath, f"world coordinates beyond {MAX_COORD_M:g} m (not a building)"))
            return
        for msg in self.geom_issues.get(gkey, []):
            self.issues.append((ppath, msg))
        K = len(mats)
        if is_mesh:
            self.meshes += K
            if st.subdiv is None:  # a property of the geometry: asked once per key
                scheme = UsdGeom.Mesh(prim).GetSubdivisionSchemeAttr().Get()
                st.subdiv = scheme is not None and str(scheme) != "none"
            if st.subdiv:
                self.subdiv += K
        else:
            self.gprims[kind] = self.gprims.get(kind, 0) + K
        pk = src.GetPath()
        if pk in self.asset_of_proto:
            key, fpath, up_levels = self.asset_of_proto[pk]
        else:
            key, fpath, up_levels = _asset_of(prim, self.root_stack, self.stage_dir)
            self.asset_of_proto[pk] = (key, fpath, up_levels)
        site = prim
        for _ in range(up_levels):
            site = site.GetParent()
        self.records.append(_Record(key, ppath, gkey, mats))
        a = self.assets.get(key)
        if a is None:
            a = self.assets[key] = SceneAsset(key=key, file=Path(fpath) if fpath else None)
            self.sites[key] = set()
        sp = site.GetPath()
        if point_instance:
            # a prototype's placement is its instances, not the prim itself: counted, not listed
            tag = ("pi", sp, id(mats))
            if tag not in self.sites[key]:
                self.sites[key].add(tag)
                a.point_instances += K
        elif sp not in self.sites[key]:
            self.sites[key].add(sp)
            a.prim_paths.append(str(sp))
        a.mesh_paths.append(ppath)
        a.vertices += st.n_vertices * K
        a.faces += st.n_faces * K

    # ------------------------------------------------------------------ result
    def result(self, up: str, mpu: float) -> IngestedScene:
        if not self.records:
            sk = self.skipped
            detail = f"; {len(sk)} prims skipped, first: {sk[0].prim_path}: {sk[0].reason}" if sk else ""
            raise LucidInputError("SRC", f"{self.p}: stage has no usable Mesh or implicit gprim{detail}")
        lo = np.full(3, np.inf)
        hi = np.full(3, -np.inf)
        by_key: dict[tuple, list[np.ndarray]] = {}
        for r in self.records:
            by_key.setdefault(r.geom_key, []).append(r.matrices)
        for gk, mats in by_key.items():
            h = self.geom_stats[gk].hull  # type: ignore[union-attr]
            # per instance k the bbox of h @ B_k + t_k, with B_k = A_k C^T: one BLAS product
            # h [H,3] @ [3, 3K] instead of K x H points (bounded: <= 1M values per product)
            step = max(1, (1 << 20) // (3 * max(len(h), 1)))
            Ms = mats[0] if len(mats) == 1 else np.concatenate(mats)  # one pass per geometry, not per record
            for s in range(0, len(Ms), step):
                M = Ms[s:s + step]
                B = M[:, :3, :3] @ self.C.T  # [k, 3, 3]
                t = M[:, 3, :3] @ self.C.T   # [k, 3]
                P = (h @ np.transpose(B, (1, 0, 2)).reshape(3, -1)).reshape(len(h), len(M), 3)
                lo = np.minimum(lo, (P.min(0) + t).min(0))
                hi = np.maximum(hi, (P.max(0) + t).max(0))
        st = self.geom_stats
        counts = SceneCounts(
            prims=self.n_prims,
            meshes=self.meshes,
            vertices=int(sum(st[r.geom_key].n_vertices * len(r.matrices) for r in self.records)),  # type: ignore[union-attr]
            faces=int(sum(st[r.geom_key].n_faces * len(r.matrices) for r in self.records)),  # type: ignore[union-attr]
            gprims=dict(sorted(self.gprims.items())),
            point_instances=self.point_instances,
            instancers=self.instancers,
        )
        scene = IngestedScene(path=self.p, counts=counts, bbox=np.stack([lo, hi]), assets=self.assets,
                              skipped=self.skipped, meters_per_unit=mpu, up_axis=up)
        scene.issues = _summarise(self.issues)
        scene.subdivision_meshes = self.subdiv
        scene._mesh_source = _make_source(self.stage, self.records, self.C, self.time)
        scene._stage = self.stage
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


def _make_source(stage, records: list[_Record], C: np.ndarray, time=None, cache_size: int = 16,
                 batch_faces: int = 250_000):
    """``iter_world_meshes``: per record, its geometry (read once per key through a small LRU)
    under its instance transforms, batched so that one yielded mesh holds at most about
    ``batch_faces`` faces (many small point instances make one chunk, not thousands)."""
    from pxr import Usd

    t = Usd.TimeCode.Default() if time is None else time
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
                    g = read_geometry(stage.GetPrimAtPath(r.prim_path), t, r.geom_key)
                    lru[r.geom_key] = g
                    if len(lru) > cache_size:
                        lru.popitem(last=False)
                else:
                    lru.move_to_end(r.geom_key)
                step = max(1, batch_faces // max(len(g.faces), 1))
                for s in range(0, len(r.matrices), step):
                    yield world_mesh_batch(r.asset, r.prim_path, g, r.matrices[s:s + step], C)

    return source


def world_mesh_batch(asset: str, prim_path: str, g: MeshGeometry, Ms: np.ndarray, C: np.ndarray) -> WorldMesh:
    """One ``WorldMesh`` of the geometry ``g`` placed under each 4x4 row-vector transform of
    ``Ms`` [K,4,4] (then ``C``): K copies, faces re-indexed, mirrored copies' winding flipped."""
    if len(Ms) == 1:
        return world_mesh(asset, prim_path, g, Ms[0], C)
    A = np.einsum("kij,lj->kil", Ms[:, :3, :3], C)  # M[:3,:3] @ C.T per instance
    tr = Ms[:, 3, :3] @ C.T
    v = (np.einsum("vj,kji->kvi", g.points, A) + tr[:, None, :]).reshape(-1, 3)
    nv = len(g.points)
    flip = np.linalg.det(A) < 0
    f = np.broadcast_to(g.faces, (len(Ms),) + g.faces.shape).copy()
    f[flip] = f[flip][:, :, ::-1]
    f = (f + (np.arange(len(Ms)) * nv)[:, None, None]).reshape(-1, 3)
    normals = None
    if g.normals is not None:
        inv_t = np.transpose(np.linalg.inv(A), (0, 2, 1))
        n = np.einsum("vj,kji->kvi", g.normals.astype(np.float64), inv_t).reshape(-1, 3)
        ln = np.linalg.norm(n, axis=1, keepdims=True)
        normals = (n / np.where(ln > 0, ln, 1.0)).astype(np.float32)
    return WorldMesh(asset=asset, prim_path=prim_path, vertices=v, faces=np.ascontiguousarray(f, np.int64),
                     normals=normals)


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
