"""Mitsuba XML + binary PLY export of a decimated scene, loadable by ``sionna.rt.load_scene``.

One binary little-endian PLY per ITU material (float32 x, y, z, nx, ny, nz; uchar-int triangle
lists) under ``meshes/``, and ``scene.xml`` with one sionna-rt ``itu-radio-material`` BSDF per
material. In Mitsuba/Sionna scene XML, shape ids and BSDF ids share one namespace, and Sionna names
a scene object after its shape id without the ``mesh-`` prefix, so BSDFs are ``itu_<material>`` and
shapes ``mesh-<material>``. Thicknesses are per material (metres); the slab model uses them for
transmission through thin walls, racks and pallets.

The twin hash (``twin_id``) is a content hash of ``scene.xml`` and of the files it references
(names and bytes): every downstream key (radio maps, nav graph) is derived from it, so a stray
file in the folder cannot change a twin's id. ``export_scene`` writes into the folder it is given;
``convert_stage`` gives it the temporary sibling of ``lucid_core.io_atomic.atomic_dir``.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Mapping

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.lake.hashing import content_hash, file_hash
from lucid_core.scene.material_specs import LiveTable
from lucid_core.scene.material_specs import thickness_m as material_thickness_m

# Slab thickness per ITU material, metres: ``MaterialSpec.thickness_m`` of the material registry
# (this name stays importable and always shows its current state).
MATERIAL_THICKNESS_M = LiveTable(material_thickness_m)
DEFAULT_THICKNESS_M = 0.1

@dataclass
class ExportedTwin:
    """What ``export_scene`` wrote: paths, per-material counts, total bytes and the twin hash."""

    xml_path: Path
    ply_paths: dict[str, Path]
    counts: dict[str, dict[str, int]]
    bytes: int
    twin_id: str
    bbox: list[list[float]] | None = None  # [[xmin, ymin, zmin], [xmax, ymax, zmax]] m

    def relocated(self, out_dir: Path) -> "ExportedTwin":
        """The same export with its paths under ``out_dir`` (where the atomic rename put it)."""
        out_dir = Path(out_dir)
        return replace(self, xml_path=out_dir / self.xml_path.name,
                       ply_paths={k: out_dir / "meshes" / v.name for k, v in self.ply_paths.items()})

    def to_dict(self) -> dict:
        return {
            "bbox": self.bbox,
            "xml": str(self.xml_path),
            "meshes": {k: str(v) for k, v in self.ply_paths.items()},
            "counts": self.counts,
            "bytes": self.bytes,
            "twin_id": self.twin_id,
        }


def check_material(material: str, frequency_hz: float, index: int | None = None) -> None:
    """Raise ``LucidInputError`` unless ``material`` is an ITU id sionna-rt defines at ``frequency_hz``."""
    from lucid_core.scene.materials import all_itu_materials, itu_catalogue

    if material not in all_itu_materials():
        raise LucidInputError("material", f"'{material}' is not an ITU material id of sionna-rt "
                              f"(known: {', '.join(sorted(all_itu_materials()))})", index=index)
    valid = itu_catalogue(frequency_hz, taggable_only=False)
    if material not in valid:
        raise LucidInputError("material", f"ITU material '{material}' is undefined at {frequency_hz / 1e9:g} GHz; "
                              f"re-tag the asset with one of: {', '.join(sorted(valid))}", index=index)


def write_ply(path: Path, vertices: np.ndarray, faces: np.ndarray, normals: np.ndarray | None = None) -> int:
    """Write a binary little-endian PLY (float32 positions [+ normals], int32 triangles); returns bytes."""
    v = np.asarray(vertices, dtype="<f4")
    cols = [v]
    props = "property float x\nproperty float y\nproperty float z\n"
    if normals is not None:
        cols.append(np.asarray(normals, dtype="<f4"))
        props += "property float nx\nproperty float ny\nproperty float nz\n"
    vert = np.ascontiguousarray(np.concatenate(cols, axis=1))
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {v.shape[0]}\n{props}"
              f"element face {faces.shape[0]}\nproperty list uchar int vertex_indices\nend_header\n").encode()
    fr = np.zeros(faces.shape[0], dtype=[("n", "u1"), ("i", "<i4", (3,))])
    fr["n"] = 3
    fr["i"] = faces
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as fh:
        fh.write(header)
        fh.write(vert.tobytes())
        fh.write(fr.tobytes())
    return path.stat().st_size


def read_ply(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a PLY written by ``write_ply``: (vertices float32 [V,3], faces int32 [F,3])."""
    data = Path(path).read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    n_v = n_f = 0
    n_props = 0
    for line in header:
        if line.startswith("element vertex"):
            n_v = int(line.split()[-1])
        elif line.startswith("element face"):
            n_f = int(line.split()[-1])
        elif line.startswith("property float"):
            n_props += 1
    vert = np.frombuffer(data, dtype="<f4", count=n_v * n_props, offset=end).reshape(n_v, n_props)
    fr = np.frombuffer(data, dtype=[("n", "u1"), ("i", "<i4", (3,))], count=n_f, offset=end + vert.nbytes)
    return vert[:, :3].copy(), fr["i"].copy()


def export_scene(meshes: Mapping[str, "object"], out_dir: Path, *, frequency_hz: float = 5.8e9,
                 thickness_m: Mapping[str, float] | None = None) -> ExportedTwin:
    """Write ``out_dir/scene.xml`` and ``out_dir/meshes/<material>.ply`` for ``meshes``
    (material -> object with ``vertices``, ``faces``, ``normals``; e.g. ``DecimatedMesh``).

    Raises ``LucidInputError`` for an empty material group or a material sionna-rt does not define
    at ``frequency_hz`` (Hz).
    """
    out_dir = Path(out_dir)
    if not meshes:
        raise LucidInputError("meshes", "nothing to export: no material group has faces")
    thick = dict(material_thickness_m())
    thick.update(thickness_m or {})
    plys: dict[str, Path] = {}
    counts: dict[str, dict[str, int]] = {}
    total = 0
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    bsdfs, shapes = [], []
    for i, material in enumerate(sorted(meshes)):
        m = meshes[material]
        check_material(material, frequency_hz, index=i)
        if m.faces.shape[0] == 0:
            raise LucidInputError("meshes", f"material group '{material}' is empty", index=i)
        rel = f"meshes/{material}.ply"
        normals = m.normals if getattr(m, "normals", None) is not None and len(m.normals) == len(m.vertices) else None
        total += write_ply(out_dir / rel, m.vertices, m.faces, normals)
        plys[material] = out_dir / rel
        counts[material] = {"vertices": int(m.vertices.shape[0]), "faces": int(m.faces.shape[0])}
        lo = np.minimum(lo, m.vertices.min(axis=0))
        hi = np.maximum(hi, m.vertices.max(axis=0))
        d = float(thick.get(material, DEFAULT_THICKNESS_M))
        bsdfs.append(f'  <bsdf type="itu-radio-material" id="itu_{material}">\n'
                     f'    <string name="type" value="{material}"/>\n'
                     f'    <float name="thickness" value="{d:g}"/>\n  </bsdf>')
        # face_normals: flat shading for ray-surface interactions (the PLY normals are kept for
        # consumers that want the area-weighted vertex normals)
        shapes.append(f'  <shape type="ply" id="mesh-{material}">\n'
                      f'    <string name="filename" value="{rel}"/>\n'
                      f'    <boolean name="face_normals" value="true"/>\n'
                      f'    <ref id="itu_{material}" name="bsdf"/>\n  </shape>')
    xml = '<scene version="2.1.0">\n' + "\n".join(bsdfs) + "\n" + "\n".join(shapes) + "\n</scene>\n"
    xml_path = out_dir / "scene.xml"
    xml_path.write_text(xml)
    total += xml_path.stat().st_size
    twin_id = twin_hash(out_dir)
    return ExportedTwin(xml_path, plys, counts, total, twin_id, [lo.tolist(), hi.tolist()])


def twin_bbox(twin_dir: Path) -> np.ndarray:
    """[2, 3] bounding box (m) of a twin: the USD stage's box recorded in ``report.json``
    (``scene_bbox``), else the exported meshes' box there, else the box of the PLYs."""
    twin_dir = Path(twin_dir)
    rep = twin_dir / "report.json"
    if rep.exists():
        try:
            report = json.loads(rep.read_text())
            bb = report.get("scene_bbox") or report.get("export", {}).get("bbox")
            if bb:
                return np.asarray(bb, dtype=np.float64)
        except (json.JSONDecodeError, AttributeError):
            pass
    plys = sorted((twin_dir / "meshes").glob("*.ply"))
    if not plys:
        raise LucidInputError("twin", f"{twin_dir} has no meshes/*.ply; run `lucid scene convert` first")
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for p in plys:
        v, _ = read_ply(p)
        lo, hi = np.minimum(lo, v.min(axis=0)), np.maximum(hi, v.max(axis=0))
    return np.stack([lo, hi]).astype(np.float64)


def referenced_files(twin_dir: Path) -> list[str]:
    """Relative paths of the files ``scene.xml`` references (``<string name="filename">``),
    sorted. Raises ``LucidInputError`` for an unreadable XML, a reference that leaves the folder
    or a referenced file that is missing."""
    twin_dir = Path(twin_dir)
    xml = twin_dir / "scene.xml"
    if not xml.exists():
        raise LucidInputError("twin", f"{twin_dir} has no scene.xml; run `lucid scene convert` first")
    try:
        root = ET.parse(xml).getroot()
    except ET.ParseError as e:
        raise LucidInputError("twin", f"{xml}: not valid XML ({e})") from None
    rels = set()
    base = twin_dir.resolve()
    for el in root.iter("string"):
        if el.get("name") != "filename":
            continue
        rel = el.get("value") or ""
        p = (twin_dir / rel).resolve()
        if not rel or base not in p.parents:
            raise LucidInputError("twin", f"{xml}: reference {rel!r} leaves the twin folder")
        if not p.is_file():
            raise LucidInputError("twin", f"{xml} references {rel}, which is missing")
        rels.add(rel)
    return sorted(rels)


def twin_hash(twin_dir: Path) -> str:
    """Content hash of a twin: ``scene.xml`` and every file it references (names and bytes).

    Files in the folder that ``scene.xml`` does not reference (an old conversion's PLYs, build
    products, notes) do not enter the hash. For a folder written by ``export_scene`` the hash is
    the one the earlier all-``meshes/*.ply`` rule gave (same names, same bytes)."""
    twin_dir = Path(twin_dir)
    refs = referenced_files(twin_dir)
    parts = {"scene.xml": file_hash(twin_dir / "scene.xml")}
    for rel in refs:
        parts[rel] = file_hash(twin_dir / rel)
    return content_hash(parts)


def write_report(out_dir: Path, report: dict) -> Path:
    """Write ``out_dir/report.json`` (counts before/after, bytes, twin id)."""
    p = Path(out_dir) / "report.json"
    p.write_text(json.dumps(report, indent=2, default=float))
    return p
