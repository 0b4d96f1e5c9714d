"""Material-preserving mesh simplification (paper Sec. V, "Material-Preserving Geometry Simplification").

SimBridge applies each instance's world transform (done by ingestion: ``WorldMesh`` is already in
world metres), aggregates the geometry by ITU material, triangulates it and merges the vertices that
share a *spatial voxel* and a *quantised normal bin* — using the original vertex normals. After the
merge, degenerate, duplicate and non-manifold faces are removed and the vertex normals are recomputed
from area-weighted face normals, so the large faces dominate the normal that sets ray incidence.

Implementation (numba kernels and vectorised numpy, bounded memory):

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

Modules: ``kernels`` (the numba loops), ``clusters`` (key grid, chunk clusters, their merge, one
clustering pass), ``voxel_search`` (the scan of the source, the voxel search, ``decimate``), ``mesh``
(input chunks, results, the scene adapter). The public names are re-exported here.
"""


from lucid_core.scene.decimate.mesh import (
    ChunkSource,
    DecimatedMesh,
    DecimationResult,
    MeshChunk,
    area_weighted_vertex_normals,
    face_normals,
    world_mesh_source,
)
from lucid_core.scene.decimate.clusters import POSITIONS, cluster_at_voxel, min_voxel
from lucid_core.scene.decimate.voxel_search import decimate

__all__ = [
    "POSITIONS",
    "ChunkSource",
    "DecimatedMesh",
    "DecimationResult",
    "MeshChunk",
    "area_weighted_vertex_normals",
    "cluster_at_voxel",
    "decimate",
    "face_normals",
    "min_voxel",
    "world_mesh_source",
]
