"""``lucid twin ...``: radio maps and navigation graph of a converted scene (digital-twin issue)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json

app = typer.Typer(help="digital twin: radio maps (Sionna RT) and navigation graph of a converted scene.",
                  no_args_is_help=True)


@app.command("build")
@handle_errors
def build(
    twin: Annotated[str, typer.Argument(metavar="TWIN", help="twin folder written by `lucid scene convert`, or a twin "
                                        "name, id or unique id prefix (`lucid twin list`)")],
    bs: Annotated[Optional[str], typer.Option("--bs", help='BS positions "x,y,z;x,y,z" in metres (default: '
                                               "radio.bs_positions, else the scene's own APs, else 4 ceiling APs)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Ray-trace path-gain maps per BS, build the navigation graph, write figures as PNG, and register
    the radio maps in the lake (what `lucid intent --scene NAME=TWIN` and the flows read)."""
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from lucid_core.lake import Lake
    from lucid_core.lake.names import short
    from lucid_core.radio.bs_layout import parse_bs
    from lucid_core.stages import build_twin, register, twin_for

    cfg = load_cli_config(config, set_)
    lake = Lake.from_config(cfg)
    row = twin_for(lake, twin, field="TWIN")
    twin_dir = Path(row["twin_uri"])
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(), console=console,
                  transient=True) as prog:
        task = prog.add_task("twin", total=None)
        built = build_twin(cfg, lake, twin_dir, twin_id=row["twin_id"], scene_id=row.get("scene_id"),
                           bs=parse_bs(bs) if bs else None, progress=lambda d: prog.update(task, description=d))
    register(lake, built.rows)
    summary = {**built.summary, "name": row.get("name")}
    if as_json:
        print_json(summary)
        return
    out.print(f"[bold]twin {row.get('name') or short(row['twin_id'])}[/] (id {short(row['twin_id'])}): radio maps "
              f"{short(built.radio_map_id)} {tuple(summary['radio_map_shape'])}, "
              f"coverage {', '.join(f'{c:.0%}' for c in summary['coverage'])}")
    out.print(f"  {len(summary['bs_positions'])} BSs from {summary['bs_source']}")
    out.print(f"  nav graph: {summary['nav_nodes']} nodes, {summary['nav_edges']} edges; floor at z = {summary['floor_z']:.2f} m")
    out.print(f"  figures: {twin_dir / 'figures'}/")
    out.print(f"  use it: lucid intent \"...\" --scene wh={row.get('name') or short(row['twin_id'])}")


@app.command("list")
@handle_errors
def list_cmd(config: ConfigOpt = None, set_: SetOpt = None, as_json: JsonOpt = False) -> None:
    """Every twin in the lake, newest first: name, ids, date, faces, folder size, radio maps."""
    from flows.cli.listing import Column, count, date, megabytes, print_listing
    from lucid_core.lake import Lake
    from lucid_core.lake.names import list_twins, short

    cfg = load_cli_config(config, set_)
    print_listing(f"twins in {cfg.pipeline.lake_root} (any id column is accepted as TWIN)", [
        Column("name", lambda r: r.get("name") or "-"), Column("twin id", lambda r: short(r["twin_id"])),
        Column("created (UTC)", lambda r: date(r.get("created_at"))),
        Column("faces", lambda r: count(r.get("n_faces_out")), True),
        Column("size MB", lambda r: megabytes(r.get("twin_bytes")), True),
        Column("radio maps", lambda r: str(r["radio_maps"]), True),
        Column("latest radio map", lambda r: short(r.get("radio_map_id")) or "-"),
        Column("nav nodes", lambda r: count(r.get("n_nodes")), True),
    ], list_twins(Lake.from_config(cfg)), as_json)


def coverage_table(rows: list[tuple[str, dict]]):
    """A rich table, one column per (twin name, ``CoverageStats.summary()``), one row per statistic."""
    from rich.table import Table

    tab = Table(title="best-server gain and SIR over the nav-graph nodes")
    tab.add_column("statistic")
    for name, _ in rows:
        tab.add_column(name, justify="right")
    f = lambda v: "inf" if v is None else f"{v:.1f}"  # noqa: E731  (None = +inf: a single AP)
    lines = [("nav nodes", lambda s: str(s["nodes"])), ("APs", lambda s: str(len(s["best_server_share"])))]
    lines += [(f"gain p{q} (dB)", lambda s, q=q: f(s["gain_db"][f"p{q}"])) for q in (5, 25, 50, 75, 95)]
    lines += [("gain span max-min (dB)", lambda s: f"{s['gain_span_db']:.1f}"),
              ("gain p95-p5 (dB)", lambda s: f"{s['gain_p95_p5_db']:.1f}")]
    lines += [(f"SIR p{q} (dB)", lambda s, q=q: f(s["sir_db"][f"p{q}"])) for q in (5, 25, 50, 75, 95)]
    lines += [("deep shadow share", lambda s: f"{s['deep_shadow_share']:.1%}"),
              ("deep shadow threshold (dB)", lambda s: f"{s['deep_shadow_threshold_db']:.1f}"),
              ("noise-limited share", lambda s: "-" if s.get("noise_limited_share") is None
               else f"{s['noise_limited_share']:.1%}")]
    for label, fn in lines:
        tab.add_row(label, *(fn(s) for _, s in rows))
    return tab


@app.command("stats")
@handle_errors
def stats(
    twin: Annotated[str, typer.Argument(metavar="TWIN", help="twin folder after `lucid twin build` (radio_map.npz, "
                                        "nav_graph.npz), or a twin name, id or unique id prefix")],
    margin_db: Annotated[float, typer.Option("--margin-db", help="deep shadow: best-server gain this far below "
                                             "the median over the nodes, dB")] = 20.0,
    rate_mbps: Annotated[Optional[float], typer.Option("--rate-mbps", help="noise-limited share at this rate "
                                                       "(default problem.rate_mbps)")] = None,
    robots: Annotated[Optional[int], typer.Option("--robots", help="fleet size for the fair band share "
                                                  "robots / APs (default problem.robots)")] = None,
    png: Annotated[Optional[Path], typer.Option("--out", help="PNG (default the twin folder/figures/coverage.png)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Best-server gain, SIR and deep-shadow share per nav-graph node: a table and a PNG."""
    import json

    from lucid_core.errors import LucidInputError
    from lucid_core.radio.coverage import load_twin_maps, twin_coverage
    from lucid_core.radio.coverage_figure import plot_coverage

    cfg = load_cli_config(config, set_)
    twin_dir = Path(twin)
    if not twin_dir.is_dir():
        from lucid_core.lake import Lake
        from lucid_core.lake.names import resolve_twin

        if "/" in twin:
            raise LucidInputError("TWIN", f"no such folder: {twin_dir}")
        twin_dir = Path(resolve_twin(Lake.from_config(cfg), twin, field="TWIN")["twin_uri"])
    rate = cfg.problem.rate_mbps if rate_mbps is None else rate_mbps
    n_rob = cfg.problem.robots if robots is None else robots
    if not rate > 0:
        raise LucidInputError("--rate-mbps", f"must be > 0, got {rate}")
    if n_rob < 1:
        raise LucidInputError("--robots", f"must be >= 1, got {n_rob}")
    rm, graph = load_twin_maps(twin_dir)
    st = twin_coverage(rm, graph, floor_db=cfg.radio.gain_floor_db, shadow_margin_db=margin_db, rate_bps=rate * 1e6,
                       bandwidth_hz=cfg.rrm.bandwidth_hz, rho_max=cfg.rrm.rho_max, noise_psd=cfg.rrm.noise_psd,
                       share=max(1.0, n_rob / rm.n_bs))
    summary = st.summary()
    png = png or twin_dir / "figures" / "coverage.png"
    plot_coverage(st, graph, rm, png, title=f"{twin_dir.name}: {graph.n_nodes} nav nodes, {rm.n_bs} APs",
                  floor_db=cfg.radio.gain_floor_db)
    summary["figure"] = str(png)
    (twin_dir / "coverage.json").write_text(json.dumps(summary, indent=1))
    if as_json:
        print_json(summary)
        return
    out.print(coverage_table([(twin_dir.name, summary)]))
    op = summary["operating_point"]
    out.print(f"deep shadow: best-server gain < median - {margin_db:g} dB = {summary['deep_shadow_threshold_db']:.1f} dB; "
              f"noise-limited: < {summary['noise_threshold_db']:.1f} dB = {op['rate_mbps']:g} Mbit/s on "
              f"{op['bandwidth_mhz']:g} MHz / {op['robots_per_ap']:.2g} robots per AP at rho_max")
    out.print(f"figure: {png}")
