"""``lucid``: the command-line entry point. Each group lives in its own module."""

from __future__ import annotations

import typer

from flows.cli import (
    agent_cmd,
    config_cmd,
    convert_cmd,
    demo_cmd,
    eval_cmd,
    lake_cmd,
    mapf_cmd,
    pipeline_cmd,
    report_cmd,
    rrm_cmd,
    scene_cmd,
    surrogate_cmd,
    twin_cmd,
)
from flows.cli.common import OneLineGroup, set_runtime_env

set_runtime_env()

app = typer.Typer(
    name="lucid",
    help="LUCID: wireless digital twin + TP-RRM operating-point search for warehouse robots.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
    cls=OneLineGroup,
)
app.add_typer(config_cmd.app, name="config")
app.add_typer(rrm_cmd.app, name="rrm")
app.add_typer(mapf_cmd.app, name="mapf")
app.add_typer(scene_cmd.app, name="scene")
app.add_typer(twin_cmd.app, name="twin")
app.add_typer(surrogate_cmd.app, name="surrogate")
app.add_typer(eval_cmd.app, name="eval")
app.add_typer(lake_cmd.app, name="lake")
# Top-level commands (demo, run, serve, server, intent, agent, mlflow, report) register themselves.
convert_cmd.register(scene_cmd.app)
demo_cmd.register(app)
pipeline_cmd.register(app)
agent_cmd.register(app)
surrogate_cmd.register(app)
report_cmd.register(app)

if __name__ == "__main__":
    app()
