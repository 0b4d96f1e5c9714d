"""The voxel-size search of the decimator and ``decimate()``, its entry point.

One scan of the source gathers the counts, the bounding box and a sample of face pieces (and the
chunks themselves when they fit in memory). The voxel size is searched on the sample (log-log regula
falsi) until the retained face ratio is within ``tolerance`` of ``retain``, then checked by full
passes; a full pass that misses is corrected by a secant in log-log on the full scene and repeated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.decimate.clusters import Grid, check_positions, count_faces, min_voxel, run_pass
from lucid_core.scene.decimate.kernels import bounds
from lucid_core.scene.decimate.mesh import (
    ChunkSource,
    DecimatedMesh,
    DecimationResult,
    MeshChunk,
    area_weighted_vertex_normals,
    face_normals,
    face_piece,
    validate_chunk,
)
from lucid_core.scene.decimate.lossless import PrepassStats, check_error, lossless_source


@dataclass
class Scan:
    """What one pass over the source found: the search ``sample`` (every ``stride``-th face piece,
    ``sample_f`` faces; a chunk is a ``MeshChunk`` plus its instance's smallest extent, m), the chunks
    themselves (``held``; None when the scene is too big to hold), the input counts, ``bbox`` [2, 3] m
    and the faces per material."""

    sample: list
    held: Optional[list]
    stride: int
    sample_f: int
    in_v: int
    in_f: int
    bbox: np.ndarray
    materials: dict[str, int]
    areas: dict[str, float] = field(default_factory=dict)  # surface area per material, m^2

    @property
    def exact_sample(self) -> bool:
        """The sample is the whole scene (one full pass is then the search's own answer)."""
        return self.stride == 1 and self.held is not None


def scan_source(source: ChunkSource, *, sample_faces: int, in_memory_faces: int) -> Scan:
    """Read ``source()`` once: validate every chunk, count, bound, sample, hold the chunks if they fit."""
    piece = int(min(1 << 14, max(256, sample_faces // 32)))  # >= ~32 pieces: a representative mix
    sample: list[MeshChunk] = []
    held: Optional[list[MeshChunk]] = []
    stride, n_piece, sample_f = 1, 0, 0
    in_v = in_f = 0
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    materials: dict[str, int] = {}
    areas: dict[str, float] = {}
    for i, ch in enumerate(source()):
        material, v, f, n = validate_chunk(i, ch)
        areas[material] = areas.get(material, 0.0) + mesh_area(v, f)
        in_v += v.shape[0]
        in_f += f.shape[0]
        materials[material] = materials.get(material, 0) + f.shape[0]
        v_lo, v_hi = bounds(v)
        lo = np.minimum(lo, v_lo)
        hi = np.maximum(hi, v_hi)
        ext = float(np.min(v_hi - v_lo))
        if held is not None:
            held.append((material, v, f, n, ext))
            if in_f > in_memory_faces:
                held = None  # too big to hold: later passes stream from source()
        for start in range(0, f.shape[0], piece):
            if n_piece % stride == 0:
                pv, pf, pn = face_piece(v, f, n, start, piece)
                sample.append((material, pv, pf, pn, ext))
                sample_f += pf.shape[0]
                while sample_f > sample_faces and len(sample) > 1:
                    stride *= 2  # keep every other sampled piece: deterministic and bounded
                    sample = sample[::2]
                    sample_f = sum(c[2].shape[0] for c in sample)
            n_piece += 1
    if in_f == 0:
        raise LucidInputError("mesh", "the scene has no faces to decimate")
    return Scan(sample, held, stride, sample_f, in_v, in_f, np.stack([lo, hi]), materials, areas)


def mesh_area(v: np.ndarray, f: np.ndarray) -> float:
    """Surface area (m^2) of a triangle mesh."""
    return 0.5 * float(np.linalg.norm(face_normals(v, f), axis=1).sum()) if f.shape[0] else 0.0


@dataclass
class VoxelSearch:
    """State shared by the sample search and the full passes: the scan, the clustering settings, the
    voxel bounds ``vmin``..``vmax`` (m), the thin-part cap in force (``thin``; relaxed when it makes
    the ratio unreachable), the grids made so far, and every (voxel m, ratio) evaluated."""

    scan: Scan
    bins: int
    chunk_faces: int
    quadric: bool
    vmin: float
    vmax: float
    scale: dict[str, float]
    thin: float
    thin_materials: tuple[str, ...]
    guess: Optional[float] = None  # first voxel guess from the sample's area, m
    fixed: dict[str, float] = field(default_factory=dict)  # rescued material groups -> their voxel (m)
    grid_cache: dict[float, Grid] = field(default_factory=dict)
    history: list[tuple[float, float]] = field(default_factory=list)
    n_evals: int = 0

    def grids(self, voxel: float) -> Callable[[str, float], Grid]:
        """The ``(material, instance extent m) -> Grid`` of a pass at ``voxel`` (m)."""
        def grid_for(material: str, extent: float) -> Grid:
            if material in self.fixed:  # a rescued group: its own voxel, whatever the search tries
                return self._grid(self.fixed[material])
            v = voxel * self.scale.get(material, 1.0)
            if self.thin > 0 and extent > 0 and v > self.thin * extent and material in self.thin_materials:
                # a thin instance (rack beam, upright, mullion): the voxel halves until it is at most
                # thin_fraction x the instance's thickness, so its faces do not collapse into holes.
                # Power-of-two levels keep the number of groups (and grids) small.
                v = v / 2.0 ** math.ceil(math.log2(v / (self.thin * extent)))
            return self._grid(v)
        return grid_for

    def _grid(self, v: float) -> Grid:
        v = max(v, self.vmin)
        g = self.grid_cache.get(v)
        if g is None:
            g = self.grid_cache[v] = Grid.make(self.scan.bbox, v, 6 * self.bins**2 + 1)
        return g

    def run(self, chunks, voxel: float, final: bool = False) -> dict[str, DecimatedMesh]:
        # normals are computed once, for the chosen result only; quadric positions only on full
        # passes (a sample pass only counts faces, which positions barely change)
        return run_pass(chunks, self.grids(voxel), self.bins, self.chunk_faces,
                        with_normals=False, quadric=self.quadric and final)

    def sample_ratio(self, voxel: float) -> float:
        """Retained face ratio of the sample at ``voxel`` (m), recorded in ``history``."""
        self.n_evals += 1
        r = count_faces(self.run(self.scan.sample, voxel)) / max(self.scan.sample_f, 1)
        self.history.append((voxel, r))
        return r


def new_search(scan: Scan, *, retain: float, bins: int, chunk_faces: int, quadric: bool,
               voxel_scale: Optional[dict[str, float]], thin_fraction: float, thin_materials: tuple[str, ...],
               max_voxel_m: Optional[float]) -> VoxelSearch:
    """The search state of ``scan``: voxel bounds (a weld .. twice the scene, at most ``max_voxel_m``)
    and the first guess (clusters ~ area / voxel^2 on surfaces, about two faces per cluster)."""
    lo, hi = scan.bbox
    vmin = min_voxel(scan.bbox, bins)
    vmax = float(np.max(hi - lo)) * 2.0 + 1e-3
    if max_voxel_m is not None:
        if not (math.isfinite(float(max_voxel_m)) and max_voxel_m > 0):
            raise LucidInputError("scene.max_voxel_m", f"must be > 0 (or unset), got {max_voxel_m}")
        vmax = max(min(vmax, float(max_voxel_m)), vmin)
    area = sum(float(np.linalg.norm(face_normals(c[1], c[2]), axis=1).sum()) * 0.5 for c in scan.sample)
    guess = math.sqrt(2.0 * area / max(float(retain) * scan.sample_f, 1.0)) if area > 0 else None
    return VoxelSearch(scan, bins, chunk_faces, quadric, vmin, vmax, dict(voxel_scale or {}), float(thin_fraction),
                       thin_materials, guess)


def search_voxel(st: VoxelSearch, target: float, tol: float) -> tuple[float, float]:
    """Voxel (m) whose sample ratio is within ``tol`` of ``target``: bracketing, then regula falsi
    (Illinois) on log(ratio) against log(voxel). Returns (voxel, sample ratio)."""
    def g(r: float) -> float:
        return math.log(max(r, 1e-9)) - math.log(target)

    if target >= 0.5 or st.guess is None:
        r_min = st.sample_ratio(st.vmin)
        if r_min <= target * (1 + tol):  # the target keeps at least what a weld keeps
            return st.vmin, r_min
        fa = g(r_min)
    else:
        fa = g(1.0)  # a weld keeps (almost) every face
    return _regula_falsi(st, g, target, tol, *_bracket(st, g, fa, tol))


def _bracket(st: VoxelSearch, g: Callable[[float], float], fa: float, tol: float) -> tuple:
    """(a, fa, b, fb, ratio at the first b) in log voxel: expand upwards until g changes sign, then
    step the lower end down while the first guess overshot."""
    a, top = math.log(st.vmin), math.log(st.vmax)
    b = min(math.log(st.guess or math.exp(a + 0.5 * fa)), top)
    r_b = st.sample_ratio(math.exp(b))
    fb = g(r_b)
    while fb > 0 and b < top:  # expand until bracketed
        a, fa = b, fb
        b = min(b + 1.0, top)
        r_b = st.sample_ratio(math.exp(b))
        fb = g(r_b)
    while fb < -math.log(1 + tol) and fa < 0 and a > math.log(st.vmin):  # start guess overshot
        # r_b stays the ratio of the upper end evaluated last: the regula falsi's first "best" has
        # always been that pair, and changing it would change which voxel a search returns
        b, fb = a, fa
        a = max(a - 1.0, math.log(st.vmin))
        fa = g(st.sample_ratio(math.exp(a)))
    return a, fa, b, fb, r_b


def _regula_falsi(st: VoxelSearch, g: Callable[[float], float], target: float, tol: float,
                  a: float, fa: float, b: float, fb: float, r_b: float) -> tuple[float, float]:
    """Illinois regula falsi on the bracket [a, b] (log voxel); returns the best (voxel, ratio) seen."""
    best = (math.exp(b), r_b)
    side = 0
    for _ in range(30):
        if abs(best[1] / target - 1.0) <= tol or fb == fa:
            break
        c = b - fb * (b - a) / (fb - fa)
        if not (min(a, b) < c < max(a, b)):
            c = 0.5 * (a + b)
        r_c = st.sample_ratio(math.exp(c))
        fc = g(r_c)
        if abs(r_c / target - 1) < abs(best[1] / target - 1):
            best = (math.exp(c), r_c)
        if fc * fb < 0:
            a, fa = b, fb
            side = -1
        else:
            if side == 1:
                fa /= 2.0  # Illinois: stop a stalled end from dominating
            side = 1
        b, fb = c, fc
        if abs(b - a) < 1e-7:
            break
    return best


def sample_search(st: VoxelSearch, retain: float, tolerance: float, max_voxel_m: Optional[float],
                  say: Callable[[str], None]) -> tuple[float, bool]:
    """The voxel (m) the sample asks for, and whether it is held at ``max_voxel_m`` (limited);
    relaxes the thin-part cap (``st.thin``) when the ratio is unreachable with it."""
    target = float(retain)
    tol_s = tolerance if st.scan.exact_sample else 0.02
    if not st.scan.exact_sample:
        # A sample misses the merges across its pieces, so its ratio runs above the full scene's:
        # aim at the upper half of the window so the first full pass usually lands inside it.
        target *= 1.0 + 0.5 * tolerance
    voxel, r_s = search_voxel(st, target, tol_s)
    limited = max_voxel_m is not None and voxel >= st.vmax * (1 - 1e-9) and r_s > target * (1 + tol_s)
    if limited:
        # Keeping the thin-part cap: relaxing it would only trade rack beams for the ratio.
        say(f"ratio {retain} needs voxels above scene.max_voxel_m = {st.vmax:.3g} m; keeping that resolution "
            f"(sample ratio {r_s:.3f})")
    while (not limited and st.thin > 0 and abs(r_s / target - 1) > tol_s
           and any(m in st.scan.materials for m in st.thin_materials)):
        # The capped thin parts alone hold more faces than the target allows (a coarsely tessellated
        # scene whose racks are a large share of its faces): the search then blows the voxel up to
        # the scene size and the rest of the twin collapses. Or the capped parts collapse all at once
        # at one voxel size and the ratio jumps over the window. The face ratio is the contract, so
        # the cap is relaxed (x2: thin parts may use voxels up to 1, 2, 4 x their thickness), then off.
        st.thin = st.thin * 2.0 if st.thin < 4.0 else 0.0
        say(f"ratio {retain} unreachable with the thin-part cap; relaxing it to {st.thin:g} x thickness")
        voxel, r_s = search_voxel(st, target, tol_s)
    return voxel, limited


def full_passes(st: VoxelSearch, source: ChunkSource, retain: float, voxel: float, *, tolerance: float,
                max_passes: int, max_voxel_m: Optional[float], limited: bool,
                say: Callable[[str], None]) -> tuple[float, dict[str, DecimatedMesh], int, bool]:
    """Full passes from ``voxel`` (m) until the ratio is within ``tolerance`` (one pass when the
    sample was the whole scene). Returns (voxel, meshes, passes, limited) of the best pass."""
    scan = st.scan
    passes = 0
    meshes: dict[str, DecimatedMesh] = {}
    full: list[tuple[float, float, Optional[dict]]] = []  # (log voxel, log ratio - log retain, meshes of the best only)
    goal = math.log(float(retain))
    for p in range(1 if scan.exact_sample else max_passes):
        say(f"full pass {p + 1} at voxel {voxel:.4g} m")
        meshes = {}  # the previous pass's output is released before this one is built (unless it is the best)
        meshes = st.run(scan.held if scan.held is not None else source(), voxel, final=True)
        passes += 1
        r_full = count_faces(meshes) / scan.in_f
        st.history.append((voxel, r_full))
        full.append((math.log(voxel), math.log(max(r_full, 1e-9)) - goal, meshes))
        # only the best pass so far keeps its meshes: every pass's output held at once was a large
        # share of the peak memory of a paper-size conversion (several passes of ~7 M faces each)
        best_i = min(range(len(full)), key=lambda i: abs(full[i][1]))
        full = [(x, f, m if i == best_i else None) for i, (x, f, m) in enumerate(full)]
        if scan.exact_sample or abs(r_full / float(retain) - 1) <= tolerance or voxel <= st.vmin:
            break
        if voxel >= st.vmax * (1 - 1e-9) and r_full > float(retain):
            limited = max_voxel_m is not None
            break
        voxel = _next_full_voxel(st, full)
    if full and not scan.exact_sample:
        best = min(full, key=lambda t: abs(t[1]))
        voxel, meshes = math.exp(best[0]), best[2]
    return voxel, meshes, passes, limited


def _next_full_voxel(st: VoxelSearch, full: list[tuple[float, float, dict]]) -> float:
    """The voxel (m) of the next full pass. The sample's ratio is biased (merges across its pieces
    are missed): solve on the full scene, by a secant in log-log; the first step uses the sample's
    local slope."""
    lo_s = [h for h in st.history[:-1] if h[0] > st.vmin]
    x1, f1, _ = full[-1]
    if len(full) == 1:
        near = sorted(lo_s, key=lambda h: abs(math.log(h[0]) - x1))[:2]
        slope = -2.0
        if len(near) == 2 and near[0][0] != near[1][0] and min(near[0][1], near[1][1]) > 0:
            slope = (math.log(near[0][1]) - math.log(near[1][1])) / (math.log(near[0][0]) - math.log(near[1][0]))
            slope = min(slope, -0.25)  # ratio falls with voxel size; keep the step finite
        x_new = x1 - f1 / slope
    else:
        # secant through the two full points bracketing (or nearest to) the goal
        pts = sorted(full, key=lambda t: abs(t[1]))[:2]
        (xa, fa, _), (xb, fb, _) = pts
        x_new = xb - fb * (xb - xa) / (fb - fa) if fb != fa else 0.5 * (xa + xb)
        pos = [t for t in full if t[1] > 0]
        neg = [t for t in full if t[1] < 0]
        if pos and neg:  # stay inside the bracket
            xl, xr = max(t[0] for t in pos), min(t[0] for t in neg)
            if not (min(xl, xr) < x_new < max(xl, xr)):
                x_new = 0.5 * (xl + xr)
    return float(min(max(math.exp(x_new), st.vmin), st.vmax))


def finish_meshes(meshes: dict[str, DecimatedMesh], materials: dict[str, int], voxel: float,
                  say: Callable[[str], None]) -> None:
    """Vertex normals of the chosen result (computed once, here), and the materials that lost every
    face dropped, each reported: never silent."""
    for m in meshes.values():
        if m.n_faces:
            m.normals = area_weighted_vertex_normals(m.vertices, m.faces)
    for material, n_faces in materials.items():
        if material in meshes and meshes[material].n_faces == 0:
            del meshes[material]
        if material not in meshes:
            say(f"material group '{material}' ({n_faces} faces) has no faces left at voxel {voxel:.4g} m")


def decimate(source: ChunkSource, *, retain: float, normal_bins_per_axis: int = 6, tolerance: float = 0.05,
             sample_faces: int = 400_000, in_memory_faces: int = 4_000_000, chunk_faces: int = 1_000_000,
             max_passes: int = 4, voxel_scale: Optional[dict[str, float]] = None,
             thin_fraction: float = 0.5, thin_materials: tuple[str, ...] = ("metal",),
             max_voxel_m: Optional[float] = None, positions: str = "quadric",
             lossless_error_m: Optional[float] = None,
             progress: Optional[Callable[[str], None]] = None) -> DecimationResult:
    """Simplify every material group so that output faces / input faces is within ``tolerance``
    (relative) of ``retain``, with one global voxel size (m) found by search.

    ``source()`` must return a fresh iterable of ``(material, vertices [V,3] m, faces [F,3], normals
    [V,3] | None)`` each time it is called. The voxel size is searched on a sample of about
    ``sample_faces`` faces (face pieces taken at a stride), then checked by a full pass — on the
    chunks held in memory when the scene has at most ``in_memory_faces`` faces (the source is read
    once), else streamed again from ``source()`` (peak memory: one chunk plus the reduced output).
    A miss corrects the sample's target and repeats, at most ``max_passes`` full passes.
    ``max_voxel_m`` bounds the voxel (m): when the target needs larger voxels (a coarse scene whose
    faces are all features), the result keeps the geometry at that resolution, retains more than
    ``retain`` and says so (``voxel_limited``) instead of collapsing the scene to meet the ratio.
    ``retain = 1.0`` only welds coincident vertices with equal normal bins. ``positions`` places each
    cluster's vertex: ``"quadric"`` (default) at the point nearest the planes of its faces and of its
    faces' border edges (a box corner stays a corner, a panel keeps its extent), ``"mean"`` at the
    members' mean (shrinks every small part by up to half a voxel per side).
    ``lossless_error_m`` (m; None = off) first runs the lossless pre-pass (``lossless``: collapses
    that move the surface by at most that much, open boundaries locked, one chunk at a time) and
    clusters only what is left above the budget: ``retain`` stays output / INPUT faces, and when the
    pre-pass alone is under budget the clustering only welds. Not applied at ``retain = 1.0`` (the
    unsimplified twin). No material group vanishes: one left with under 10 % of its surface area
    is re-clustered alone at halved voxels until it keeps that (``rescued`` in the result). Raises
    ``LucidInputError`` for a ratio outside (0, 1], a bad ``lossless_error_m``, an empty material
    group or malformed meshes.
    """
    if not math.isfinite(float(retain)) or not (0.0 < float(retain) <= 1.0):
        raise LucidInputError("scene.retain", f"face ratio must be in (0, 1], got {retain}")
    if normal_bins_per_axis < 1:
        raise LucidInputError("scene.normal_bins", f"must be >= 1, got {normal_bins_per_axis}")
    quadric = check_positions(positions)
    say = progress or (lambda s: None)
    pre: Optional[PrepassStats] = None
    if lossless_error_m is not None:
        pre = PrepassStats(check_error(lossless_error_m))
        if float(retain) < 1.0:
            source = lossless_source(source, pre)
        else:
            pre = None  # the 100 % twin is the unsimplified scene
    scan = scan_source(source, sample_faces=sample_faces, in_memory_faces=in_memory_faces)
    in_f, in_v, materials = scan.in_f, scan.in_v, scan.materials
    target = float(retain)
    if pre is not None:
        # the budget is a share of the INPUT faces: the clustering removes only what is left above it
        in_f, in_v = pre.input_faces, pre.input_vertices
        materials = {m: a for m, (a, _b) in pre.materials.items()}
        target = min(1.0, float(retain) * in_f / scan.in_f)
        rest = f"clustering to {target:.3g} of the rest" if target < 1.0 else "under budget: weld only"
        say(f"lossless pre-pass: {in_f:,} -> {scan.in_f:,} faces ({pre.seconds:.1f} s); {rest}")
    st = new_search(scan, retain=target, bins=normal_bins_per_axis, chunk_faces=chunk_faces, quadric=quadric,
                    voxel_scale=voxel_scale, thin_fraction=thin_fraction, thin_materials=thin_materials,
                    max_voxel_m=max_voxel_m)
    say(f"searching voxel size on a {scan.sample_f:,}-face sample of {scan.in_f:,} faces")
    voxel, limited = sample_search(st, target, tolerance, max_voxel_m, say)
    voxel, meshes, passes, limited = full_passes(st, source, target, voxel, tolerance=tolerance, max_passes=max_passes,
                                                 max_voxel_m=max_voxel_m, limited=limited, say=say)
    for _ in range(len(scan.materials)):
        got = rescue_materials(st, source, meshes, voxel, target, say)
        if not got or abs(count_faces(meshes) / scan.in_f / target - 1) <= tolerance or limited:
            break
        # the rescued groups keep their voxel; the others pay for their faces: search again (each round
        # fixes at least one more group, so this ends)
        say("ratio missed after keeping those material groups; searching the voxel again")
        voxel, limited = sample_search(st, target, tolerance, max_voxel_m, say)
        voxel, meshes, more, limited = full_passes(st, source, target, voxel, tolerance=tolerance,
                                                   max_passes=max_passes, max_voxel_m=max_voxel_m, limited=limited,
                                                   say=say)
        passes += more
    rescue_materials(st, source, meshes, voxel, target, say)  # the guarantee, even if the ratio is then missed
    rescued = dict(st.fixed)
    finish_meshes(meshes, materials, voxel, say)
    for m, mesh in meshes.items():
        mesh.input_faces = materials.get(m, mesh.input_faces)
    over = count_faces(meshes) / scan.in_f > target * (1 + tolerance)
    return DecimationResult(meshes=meshes, retain_target=float(retain), voxel_m=voxel, input_vertices=in_v,
                            input_faces=in_f, bbox=scan.bbox, passes=passes, search_evals=st.n_evals,
                            history=st.history, thin_fraction=st.thin,
                            max_voxel_m=None if max_voxel_m is None else st.vmax,
                            voxel_limited=bool(limited and voxel >= st.vmax * (1 - 1e-9) and over),
                            prepass=None if pre is None else pre.summary(), rescued=rescued)


RESCUE_AREA = 0.1  # a material group keeping under this share of its surface area has vanished


def rescue_materials(st: VoxelSearch, source: ChunkSource, meshes: dict[str, DecimatedMesh], voxel: float,
                     target: float, say: Callable[[str], None]) -> dict[str, float]:
    """Re-cluster every material group that the pass at ``voxel`` (m) left with less than
    ``RESCUE_AREA`` of its surface area (none, or a few slivers: it vanished; a face count says
    nothing here, a flat floor rightly keeps two triangles), alone, at half its voxel, then a quarter,
    ... (down to the weld) until it keeps that share; ``meshes`` is updated in place.
    Why: a voxel the ratio search blew up to the scene's size (an unreachable ratio with the
    thin-part cap relaxed: the 81 m voxel of the small render scene at 20 %) merges a whole material
    into a few points, and a twin without the material's walls or racks is not a twin of this scene.
    The group keeps that voxel in later passes (``st.fixed``). Returns {material: the voxel (m) it got}."""
    out: dict[str, float] = {}
    for material, n_in in sorted(st.scan.materials.items()):
        need = RESCUE_AREA * st.scan.areas.get(material, 0.0)
        if material in meshes and meshes[material].n_faces and mesh_area(meshes[material].vertices,
                                                                           meshes[material].faces) >= need:
            continue
        v = st.fixed.get(material, voxel * st.scale.get(material, 1.0))
        while v > st.vmin:
            v = max(v / 2.0, st.vmin)
            st.fixed[material] = v
            chunks = st.scan.held if st.scan.held is not None else source()
            part = st.run((c for c in chunks if c[0] == material), voxel, final=True).get(material)
            if part is not None and part.n_faces and (mesh_area(part.vertices, part.faces) >= need or v <= st.vmin):
                meshes[material] = part
                out[material] = v
                say(f"material group '{material}' kept under {RESCUE_AREA:g} of its area at voxel {voxel:.4g} m; "
                    f"kept at {v:.4g} m ({part.n_faces} faces)")
                break
    return out
