"""``lucid mapf ...``: multi-robot planning on MovingAI grids (CBS, ECBS, wireless CBS/ECBS).

``lucid mapf solve --map M.map --scen S.scen --agents K --method cbs|ecbs|wcbs|wecbs [--w 1.5]
[--time-limit 60] [--bs "x,y;x,y" --rate-mbps R] --json`` prints one JSON object; paths are
[x, y] grid cells (x = column, y = row), one point per slot, in the scenario's agent order.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, print_json
from lucid_core.planning.branching import rule_names

app = typer.Typer(help="Multi-robot path planning (CBS, ECBS, wireless CBS/ECBS).", no_args_is_help=True)


def parse_bs(text: str) -> list[tuple[float, float]]:
    """``"x,y;x,y"`` (grid cells, may be fractional) -> list of (x, y)."""
    from lucid_core.errors import LucidInputError

    out = []
    for k, part in enumerate(p for p in text.split(";") if p.strip()):
        xy = part.split(",")
        try:
            if len(xy) != 2:
                raise ValueError
            out.append((float(xy[0]), float(xy[1])))
        except ValueError:
            raise LucidInputError("bs", f"expected 'x,y', got {part.strip()!r}", index=k) from None
    if not out:
        raise LucidInputError("bs", "no BS positions given")
    return out


@app.command("solve")
@handle_errors
def solve(
    map_path: Annotated[Path, typer.Option("--map", help="MovingAI .map file")],
    scen: Annotated[Path, typer.Option("--scen", help="MovingAI .scen file")],
    agents: Annotated[int, typer.Option("--agents", "-k", help="first K agents of the scenario")],
    method: Annotated[Optional[str], typer.Option("--method", help="cbs | ecbs | wcbs | wecbs")] = None,
    w: Annotated[Optional[float], typer.Option("--w", help="ECBS suboptimality bound")] = None,
    time_limit: Annotated[Optional[float], typer.Option("--time-limit", help="seconds")] = None,
    cell_size: Annotated[Optional[float], typer.Option("--cell-size", help="metres per grid cell")] = None,
    d_min: Annotated[Optional[float], typer.Option("--d-min", help="safe distance, m (default nav.d_min_m)")] = None,
    bs: Annotated[Optional[str], typer.Option("--bs", help="BS cells 'x,y;x,y' (wcbs/wecbs)")] = None,
    rate_mbps: Annotated[Optional[float], typer.Option("--rate-mbps", help="uplink rate per robot, Mbit/s")] = None,
    branching: Annotated[Optional[str], typer.Option("--branching", help=f"wireless branching rule: {rule_names()} (default planner.branching)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Plan K agents of a MovingAI scenario and print the result."""
    import numpy as np

    from lucid_core.errors import LucidInputError
    from lucid_core.eval.environment import grid_environment
    from lucid_core.nav import load_movingai_scen, scenario_nodes
    from lucid_core.planning import RrmSlotValidator, plan

    cfg = load_cli_config(config, set_)
    pc = cfg.planner
    method = method or pc.method
    cs = cell_size if cell_size is not None else cfg.nav.cell_size_m
    if agents < 1:
        raise LucidInputError("agents", f"must be >= 1, got {agents}")
    bs_m = (np.asarray(parse_bs(bs)) + 0.5) * cs if bs else None  # cell centres, metres
    env = grid_environment(cfg, map_path, bs=bs_m, cell_size_m=cs, field="--map")
    graph = env.graph
    starts, goals = scenario_nodes(graph, load_movingai_scen(scen, agents))
    validator = None
    if method in ("wcbs", "wecbs"):
        rate = (rate_mbps if rate_mbps is not None else cfg.problem.rate_mbps) * 1e6
        if not rate > 0:
            raise LucidInputError("rate-mbps", f"must be > 0, got {rate / 1e6}")
        validator = RrmSlotValidator(graph, env.channel, rate, cfg.rrm)
    with console.status(f"planning {agents} agents with {method}"):
        res = plan(graph, starts, goals, method, w=w if w is not None else pc.w, validator=validator,
                   d_min_m=d_min if d_min is not None else cfg.nav.d_min_m,
                   time_limit_s=time_limit if time_limit is not None else pc.time_limit_s,
                   node_limit=pc.node_limit, branching=branching or pc.branching,
                   wireless_window=pc.wireless_window)
    cells = graph.grid.cells
    paths = [[[int(cells[v, 1]), int(cells[v, 0])] for v in p] for p in res.paths]
    out = res.to_dict()
    out["paths"] = paths
    if json_out:
        print_json(out)
        return
    from rich.table import Table

    t = Table(title=f"lucid mapf solve: {map_path.name}, {agents} agents, {method}")
    for k in ("solved", "reason", "sum_of_costs", "makespan", "lower_bound", "expanded", "validator_calls",
              "runtime_s"):
        t.add_row(k, f"{out[k]:.3f}" if isinstance(out[k], float) else str(out[k]))
    console.print(t)
