"""``lucid surrogate train|evaluate|predict`` and ``lucid mlflow`` (FastConfigNet issue)."""

from __future__ import annotations

import typer

app = typer.Typer(help="FastConfigNet surrogate.", no_args_is_help=True)


def register(root: typer.Typer) -> None:
    """Top-level commands of this module (``lucid mlflow``)."""
