"""``lucid scene convert``: ingestion + tagging + decimation + Mitsuba export (digital-twin issue)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, ForceOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json
from flows.cli.usd_opts import AllowMissingOpt, NoPayloadsOpt, ingest_sets, warn_missing
from lucid_core.scene.convert import usd_bytes  # noqa: F401  (re-exported: benchmarks/fidelity.py imports it here)


def register(scene_app: typer.Typer) -> None:
    """Add ``convert`` to the ``lucid scene`` group."""

    @scene_app.command("convert")
    @handle_errors
    def convert(
        src: Annotated[Path, typer.Argument(help="USD stage (.usd/.usda/.usdc/.usdz)")],
        out_dir: Annotated[Path, typer.Option("--out", "-o", help="twin folder: scene.xml, meshes/*.ply, report.json")],
        retain: Annotated[Optional[float], typer.Option("--retain", help="face ratio to keep, (0, 1] (scene.retain)")] = None,
        no_payloads: NoPayloadsOpt = False,
        allow_missing: AllowMissingOpt = False,
        config: ConfigOpt = None,
        set_: SetOpt = None,
        as_json: JsonOpt = False,
        force: ForceOpt = False,
        name: Annotated[Optional[str], typer.Option("--name", help="human name of the scene and its twin "
                                                    "(default: the USD file's stem)")] = None,
    ) -> None:
        """USD -> material tags -> material-preserving decimation -> Mitsuba XML + binary PLY; registers
        the scene, its assets and the twin in the lake under a human name."""
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        from lucid_core.errors import LucidInputError
        from lucid_core.lake import Lake
        from lucid_core.lake.names import short
        from lucid_core.stages import convert_scene, register, scene_name

        sets = ingest_sets(set_, no_payloads, allow_missing)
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
        from lucid_core.io_atomic import check_target

        scene_name(src, name)  # a bad --name fails before the expensive part
        check_target(out_dir, force, "--out")
        with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      console=console, transient=True) as prog:
            task = prog.add_task("ingest", total=None)
            conv = convert_scene(cfg, src, out_dir, name=name, force=force,
                                 progress=lambda stage, done, total: prog.update(
                                     task, description=stage, completed=done or 0, total=total))
        # the same rows the convert_scene flow writes: `lucid twin build NAME` and the flows find it
        register(Lake.from_config(cfg), conv.rows)
        res = conv.result
        warn_missing(res.scene)
        report, dec, ex = res.report, res.decimation, res.export
        before, after = report["before"], report["after"]
        if as_json:
            print_json({"before": before, "after": after, "twin_id": ex.twin_id, "scene_id": conv.scene_id,
                        "name": conv.name, "out": str(out_dir),
                        "retained_ratio": dec.ratio, "voxel_limited": dec.voxel_limited})
            return
        out.print(f"[bold]{src.name}[/] -> {out_dir}/scene.xml  (twin [bold]{conv.name}[/], id {short(ex.twin_id)})")
        out.print(f"  before: {before['vertices']:>12,} vertices {before['faces']:>12,} faces "
                  f"{before['bytes'] / 1e6:>10.1f} MB (USD)")
        out.print(f"  after:  {after['vertices']:>12,} vertices {after['faces']:>12,} faces "
                  f"{after['bytes'] / 1e6:>10.1f} MB (XML+PLY)")
        out.print(f"  retained {dec.ratio:.3f} of the faces (target {cfg.scene.retain}), voxel {dec.voxel_m:.4g} m, "
                  f"{len(dec.meshes)} materials, {report['seconds']:.1f} s")
        if dec.prepass:
            out.print(f"  lossless pre-pass (scene.lossless_prepass): {dec.prepass['input_faces']:,} -> "
                      f"{dec.prepass['output_faces']:,} faces before the clustering")
        if dec.rescued:
            out.print(f"  [yellow]note:[/] material groups kept from vanishing at a finer voxel: "
                      + ", ".join(f"{m} ({v:.3g} m)" for m, v in sorted(dec.rescued.items())))
        if dec.voxel_limited:
            out.print(f"  [yellow]note:[/] retain {cfg.scene.retain} needs voxels above scene.max_voxel_m = "
                      f"{dec.max_voxel_m:g} m on this scene; kept that resolution instead "
                      f"(--set scene.max_voxel_m=none to force the ratio)")
