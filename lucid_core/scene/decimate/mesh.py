"""What the decimator reads and returns: mesh chunks, the simplified meshes and the result record,
the input checks, and the adapter from an ingested scene."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Iterable, Iterator, Optional

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.decimate.kernels import vertex_normals

# One chunk of input: (material id, vertices float64 [V,3] m, faces int64 [F,3], normals [V,3] | None)
MeshChunk = tuple[str, np.ndarray, np.ndarray, Optional[np.ndarray]]
ChunkSource = Callable[[], Iterable[MeshChunk]]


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
    prepass: Optional[dict] = None  # what the lossless pre-pass removed (lossless.PrepassStats.summary); None = off
    rescued: dict[str, float] = field(default_factory=dict)  # material -> voxel (m) it was re-clustered at (none lost)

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
            "lossless_prepass": self.prepass,
            "rescued_materials": self.rescued,
            "materials": {
                k: {"vertices": m.n_vertices, "faces": m.n_faces, "input_faces": m.input_faces}
                for k, m in sorted(self.meshes.items())
            },
        }


def face_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unnormalised face normals (cross products): length = 2 * triangle area (m^2), float64 [F,3]."""
    v0 = vertices[faces[:, 0]]
    return np.cross(vertices[faces[:, 1]] - v0, vertices[faces[:, 2]] - v0)


def area_weighted_vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit vertex normals from area-weighted face normals, float32 [V,3] (the large faces dominate
    the normal that sets ray incidence). A vertex whose weighted sum vanishes (it touches only faces
    that cancel) gets the normal of its largest incident face, so every returned normal has unit
    length."""
    return vertex_normals(np.ascontiguousarray(vertices, dtype=np.float64), np.ascontiguousarray(faces, dtype=np.int64))


def validate_chunk(i: int, ch: MeshChunk) -> MeshChunk:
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


def face_piece(v, f, n, start: int, piece: int) -> tuple:
    """One face piece of a mesh with its own (copied, sliced) vertex arrays."""
    ff = f[start : start + piece]
    a, b = int(ff.min()), int(ff.max()) + 1
    return (np.array(v[a:b]), ff - a, None if n is None else np.array(n[a:b]))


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
