"""``lucid rrm ...``: commands are added by the issue that builds ``lucid_core.rrm``."""

from __future__ import annotations

import typer

app = typer.Typer(help="rrm commands.", no_args_is_help=True)
