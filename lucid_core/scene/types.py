"""Types at the seam SimBridge I (ingestion, tagging) -> SimBridge II (decimation, export).

Units: metres, world frame, Z up — whatever the source stage's own ``metersPerUnit`` and up axis.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Iterator, Optional

import numpy as np


@dataclass
class WorldMesh:
    """One mesh prim (or instance proxy) in world space, triangulated.

    ``vertices``: float64 [V, 3], metres, Z up. ``faces``: int64 [F, 3] indices into ``vertices``.
    ``normals``: float32 [V, 3] unit vertex normals in world space, or None when the stage has none.
    ``asset``: the key of the ``SceneAsset`` this mesh belongs to (the asset file it comes from).
    """

    asset: str
    prim_path: str
    vertices: np.ndarray
    faces: np.ndarray
    normals: Optional[np.ndarray] = None

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])


@dataclass
class SceneAsset:
    """An asset file (reference/payload target) and every prim or instance that uses it.

    ``key``: the asset path as spelled in ``ground_truth.json`` (relative to the stage's folder when
    the file lies below it, else the resolved absolute path; for geometry authored directly in the
    stage, the prim path of the top-most prim that holds it).
    ``prim_paths``: every placement prim (reference site) that brings the asset in, one per instance.
    ``mesh_paths``: the mesh prims (world paths, instance proxies included) ingested for it.
    ``file``: resolved file on disk, or None for geometry authored in the stage itself.
    ``vertices``/``faces``: totals over all its world meshes (triangles).
    ``point_instances``: PointInstancer instances of the asset (they have no prim of their own,
    so they are counted here and not listed in ``prim_paths``).
    """

    key: str
    prim_paths: list[str] = field(default_factory=list)
    mesh_paths: list[str] = field(default_factory=list)
    file: Optional[Path] = None
    vertices: int = 0
    faces: int = 0
    point_instances: int = 0

    @property
    def prims(self) -> int:
        """Number of prims/instances this asset's material propagates to."""
        return len(self.prim_paths) + self.point_instances


@dataclass
class SceneCounts:
    """Counts of an ingested stage. ``prims``: every prim traversed (instance proxies and prototype
    prims visited once per instancer included); ``meshes``: Mesh placements ingested (a point
    instance of a prototype mesh counts once per instance); ``gprims``: implicit-gprim placements
    by type (``{"Cube": 3}``), their own category; ``point_instances``: PointInstancer instances
    expanded (visible and active); ``instancers``: PointInstancer prims; ``vertices``/``faces``:
    world totals after triangulation and tessellation."""

    prims: int = 0
    meshes: int = 0
    vertices: int = 0
    faces: int = 0
    gprims: dict[str, int] = field(default_factory=dict)
    point_instances: int = 0
    instancers: int = 0

    def to_dict(self) -> dict:
        return {"prims": self.prims, "meshes": self.meshes, "vertices": self.vertices, "faces": self.faces,
                "implicit_gprims": dict(self.gprims), "point_instances": self.point_instances,
                "instancers": self.instancers}


@dataclass
class SkippedPrim:
    """A prim the ingestion did not use, with the reason (never a silent drop)."""

    prim_path: str
    reason: str


@dataclass
class IngestedScene:
    """A USD stage after ingestion.

    ``bbox``: float64 [2, 3] = [[xmin, ymin, zmin], [xmax, ymax, zmax]] in metres, Z up.
    ``iter_world_meshes(assets=None)`` streams the meshes (optionally only those of the named asset
    keys) one at a time, so memory stays bounded by the largest mesh, not by the scene.
    """

    path: Path
    counts: SceneCounts
    bbox: np.ndarray
    assets: dict[str, SceneAsset]
    skipped: list[SkippedPrim] = field(default_factory=list)
    # partial repairs that kept the prim (degenerate faces removed, non-planar polygons fanned,
    # unit/up-axis fallbacks), same shape as ``skipped``
    issues: list[SkippedPrim] = field(default_factory=list)
    meters_per_unit: float = 1.0
    up_axis: str = "Z"
    # referenced/payloaded/sublayered files that could not be opened (only with allow_missing):
    # [{"prim": ..., "path": ..., "arc": "reference" | "payload" | "sublayer"}]
    missing: list[dict] = field(default_factory=list)
    payloads_loaded: bool = True
    time_code: object = "default"  # "default" or the float time code the stage was read at
    subdivision_meshes: int = 0  # Mesh placements with a subdivisionScheme other than none: read as their cage
    _mesh_source: Optional[Callable[[Optional[Iterable[str]]], Iterator[WorldMesh]]] = field(
        default=None, repr=False
    )
    _stage: object = field(default=None, repr=False)  # the open Usd.Stage behind _mesh_source

    def iter_world_meshes(self, assets: Optional[Iterable[str]] = None) -> Iterator[WorldMesh]:
        """Yield every ingested mesh in world space (metres, Z up), optionally only of ``assets``."""
        if self._mesh_source is None:
            raise RuntimeError("this IngestedScene has no mesh source (built without a stage)")
        return self._mesh_source(assets)

    def info(self) -> dict:
        """The JSON answer of ``lucid scene info``."""
        d = self.counts.to_dict()
        d["assets"] = len(self.assets)
        d["missing"] = len(self.missing)
        d["bbox"] = [[float(v) for v in self.bbox[0]], [float(v) for v in self.bbox[1]]]
        return d


@dataclass
class MaterialTag:
    """The radio material of one asset, propagated to every prim that references it.

    ``material``: an ITU id of sionna-rt valid at the configured frequency (e.g. ``"concrete"``,
    ``"metal"``). ``confidence`` in [0, 1]. ``backend``: ``"embedded"``, ``"vlm"``, or
    ``"vlm->embedded"`` when the VLM failed and the embedded answer was used. ``raw_answer``: the
    backend's text before canonicalisation. ``prims``: number of prims/instances covered.
    ``low_confidence``: confidence below ``scene.low_confidence``. ``top3``: [(id, score), ...].
    ``needs_review``: confidence below ``scene.tag_review_below`` and not overridden: a person
    should look (``lucid scene tag --overrides``). ``source``: where an override came from
    (``FILE:PATTERN``), empty for a tagger's answer.
    """

    asset: str
    material: str
    confidence: float
    backend: str
    raw_answer: str = ""
    prims: int = 0
    low_confidence: bool = False
    top3: list[tuple[str, float]] = field(default_factory=list)
    needs_review: bool = False
    source: str = ""

    def to_dict(self) -> dict:
        return {
            "asset": self.asset,
            "material": self.material,
            "confidence": float(self.confidence),
            "backend": self.backend,
            "prims": int(self.prims),
            "low_confidence": bool(self.low_confidence),
            "raw_answer": self.raw_answer,
            "top3": [[m, float(s)] for m, s in self.top3],
            "needs_review": bool(self.needs_review),
            "source": self.source,
        }

    @classmethod
    def from_dict(cls, d: dict) -> "MaterialTag":
        return cls(
            asset=d["asset"],
            material=d["material"],
            confidence=float(d["confidence"]),
            backend=d["backend"],
            raw_answer=d.get("raw_answer", ""),
            prims=int(d.get("prims", 0)),
            low_confidence=bool(d.get("low_confidence", False)),
            top3=[(m, float(s)) for m, s in d.get("top3", [])],
            needs_review=bool(d.get("needs_review", False)),
            source=str(d.get("source", "")),
        )
