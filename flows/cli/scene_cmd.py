"""``lucid scene generate|edit|tag|info``: procedural USD warehouses, Phase III edits, material
tagging (paper Sec. V) and stage statistics."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, ForceOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, print_json
from flows.cli.usd_opts import AllowMissingOpt, NoPayloadsOpt, ingest_sets, warn_missing

app = typer.Typer(help="scene commands: generate, edit, tag, info.", no_args_is_help=True)


def _progress():
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                    console=console, transient=True)


@app.command()
@handle_errors
def generate(
    out: Annotated[Path, typer.Option("--out", "-o", help="output folder")],
    size: Annotated[Optional[str], typer.Option("--size", help="small | medium | paper (default scene.size; "
                                                "the profile says which it has)")] = None,
    profile: Annotated[Optional[str], typer.Option("--profile", help="generator profile: standard | highbay "
                                                   "(default scene.profile)")] = None,
    seed: Annotated[Optional[int], typer.Option("--seed", help="random seed (default scene.seed)")] = None,
    layout: Annotated[Optional[str], typer.Option("--layout", help="'rows', inline JSON or a JSON file of Layout overrides")] = None,
    detail: Annotated[Optional[str], typer.Option("--detail", help="base | render (render tessellation on the same "
                                                  "solids), or a base level of detail 0-2 (default scene.detail)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    json_out: JsonOpt = False,
    force: ForceOpt = False,
):
    """Write DIR/warehouse.usda, its asset library (one file per asset) and DIR/ground_truth.json."""
    from lucid_core.stages import generate_scene

    cfg = load_cli_config(config, set_)
    with _progress() as prog:
        task = prog.add_task("writing warehouse assets", total=None)
        gt = generate_scene(cfg, out, size=size, seed=seed, profile=profile, layout=layout, detail=detail,
                            progress=lambda d, t: prog.update(task, completed=d, total=t), force=force)
    size, seed, prof_name = gt["size"], gt["seed"], gt["profile"]
    summary = {"stage": gt["stage"], "ground_truth": str(Path(out) / "ground_truth.json"),
               "profile": prof_name, "size": size, "seed": seed, "assets": len(gt["assets"]),
               "placements": gt["placements"]}
    if gt.get("access_points"):
        summary["access_points"] = [a["xyz"] for a in gt["access_points"]]
    if json_out:
        print_json(summary)
    else:
        console.print(f"wrote {summary['stage']} ({prof_name}): {summary['assets']} asset files, "
                      f"{summary['placements']} placements")
        if gt.get("access_points"):
            console.print(f"  {len(gt['access_points'])} access points in the stage metadata (used by `lucid twin build`)")


@app.command()
@handle_errors
def edit(
    src: Annotated[Path, typer.Argument(help="scene folder or its warehouse.usda")],
    out: Annotated[Path, typer.Option("--out", "-o", help="output scene folder (DST)")],
    remove_boxes: Annotated[Optional[str], typer.Option("--remove-boxes", help="REGION xmin,ymin,xmax,ymax (m)")] = None,
    move_rack: Annotated[Optional[tuple[int, float, float]], typer.Option("--move-rack", help="ROW DX DY (m)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    json_out: JsonOpt = False,
    force: ForceOpt = False,
):
    """Phase III scene change: remove the boxes in a region, or move a rack row."""
    from lucid_core.errors import LucidInputError
    from lucid_core.scene.generator import edits

    load_cli_config(config, set_)
    if (remove_boxes is None) == (move_rack is None):
        raise LucidInputError("edit", "give exactly one of --remove-boxes REGION or --move-rack ROW DX DY")
    if remove_boxes is not None:
        res = edits.remove_boxes(src, edits.parse_region(remove_boxes), out, force=force)
        res.pop("prims")
    else:
        row, dx, dy = move_rack
        res = edits.move_rack_row(src, row, dx, dy, out, force=force)
    if json_out:
        print_json(res)
    else:
        console.print(f"wrote {res['stage']}: {res}")


@app.command()
@handle_errors
def tag(
    src: Annotated[Path, typer.Argument(help="USD stage (or a scene folder)")],
    backend: Annotated[Optional[str], typer.Option("--backend", help="embedded | vlm (default scene.tagger)")] = None,
    out: Annotated[Optional[Path], typer.Option("--out", help="tags JSON (default: <stage>.tags.json beside it)")] = None,
    cache: Annotated[Optional[Path], typer.Option("--cache", help="tag cache folder (default scene.tag_cache_dir, empty: <pipeline.data_dir>/cache/tags)")] = None,
    thumbnails: Annotated[Optional[Path], typer.Option("--thumbnails", help="also write the thumbnails here")] = None,
    overrides: Annotated[Optional[Path], typer.Option("--overrides", help="TOML: asset path or glob -> ITU material; "
                                                      "wins over every backend (scene.tag_overrides)")] = None,
    no_payloads: NoPayloadsOpt = False,
    allow_missing: AllowMissingOpt = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    json_out: JsonOpt = False,
):
    """Tag every asset with an ITU material and propagate it to all prims that reference it.
    Tags below scene.tag_review_below are marked needs_review; --overrides settles them."""
    import json

    from lucid_core.scene.tagging import make_tagger, tag_cache_dir, tag_options, tag_scene, write_tag_layer
    from lucid_core.scene.usd_io import ingest_options, ingest_stage

    cfg = load_cli_config(config, ingest_sets(set_, no_payloads, allow_missing, overrides))
    tagger = make_tagger(cfg, backend)
    topts = tag_options(cfg)
    scene = ingest_stage(src, **ingest_options(cfg))
    warn_missing(scene)
    stats: dict = {}
    with _progress() as prog:
        task = prog.add_task("rendering thumbnails", total=len(scene.assets))
        tags = tag_scene(scene, tagger, cache if cache is not None else tag_cache_dir(cfg),
                         stats=stats, thumbnails_dir=thumbnails,
                         progress=lambda d, t: prog.update(task, completed=d, total=t), **topts)
    stage = scene.path
    out = out or stage.with_name(stage.stem + ".tags.json")
    payload = {"stage": str(stage), "frequency_hz": cfg.radio.frequency_hz, "summary": stats,
               "overrides": cfg.scene.tag_overrides, "missing_assets": scene.missing,
               "assets": [t.to_dict() for t in tags.values()]}
    out.write_text(json.dumps(payload, indent=1))
    n_layer = write_tag_layer(scene, tags, out.with_suffix(".usda"))
    if json_out:
        print_json({"assets": [{"asset": t.asset, "material": t.material, "confidence": round(t.confidence, 4),
                                "backend": t.backend, "prims": t.prims, "needs_review": t.needs_review,
                                "source": t.source} for t in tags.values()],
                    "summary": stats, "missing_assets": scene.missing})
        return
    from rich.markup import escape  # usdz asset keys look like markup: pkg.usdz[lib/box.usda]
    from rich.table import Table

    tab = Table(title=f"{len(tags)} assets, {stats['prims_covered']} prims covered, {stats['cache_hits']} cached, "
                      f"{stats['needs_review']} need review")
    for c in ("asset", "material", "confidence", "backend", "prims", "review"):
        tab.add_column(c)
    for t in tags.values():
        name = t.asset if len(t.asset) < 70 else "..." + t.asset[-67:]
        tab.add_row(escape(name), t.material, f"{t.confidence:.2f}{' (low)' if t.low_confidence else ''}", t.backend, str(t.prims),
                    "needs_review" if t.needs_review else "")
    console.print(tab)
    if stats["needs_review"]:
        console.print(f"{stats['needs_review']} tags below scene.tag_review_below={cfg.scene.tag_review_below} need "
                      "review: settle them with --overrides FILE.toml (asset path or glob = \"ITU material\")")
    console.print(f"tags: {out}; USD overlay with lucid:radioMaterial on {n_layer} prims: {out.with_suffix('.usda')}")


@app.command()
@handle_errors
def info(
    src: Annotated[Path, typer.Argument(help="USD stage (usda/usdc/usdz) or a scene folder")],
    no_payloads: NoPayloadsOpt = False,
    allow_missing: AllowMissingOpt = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    json_out: JsonOpt = False,
):
    """Counts (prims, meshes, implicit gprims by type, point instances, vertices, faces, assets)
    and the bbox in metres, Z up."""
    from lucid_core.scene.usd_io import ingest_options, ingest_stage

    cfg = load_cli_config(config, ingest_sets(set_, no_payloads, allow_missing))
    scene = ingest_stage(src, **ingest_options(cfg))
    warn_missing(scene)
    d = scene.info()
    if json_out:
        d["missing_assets"] = scene.missing
        print_json(d)
        return
    for k, v in d.items():
        console.print(f"{k:>15}: {v}")
    console.print(f"units: metersPerUnit={scene.meters_per_unit} upAxis={scene.up_axis}; "
                  f"{len(scene.skipped)} prims skipped, {len(scene.issues)} issues")
    from rich.markup import escape

    for s in scene.skipped[:10]:
        console.print(escape(f"  skipped {s.prim_path}: {s.reason}"))


@app.command("list")
@handle_errors
def list_cmd(config: ConfigOpt = None, set_: SetOpt = None, json_out: JsonOpt = False) -> None:
    """Every converted scene in the lake, newest first: name, id, date, faces, source file and size."""
    from flows.cli.listing import Column, count, date, megabytes, print_listing
    from lucid_core.lake import Lake
    from lucid_core.lake.names import list_scenes, short

    cfg = load_cli_config(config, set_)
    print_listing(f"scenes in {cfg.pipeline.lake_root} (their twins: `lucid twin list`)", [
        Column("name", lambda r: r.get("name") or "-"), Column("scene id", lambda r: short(r["scene_id"])),
        Column("created (UTC)", lambda r: date(r.get("created_at"))),
        Column("faces", lambda r: count(r.get("n_faces")), True),
        Column("assets", lambda r: count(r.get("n_assets")), True),
        Column("source MB", lambda r: megabytes(r.get("source_bytes")), True),
        Column("source", lambda r: r.get("source_uri") or "-"),
    ], list_scenes(Lake.from_config(cfg)), json_out)
