"""``lucid twin ...``: radio maps and navigation graph of a converted scene (digital-twin issue)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json

app = typer.Typer(help="digital twin: radio maps (Sionna RT) and navigation graph of a converted scene.",
                  no_args_is_help=True)


def plot_radio_maps(rm, floor_db: float, path: Path) -> list[Path]:
    """One PNG per BS: path gain (dB) with every BS marked (the served one highlighted)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    db = rm.path_gain_db(floor_db)
    shown = db[db > floor_db]
    vmin, vmax = (float(shown.min()), float(shown.max())) if shown.size else (floor_db, floor_db + 1)
    paths = []
    for b in range(rm.n_bs):
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
        im = ax.imshow(db[b], origin="lower", extent=rm.extent(), cmap="viridis", vmin=vmin, vmax=vmax)
        ax.scatter(rm.bs_positions[:, 0], rm.bs_positions[:, 1], marker="^", s=60, c="white", edgecolors="k",
                   label="BS")
        ax.scatter(rm.bs_positions[b, 0], rm.bs_positions[b, 1], marker="^", s=120, c="red", edgecolors="k",
                   label=f"BS {b}")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"path gain, BS {b} at z = {rm.bs_positions[b, 2]:.1f} m (plane z = {rm.z_m:.2f} m)")
        fig.colorbar(im, ax=ax, label="path gain [dB]")
        ax.legend(loc="upper right", fontsize=7)
        p = path / f"path_gain_bs{b}.png"
        fig.tight_layout()
        fig.savefig(p)
        plt.close(fig)
        paths.append(p)
    return paths


def plot_nav_graph(hm, free, graph, path: Path) -> Path:
    """PNG: navigable mask with the graph's nodes and edges on top."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    ax.imshow(free, origin="lower", extent=hm.extent(), cmap="gray", vmin=0, vmax=1)
    import numpy as np

    src = np.repeat(np.arange(graph.n_nodes), np.diff(graph.indptr))
    segs = [(graph.positions[u], graph.positions[v]) for u, v in zip(src, graph.indices) if u < v]
    ax.add_collection(LineCollection(segs, colors="tab:blue", linewidths=0.6))
    ax.scatter(graph.positions[:, 0], graph.positions[:, 1], s=6, c="tab:orange", zorder=3)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"navigation graph: {graph.n_nodes} nodes, {graph.n_edges} edges (white = navigable)")
    p = path / "nav_graph.png"
    fig.tight_layout()
    fig.savefig(p)
    plt.close(fig)
    return p


@app.command("build")
@handle_errors
def build(
    twin_dir: Annotated[Path, typer.Argument(help="folder written by `lucid scene convert` (scene.xml, meshes/)")],
    bs: Annotated[Optional[str], typer.Option("--bs", help='BS positions "x,y,z;x,y,z" in metres (default: '
                                               "radio.bs_positions, else the scene's own APs, else 4 ceiling APs)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Ray-trace path-gain maps per BS and build the navigation graph; write figures as PNG."""
    from lucid_core.io_atomic import atomic_dir, link_tree
    from lucid_core.scene.mitsuba_export import twin_bbox, twin_hash

    cfg = load_cli_config(config, set_)
    twin_id = twin_hash(twin_dir)
    bbox = twin_bbox(twin_dir)
    # Atomic build: the products are written into a staged copy of the twin (its other files
    # hard-linked) that replaces the folder only when every product is there; an interrupted or
    # failed build leaves the folder as it was. A rebuild replaces the previous build's products
    # whole: they are derived from this same twin, so no --force is asked for.
    with atomic_dir(twin_dir, force=True, field="TWIN_DIR") as work:
        link_tree(twin_dir, work, skip=BUILD_PRODUCTS)
        summary = _build_into(work, twin_dir, twin_id, bbox, bs, cfg)
    if as_json:
        print_json(summary)
        return
    out.print(f"[bold]twin {twin_id[:12]}[/]: radio maps {tuple(summary['radio_map_shape'])} (key {summary['radio_map_id'][:12]}), "
              f"coverage {', '.join(f'{c:.0%}' for c in summary['coverage'])}")
    out.print(f"  {len(summary['bs_positions'])} BSs from {summary['bs_source']}")
    out.print(f"  nav graph: {summary['nav_nodes']} nodes, {summary['nav_edges']} edges; floor at z = {summary['floor_z']:.2f} m")
    out.print(f"  figures: {twin_dir / 'figures'}/")


#: what ``lucid twin build`` writes into a twin folder (replaced whole by a rebuild)
BUILD_PRODUCTS = ("figures", "height_map.npz", "nav_graph.npz", "radio_map.npz", "twin.json")


def _build_into(work: Path, twin_dir: Path, twin_id: str, bbox, bs, cfg) -> dict:
    """Write every build product into ``work``; paths in the summary name ``twin_dir``."""
    import json

    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from lucid_core.nav.from_twin import build_nav_graph, navigable_mask, save_nav_graph
    from lucid_core.nav.heightmap import trace_height_map
    from lucid_core.radio.bs_layout import bs_layout, choose_bs_positions, parse_bs
    from lucid_core.radio.solver import solve_radio_maps

    fig_dir = work / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(), console=console,
                  transient=True) as prog:
        task = prog.add_task("height map (Mitsuba downward rays)", total=None)
        hm = trace_height_map(work / "scene.xml", cfg.radio, cfg.nav, bbox=bbox)
        hm.save(work / "height_map.npz")
        prog.update(task, description="navigation graph")
        graph = build_nav_graph(hm, cfg.nav)
        save_nav_graph(graph, work / "nav_graph.npz")
        positions, bs_source = choose_bs_positions(parse_bs(bs) if bs else None, cfg.radio.bs_positions, work)
        bs_xyz = bs_layout(positions, bbox, height_m=cfg.radio.bs_height_m, floor_z=hm.floor_z, field=bs_source)
        prog.update(task, description=f"radio maps: {len(bs_xyz)} BS (Sionna RT)")
        rm = solve_radio_maps(work, bs_xyz, cfg.radio, cache_dir=Path(cfg.pipeline.data_dir) / cfg.radio.cache_subdir,
                              bbox=bbox, floor_z=hm.floor_z, twin_id=twin_id,
                              progress=lambda s: prog.update(task, description=s))
        rm.save(work / "radio_map.npz")
        prog.update(task, description="figures")
        figs = plot_radio_maps(rm, cfg.radio.gain_floor_db, fig_dir)
        figs.append(plot_nav_graph(hm, navigable_mask(hm, cfg.nav.height_threshold_m), graph, fig_dir))
    summary = {
        "twin_id": twin_id, "radio_map_id": rm.key, "bs_positions": rm.bs_positions.tolist(), "bs_source": bs_source,
        "radio_map_shape": list(rm.path_gain.shape), "coverage": rm.coverage().tolist(),
        "floor_z": hm.floor_z, "nav_nodes": graph.n_nodes, "nav_edges": graph.n_edges,
        "files": {"radio_map": str(twin_dir / "radio_map.npz"), "nav_graph": str(twin_dir / "nav_graph.npz"),
                  "height_map": str(twin_dir / "height_map.npz")},
        "figures": [str(twin_dir / "figures" / p.name) for p in figs],
    }
    (work / "twin.json").write_text(json.dumps(summary, indent=2))
    return summary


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
    twin_dir: Annotated[Path, typer.Argument(help="twin folder after `lucid twin build` (radio_map.npz, nav_graph.npz)")],
    margin_db: Annotated[float, typer.Option("--margin-db", help="deep shadow: best-server gain this far below "
                                             "the median over the nodes, dB")] = 20.0,
    rate_mbps: Annotated[Optional[float], typer.Option("--rate-mbps", help="noise-limited share at this rate "
                                                       "(default problem.rate_mbps)")] = None,
    robots: Annotated[Optional[int], typer.Option("--robots", help="fleet size for the fair band share "
                                                  "robots / APs (default problem.robots)")] = None,
    png: Annotated[Optional[Path], typer.Option("--out", help="PNG (default TWIN_DIR/figures/coverage.png)")] = None,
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
    if not twin_dir.is_dir():
        raise LucidInputError("TWIN_DIR", f"no such folder: {twin_dir}")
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
