"""Material-preserving mesh simplification (paper Sec. V, "Material-Preserving Geometry Simplification").

SimBridge applies each instance's world transform (done by ingestion: ``WorldMesh`` is already in
world metres), aggregates the geometry by ITU material, triangulates it and merges the vertices that
share a *spatial voxel* and a *quantised normal bin* — using the original vertex normals. After the
merge, degenerate, duplicate and non-manifold faces are removed and the vertex normals are recomputed
from area-weighted face normals, so the large faces dominate the normal that sets ray incidence.

Implementation (vectorised numpy, bounded memory):

* a cluster key is one exact int64: ``(ix, iy, iz, normal_bin)`` packed with as many bits per axis
  as the scene extent needs at the current voxel size (no hashing, no collisions). Keys are computed
  on a *global* grid, so a mesh can be cut into face chunks and the chunks' clusters merged later by
  key with the same result as one whole-material pass. That is what keeps the peak memory bounded by
  the chunk size (``chunk_faces``) plus the reduced output, whatever the scene size;
* a cluster's vertex is placed where the planes of its faces and of its faces' border edges meet
  best (the quadric of vertex clustering, Lindstrom 2000), regularised towards the members' mean and
  clamped to the members' bounding box (so a bounding box moves by at most one voxel diagonal). Why
  not the mean the paper leaves implied: the mean of a voxel's vertices lies inside it, so every part
  shrinks by up to half a voxel per side (faces a ray no longer crosses are attenuation lost). The
  quadric keeps corners and extents; the parts narrower than a voxel still vanish (measured:
  docs/twin.md);
* the voxel size is searched (log-log regula falsi) until the retained face ratio is within
  ``tolerance`` of ``retain``. The search runs on an in-memory sample of the chunks (the whole scene
  when it fits ``sample_faces``) and, if the streamed full pass misses, is corrected and repeated;
* materials never merge: every step runs inside one material group.

Normal bins: a cube map. The dominant axis and its sign pick one of 6 faces; the two remaining
components divided by the dominant one (in [-1, 1]) are quantised into ``normal_bins`` bins each, so
there are ``6 * normal_bins**2`` bins (plus one for zero-length normals).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Iterable, Iterator, Optional

import numba
import numpy as np

from lucid_core.errors import LucidInputError

# One chunk of input: (material id, vertices float64 [V,3] m, faces int64 [F,3], normals [V,3] | None)
MeshChunk = tuple[str, np.ndarray, np.ndarray, Optional[np.ndarray]]
ChunkSource = Callable[[], Iterable[MeshChunk]]

_KEY_BITS = 63  # packed keys stay non-negative int64
# Tikhonov weight (x trace of the cluster quadric) pulling a representative towards the member mean:
# small enough that three planes pin a corner to < 1 mm, large enough to keep near-parallel planes
# (a 12-segment cylinder's facets) from throwing the point across the voxel.
_QUADRIC_REG = 1e-3


@dataclass
class DecimatedMesh:
    """One material's simplified mesh. ``vertices`` float64 [V,3] m, ``faces`` int64 [F,3],
    ``normals`` float32 [V,3] unit length (area-weighted face normals)."""

    material: str
    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray
    input_vertices: int = 0
    input_faces: int = 0

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])


@dataclass
class DecimationResult:
    """Simplified scene, one mesh per material, and how the target was met."""

    meshes: dict[str, DecimatedMesh]
    retain_target: float
    voxel_m: float
    input_vertices: int
    input_faces: int
    bbox: np.ndarray  # [2, 3] of the input, m
    passes: int = 1
    search_evals: int = 0
    history: list[tuple[float, float]] = field(default_factory=list)  # (voxel_m, sample ratio)
    thin_fraction: float = 0.0  # the thin-part cap actually used (0 = off; may be relaxed, see decimate)
    max_voxel_m: Optional[float] = None  # the search's voxel ceiling (None = none)
    voxel_limited: bool = False  # the ratio target needed voxels above max_voxel_m: not met, geometry kept

    @property
    def output_faces(self) -> int:
        return sum(m.n_faces for m in self.meshes.values())

    @property
    def output_vertices(self) -> int:
        return sum(m.n_vertices for m in self.meshes.values())

    @property
    def ratio(self) -> float:
        """Retained face ratio: output faces / input faces."""
        return self.output_faces / max(self.input_faces, 1)

    def summary(self) -> dict:
        return {
            "retain_target": self.retain_target,
            "retained_ratio": self.ratio,
            "voxel_m": self.voxel_m,
            "input_vertices": self.input_vertices,
            "input_faces": self.input_faces,
            "output_vertices": self.output_vertices,
            "output_faces": self.output_faces,
            "passes": self.passes,
            "search_evals": self.search_evals,
            "thin_fraction": self.thin_fraction,
            "max_voxel_m": self.max_voxel_m,
            "voxel_limited": self.voxel_limited,
            "materials": {
                k: {"vertices": m.n_vertices, "faces": m.n_faces, "input_faces": m.input_faces}
                for k, m in sorted(self.meshes.items())
            },
        }


# --------------------------------------------------------------------------------------------
# geometry helpers
# --------------------------------------------------------------------------------------------


def face_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unnormalised face normals (cross products): length = 2 * triangle area (m^2), float64 [F,3]."""
    v0 = vertices[faces[:, 0]]
    return np.cross(vertices[faces[:, 1]] - v0, vertices[faces[:, 2]] - v0)


def area_weighted_vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit vertex normals from area-weighted face normals, float32 [V,3].

    A vertex whose weighted sum vanishes (it touches only faces that cancel) gets the normal of its
    largest incident face, so every returned normal has unit length.
    """
    n_v = vertices.shape[0]
    fn = face_normals(vertices, faces)  # |fn| = 2 area: the area weighting is built in
    acc = np.zeros((n_v, 3))
    for c in range(3):
        idx = faces[:, c]
        for k in range(3):
            acc[:, k] += np.bincount(idx, weights=fn[:, k], minlength=n_v)
    norm = np.linalg.norm(acc, axis=1)
    bad = norm <= 1e-30
    if bad.any():
        # fall back to the largest incident face's own normal
        area = np.linalg.norm(fn, axis=1)
        order = np.argsort(area, kind="stable")  # ascending: the largest face is written last
        corner_v = faces[order].ravel()
        corner_f = np.repeat(order, 3)
        best = np.full(n_v, -1, dtype=np.int64)
        best[corner_v] = corner_f
        fix = np.nonzero(bad & (best >= 0))[0]
        acc[fix] = fn[best[fix]]
        norm = np.linalg.norm(acc, axis=1)
        bad = norm <= 1e-30
        acc[bad] = (0.0, 0.0, 1.0)
        norm[bad] = 1.0
    return (acc / norm[:, None]).astype(np.float32)


def normal_bins(normals: np.ndarray, bins: int) -> np.ndarray:
    """Cube-map bin of each normal, int64 in [0, 6*bins^2] (the last id = zero-length normal)."""
    n = np.asarray(normals, dtype=np.float32)
    a = np.abs(n)
    axis = np.argmax(a, axis=1)
    rows = np.arange(n.shape[0])
    major = n[rows, axis]
    amaj = np.abs(major)
    zero = amaj <= 1e-12
    face = axis * 2 + (major < 0)
    # the two other components, in cyclic order after the major axis
    u = n[rows, (axis + 1) % 3]
    v = n[rows, (axis + 2) % 3]
    inv = np.where(zero, 0.0, 1.0 / np.where(zero, 1.0, amaj)).astype(np.float32)
    iu = np.clip(((u * inv + 1.0) * (0.5 * bins)).astype(np.int64), 0, bins - 1)
    iv = np.clip(((v * inv + 1.0) * (0.5 * bins)).astype(np.int64), 0, bins - 1)
    out = (face * bins + iu) * bins + iv
    out[zero] = 6 * bins * bins
    return out


@dataclass
class _Grid:
    """Global packing of (voxel index, normal bin) into one int64 key."""

    lo: np.ndarray  # [3] grid origin, m
    voxel: float
    bits: tuple[int, int, int]
    nbin_bits: int

    @classmethod
    def make(cls, bbox: np.ndarray, voxel: float, n_bins_total: int) -> "_Grid":
        lo = np.asarray(bbox[0], dtype=np.float64) - 0.5 * voxel
        ext = np.asarray(bbox[1], dtype=np.float64) - lo
        nb = max(1, int(math.ceil(math.log2(n_bins_total + 1))))
        bits = tuple(max(1, int(math.ceil(math.log2(e / voxel + 2.0)))) for e in ext)
        if sum(bits) + nb > _KEY_BITS:
            raise ValueError(f"voxel {voxel} too small for the scene extent")  # guarded by min_voxel
        return cls(lo=lo, voxel=voxel, bits=bits, nbin_bits=nb)  # type: ignore[arg-type]

    def keys(self, vertices: np.ndarray, nbin: np.ndarray) -> np.ndarray:
        idx = np.floor((vertices - self.lo) * (1.0 / self.voxel)).astype(np.int64)
        np.clip(idx, 0, None, out=idx)
        bx, by, bz = self.bits
        key = idx[:, 0]
        key = (key << by) | idx[:, 1]
        key = (key << bz) | idx[:, 2]
        return (key << self.nbin_bits) | nbin


def min_voxel(bbox: np.ndarray, normal_bins_per_axis: int) -> float:
    """Smallest voxel (m) whose packed keys fit 63 bits for this extent (a weld, not a simplification)."""
    nb = int(math.ceil(math.log2(6 * normal_bins_per_axis**2 + 2)))
    per_axis = (_KEY_BITS - nb) // 3
    ext = float(np.max(np.asarray(bbox[1]) - np.asarray(bbox[0])))
    return max(ext, 1e-3) / (2.0 ** (per_axis - 2))


# --------------------------------------------------------------------------------------------
# clustering
# --------------------------------------------------------------------------------------------



# --------------------------------------------------------------------------------------------
# numba kernels: hash-based grouping in one O(n) pass (np.unique sorts, which is what makes a
# straightforward numpy clustering by voxel + normal + material 3-6x slower than by voxel alone)
# --------------------------------------------------------------------------------------------

_HASH_MUL = np.uint64(0x9E3779B97F4A7C15)


@numba.njit(cache=True, nogil=True)
def _table_size(n):
    size = 16
    while size < 2 * n:
        size *= 2
    return size


@numba.njit(cache=True, nogil=True)
def _group_keys(keys):
    """First-occurrence grouping of non-negative int64 keys (negative keys are skipped, id -1).
    Returns (inverse ids [n], unique keys [C] in first-occurrence order)."""
    n = keys.shape[0]
    size = _table_size(n)
    mask = np.uint64(size - 1)
    slot_key = np.full(size, -1, dtype=np.int64)
    slot_id = np.empty(size, dtype=np.int64)
    inv = np.empty(n, dtype=np.int64)
    uniq = np.empty(n, dtype=np.int64)
    c = 0
    for i in range(n):
        k = keys[i]
        if k < 0:
            inv[i] = -1
            continue
        h = (np.uint64(k) * _HASH_MUL) >> np.uint64(20)
        j = h & mask
        while True:
            sk = slot_key[j]
            if sk == k:
                inv[i] = slot_id[j]
                break
            if sk == -1:
                slot_key[j] = k
                slot_id[j] = c
                uniq[c] = k
                inv[i] = c
                c += 1
                break
            j = (j + np.uint64(1)) & mask
    return inv, uniq[:c]


@numba.njit(cache=True, nogil=True)
def _vertex_keys(vertices, normals, used, lo, inv_voxel, by, bz, nb_bits, bins):
    """Packed (ix, iy, iz, cube-map normal bin) key per vertex; -1 for vertices no face uses."""
    n = vertices.shape[0]
    out = np.empty(n, dtype=np.int64)
    zero_bin = 6 * bins * bins
    for i in range(n):
        if not used[i]:
            out[i] = -1
            continue
        ix = np.int64(np.floor((vertices[i, 0] - lo[0]) * inv_voxel))
        iy = np.int64(np.floor((vertices[i, 1] - lo[1]) * inv_voxel))
        iz = np.int64(np.floor((vertices[i, 2] - lo[2]) * inv_voxel))
        ix = max(ix, 0)
        iy = max(iy, 0)
        iz = max(iz, 0)
        nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
        ax, ay, az = abs(nx), abs(ny), abs(nz)
        if ax >= ay and ax >= az:
            axis, m, u, v = 0, nx, ny, nz
        elif ay >= az:
            axis, m, u, v = 1, ny, nz, nx
        else:
            axis, m, u, v = 2, nz, nx, ny
        am = abs(m)
        if am <= 1e-12:
            nbin = zero_bin
        else:
            face = axis * 2 + (1 if m < 0 else 0)
            iu = int((u / am + 1.0) * 0.5 * bins)
            iv = int((v / am + 1.0) * 0.5 * bins)
            iu = min(max(iu, 0), bins - 1)
            iv = min(max(iv, 0), bins - 1)
            nbin = (face * bins + iu) * bins + iv
        out[i] = ((((ix << by) | iy) << bz | iz) << nb_bits) | nbin
    return out


@numba.njit(cache=True, nogil=True)
def _sums_counts(inv, vertices, n_c, count):
    """Per-cluster position sums and member counts over the vertices with ``count[i]``."""
    sums = np.zeros((n_c, 3))
    counts = np.zeros(n_c, dtype=np.int64)
    for i in range(inv.shape[0]):
        c = inv[i]
        if c >= 0 and count[i]:
            sums[c, 0] += vertices[i, 0]
            sums[c, 1] += vertices[i, 1]
            sums[c, 2] += vertices[i, 2]
            counts[c] += 1
    return sums, counts


@numba.njit(cache=True, nogil=True)
def _remap_faces(faces, inv):
    """Faces in cluster ids, without degenerate faces (two corners in one cluster) and without
    duplicates (same cluster set, either orientation; the first is kept)."""
    n = faces.shape[0]
    out = np.empty((n, 3), dtype=np.int64)
    size = _table_size(n)
    mask = np.uint64(size - 1)
    ka = np.full(size, -1, dtype=np.int64)
    kb = np.empty(size, dtype=np.int64)
    kc = np.empty(size, dtype=np.int64)
    m = 0
    for i in range(n):
        a = inv[faces[i, 0]]
        b = inv[faces[i, 1]]
        c = inv[faces[i, 2]]
        if a == b or b == c or a == c:
            continue
        # sorted triple as the duplicate key
        x, y, z = a, b, c
        if x > y:
            x, y = y, x
        if y > z:
            y, z = z, y
        if x > y:
            x, y = y, x
        h = ((np.uint64(x) * _HASH_MUL) ^ (np.uint64(y) * np.uint64(0xC2B2AE3D27D4EB4F))
             ^ (np.uint64(z) * np.uint64(0x165667B19E3779F9))) >> np.uint64(17)
        j = h & mask
        dup = False
        while True:
            if ka[j] == -1:
                ka[j] = x
                kb[j] = y
                kc[j] = z
                break
            if ka[j] == x and kb[j] == y and kc[j] == z:
                dup = True
                break
            j = (j + np.uint64(1)) & mask
        if not dup:
            out[m, 0] = a
            out[m, 1] = b
            out[m, 2] = c
            m += 1
    return out[:m]


@numba.njit(cache=True, nogil=True, inline="always")
def _face_cross(vertices, a, b, c):
    """(b - a) x (c - a) of triangle (a, b, c): its normal times twice its area."""
    e1x = vertices[b, 0] - vertices[a, 0]
    e1y = vertices[b, 1] - vertices[a, 1]
    e1z = vertices[b, 2] - vertices[a, 2]
    e2x = vertices[c, 0] - vertices[a, 0]
    e2y = vertices[c, 1] - vertices[a, 1]
    e2z = vertices[c, 2] - vertices[a, 2]
    return e1y * e2z - e1z * e2y, e1z * e2x - e1x * e2z, e1x * e2y - e1y * e2x


@numba.njit(cache=True, nogil=True)
def _vertex_normals_nb(vertices, faces):
    """Unit vertex normals from area-weighted face normals (float32 [V,3]); a vertex whose sum
    vanishes gets its largest incident face's normal (as area_weighted_vertex_normals does)."""
    n_v = vertices.shape[0]
    acc = np.zeros((n_v, 3))
    best_area = np.zeros(n_v)
    best = np.zeros((n_v, 3))
    for i in range(faces.shape[0]):
        a, b, c = faces[i, 0], faces[i, 1], faces[i, 2]
        nx, ny, nz = _face_cross(vertices, a, b, c)
        ar = nx * nx + ny * ny + nz * nz
        for v in (a, b, c):
            acc[v, 0] += nx
            acc[v, 1] += ny
            acc[v, 2] += nz
            if ar > best_area[v]:
                best_area[v] = ar
                best[v, 0] = nx
                best[v, 1] = ny
                best[v, 2] = nz
    out = np.empty((n_v, 3), dtype=np.float32)
    for v in range(n_v):
        x, y, z = acc[v, 0], acc[v, 1], acc[v, 2]
        nrm = np.sqrt(x * x + y * y + z * z)
        if nrm <= 1e-30:
            x, y, z = best[v, 0], best[v, 1], best[v, 2]
            nrm = np.sqrt(x * x + y * y + z * z)
        if nrm <= 1e-30:
            x, y, z, nrm = 0.0, 0.0, 1.0, 1.0
        out[v, 0] = x / nrm
        out[v, 1] = y / nrm
        out[v, 2] = z / nrm
    return out


@numba.njit(cache=True, nogil=True)
def _boundary_edges(faces):
    """bool [F, 3]: edge j of face i (corners j, j+1) is used by no other face of the mesh — a
    border, or a crease of a split-normal mesh (each side has its own vertices).

    Per-vertex lists of directed edges (a counting sort by start vertex) instead of an edge hash
    table: a vertex has a handful of edges and faces of real meshes are index-coherent, so the
    lookups stay in cache (10 M faces: 0.28 s against 1.27 s for a hash table of the 3F edges, which
    also needed 20 bytes per slot)."""
    n = faces.shape[0]
    n_v = 0
    for i in range(n):
        for j in range(3):
            if faces[i, j] + 1 > n_v:
                n_v = faces[i, j] + 1
    start = np.zeros(n_v + 1, dtype=np.int64)
    for i in range(n):
        for j in range(3):
            start[faces[i, j] + 1] += 1
    for v in range(n_v):
        start[v + 1] += start[v]
    fill = start[:-1].copy()
    nxt = np.empty(3 * n, dtype=np.int64)
    for i in range(n):
        for j in range(3):
            a = faces[i, j]
            nxt[fill[a]] = faces[i, (j + 1) % 3]
            fill[a] += 1
    out = np.empty((n, 3), dtype=np.bool_)
    for i in range(n):
        for j in range(3):
            a = faces[i, j]
            b = faces[i, (j + 1) % 3]
            shared = False
            for k in range(start[b], start[b + 1]):  # b -> a: the other side of an oriented edge
                if nxt[k] == a:
                    shared = True
                    break
            if not shared:  # a -> b more than once (flipped neighbour or duplicate face)?
                c = 0
                for k in range(start[a], start[a + 1]):
                    if nxt[k] == b:
                        c += 1
                shared = c > 1
            out[i, j] = not shared
    return out


@numba.njit(cache=True, nogil=True, inline="always")
def _plane_through(nx, ny, nz, vertices, p):
    """(unit normal, offset d, |n|) of the plane n.x + d = 0 with normal direction (nx, ny, nz)
    through vertex p; |n| = 0 (and zeros) when the direction is degenerate."""
    ln = np.sqrt(nx * nx + ny * ny + nz * nz)
    if ln <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0
    nx /= ln
    ny /= ln
    nz /= ln
    return nx, ny, nz, -(nx * vertices[p, 0] + ny * vertices[p, 1] + nz * vertices[p, 2]), ln


@numba.njit(cache=True, nogil=True)
def _add_plane(q, c, nx, ny, nz, d, w):
    q[c, 0] += w * nx * nx
    q[c, 1] += w * ny * ny
    q[c, 2] += w * nz * nz
    q[c, 3] += w * nx * ny
    q[c, 4] += w * nx * nz
    q[c, 5] += w * ny * nz
    q[c, 6] += w * nx * d
    q[c, 7] += w * ny * d
    q[c, 8] += w * nz * d


@numba.njit(cache=True, nogil=True)
def _cluster_quadrics(vertices, faces, boundary, inv, n_c):
    """Per-cluster plane quadrics (Lindstrom-style vertex clustering) and member bounding boxes.

    Returns ``q`` float64 [C, 9] = sum of w (n n^T (6 unique terms), n d) over the planes
    n.x + d = 0 that touch the cluster: every face's plane (w = its area, m^2) once at each distinct
    cluster among its corners, and for every boundary edge the plane through the edge perpendicular to its face
    (w = edge length^2) at the edge's two clusters. ``lo``/``hi`` [C, 3] m: the AABB of the members.
    """
    q = np.zeros((n_c, 9))
    lo = np.full((n_c, 3), np.inf)
    hi = np.full((n_c, 3), -np.inf)
    for i in range(vertices.shape[0]):
        c = inv[i]
        if c < 0:
            continue
        for k in range(3):
            x = vertices[i, k]
            if x < lo[c, k]:
                lo[c, k] = x
            if x > hi[c, k]:
                hi[c, k] = x
    for i in range(faces.shape[0]):
        a, b, c = faces[i, 0], faces[i, 1], faces[i, 2]
        fx, fy, fz = _face_cross(vertices, a, b, c)
        nx, ny, nz, d, ln = _plane_through(fx, fy, fz, vertices, a)
        if ln <= 0.0:
            continue
        w = 0.5 * ln
        ca, cb, cc = inv[a], inv[b], inv[c]
        if ca == cb and cb == cc:  # collapsed into one cluster (most faces at 10 %): add once
            _add_plane(q, ca, nx, ny, nz, d, w)
        else:
            _add_plane(q, ca, nx, ny, nz, d, w)
            if cb != ca:
                _add_plane(q, cb, nx, ny, nz, d, w)
            if cc != ca and cc != cb:
                _add_plane(q, cc, nx, ny, nz, d, w)
        for j in range(3):
            if not boundary[i, j]:
                continue
            p0 = faces[i, j]
            p1 = faces[i, (j + 1) % 3]
            ex = vertices[p1, 0] - vertices[p0, 0]
            ey = vertices[p1, 1] - vertices[p0, 1]
            ez = vertices[p1, 2] - vertices[p0, 2]
            # edge x face normal: in the face plane, across the edge
            px, py, pz, dp, lp = _plane_through(ey * nz - ez * ny, ez * nx - ex * nz, ex * ny - ey * nx, vertices, p0)
            if lp <= 0.0:
                continue
            we = ex * ex + ey * ey + ez * ez
            for v in (p0, p1):
                if inv[v] >= 0:
                    _add_plane(q, inv[v], px, py, pz, dp, we)
    return q, lo, hi


@numba.njit(cache=True, nogil=True)
def _quadric_positions(mean, q, lo, hi, reg):
    """Cluster representatives: the point minimising the cluster's plane quadric, regularised
    towards the member mean (Tikhonov, ``reg`` x trace), clamped to the members' bounding box.
    Directions no plane constrains keep the mean; a box corner's three planes pin the corner."""
    n = mean.shape[0]
    out = np.empty((n, 3))
    for c in range(n):
        a00, a11, a22, a01, a02, a12 = q[c, 0], q[c, 1], q[c, 2], q[c, 3], q[c, 4], q[c, 5]
        tr = a00 + a11 + a22
        mx, my, mz = mean[c, 0], mean[c, 1], mean[c, 2]
        if not tr > 0.0:
            out[c, 0], out[c, 1], out[c, 2] = mx, my, mz
            continue
        # residual r = -(A m + b); solve (A + eps I) dx = r
        rx = -(a00 * mx + a01 * my + a02 * mz + q[c, 6])
        ry = -(a01 * mx + a11 * my + a12 * mz + q[c, 7])
        rz = -(a02 * mx + a12 * my + a22 * mz + q[c, 8])
        eps = reg * tr
        b00, b11, b22 = a00 + eps, a11 + eps, a22 + eps
        c00 = b11 * b22 - a12 * a12
        c01 = a02 * a12 - a01 * b22
        c02 = a01 * a12 - a02 * b11
        c11 = b00 * b22 - a02 * a02
        c12 = a01 * a02 - b00 * a12
        c22 = b00 * b11 - a01 * a01
        det = b00 * c00 + a01 * c01 + a02 * c02
        if not abs(det) > 0.0:
            out[c, 0], out[c, 1], out[c, 2] = mx, my, mz
            continue
        x = mx + (c00 * rx + c01 * ry + c02 * rz) / det
        y = my + (c01 * rx + c11 * ry + c12 * rz) / det
        z = mz + (c02 * rx + c12 * ry + c22 * rz) / det
        out[c, 0] = min(max(x, lo[c, 0]), hi[c, 0])
        out[c, 1] = min(max(y, lo[c, 1]), hi[c, 1])
        out[c, 2] = min(max(z, lo[c, 2]), hi[c, 2])
    return out


@numba.njit(cache=True, nogil=True)
def _merge_boxes(inv, lo_all, hi_all, n_c):
    lo = np.full((n_c, 3), np.inf)
    hi = np.full((n_c, 3), -np.inf)
    for i in range(inv.shape[0]):
        c = inv[i]
        for k in range(3):
            if lo_all[i, k] < lo[c, k]:
                lo[c, k] = lo_all[i, k]
            if hi_all[i, k] > hi[c, k]:
                hi[c, k] = hi_all[i, k]
    return lo, hi


@dataclass
class _Clusters:
    """Clusters of one chunk (or merged chunks): unique keys, member position sums, member counts,
    and the surviving faces as indices into ``keys``."""

    keys: np.ndarray  # int64 [C], sorted
    sums: np.ndarray  # float64 [C, 3]
    counts: np.ndarray  # int64 [C]
    faces: np.ndarray  # int64 [F', 3]
    quad: Optional[np.ndarray] = None  # float64 [C, 9] plane quadrics (see _cluster_quadrics)
    lo: Optional[np.ndarray] = None  # float64 [C, 3] member AABB, m
    hi: Optional[np.ndarray] = None


def _cluster_chunk(vertices, faces, normals, grid: _Grid, bins: int, counted=None, boundary=None) -> _Clusters:
    """Clusters of one chunk. ``counted`` (bool [V], shared by the chunks of one mesh) marks the
    vertices already summed by an earlier chunk, so each vertex enters its cluster mean once.
    ``boundary`` (bool [F, 3], from the whole mesh): with it, the clusters also carry plane quadrics
    and member boxes, for quadric-optimal positions (see ``_finalize``)."""
    if normals is None:
        normals = area_weighted_vertex_normals(vertices, faces)
    # only vertices some face uses take part (unused ones would make stray clusters)
    used = np.zeros(vertices.shape[0], dtype=np.bool_)
    used[faces.ravel()] = True
    if counted is None:
        count = used
    else:
        count = used & ~counted
        counted |= used
    key = _vertex_keys(np.ascontiguousarray(vertices, dtype=np.float64),
                       np.ascontiguousarray(normals, dtype=np.float32), used, grid.lo, 1.0 / grid.voxel,
                       grid.bits[1], grid.bits[2], grid.nbin_bits, bins)
    inv, ukeys = _group_keys(key)
    sums, counts = _sums_counts(inv, vertices, ukeys.shape[0], count)
    f = _remap_faces(np.ascontiguousarray(faces, dtype=np.int64), inv)
    if boundary is None:
        return _Clusters(ukeys, sums, counts, f)
    q, lo, hi = _cluster_quadrics(np.ascontiguousarray(vertices, dtype=np.float64),
                                  np.ascontiguousarray(faces, dtype=np.int64), boundary, inv, ukeys.shape[0])
    return _Clusters(ukeys, sums, counts, f, q, lo, hi)


def _merge_clusters(parts: list[_Clusters]) -> _Clusters:
    """Merge chunk clusters by key (exactly what one pass over the union would give)."""
    if len(parts) == 1:
        return parts[0]
    keys = np.concatenate([p.keys for p in parts])
    inv, ukeys = _group_keys(keys)
    n_c = ukeys.shape[0]
    sums_all = np.concatenate([p.sums for p in parts])
    sums = np.empty((n_c, 3))
    for k in range(3):
        sums[:, k] = np.bincount(inv, weights=sums_all[:, k], minlength=n_c)
    counts = np.bincount(inv, weights=np.concatenate([p.counts for p in parts]), minlength=n_c)
    faces = []
    off = 0
    for p in parts:
        faces.append(p.faces + off)
        off += p.keys.shape[0]
    f = _remap_faces(np.concatenate(faces), inv)  # removes duplicates across chunks
    if parts[0].quad is None:
        return _Clusters(ukeys, sums, counts.astype(np.int64), f)
    qa = np.concatenate([p.quad for p in parts])
    q = np.empty((n_c, 9))
    for k in range(9):
        q[:, k] = np.bincount(inv, weights=qa[:, k], minlength=n_c)
    lo, hi = _merge_boxes(inv, np.concatenate([p.lo for p in parts]), np.concatenate([p.hi for p in parts]), n_c)
    return _Clusters(ukeys, sums, counts.astype(np.int64), f, q, lo, hi)


def _unique_face_rows(faces: np.ndarray) -> np.ndarray:
    """Indices of the first face of every vertex set (duplicates in either orientation dropped)."""
    if faces.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    s = np.sort(faces, axis=1)
    n_v = int(s[:, 2].max()) + 1
    if n_v < (1 << 21):
        packed = (s[:, 0] << 42) | (s[:, 1] << 21) | s[:, 2]
        _, first = np.unique(packed, return_index=True)
        return np.sort(first)
    order = np.lexsort((s[:, 2], s[:, 1], s[:, 0]))
    ss = s[order]
    keep = np.ones(faces.shape[0], dtype=bool)
    keep[1:] = np.any(ss[1:] != ss[:-1], axis=1)
    return np.sort(order[keep])


def _clean_faces(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Remove degenerate (zero-area), duplicate and non-manifold faces.

    Duplicate: same vertex set (either orientation); the first is kept. Non-manifold: an undirected
    edge shared by more than two faces; the two largest faces on it are kept and the others dropped
    (one pass suffices: dropping faces only lowers edge multiplicities).
    """
    if faces.shape[0] == 0:
        return faces
    fn = face_normals(vertices, faces)  # duplicates are gone already (_remap_faces)
    area2 = np.einsum("ij,ij->i", fn, fn)
    scale = float(np.max(np.ptp(vertices, axis=0))) if vertices.shape[0] else 1.0
    ok = area2 > (1e-12 * scale * scale) ** 2  # zero area: collinear cluster means
    faces, area2 = faces[ok], area2[ok]
    if faces.shape[0] == 0:
        return faces
    n_v = int(faces.max()) + 1
    # non-manifold edges: only the (rare) edges with more than two faces need ranking
    e0 = np.concatenate([faces[:, 0], faces[:, 1], faces[:, 2]])
    e1 = np.concatenate([faces[:, 1], faces[:, 2], faces[:, 0]])
    ek = np.minimum(e0, e1) * n_v + np.maximum(e0, e1)
    eks = np.sort(ek)
    multi = eks[2:] == eks[:-2]  # a key repeated at distance 2: multiplicity >= 3
    if not multi.any():
        return faces
    bad_keys = np.unique(eks[2:][multi])
    inc = np.nonzero(np.isin(ek, bad_keys))[0]
    fid = inc % faces.shape[0]
    order = np.lexsort((-area2[fid], ek[inc]))
    eko = ek[inc][order]
    start = np.ones(eko.shape[0], dtype=bool)
    start[1:] = eko[1:] != eko[:-1]
    group_start = np.maximum.accumulate(np.where(start, np.arange(eko.shape[0]), 0))
    rank = np.arange(eko.shape[0]) - group_start
    drop = np.zeros(faces.shape[0], dtype=bool)
    drop[fid[order][rank >= 2]] = True
    return faces[~drop]


def _finalize(material: str, cl: _Clusters, in_v: int, in_f: int, with_normals: bool = True) -> DecimatedMesh:
    verts = cl.sums / np.maximum(cl.counts, 1)[:, None]
    if cl.quad is not None:
        verts = _quadric_positions(verts, cl.quad, cl.lo, cl.hi, _QUADRIC_REG)
    faces = _clean_faces(verts, cl.faces)
    used = np.zeros(verts.shape[0], dtype=bool)
    used[faces.ravel()] = True
    remap = np.cumsum(used) - 1
    verts = verts[used]
    faces = remap[faces]
    normals = (area_weighted_vertex_normals(verts, faces) if with_normals and faces.shape[0]
               else np.zeros((0, 3), np.float32))
    return DecimatedMesh(material, verts, faces.astype(np.int64), normals, in_v, in_f)


def _split(vertices, faces, normals, chunk_faces: int, quadric: bool = False) -> Iterator[tuple]:
    """Cut a big mesh into face chunks (keys are global, so the later merge is exact). With
    ``quadric`` each chunk also gets its faces' boundary-edge flags, found on the whole mesh so that
    a cut does not invent borders."""
    bnd = _boundary_edges(np.ascontiguousarray(faces, dtype=np.int64)) if quadric else None
    if faces.shape[0] <= chunk_faces:
        yield vertices, faces, normals, None, bnd
        return
    if normals is None:  # normals need the whole mesh's faces around each vertex
        normals = area_weighted_vertex_normals(vertices, faces)
    counted = np.zeros(vertices.shape[0], dtype=np.bool_)
    for s in range(0, faces.shape[0], chunk_faces):
        f = faces[s : s + chunk_faces]
        # faces of real meshes are index-coherent: slicing the vertex range they use is O(1)
        # and exact (vertices in the slice that no face uses are ignored by _cluster_chunk)
        a, b = int(f.min()), int(f.max()) + 1
        yield vertices[a:b], f - a, normals[a:b], counted[a:b], None if bnd is None else bnd[s : s + chunk_faces]


class _Group:
    """Running clusters of one material during a pass."""

    def __init__(self) -> None:
        self.parts: list[_Clusters] = []
        self.n_keys = 0
        self.merged_keys = 0  # keys of the last merge (parts[0] after it)
        self.in_v = 0
        self.in_f = 0

    def add(self, cl: _Clusters, compact_at: int) -> None:
        self.parts.append(cl)
        self.n_keys += cl.keys.shape[0]
        # Merge once the parts added since the last merge hold as many keys as it did (and at least
        # compact_at): geometric, so every key is merged O(log) times. Merging whenever the total
        # passed compact_at re-merged the whole running result on every chunk once the result alone
        # was that big: a 7.5 M-face scene at 80 % took 8 min a pass instead of seconds.
        if len(self.parts) > 1 and self.n_keys - self.merged_keys > max(compact_at, self.merged_keys):
            merged = _merge_clusters(self.parts)
            self.parts = [merged]
            self.n_keys = self.merged_keys = merged.keys.shape[0]


def _run_pass(chunks: Iterable, grid, bins: int, chunk_faces: int,
              with_normals: bool = True, quadric: bool = False) -> dict[str, DecimatedMesh]:
    """One clustering pass. ``grid`` is a ``_Grid`` or a callable ``(material, extent_m) -> _Grid``:
    per-material and per-instance voxel sizes (keys never meet across groups, so every (material,
    voxel) group has its own grid; the groups of one material are concatenated at the end). A chunk
    is a ``MeshChunk``, optionally with a fifth item: the smallest bbox extent (m) of the instance
    it was cut from (sample pieces carry their instance's; otherwise the chunk's own is used)."""
    grid_for = grid if callable(grid) else (lambda _m, _e: grid)
    groups: dict[tuple[str, float], _Group] = {}
    for ch in chunks:
        material, v, f, n = ch[:4]
        ext = float(ch[4]) if len(ch) > 4 else _min_extent(v)
        gr = grid_for(material, ext)
        g = groups.setdefault((material, gr.voxel), _Group())
        g.in_v += v.shape[0]
        g.in_f += f.shape[0]
        for cv, cf, cn, cc, cb in _split(v, f, n, chunk_faces, quadric):
            # merge the running parts once they hold as many keys as a chunk: bounded list length
            g.add(_cluster_chunk(cv, cf, cn, gr, bins, cc, cb), compact_at=2 * chunk_faces)
    per_mat: dict[str, list[DecimatedMesh]] = {}
    for (material, _v), g in groups.items():
        per_mat.setdefault(material, []).append(
            _finalize(material, _merge_clusters(g.parts), g.in_v, g.in_f, with_normals))
    return {m: _concat(m, parts) for m, parts in per_mat.items()}


@numba.njit(cache=True, nogil=True)
def _bounds(v):
    """(lo [3], hi [3]) of a vertex set in one pass (numpy's axis-0 min/max on [V, 3] is strided and
    cost more than the clustering itself on a 10 M-face scene)."""
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for i in range(v.shape[0]):
        for k in range(3):
            x = v[i, k]
            if x < lo[k]:
                lo[k] = x
            if x > hi[k]:
                hi[k] = x
    return lo, hi


def _min_extent(v: np.ndarray) -> float:
    """Smallest axis-aligned extent (m) of a vertex set: the thickness that sets the thin-part cap."""
    if not v.shape[0]:
        return 0.0
    lo, hi = _bounds(np.ascontiguousarray(v, dtype=np.float64))
    return float(np.min(hi - lo))


def _concat(material: str, parts: list[DecimatedMesh]) -> DecimatedMesh:
    if len(parts) == 1:
        return parts[0]
    offs = np.cumsum([0] + [p.n_vertices for p in parts[:-1]])
    return DecimatedMesh(material, np.concatenate([p.vertices for p in parts]),
                         np.concatenate([p.faces + o for p, o in zip(parts, offs)]),
                         np.concatenate([p.normals for p in parts]),
                         sum(p.input_vertices for p in parts), sum(p.input_faces for p in parts))


def _count_faces(meshes: dict[str, DecimatedMesh]) -> int:
    return sum(m.n_faces for m in meshes.values())


# --------------------------------------------------------------------------------------------
# public API
# --------------------------------------------------------------------------------------------


def cluster_at_voxel(chunks: Iterable[MeshChunk], voxel_m: float, *, bbox: np.ndarray, normal_bins_per_axis: int = 6,
                     chunk_faces: int = 1_000_000, positions: str = "quadric") -> dict[str, DecimatedMesh]:
    """One clustering pass at a fixed voxel size (m); returns one mesh per material.
    ``positions``: cluster representatives, see :func:`decimate`."""
    grid = _Grid.make(np.asarray(bbox, float), max(voxel_m, min_voxel(bbox, normal_bins_per_axis)),
                      6 * normal_bins_per_axis**2 + 1)
    return _run_pass(chunks, grid, normal_bins_per_axis, chunk_faces, quadric=_check_positions(positions))


POSITIONS = ("quadric", "mean")


def _check_positions(positions: str) -> bool:
    if positions not in POSITIONS:
        raise LucidInputError("scene.cluster_positions", f"must be one of {', '.join(POSITIONS)}, got {positions!r}")
    return positions == "quadric"


def _validate_chunk(i: int, ch: MeshChunk) -> MeshChunk:
    material, v, f, n = ch
    v = np.asarray(v, dtype=np.float64)
    f = np.asarray(f, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3:
        raise LucidInputError("mesh", f"{material}: vertices must be [V,3] and faces [F,3] triangles", index=i)
    if f.shape[0] == 0 or v.shape[0] == 0:
        raise LucidInputError("mesh", f"empty mesh in material group '{material}'", index=i)
    if f.min() < 0 or f.max() >= v.shape[0]:
        raise LucidInputError("mesh", f"{material}: face index out of range", index=i)
    if not np.isfinite(v).all():
        raise LucidInputError("mesh", f"{material}: non-finite vertex coordinates", index=i)
    if n is not None:
        n = np.asarray(n, dtype=np.float32)
        if n.shape != v.shape:
            n = None  # malformed normals: recompute (the paper clusters on the source normals if any)
    return material, v, f, n


def _piece(v, f, n, start: int, piece: int) -> tuple:
    """One face piece of a mesh with its own (copied, sliced) vertex arrays."""
    ff = f[start : start + piece]
    a, b = int(ff.min()), int(ff.max()) + 1
    return (np.array(v[a:b]), ff - a, None if n is None else np.array(n[a:b]))


def decimate(source: ChunkSource, *, retain: float, normal_bins_per_axis: int = 6, tolerance: float = 0.05,
             sample_faces: int = 400_000, in_memory_faces: int = 4_000_000, chunk_faces: int = 1_000_000,
             max_passes: int = 4, voxel_scale: Optional[dict[str, float]] = None,
             thin_fraction: float = 0.5, thin_materials: tuple[str, ...] = ("metal",),
             max_voxel_m: Optional[float] = None, positions: str = "quadric",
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
    members' mean (shrinks every small part by up to half a voxel per side). Raises
    ``LucidInputError`` for a ratio outside (0, 1], an empty material group or malformed meshes.
    """
    if not math.isfinite(float(retain)) or not (0.0 < float(retain) <= 1.0):
        raise LucidInputError("scene.retain", f"face ratio must be in (0, 1], got {retain}")
    if normal_bins_per_axis < 1:
        raise LucidInputError("scene.normal_bins", f"must be >= 1, got {normal_bins_per_axis}")
    quadric = _check_positions(positions)
    say = progress or (lambda s: None)
    piece = int(min(1 << 14, max(256, sample_faces // 32)))  # >= ~32 pieces: a representative mix

    # pass 1: counts, bbox, the search sample (every stride-th face piece), the chunks if they fit
    sample: list[MeshChunk] = []
    held: Optional[list[MeshChunk]] = []
    stride, n_piece, sample_f = 1, 0, 0
    in_v = in_f = 0
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    materials: dict[str, int] = {}
    for i, ch in enumerate(source()):
        material, v, f, n = _validate_chunk(i, ch)
        in_v += v.shape[0]
        in_f += f.shape[0]
        materials[material] = materials.get(material, 0) + f.shape[0]
        v_lo, v_hi = _bounds(v)
        lo = np.minimum(lo, v_lo)
        hi = np.maximum(hi, v_hi)
        ext = float(np.min(v_hi - v_lo))
        if held is not None:
            held.append((material, v, f, n, ext))
            if in_f > in_memory_faces:
                held = None  # too big to hold: later passes stream from source()
        for start in range(0, f.shape[0], piece):
            if n_piece % stride == 0:
                pv, pf, pn = _piece(v, f, n, start, piece)
                sample.append((material, pv, pf, pn, ext))
                sample_f += pf.shape[0]
                while sample_f > sample_faces and len(sample) > 1:
                    stride *= 2  # keep every other sampled piece: deterministic and bounded
                    sample = sample[::2]
                    sample_f = sum(c[2].shape[0] for c in sample)
            n_piece += 1
    if in_f == 0:
        raise LucidInputError("mesh", "the scene has no faces to decimate")
    bbox = np.stack([lo, hi])
    n_bins_total = 6 * normal_bins_per_axis**2 + 1
    vmin = min_voxel(bbox, normal_bins_per_axis)
    vmax = float(np.max(hi - lo)) * 2.0 + 1e-3
    if max_voxel_m is not None:
        if not (math.isfinite(float(max_voxel_m)) and max_voxel_m > 0):
            raise LucidInputError("scene.max_voxel_m", f"must be > 0 (or unset), got {max_voxel_m}")
        vmax = max(min(vmax, float(max_voxel_m)), vmin)
    exact_sample = stride == 1 and held is not None  # the sample is the whole scene
    scale = dict(voxel_scale or {})
    grid_cache: dict[float, _Grid] = {}
    thin = float(thin_fraction)  # the cap in force; relaxed below if it makes the ratio unreachable

    def grids(voxel: float):
        def grid_for(material: str, extent: float) -> _Grid:
            v = voxel * scale.get(material, 1.0)
            if thin > 0 and extent > 0 and v > thin * extent and material in thin_materials:
                # a thin instance (rack beam, upright, mullion): the voxel halves until it is at most
                # thin_fraction x the instance's thickness, so its faces do not collapse into holes.
                # Power-of-two levels keep the number of groups (and grids) small.
                v = v / 2.0 ** math.ceil(math.log2(v / (thin * extent)))
            v = max(v, vmin)
            g = grid_cache.get(v)
            if g is None:
                g = grid_cache[v] = _Grid.make(bbox, v, n_bins_total)
            return g
        return grid_for

    def run(chunks, voxel, final: bool = False) -> dict[str, DecimatedMesh]:
        # normals are computed once, for the chosen result only; quadric positions only on full
        # passes (a sample pass only counts faces, which positions barely change)
        return _run_pass(chunks, grids(voxel), normal_bins_per_axis, chunk_faces,
                         with_normals=False, quadric=quadric and final)

    history: list[tuple[float, float]] = []
    n_evals = 0

    def sample_ratio(voxel: float) -> float:
        nonlocal n_evals
        n_evals += 1
        r = _count_faces(run(sample, voxel)) / max(sample_f, 1)
        history.append((voxel, r))
        return r

    def search(target: float, tol: float, start: Optional[float] = None) -> tuple[float, float]:
        """Voxel (m) whose sample ratio is within tol of target: bracketing, then regula falsi
        (Illinois) on log(ratio) against log(voxel). Returns (voxel, sample ratio)."""
        g = lambda r: math.log(max(r, 1e-9)) - math.log(target)  # noqa: E731
        if target >= 0.5 or start is None and guess is None:
            r_min = sample_ratio(vmin)
            if r_min <= target * (1 + tol):  # the target keeps at least what a weld keeps
                return vmin, r_min
            fa = g(r_min)
        else:
            fa = g(1.0)  # a weld keeps (almost) every face
        a = math.log(vmin)
        # first guess: clusters ~ area / voxel^2 on surfaces, about two faces per cluster
        b = min(math.log(start or guess or math.exp(a + 0.5 * fa)), math.log(vmax))
        r_b = sample_ratio(math.exp(b))
        fb = g(r_b)
        while fb > 0 and b < math.log(vmax):  # expand until bracketed
            a, fa = b, fb
            b = min(b + 1.0, math.log(vmax))
            r_b = sample_ratio(math.exp(b))
            fb = g(r_b)
        while fb < -math.log(1 + tol) and fa < 0 and a > math.log(vmin):  # start guess overshot
            b, fb = a, fa
            a = max(a - 1.0, math.log(vmin))
            fa = g(sample_ratio(math.exp(a)))
        best = (math.exp(b), r_b)
        side = 0
        for _ in range(30):
            if abs(best[1] / target - 1.0) <= tol or fb == fa:
                break
            c = b - fb * (b - a) / (fb - fa)
            if not (min(a, b) < c < max(a, b)):
                c = 0.5 * (a + b)
            r_c = sample_ratio(math.exp(c))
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

    area = sum(float(np.linalg.norm(face_normals(c[1], c[2]), axis=1).sum()) * 0.5 for c in sample)
    guess = math.sqrt(2.0 * area / max(float(retain) * sample_f, 1.0)) if area > 0 else None
    target = float(retain)
    say(f"searching voxel size on a {sample_f:,}-face sample of {in_f:,} faces")
    tol_s = tolerance if exact_sample else 0.02
    if not exact_sample:
        # A sample misses the merges across its pieces, so its ratio runs above the full scene's:
        # aim at the upper half of the window so the first full pass usually lands inside it.
        target *= 1.0 + 0.5 * tolerance
    voxel, r_s = search(target, tol_s)
    limited = max_voxel_m is not None and voxel >= vmax * (1 - 1e-9) and r_s > target * (1 + tol_s)
    if limited:
        # Keeping the thin-part cap: relaxing it would only trade rack beams for the ratio.
        say(f"ratio {retain} needs voxels above scene.max_voxel_m = {vmax:.3g} m; keeping that resolution "
            f"(sample ratio {r_s:.3f})")
    while not limited and thin > 0 and abs(r_s / target - 1) > tol_s and any(m in materials for m in thin_materials):
        # The capped thin parts alone hold more faces than the target allows (a coarsely tessellated
        # scene whose racks are a large share of its faces): the search then blows the voxel up to
        # the scene size and the rest of the twin collapses. Or the capped parts collapse all at once
        # at one voxel size and the ratio jumps over the window. The face ratio is the contract, so
        # the cap is relaxed (x2: thin parts may use voxels up to 1, 2, 4 x their thickness), then off.
        thin = thin * 2.0 if thin < 4.0 else 0.0
        say(f"ratio {retain} unreachable with the thin-part cap; relaxing it to {thin:g} x thickness")
        voxel, r_s = search(target, tol_s)
    passes = 0
    meshes: dict[str, DecimatedMesh] = {}
    full: list[tuple[float, float, dict]] = []  # (log voxel, log ratio - log retain, meshes)
    goal = math.log(float(retain))
    for p in range(1 if exact_sample else max_passes):
        say(f"full pass {p + 1} at voxel {voxel:.4g} m")
        meshes = run(held if held is not None else source(), voxel, final=True)
        passes += 1
        r_full = _count_faces(meshes) / in_f
        history.append((voxel, r_full))
        full.append((math.log(voxel), math.log(max(r_full, 1e-9)) - goal, meshes))
        if exact_sample or abs(r_full / float(retain) - 1) <= tolerance or voxel <= vmin:
            break
        if voxel >= vmax * (1 - 1e-9) and r_full > float(retain):
            limited = max_voxel_m is not None
            break
        # the sample's ratio is biased (merges across its pieces are missed): solve on the full
        # scene, by a secant in log-log; the first step uses the sample's local slope
        lo_s = [h for h in history[:-1] if h[0] > vmin]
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
        voxel = float(min(max(math.exp(x_new), vmin), vmax))
    if full and not exact_sample:
        best = min(full, key=lambda t: abs(t[1]))
        voxel, meshes = math.exp(best[0]), best[2]
    for m in meshes.values():
        if m.n_faces:
            m.normals = _vertex_normals_nb(m.vertices, m.faces)
    for material, n_faces in materials.items():
        if material in meshes and meshes[material].n_faces == 0:
            del meshes[material]
        if material not in meshes:
            # a material whose every face collapsed at this voxel size: reported, never silent
            say(f"material group '{material}' ({n_faces} faces) has no faces left at voxel {voxel:.4g} m")
    return DecimationResult(meshes=meshes, retain_target=float(retain), voxel_m=voxel, input_vertices=in_v,
                            input_faces=in_f, bbox=bbox, passes=passes, search_evals=n_evals, history=history,
                            thin_fraction=thin, max_voxel_m=None if max_voxel_m is None else vmax,
                            voxel_limited=bool(limited and voxel >= vmax * (1 - 1e-9)
                                               and _count_faces(meshes) / in_f > float(retain) * (1 + tolerance)))


def world_mesh_source(scene, tags: dict, *, chunk_faces: int = 1_000_000) -> ChunkSource:
    """Adapter: an ``IngestedScene`` plus its ``MaterialTag``s as a ``decimate`` chunk source.

    Raises ``LucidInputError`` when an asset with geometry has no tag, or when a material group is
    empty (a tag whose asset has no faces).
    """
    def src() -> Iterator[MeshChunk]:
        for wm in scene.iter_world_meshes():
            tag = tags.get(wm.asset)
            if tag is None:
                raise LucidInputError("tags", f"asset '{wm.asset}' has no material tag; run tagging first")
            if wm.faces.shape[0] == 0:
                continue
            yield tag.material, wm.vertices, wm.faces, wm.normals

    return src
