"""``lucid mapf ...``: commands are added by the issue that builds ``lucid_core.mapf``."""

from __future__ import annotations

import typer

app = typer.Typer(help="mapf commands.", no_args_is_help=True)
