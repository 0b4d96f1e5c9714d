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
                                               "radio.bs_positions, else 4 ceiling APs)")] = None,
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
    from lucid_core.radio.bs_layout import bs_layout, parse_bs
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
        positions = parse_bs(bs) if bs else cfg.radio.bs_positions
        bs_xyz = bs_layout(positions, bbox, height_m=cfg.radio.bs_height_m, floor_z=hm.floor_z,
                           field="--bs" if bs else "radio.bs_positions")
        prog.update(task, description=f"radio maps: {len(bs_xyz)} BS (Sionna RT)")
        rm = solve_radio_maps(work, bs_xyz, cfg.radio, cache_dir=Path(cfg.pipeline.data_dir) / cfg.radio.cache_subdir,
                              bbox=bbox, floor_z=hm.floor_z, twin_id=twin_id,
                              progress=lambda s: prog.update(task, description=s))
        rm.save(work / "radio_map.npz")
        prog.update(task, description="figures")
        figs = plot_radio_maps(rm, cfg.radio.gain_floor_db, fig_dir)
        figs.append(plot_nav_graph(hm, navigable_mask(hm, cfg.nav.height_threshold_m), graph, fig_dir))
    summary = {
        "twin_id": twin_id, "radio_map_id": rm.key, "bs_positions": rm.bs_positions.tolist(),
        "radio_map_shape": list(rm.path_gain.shape), "coverage": rm.coverage().tolist(),
        "floor_z": hm.floor_z, "nav_nodes": graph.n_nodes, "nav_edges": graph.n_edges,
        "files": {"radio_map": str(twin_dir / "radio_map.npz"), "nav_graph": str(twin_dir / "nav_graph.npz"),
                  "height_map": str(twin_dir / "height_map.npz")},
        "figures": [str(twin_dir / "figures" / p.name) for p in figs],
    }
    (work / "twin.json").write_text(json.dumps(summary, indent=2))
    return summary
