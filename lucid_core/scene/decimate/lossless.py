"""Lossless pre-pass of the decimator: remove the tessellation that carries no radio geometry.

Render-detail assets (Isaac/SimReady, the generator's ``--detail render``) subdivide flat panels,
round edges with a few segments and give cylinders 100+ sides. A global vertex clustering can only
remove a panel's subdivision with a voxel as large as the subdivision, which erases the small real
solids elsewhere in the scene. This pass runs *before* the clustering, one mesh chunk at a time
(one instance: one material, so material borders are never touched), and removes only vertices
whose removal moves the surface by at most ``error_m`` (m; and 1 % of a thin part's thickness): coplanar subdivisions (zero error)
and near-degenerate curvature tessellation. It is a deviation from the paper's pure clustering.

How (meshoptimizer's ``simplify``, a quadric edge collapse that only ever collapses onto existing
vertices, so no vertex moves and the bounding box shrinks only by what ``error_m`` allows):

* the chunk's coincident vertices are welded (to ``WELD_M``): the flat faces of a solid stored with
  split vertices become one closed surface, so its creases can be collapsed along their lines;
* ``SIMPLIFY_LOCK_BORDER``: vertices on an open boundary (a sheet's edge, a hole) stay, so a sheet
  keeps its outline and area;
* ``SIMPLIFY_ERROR_ABSOLUTE`` with ``target_error = error_m`` and no face target: collapse while
  the error bound holds.

Output chunks have no normals (the clustering recomputes area-weighted ones); their vertices are
split again at creases (``split_creases``), as the source's were. Memory: one chunk at
a time, as the rest of the decimator.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Iterator

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.decimate.mesh import ChunkSource, MeshChunk, validate_chunk

WELD_M = 1e-6  # coincident-vertex tolerance of the weld (m): far below any tessellation the pass keeps
# a collapse moves the surface by at most this share of the part's thinnest extent. 1 %: no extent of
# any part (so no asset's bounding box) moves by more than 1 %, the render-detail bound; measured on the
# small render warehouse at 10 % retention (docs/twin.md): 0.5 % and 1 mm left 214 k of 871 k faces to
# the clustering (voxel 0.52 m), 1 % and 2 mm leave 172 k (voxel 0.22 m); 10 % would leave 128 k
# (0.09 m) but moves a 12 mm pane's faces by 6 % of its thickness
REL_ERROR = 0.01
KEEP_SOURCE = 0.9  # a chunk the pass shrinks by under 10 % is passed on unchanged
MAX_ERROR_M = 0.01  # above 1 cm (λ/5 at 5.8 GHz) the pass is no longer lossless for the radio: use retain


def check_error(error_m) -> float:
    """``error_m`` (m) as a float in (0, ``MAX_ERROR_M``]; ``LucidInputError`` otherwise."""
    try:
        e = float(error_m)
    except (TypeError, ValueError):
        raise LucidInputError("scene.lossless_error_m", f"must be a distance in metres, got {error_m!r}") from None
    if not math.isfinite(e) or not (0.0 < e <= MAX_ERROR_M):
        raise LucidInputError("scene.lossless_error_m", f"must be in (0, {MAX_ERROR_M}] m (a lossless bound, "
                              f"not a decimation: use scene.retain), got {error_m}")
    return e


@dataclass
class PrepassStats:
    """What the pre-pass removed on its first read of the source: faces and vertices in and out,
    per material ``{material: [faces in, faces out]}``, and its own time (s, the simplification only)."""

    error_m: float
    input_faces: int = 0
    output_faces: int = 0
    input_vertices: int = 0
    output_vertices: int = 0
    materials: dict[str, list[int]] = field(default_factory=dict)
    seconds: float = 0.0
    done: bool = False

    def summary(self) -> dict:
        return {"error_m": self.error_m, "input_faces": self.input_faces, "output_faces": self.output_faces,
                "removed_faces": self.input_faces - self.output_faces,
                "removed_fraction": 1.0 - self.output_faces / max(self.input_faces, 1),
                "input_vertices": self.input_vertices, "output_vertices": self.output_vertices,
                "seconds": self.seconds,
                "materials": {k: {"input_faces": a, "output_faces": b} for k, (a, b) in sorted(self.materials.items())}}


def weld(vertices: np.ndarray, faces: np.ndarray, tol: float = WELD_M) -> tuple[np.ndarray, np.ndarray]:
    """Merge vertices that round to the same ``tol`` (m) grid point; drop faces that become
    degenerate (two equal indices). Returns (vertices float64 [V',3], faces int64 [F',3])."""
    key = np.round(vertices / tol).astype(np.int64)
    uniq, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    f = inv.reshape(-1)[faces]
    ok = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    return vertices[first], f[ok]


def simplify_chunk(vertices: np.ndarray, faces: np.ndarray, error_m: float) -> tuple[np.ndarray, np.ndarray]:
    """One chunk's lossless simplification (see the module): welded, then every collapse whose
    surface error is at most ``error_m`` (m) and ``REL_ERROR`` x the chunk's thinnest (non-zero)
    bounding-box extent, open boundaries locked. Returns (vertices float64
    [V',3], a subset of the welded input's, faces int64 [F',3])."""
    import meshoptimizer as mo

    v, f = weld(vertices, faces)
    if f.shape[0] == 0:
        return v[:0], f
    lo, hi = v.min(axis=0), v.max(axis=0)
    ext = np.sort(hi - lo)
    thin = ext[ext > 1e-6]
    # a 2 mm flange must not lose 1 mm of its thickness: the bound is relative on thin parts
    err = min(float(error_m), REL_ERROR * float(thin[0])) if thin.size else float(error_m)
    centre = 0.5 * (lo + hi)  # float32 positions: keep them near 0 for precision
    pos = np.ascontiguousarray(v - centre, dtype=np.float32)
    idx = np.ascontiguousarray(f.reshape(-1), dtype=np.uint32)
    dst = np.empty_like(idx)
    n = mo.simplify(dst, idx, pos, target_index_count=0, target_error=err,
                    options=mo.SIMPLIFY_LOCK_BORDER | mo.SIMPLIFY_ERROR_ABSOLUTE)
    out = dst[:n].astype(np.int64).reshape(-1, 3)
    return split_creases(v, out)


def split_creases(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Give each face corner its own vertex per dominant axis (and sign) of the face's normal: the
    creases of a box get split vertices again, as the source stored them. Why: the clustering bins
    vertices by their normal, and a welded corner's averaged normal lands in its own bin, which keeps
    faces apart that the source's split vertices let merge. Returns (vertices [V',3], faces [F,3])
    with only the vertices the faces use."""
    fn = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]], vertices[faces[:, 2]] - vertices[faces[:, 0]])
    ax = np.argmax(np.abs(fn), axis=1)
    side = ax * 2 + (fn[np.arange(fn.shape[0]), ax] < 0)  # 0..5: +x, -x, +y, -y, +z, -z
    key = faces * 6 + side[:, None]
    uniq, inv = np.unique(key.reshape(-1), return_inverse=True)
    return vertices[uniq // 6], inv.reshape(-1, 3).astype(np.int64)


def lossless_source(source: ChunkSource, stats: PrepassStats) -> ChunkSource:
    """``source`` with every chunk simplified by ``simplify_chunk`` at ``stats.error_m``. The counts of
    the first full read go to ``stats`` (later reads, the decimator's streamed passes, give the same
    chunks). A chunk the pass shrinks by less than ``1 - KEEP_SOURCE`` is passed on as it came; one
    it empties (all of it degenerate) is left out."""
    def src() -> Iterator[MeshChunk]:
        record = not stats.done
        for i, ch in enumerate(source()):
            material, v, f, n = validate_chunk(i, ch)
            t0 = time.perf_counter()
            sv, sf = simplify_chunk(v, f, stats.error_m)
            sn = None
            if sf.shape[0] > KEEP_SOURCE * f.shape[0]:
                # little tessellation to remove: the source chunk as it was (its vertex layout and
                # normals, which the clustering bins on), so a base-detail scene is not reshuffled
                sv, sf, sn = v, f, n
            if record:
                stats.seconds += time.perf_counter() - t0
                stats.input_faces += f.shape[0]
                stats.input_vertices += v.shape[0]
                stats.output_faces += sf.shape[0]
                stats.output_vertices += sv.shape[0]
                m = stats.materials.setdefault(material, [0, 0])
                m[0] += f.shape[0]
                m[1] += sf.shape[0]
            if sf.shape[0]:
                yield material, sv, sf, sn
        if record:
            stats.done = True

    return src
