"""Lake writes as tasks: one Delta commit per call, retried on transient failures."""

from __future__ import annotations

from typing import Any

from tasks._common import lake_of, lucid_task


def _rows_key(params: dict) -> Any:
    # The rows' content, not the time they were built: a rerun with the same rows is a cache hit.
    rows = [{k: v for k, v in r.items() if k != "created_at"} for r in params["rows"]]
    return [params["cfg"].pipeline.lake_root, params["table"], rows]


@lucid_task(name="lake-upsert", key=_rows_key, retries=3, retry_delay_s=1.0)
def upsert_rows(cfg: Any, table: str, rows: list[dict]) -> dict:
    """Upsert ``rows`` into ``table`` (merge on its key; identical rows are skipped)."""
    r = lake_of(cfg).upsert(table, rows)
    return {"table": table, "inserted": r.inserted, "updated": r.updated, "unchanged": r.unchanged,
            "version": r.version}
