"""One conversion stage, USD stage -> wireless-ready twin folder (paper Sec. V, SimBridge):
ingest -> material tags -> material-preserving decimation -> Mitsuba XML + binary PLY + report.json.

The only implementation of the conversion steps: the ``convert-usd`` task and ``lucid scene
convert`` both call ``convert_stage``, so they cannot drift apart.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

#: ``progress(stage, done, total)``: stage is "ingest", "tag", "decimate: <step>" or "export";
#: done/total are prim counts (ingest), asset counts (tag) or None.
Progress = Callable[[str, Optional[int], Optional[int]], None]


@dataclass
class ConvertResult:
    """What ``convert_stage`` produced: the ingested scene, its tags, the decimation, the export
    and the report written to ``out_dir/report.json``."""

    scene: Any       # IngestedScene
    tags: dict       # asset key -> MaterialTag
    decimation: Any  # DecimationResult
    export: Any      # ExportedTwin
    report: dict
    out_dir: Path

    @property
    def twin_id(self) -> str:
        return self.export.twin_id


def usd_bytes(scene: Any) -> int:
    """Bytes of the stage file plus every distinct asset file it references."""
    files = {Path(scene.path).resolve()}
    files |= {Path(a.file).resolve() for a in scene.assets.values() if a.file is not None}
    return sum(f.stat().st_size for f in files if f.is_file())


def ingest_report(scene: Any, cfg: Any) -> dict:
    """The ``ingest`` section of report.json: what was read and how (composition choices, the
    categories of geometry, missing referenced files, subdivision surfaces read as their cage)."""
    c = scene.counts
    return {
        "payloads_loaded": bool(scene.payloads_loaded), "time_code": scene.time_code,
        "purposes": list(cfg.scene.purposes), "meshes": int(c.meshes), "implicit_gprims": dict(c.gprims),
        "point_instances": int(c.point_instances), "instancers": int(c.instancers),
        "missing_assets": list(scene.missing),
        "subdivision": {"meshes": int(scene.subdivision_meshes),
                        "treated_as": "control cage (the authored polygons, not refined)"},
        "skipped_prims": len(scene.skipped),
    }


def convert_stage(src: Path | str, out_dir: Path | str, cfg: Any, *, tag_cache_dir: Optional[Path | str],
                  progress: Optional[Progress] = None, force: bool = False) -> ConvertResult:
    """Convert the USD stage ``src`` into ``out_dir`` (scene.xml, meshes/<material>.ply, report.json).

    Ingests with ``usd_io.ingest_options(cfg)`` (payloads, missing references, time code,
    purposes, gprim resolution), tags with ``cfg.scene.tagger`` (cache in ``tag_cache_dir``; None
    disables it; ``cfg.scene.tag_overrides`` win), flags tags below ``cfg.scene.low_confidence``
    and marks those below ``cfg.scene.tag_review_below`` needs_review, decimates to the face ratio ``cfg.scene.retain`` with
    ``cfg.scene.normal_bins`` normal bins per axis, and exports materials valid at
    ``cfg.radio.frequency_hz`` (Hz). Counts before/after are vertices, faces and bytes (USD
    files before, XML + PLY after). Access points the stage declares (``usd_io.ACCESS_POINTS_KEY``)
    go to ``report["access_points"]`` (metres, Z up). Raises ``LucidInputError`` for a missing or unusable stage.

    The folder is written atomically (``lucid_core.io_atomic.atomic_dir``): an interrupted run
    leaves the old ``out_dir`` or none. An existing non-empty ``out_dir`` is refused before any
    work unless ``force``, which replaces it as a whole.
    """
    from lucid_core.io_atomic import atomic_dir, check_target
    from lucid_core.errors import LucidInputError
    from lucid_core.scene.decimate import decimate, world_mesh_source
    from lucid_core.scene.mitsuba_export import export_scene, write_report
    from lucid_core.scene.tagging import make_tagger, tag_options, tag_scene
    from lucid_core.scene.usd_io import ingest_options, ingest_stage, stage_access_points

    say: Progress = progress or (lambda stage, done=None, total=None: None)
    out_dir = check_target(out_dir, force, "--out")  # refuse before the expensive part
    if Path(out_dir).resolve() in Path(src).resolve().parents:
        # --force would replace the folder the stage (and its assets) live in
        raise LucidInputError("--out", f"{out_dir} holds the source stage {src}; choose another folder")
    t0 = time.perf_counter()
    say("ingest", 0, None)
    topts = tag_options(cfg)  # a bad overrides file fails before the (slow) ingestion
    scene = ingest_stage(src, progress=lambda n: say("ingest", n, None), **ingest_options(cfg))
    say("tag", 0, len(scene.assets))
    tstats: dict = {}
    tags = tag_scene(scene, make_tagger(cfg), cache_dir=None if tag_cache_dir is None else Path(tag_cache_dir),
                     progress=lambda d, t: say("tag", d, t), stats=tstats, **topts)
    say("decimate", None, None)
    dec = decimate(world_mesh_source(scene, tags), retain=cfg.scene.retain, normal_bins_per_axis=cfg.scene.normal_bins,
                   max_voxel_m=cfg.scene.max_voxel_m, positions=cfg.scene.cluster_positions,
                   lossless_error_m=cfg.scene.lossless_error_m if cfg.scene.lossless_prepass else None, progress=lambda s: say(f"decimate: {s}", None, None))
    say("export", None, None)
    with atomic_dir(out_dir, force=force, field="--out") as tmp:
        ex = export_scene(dec.meshes, tmp, frequency_hz=cfg.radio.frequency_hz).relocated(out_dir)
        before = {"vertices": int(scene.counts.vertices), "faces": int(scene.counts.faces), "bytes": usd_bytes(scene)}
        after = {"vertices": int(dec.output_vertices), "faces": int(dec.output_faces), "bytes": int(ex.bytes)}
        report = {
            "source": str(Path(src).resolve()), "before": before, "after": after,
            "decimation": dec.summary(), "export": ex.to_dict(), "twin_id": ex.twin_id,
            # the USD stage's bounding box (m): the radio map and nav graph cover it, whichever
            # path builds the twin (the decimated meshes' box in "export" can differ by a voxel)
            "scene_bbox": [[float(v) for v in scene.bbox[0]], [float(v) for v in scene.bbox[1]]],
            "ingest": ingest_report(scene, cfg),
            "tags": {k: t.to_dict() for k, t in sorted(tags.items())},
            "needs_review": sorted(k for k, t in tags.items() if t.needs_review),
            # Phase III edits: tags are keyed by asset content hash, so an edit re-tags only the
            # assets whose bytes changed (misses); the rest come from the cache (hits)
            "tag_cache": {"assets": tstats.get("assets", 0), "hits": tstats.get("cache_hits", 0),
                          "misses": tstats.get("tagged", 0)},
            "seconds": time.perf_counter() - t0,
        }
        aps = stage_access_points(scene)
        if aps is not None:  # the scene's own AP deployment: `lucid twin build` uses it by default
            report["access_points"] = aps
        write_report(tmp, report)
    return ConvertResult(scene, tags, dec, ex, report, out_dir)
