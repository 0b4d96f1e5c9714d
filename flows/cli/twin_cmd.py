"""``lucid twin ...``: commands are added by the issue that builds ``lucid_core.twin``."""

from __future__ import annotations

import typer

app = typer.Typer(help="twin commands.", no_args_is_help=True)
