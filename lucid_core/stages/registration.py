"""Commit a stage's rows to the lake: the one writer the CLI commands and the flows share."""

from __future__ import annotations

from typing import Any, Mapping


def register(lake: Any, rows: Mapping[str, list[dict]]) -> dict[str, int]:
    """Upsert ``rows`` (table -> rows) in dependency order (scenes, assets, twins, radio_maps, ...):
    a reader that finds a twin also finds its scene. Returns table -> rows inserted or updated."""
    from lucid_core.lake import TABLES

    done = {}
    for table in sorted(rows, key=lambda t: TABLES.index(t) if t in TABLES else len(TABLES)):
        if rows[table]:
            r = lake.upsert(table, rows[table])
            done[table] = r.inserted + r.updated
    return done
