"""``lucid eval compare``: LUCID against Separated TP/RRM in closed-loop execution (thin CLI over
``lucid_core.eval.compare.run_comparison``; the ``compare_designs`` flow is the same stage)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json

app = typer.Typer(help="closed-loop evaluation: the design comparison of the paper", no_args_is_help=True)


def parse_list(text: str, field: str, kind=float) -> list:
    """'3,6,9' -> [3.0, 6.0, 9.0]; a one-line LucidInputError naming ``field`` otherwise."""
    from lucid_core.errors import LucidInputError

    try:
        return [kind(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise LucidInputError(field, f"expected comma-separated numbers, got {text!r}") from None


@app.command("compare")
@handle_errors
def compare(
    twin: Annotated[str, typer.Option("--twin", help="radio map id (or a unique prefix of at least 6 characters)")],
    robots: Annotated[str, typer.Option(help="comma-separated robot counts")] = "8,16",
    rates: Annotated[str, typer.Option(help="comma-separated required rates, Mbit/s")] = "3,6,9,12,15",
    seeds: Annotated[int, typer.Option(help="seeds per (robots, rate): 1..N")] = 5,
    first_seed: Annotated[int, typer.Option("--first-seed", help="the first seed (starts and goals)")] = 1,
    designs: Annotated[str, typer.Option(help="comma-separated designs: separated, lucid")] = "separated,lucid",
    export: Annotated[Optional[Path], typer.Option("--export", help="folder: one JSON file per trial")] = None,
    figure: Annotated[Optional[Path], typer.Option("--figure", help="PNG of the 2 x 5 comparison figure")] = None,
    config: ConfigOpt = None,
    sets: SetOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Run every trial, store them in the lake's ``trials`` table, print the table (mean over seeds)."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from lucid_core.eval.compare import run_comparison

    cfg = load_cli_config(config, sets)
    rk = parse_list(robots, "robots", int)
    rr = parse_list(rates, "rates", float)
    ds = [d.strip() for d in designs.split(",") if d.strip()]
    n = len(rk) * len(rr) * len(ds) * max(seeds, 0)
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=console, transient=True) as prog:
        bar = prog.add_task("trials", total=n)

        def step(tr):
            prog.update(bar, advance=1, description=f"{tr.design} {tr.robots} robots @ {tr.rate_mbps:g} Mbit/s seed {tr.seed}")

        res = run_comparison(cfg, twin, ds, rk, rr, seeds, export_dir=export, figure_path=figure, progress=step,
                             first_seed=first_seed)
    rows = res["summary"]
    if json_out:
        print_json({"radio_map_id": res["radio_map_id"], "summary": rows,
                    "figure": str(res["figure"]) if res["figure"] else None, "exports": [str(p) for p in res["exports"]]})
        return
    print_comparison_table(rows, f"LUCID vs Separated TP/RRM, twin {res['radio_map_id'][:12]}, {seeds} seeds")
    if res["figure"]:
        console.print(f"figure: {res['figure']}")
    if res["exports"]:
        console.print(f"exported {len(res['exports'])} trials to {export}")


def print_comparison_table(rows: list[dict], title: str) -> None:
    """The comparison summary as one rich table (means over seeds)."""
    from rich.console import Console
    from rich.table import Table

    tab = Table(title=title)
    cols = ("robots", "Mbit/s", "design", "committed", "goal ratio (req.)", "job thr.", "service Mbit/s",
            "failure rate", "tx dBm", "dist. m", "deadlocks", "timeouts", "LUCID/Sep. job")
    for c in cols:
        tab.add_column(c, justify="left" if c == "design" else "right", no_wrap=True)
    for r in rows:
        ratio = r.get("job_throughput_ratio")
        tab.add_row(str(r["robots"]), f"{r['rate_mbps']:g}", r["design"], f"{r['committed_mean']:.1f}",
                    f"{r['goal_reaching_ratio']:.2f} ({r['goal_reaching_ratio_requested']:.2f})",
                    f"{r['qos_job_throughput']:.1f}", f"{r['qos_service_throughput_mbps']:.1f}",
                    f"{r['rrm_failure_rate']:.2f}", f"{r['transmit_power_dbm']:.1f}", f"{r['distance_travelled_m']:.1f}",
                    str(r["deadlocks"]), str(r["timeouts"]), "-" if ratio is None else f"{ratio:.2f}x")
    Console(width=max(out.width, 160)).print(tab)
