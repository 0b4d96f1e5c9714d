"""``lucid report``: one static HTML page of every figure and table (thin CLI over
``lucid_core.report.build_report``; the ``report`` flow is the same stage, nightly)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, handle_errors, load_cli_config, out, print_json


def register(root: typer.Typer) -> None:
    """Add ``lucid report`` to the root app."""

    @root.command("report")
    @handle_errors
    def report(
        out_dir: Annotated[Optional[Path], typer.Option("--out", help="report folder (default <pipeline.data_dir>/report); "
                                                         "a previous report there is replaced whole")] = None,
        results: Annotated[Optional[Path], typer.Option("--results", help="folder of result files "
                                                         "(default docs/results of the checkout)")] = None,
        config: ConfigOpt = None,
        sets: SetOpt = None,
        json_out: JsonOpt = False,
    ) -> None:
        """Build the report from the lake and the result files; print the path of its index.html."""
        import json

        from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

        from lucid_core.report import build_report, default_out_dir

        cfg = load_cli_config(config, sets)
        target = out_dir if out_dir is not None else default_out_dir(cfg)
        with Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(), console=console,
                      transient=True) as prog:
            task = prog.add_task("report", total=None)
            index = build_report(cfg, target, results, progress=lambda s: prog.update(task, description=s))
        manifest = json.loads((index.parent / "report.json").read_text())
        empty = [s["title"] for s in manifest["sections"] if s["empty"]]
        if json_out:
            print_json({"index": str(index), "sections": len(manifest["sections"]), "empty": empty})
            return
        console.print(f"{len(manifest['sections'])} sections, {len(empty)} empty"
                      + (f" ({'; '.join(empty)})" if empty else ""))
        out.print(str(index), highlight=False)
