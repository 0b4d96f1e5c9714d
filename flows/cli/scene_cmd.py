"""``lucid scene ...``: commands are added by the issue that builds ``lucid_core.scene``."""

from __future__ import annotations

import typer

app = typer.Typer(help="scene commands.", no_args_is_help=True)
