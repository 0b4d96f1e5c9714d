"""What one section of the report holds, before it is HTML: text, tables, figures, provenance.

A section either has content or says why it is empty (``empty``, with the command that fills it):
the report never drops a section silently and never shows numbers without their source.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class Table:
    """One table: ``columns`` (header names) and ``rows`` (one list of cell values per row)."""

    caption: str
    columns: list[str]
    rows: list[list[Any]]


@dataclass
class Section:
    """One section of the page.

    key: HTML anchor; title: heading; intro: one line saying what it shows and which part of the
    paper it reproduces; source: provenance shown under the heading (``date``, ``git_rev``,
    ``command``, and for lake sections ``lake``); tables/figures: content (figure paths relative
    to the report folder); paper: the paper's values to show beside ours; details: extra
    key -> value lines (versions, twin ids, notes), shown folded; empty: why there is nothing
    to show and what fills it (None when there is content).
    """

    key: str
    title: str
    intro: str
    source: dict[str, str] = field(default_factory=dict)
    tables: list[Table] = field(default_factory=list)
    figures: list[tuple[str, str]] = field(default_factory=list)  # (relative path, caption)
    paper: dict[str, Any] = field(default_factory=dict)
    details: dict[str, Any] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    empty: str | None = None
    group: str = ""
    code: str = ""  # preformatted text (the effective configuration)
