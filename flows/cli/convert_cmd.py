"""``lucid scene convert``: ingestion + tagging + decimation + Mitsuba export (digital-twin issue)."""

from __future__ import annotations

import typer


def register(scene_app: typer.Typer) -> None:
    """Add ``convert`` to the ``lucid scene`` group."""
