"""``lucid scene list`` / ``lucid twin list``: one printer for what the lake holds.

A listing is a list of ``Column`` (header, how to read a cell from a row, alignment); rows come
from ``lucid_core.lake.names.list_scenes`` / ``list_twins``. ``--json`` prints the rows as they
are; otherwise one rich table, never wrapped at a piped 80 columns.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from flows.cli.common import out, print_json


@dataclass(frozen=True)
class Column:
    header: str
    cell: Callable[[dict], str]
    right: bool = False  # numbers are right-aligned


def date(ts: Any) -> str:
    """A row's ``created_at`` (UTC) to the minute."""
    return ts.strftime("%Y-%m-%d %H:%M") if ts is not None else "-"


def count(v: Any) -> str:
    return "-" if v is None else f"{v:,}"


def megabytes(v: Any) -> str:
    return "-" if v is None else f"{v / 1e6:.1f}"


def print_listing(title: str, columns: list[Column], rows: list[dict], as_json: bool) -> None:
    """Print ``rows`` as JSON or as a table of ``columns``."""
    if as_json:
        print_json(rows)
        return
    from rich.console import Console
    from rich.table import Table

    tab = Table(title=title)
    for c in columns:
        tab.add_column(c.header, justify="right" if c.right else "left", no_wrap=True)
    for r in rows:
        tab.add_row(*(c.cell(r) for c in columns))
    Console(width=max(out.width, 160)).print(tab)
