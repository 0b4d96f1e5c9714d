"""Vertex clustering and cluster merging: the global key grid, the clusters of one face chunk, their
exact merge by key, the clean-up of the clustered faces, and one clustering pass over a chunk stream.

Keys are computed on a *global* grid (``Grid``), so a mesh can be cut into face chunks and the
chunks' clusters merged later by key with the same result as one whole-material pass: that keeps the
peak memory bounded by the chunk size plus the reduced output. Materials never merge: every step runs
inside one material group.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Iterator, Optional

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.decimate.kernels import (
    boundary_edges,
    bounds,
    cluster_quadrics,
    group_keys,
    merge_boxes,
    quadric_positions,
    remap_faces,
    sums_counts,
    vertex_keys,
)
from lucid_core.scene.decimate.mesh import (
    DecimatedMesh,
    MeshChunk,
    area_weighted_vertex_normals,
    face_normals,
)

_KEY_BITS = 63  # packed keys stay non-negative int64
# Tikhonov weight (x trace of the cluster quadric) pulling a representative towards the member mean:
# small enough that three planes pin a corner to < 1 mm, large enough to keep near-parallel planes
# (a 12-segment cylinder's facets) from throwing the point across the voxel.
_QUADRIC_REG = 1e-3


@dataclass
class Grid:
    """Global packing of (voxel index, normal bin) into one int64 key."""

    lo: np.ndarray  # [3] grid origin, m
    voxel: float
    bits: tuple[int, int, int]
    nbin_bits: int

    @classmethod
    def make(cls, bbox: np.ndarray, voxel: float, n_bins_total: int) -> "Grid":
        lo = np.asarray(bbox[0], dtype=np.float64) - 0.5 * voxel
        ext = np.asarray(bbox[1], dtype=np.float64) - lo
        nb = max(1, int(math.ceil(math.log2(n_bins_total + 1))))
        bits = tuple(max(1, int(math.ceil(math.log2(e / voxel + 2.0)))) for e in ext)
        if sum(bits) + nb > _KEY_BITS:
            raise ValueError(f"voxel {voxel} too small for the scene extent")  # guarded by min_voxel
        return cls(lo=lo, voxel=voxel, bits=bits, nbin_bits=nb)  # type: ignore[arg-type]


def min_voxel(bbox: np.ndarray, normal_bins_per_axis: int) -> float:
    """Smallest voxel (m) whose packed keys fit 63 bits for this extent (a weld, not a simplification)."""
    nb = int(math.ceil(math.log2(6 * normal_bins_per_axis**2 + 2)))
    per_axis = (_KEY_BITS - nb) // 3
    ext = float(np.max(np.asarray(bbox[1]) - np.asarray(bbox[0])))
    return max(ext, 1e-3) / (2.0 ** (per_axis - 2))


@dataclass
class Clusters:
    """Clusters of one chunk (or merged chunks): unique keys, member position sums, member counts,
    and the surviving faces as indices into ``keys``."""

    keys: np.ndarray  # int64 [C], sorted
    sums: np.ndarray  # float64 [C, 3]
    counts: np.ndarray  # int64 [C]
    faces: np.ndarray  # int64 [F', 3]
    quad: Optional[np.ndarray] = None  # float64 [C, 9] plane quadrics (see cluster_quadrics)
    lo: Optional[np.ndarray] = None  # float64 [C, 3] member AABB, m
    hi: Optional[np.ndarray] = None


def cluster_chunk(vertices, faces, normals, grid: Grid, bins: int, counted=None, boundary=None) -> Clusters:
    """Clusters of one chunk. ``counted`` (bool [V], shared by the chunks of one mesh) marks the
    vertices already summed by an earlier chunk, so each vertex enters its cluster mean once.
    ``boundary`` (bool [F, 3], from the whole mesh): with it, the clusters also carry plane quadrics
    and member boxes, for quadric-optimal positions (see ``finalize``)."""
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
    key = vertex_keys(np.ascontiguousarray(vertices, dtype=np.float64),
                       np.ascontiguousarray(normals, dtype=np.float32), used, grid.lo, 1.0 / grid.voxel,
                       grid.bits[1], grid.bits[2], grid.nbin_bits, bins)
    inv, ukeys = group_keys(key)
    sums, counts = sums_counts(inv, vertices, ukeys.shape[0], count)
    f = remap_faces(np.ascontiguousarray(faces, dtype=np.int64), inv)
    if boundary is None:
        return Clusters(ukeys, sums, counts, f)
    q, lo, hi = cluster_quadrics(np.ascontiguousarray(vertices, dtype=np.float64),
                                  np.ascontiguousarray(faces, dtype=np.int64), boundary, inv, ukeys.shape[0])
    return Clusters(ukeys, sums, counts, f, q, lo, hi)


def merge_clusters(parts: list[Clusters]) -> Clusters:
    """Merge chunk clusters by key (exactly what one pass over the union would give)."""
    if len(parts) == 1:
        return parts[0]
    keys = np.concatenate([p.keys for p in parts])
    inv, ukeys = group_keys(keys)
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
    f = remap_faces(np.concatenate(faces), inv)  # removes duplicates across chunks
    if parts[0].quad is None:
        return Clusters(ukeys, sums, counts.astype(np.int64), f)
    qa = np.concatenate([p.quad for p in parts])
    q = np.empty((n_c, 9))
    for k in range(9):
        q[:, k] = np.bincount(inv, weights=qa[:, k], minlength=n_c)
    lo, hi = merge_boxes(inv, np.concatenate([p.lo for p in parts]), np.concatenate([p.hi for p in parts]), n_c)
    return Clusters(ukeys, sums, counts.astype(np.int64), f, q, lo, hi)


def clean_faces(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Remove degenerate (zero-area), duplicate and non-manifold faces.

    Duplicate: same vertex set (either orientation); the first is kept. Non-manifold: an undirected
    edge shared by more than two faces; the two largest faces on it are kept and the others dropped
    (one pass suffices: dropping faces only lowers edge multiplicities).
    """
    if faces.shape[0] == 0:
        return faces
    fn = face_normals(vertices, faces)  # duplicates are gone already (remap_faces)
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


def finalize(material: str, cl: Clusters, in_v: int, in_f: int, with_normals: bool = True) -> DecimatedMesh:
    verts = cl.sums / np.maximum(cl.counts, 1)[:, None]
    if cl.quad is not None:
        verts = quadric_positions(verts, cl.quad, cl.lo, cl.hi, _QUADRIC_REG)
    faces = clean_faces(verts, cl.faces)
    used = np.zeros(verts.shape[0], dtype=bool)
    used[faces.ravel()] = True
    remap = np.cumsum(used) - 1
    verts = verts[used]
    faces = remap[faces]
    normals = (area_weighted_vertex_normals(verts, faces) if with_normals and faces.shape[0]
               else np.zeros((0, 3), np.float32))
    return DecimatedMesh(material, verts, faces.astype(np.int64), normals, in_v, in_f)


def split_chunks(vertices, faces, normals, chunk_faces: int, quadric: bool = False) -> Iterator[tuple]:
    """Cut a big mesh into face chunks (keys are global, so the later merge is exact). With
    ``quadric`` each chunk also gets its faces' boundary-edge flags, found on the whole mesh so that
    a cut does not invent borders."""
    bnd = boundary_edges(np.ascontiguousarray(faces, dtype=np.int64)) if quadric else None
    if faces.shape[0] <= chunk_faces:
        yield vertices, faces, normals, None, bnd
        return
    if normals is None:  # normals need the whole mesh's faces around each vertex
        normals = area_weighted_vertex_normals(vertices, faces)
    counted = np.zeros(vertices.shape[0], dtype=np.bool_)
    for s in range(0, faces.shape[0], chunk_faces):
        f = faces[s : s + chunk_faces]
        # faces of real meshes are index-coherent: slicing the vertex range they use is O(1)
        # and exact (vertices in the slice that no face uses are ignored by cluster_chunk)
        a, b = int(f.min()), int(f.max()) + 1
        yield vertices[a:b], f - a, normals[a:b], counted[a:b], None if bnd is None else bnd[s : s + chunk_faces]


class RunningGroup:
    """Running clusters of one material during a pass."""

    def __init__(self) -> None:
        self.parts: list[Clusters] = []
        self.n_keys = 0
        self.merged_keys = 0  # keys of the last merge (parts[0] after it)
        self.in_v = 0
        self.in_f = 0

    def add(self, cl: Clusters, compact_at: int) -> None:
        self.parts.append(cl)
        self.n_keys += cl.keys.shape[0]
        # Merge once the parts added since the last merge hold as many keys as it did (and at least
        # compact_at): geometric, so every key is merged O(log) times. Merging whenever the total
        # passed compact_at re-merged the whole running result on every chunk once the result alone
        # was that big: a 7.5 M-face scene at 80 % took 8 min a pass instead of seconds.
        if len(self.parts) > 1 and self.n_keys - self.merged_keys > max(compact_at, self.merged_keys):
            merged = merge_clusters(self.parts)
            self.parts = [merged]
            self.n_keys = self.merged_keys = merged.keys.shape[0]


def run_pass(chunks: Iterable, grid, bins: int, chunk_faces: int,
              with_normals: bool = True, quadric: bool = False) -> dict[str, DecimatedMesh]:
    """One clustering pass. ``grid`` is a ``Grid`` or a callable ``(material, extent_m) -> Grid``:
    per-material and per-instance voxel sizes (keys never meet across groups, so every (material,
    voxel) group has its own grid; the groups of one material are concatenated at the end). A chunk
    is a ``MeshChunk``, optionally with a fifth item: the smallest bbox extent (m) of the instance
    it was cut from (sample pieces carry their instance's; otherwise the chunk's own is used)."""
    grid_for = grid if callable(grid) else (lambda _m, _e: grid)
    groups: dict[tuple[str, float], RunningGroup] = {}
    for ch in chunks:
        material, v, f, n = ch[:4]
        ext = float(ch[4]) if len(ch) > 4 else min_extent(v)
        gr = grid_for(material, ext)
        g = groups.setdefault((material, gr.voxel), RunningGroup())
        g.in_v += v.shape[0]
        g.in_f += f.shape[0]
        for cv, cf, cn, cc, cb in split_chunks(v, f, n, chunk_faces, quadric):
            # merge the running parts once they hold as many keys as a chunk: bounded list length
            g.add(cluster_chunk(cv, cf, cn, gr, bins, cc, cb), compact_at=2 * chunk_faces)
    per_mat: dict[str, list[DecimatedMesh]] = {}
    # one group at a time, each released once finalized: holding every group's running clusters
    # while the outputs accumulated was the peak of a paper-size conversion (render level: 4.57 -> 3.87 GB)
    for key in list(groups):
        g = groups.pop(key)
        merged = merge_clusters(g.parts)
        g.parts = []
        per_mat.setdefault(key[0], []).append(finalize(key[0], merged, g.in_v, g.in_f, with_normals))
        del merged, g
    return {m: concat(m, parts) for m, parts in per_mat.items()}


def min_extent(v: np.ndarray) -> float:
    """Smallest axis-aligned extent (m) of a vertex set: the thickness that sets the thin-part cap."""
    if not v.shape[0]:
        return 0.0
    lo, hi = bounds(np.ascontiguousarray(v, dtype=np.float64))
    return float(np.min(hi - lo))


def concat(material: str, parts: list[DecimatedMesh]) -> DecimatedMesh:
    if len(parts) == 1:
        return parts[0]
    offs = np.cumsum([0] + [p.n_vertices for p in parts[:-1]])
    return DecimatedMesh(material, np.concatenate([p.vertices for p in parts]),
                         np.concatenate([p.faces + o for p, o in zip(parts, offs)]),
                         np.concatenate([p.normals for p in parts]),
                         sum(p.input_vertices for p in parts), sum(p.input_faces for p in parts))


def count_faces(meshes: dict[str, DecimatedMesh]) -> int:
    return sum(m.n_faces for m in meshes.values())


def cluster_at_voxel(chunks: Iterable[MeshChunk], voxel_m: float, *, bbox: np.ndarray, normal_bins_per_axis: int = 6,
                     chunk_faces: int = 1_000_000, positions: str = "quadric") -> dict[str, DecimatedMesh]:
    """One clustering pass at a fixed voxel size (m); returns one mesh per material.
    ``positions``: cluster representatives, see :func:`decimate`."""
    grid = Grid.make(np.asarray(bbox, float), max(voxel_m, min_voxel(bbox, normal_bins_per_axis)),
                      6 * normal_bins_per_axis**2 + 1)
    return run_pass(chunks, grid, normal_bins_per_axis, chunk_faces, quadric=check_positions(positions))


POSITIONS = ("quadric", "mean")


def check_positions(positions: str) -> bool:
    if positions not in POSITIONS:
        raise LucidInputError("scene.cluster_positions", f"must be one of {', '.join(POSITIONS)}, got {positions!r}")
    return positions == "quadric"
