"""``lucid scene convert``: ingestion + tagging + decimation + Mitsuba export (digital-twin issue)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json


def usd_bytes(scene) -> int:
    """Bytes of the stage file plus every distinct asset file it references."""
    files = {Path(scene.path).resolve()}
    files |= {Path(a.file).resolve() for a in scene.assets.values() if a.file is not None}
    return sum(f.stat().st_size for f in files if f.is_file())


def register(scene_app: typer.Typer) -> None:
    """Add ``convert`` to the ``lucid scene`` group."""

    @scene_app.command("convert")
    @handle_errors
    def convert(
        src: Annotated[Path, typer.Argument(help="USD stage (.usd/.usda/.usdc)")],
        out_dir: Annotated[Path, typer.Option("--out", "-o", help="twin folder: scene.xml, meshes/*.ply, report.json")],
        retain: Annotated[Optional[float], typer.Option("--retain", help="face ratio to keep, (0, 1] (scene.retain)")] = None,
        config: ConfigOpt = None,
        set_: SetOpt = None,
        as_json: JsonOpt = False,
    ) -> None:
        """USD -> material tags -> material-preserving decimation -> Mitsuba XML + binary PLY."""
        import time

        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        from lucid_core.errors import LucidInputError
        from lucid_core.scene.decimate import decimate, world_mesh_source
        from lucid_core.scene.mitsuba_export import export_scene, write_report
        from lucid_core.scene.tagging import make_tagger, tag_scene
        from lucid_core.scene.usd_io import ingest_stage

        sets = list(set_ or [])
        if retain is not None:
            sets.append(f"scene.retain={retain}")
        try:
            cfg = load_cli_config(config, sets)
        except Exception as e:  # pydantic range check on scene.retain
            if retain is not None and not (0 < retain <= 1):
                raise LucidInputError("--retain", f"face ratio must be in (0, 1], got {retain}") from None
            raise e
        if not src.exists():
            raise LucidInputError("SRC", f"no such file: {src}")
        t0 = time.perf_counter()
        with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      console=console, transient=True) as prog:
            task = prog.add_task("ingest", total=None)
            scene = ingest_stage(src, progress=lambda n: prog.update(task, completed=n))
            prog.update(task, description="tag materials", total=len(scene.assets), completed=0)
            tags = tag_scene(scene, make_tagger(cfg), cache_dir=Path(cfg.pipeline.data_dir) / "cache" / "tags",
                             low_confidence=cfg.scene.low_confidence)
            prog.update(task, completed=len(scene.assets), description="decimate")
            dec = decimate(world_mesh_source(scene, tags), retain=cfg.scene.retain,
                           normal_bins_per_axis=cfg.scene.normal_bins,
                           progress=lambda s: prog.update(task, description=f"decimate: {s}"))
            prog.update(task, description="export Mitsuba XML + PLY")
            ex = export_scene(dec.meshes, out_dir, frequency_hz=cfg.radio.frequency_hz)
        before = {"vertices": int(scene.counts.vertices), "faces": int(scene.counts.faces), "bytes": usd_bytes(scene)}
        after = {"vertices": dec.output_vertices, "faces": dec.output_faces, "bytes": int(ex.bytes)}
        report = {
            "source": str(Path(src).resolve()), "before": before, "after": after,
            "decimation": dec.summary(), "export": ex.to_dict(), "twin_id": ex.twin_id,
            "tags": {k: t.to_dict() for k, t in sorted(tags.items())},
            "seconds": time.perf_counter() - t0,
        }
        write_report(out_dir, report)
        if as_json:
            print_json({"before": before, "after": after, "twin_id": ex.twin_id, "out": str(out_dir),
                        "retained_ratio": dec.ratio})
            return
        out.print(f"[bold]{src.name}[/] -> {out_dir}/scene.xml  (twin {ex.twin_id[:12]})")
        out.print(f"  before: {before['vertices']:>12,} vertices {before['faces']:>12,} faces "
                  f"{before['bytes'] / 1e6:>10.1f} MB (USD)")
        out.print(f"  after:  {after['vertices']:>12,} vertices {after['faces']:>12,} faces "
                  f"{after['bytes'] / 1e6:>10.1f} MB (XML+PLY)")
        out.print(f"  retained {dec.ratio:.3f} of the faces (target {cfg.scene.retain}), voxel {dec.voxel_m:.4g} m, "
                  f"{len(dec.meshes)} materials, {report['seconds']:.1f} s")
