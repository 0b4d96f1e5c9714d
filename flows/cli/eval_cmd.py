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


def check_output_folder(folder: Optional[Path], field: str) -> None:
    """Refuse (one-line ``LucidInputError``) an output folder that is a file or lies under one."""
    from lucid_core.errors import LucidInputError

    if folder is None:
        return
    p = Path(folder).absolute()
    while not p.exists():
        p = p.parent
    if not p.is_dir():
        raise LucidInputError(field, f"cannot write under {folder}: {p} is not a folder")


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


@app.command("phases")
@handle_errors
def phases(
    twin: Annotated[str, typer.Option("--twin", help="the twin: name, twin or radio-map id, or a unique id prefix")],
    requests: Annotated[Optional[Path], typer.Option(
        "--requests", help="requests, one a line (max 20, no empty line); '[edit move-rack ROW DX DY] ...' or "
                           "'[edit remove-boxes X0,Y0,X1,Y1] ...' edits the scene first (docs/evaluation.md); "
                           "default: the paper's four phases")] = None,
    figure: Annotated[Optional[Path], typer.Option("--figure", help="PNG of the phase timeline")] = None,
    result_dir: Annotated[Optional[Path], typer.Option(
        "--result-dir", help="also write the table as DIR/phases.csv + phases.meta.json and the figure as "
                             "DIR/phases_timeline.png, for `lucid report` (e.g. docs/results)")] = None,
    transcript: Annotated[bool, typer.Option("--transcript/--no-transcript",
                                             help="print each request, its intent and the evaluated points")] = True,
    config: ConfigOpt = None,
    sets: SetOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """The paper's multi-phase scenario: the agent reads one request a phase, LUCID searches the
    operating point, LUCID, Separated TP/RRM and Fixed UE/QoS run closed loop; rows go to the lake."""
    from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from lucid_core.eval.figures import plot_phase_timeline
    from lucid_core.eval.phases import format_transcript, read_requests, run_phases
    from lucid_core.lake import Lake
    from lucid_core.lake.names import resolve_radio_map

    cfg = load_cli_config(config, sets)
    reqs = read_requests(requests, "--requests")
    # outputs are checked before a run of minutes, not after it
    check_output_folder(result_dir, "--result-dir")
    check_output_folder(figure.parent if figure is not None else None, "--figure")
    if not twin.startswith("grid:"):  # an unknown twin fails before anything runs
        resolve_radio_map(Lake.from_config(cfg), twin, "--twin")
    steps = sum(4 + (2 if r.edits else 0) for r in reqs)
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), BarColumn(), TimeElapsedColumn(),
                  console=console, transient=True) as prog:
        bar = prog.add_task("phases", total=steps)

        def step(text: str) -> None:
            prog.update(bar, advance=1, description=text)

        run = run_phases(cfg, twin, reqs, progress=step)
    fig = None
    if figure is not None:
        fig = plot_phase_timeline(figure, run.rows, title=f"multi-phase scenario on {run.radio_map_id[:12]}")
    if result_dir is not None:
        import shlex
        import sys

        from lucid_core.eval.phases.result import write_phase_result

        write_phase_result(run, result_dir, command="lucid " + " ".join(shlex.quote(a) for a in sys.argv[1:]))
    if json_out:
        print_json({"run_id": run.run_id, "radio_map_id": run.radio_map_id, "scenes": run.scenes, "rows": run.rows,
                    "turns": run.turns, "figure": str(fig) if fig else None})
        return
    if transcript:
        out.print(format_transcript(run.turns), highlight=False, markup=False)
    print_phase_table(run.rows, f"multi-phase run {run.run_id[:12]} on {run.radio_map_id[:12]} "
                                f"({run.runtime_s:.0f} s)")
    if fig:
        console.print(f"figure: {fig}")


@app.command("transcript")
@handle_errors
def transcript_cmd(
    run_id: Annotated[str, typer.Argument(help="a multi-phase run id (or a unique prefix of at least 6 characters)")],
    config: ConfigOpt = None,
    sets: SetOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Print a stored multi-phase run from the lake: its transcript and its table."""
    from lucid_core.eval.phases import format_transcript, read_run
    from lucid_core.lake import Lake

    rows, turns = read_run(Lake.from_config(load_cli_config(config, sets)), run_id)
    if json_out:
        print_json({"rows": rows, "turns": turns})
        return
    out.print(format_transcript(turns), highlight=False, markup=False)
    print_phase_table(rows, f"multi-phase run {rows[0]['run_id'][:12]}" if rows else "multi-phase run")


def print_phase_table(rows: list[dict], title: str) -> None:
    """One line per phase x design: requested and chosen point, goal ratio, job throughput."""
    from rich.console import Console
    from rich.table import Table

    def f(v, fmt="{:g}"):
        return "-" if v is None else fmt.format(v)

    tab = Table(title=title)
    for c in ("phase", "design", "scene", "requested", "ran at", "committed", "goal ratio", "job thr.",
              "service Mbit/s", "failure rate", "outcome"):
        tab.add_column(c, justify="left" if c in ("phase", "design", "scene", "outcome") else "right", no_wrap=True)
    for r in rows:
        tab.add_row(str(r["phase_label"]), r["design"], str(r["scene"]),
                    f"{f(r['requested_robots'])} @ {f(r['requested_rate_mbps'])}",
                    f"{r['chosen_robots']} @ {r['chosen_rate_mbps']:g}", str(r["committed"]),
                    f(r["goal_ratio"], "{:.2f}"), f(r["job_throughput"], "{:.1f}"),
                    f(r["service_throughput_mbps"], "{:.1f}"), f(r["rrm_failure_rate"], "{:.2f}"), r["outcome"])
    Console(width=max(out.width, 160)).print(tab)
