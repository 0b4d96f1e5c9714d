"""``Lake``: idempotent upserts into, and reads from, LUCID's Delta tables.

Writes are merges on the table's key (``schemas.KEYS``): a row whose key is new is inserted, a row
whose key exists with different content is updated, a row identical to the stored one is skipped
before any commit, so a retried task writes nothing (not even a new table version). Concurrent
writers conflict at commit time (``CommitFailedError`` and kin); the whole read-merge-commit is
then retried with jittered exponential backoff, never dropped. Each upsert is one Delta commit, so
a crash leaves either all of a batch or none of it.

The root is a local folder (default ``data/lake``) or any object-store URI delta-rs understands
(``s3://bucket/lake`` with ``storage_options``). An ``s3://`` lake is probed once, before its first
read or write (``check``): an unreachable endpoint, refused credentials or a missing bucket raise a
one-line ``LucidInputError`` naming the endpoint within ``timeout_s``, before anything is written.
Its commits use S3 conditional writes (``objstore.delta_options``; docs/storage.md). Note: delta-rs
must not be used in a forked child of a process that already used it; run parallel writers as
spawned processes.
"""

from __future__ import annotations

import json
import os
import random
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from typing import Any, Iterable, Mapping

import pyarrow as pa
import pyarrow.compute as pc

from lucid_core.errors import LucidInputError
from lucid_core.lake.blobs import BlobRef, read_blob, write_blob
from lucid_core.lake.hashing import content_hash
from lucid_core.lake.objstore import S3Target, delta_options, is_s3, probe
from lucid_core.lake.schemas import KEYS, SCHEMAS, content_columns

# Messages of delta-rs errors that mean "someone else committed first; try again".
_CONFLICT_MARKERS = ("conflict", "concurrent", "already exists", "version", "commit failed", "transaction")


@dataclass(frozen=True)
class UpsertResult:
    """What one upsert did: rows inserted, rows updated, rows skipped as identical, attempts, version."""

    inserted: int
    updated: int
    unchanged: int
    attempts: int
    version: int | None


class Lake:
    """The Delta Lake at ``root``; one Delta table per name in ``schemas.SCHEMAS``."""

    def __init__(
        self,
        root: str,
        storage_options: Mapping[str, str] | None = None,
        *,
        max_attempts: int = 30,
        backoff_s: float = 0.05,
        timeout_s: float = 10.0,
    ):
        if not root:
            raise LucidInputError("pipeline.lake_root", "must not be empty")
        self.is_local = "://" not in root or root.startswith("file://")
        self.root = os.path.abspath(root.removeprefix("file://")) if self.is_local else root.rstrip("/")
        self.timeout_s = timeout_s
        self.s3: S3Target | None = S3Target.parse(self.root, storage_options) if is_s3(self.root) else None
        opts = delta_options(storage_options, timeout_s) if self.s3 else dict(storage_options or {})
        self.storage_options = opts or None
        self.max_attempts = max_attempts
        self.backoff_s = backoff_s
        self._checked = self.s3 is None

    @classmethod
    def from_config(cls, cfg) -> "Lake":
        """The lake of a ``LucidConfig`` (``cfg.pipeline.lake_root``, ``lake_storage_options`` and
        ``store_timeout_s``)."""
        p = cfg.pipeline
        return cls(p.lake_root, p.lake_storage_options, timeout_s=p.store_timeout_s)

    def check(self) -> None:
        """For an object-store lake: that its endpoint answers within ``timeout_s`` s, the
        credentials are accepted and the bucket exists (probed once per ``Lake``), else
        ``LucidInputError``. A local lake needs no check."""
        if not self._checked:
            probe(self.s3, self.timeout_s)
            self._checked = True

    # ---------------------------------------------------------------- paths
    def table_uri(self, table: str) -> str:
        """URI of a table (what any Delta client opens)."""
        _check_table(table)
        return f"{self.root}/{table}"

    def exists(self, table: str) -> bool:
        from deltalake import DeltaTable

        self.check()
        return DeltaTable.is_deltatable(self.table_uri(table), storage_options=self.storage_options)

    def _open(self, table: str, create: bool):
        from deltalake import DeltaTable

        uri = self.table_uri(table)
        self.check()
        if DeltaTable.is_deltatable(uri, storage_options=self.storage_options):
            return DeltaTable(uri, storage_options=self.storage_options)
        if not create:
            return None
        if self.is_local:
            os.makedirs(uri, exist_ok=True)
        return DeltaTable.create(
            uri, SCHEMAS[table], mode="ignore", name=table, storage_options=self.storage_options
        )

    # ---------------------------------------------------------------- writes
    def upsert(self, table: str, rows: pa.Table | Iterable[Mapping[str, Any]]) -> UpsertResult:
        """Insert-or-update ``rows`` on the table's key; identical rows are skipped.

        ``rows``: dicts or an Arrow table with the table's content columns (missing nullable
        columns become null; unknown columns are an error). Duplicate keys within one call: the
        last one wins. Retries commit conflicts up to ``max_attempts`` times, then raises.
        """
        from deltalake.exceptions import CommitFailedError, DeltaError

        data = self.prepare(table, rows)
        keys = KEYS[table]
        if data.num_rows == 0:
            return UpsertResult(0, 0, 0, 0, self.version(table))
        last: Exception | None = None
        for attempt in range(1, self.max_attempts + 1):
            try:
                dt = self._open(table, create=True)
                fresh, n_new, n_changed = self._changed_rows(dt, table, data)
                if fresh.num_rows == 0:
                    return UpsertResult(0, 0, data.num_rows, attempt, dt.version())
                predicate = " AND ".join(f"t.{k} = s.{k}" for k in keys)
                (
                    dt.merge(fresh, predicate=predicate, source_alias="s", target_alias="t", merge_schema=True)
                    .when_matched_update_all(predicate="t.row_hash <> s.row_hash")
                    .when_not_matched_insert_all()
                    .execute()
                )
                return UpsertResult(n_new, n_changed, data.num_rows - fresh.num_rows, attempt, dt.version())
            except (CommitFailedError, DeltaError, OSError) as e:
                if not isinstance(e, CommitFailedError) and not _is_conflict(e):
                    raise
                last = e
                time.sleep(self.backoff_s * (2 ** min(attempt, 6)) * (0.5 + random.random()))
        raise RuntimeError(f"lake: upsert into {table} failed after {self.max_attempts} attempts: {last}")

    def prepare(self, table: str, rows: pa.Table | Iterable[Mapping[str, Any]]) -> pa.Table:
        """Validate ``rows`` against the schema, fill ``row_hash``/``created_at``, dedupe on key."""
        _check_table(table)
        schema = SCHEMAS[table]
        cols = content_columns(table)
        if isinstance(rows, pa.Table):
            records = rows.to_pylist()
        else:
            records = [dict(r) for r in rows]
        now = datetime.now(timezone.utc)
        out: dict[tuple, dict] = {}
        for i, r in enumerate(records):
            unknown = set(r) - set(cols) - {"row_hash", "created_at"}
            if unknown:
                raise LucidInputError(f"{table}.rows", f"unknown column(s) {sorted(unknown)}", index=i)
            rec = {c: r.get(c) for c in cols}
            for k in KEYS[table]:
                if rec[k] in (None, ""):
                    raise LucidInputError(f"{table}.{k}", "key column must be set", index=i)
            rec["row_hash"] = content_hash(*[_jsonable(rec[c]) for c in cols])
            rec["created_at"] = r.get("created_at") or now
            out[tuple(rec[k] for k in KEYS[table])] = rec
        try:
            return pa.Table.from_pylist(list(out.values()), schema=schema)
        except (pa.ArrowInvalid, pa.ArrowTypeError) as e:
            raise LucidInputError(f"{table}.rows", f"does not match the schema: {e}") from None

    def _changed_rows(self, dt, table: str, data: pa.Table) -> tuple[pa.Table, int, int]:
        keys = KEYS[table]
        existing = _scan(dt, table, list(keys) + ["row_hash"])
        existing = existing.filter(pc.is_in(existing.column(keys[0]), value_set=data.column(keys[0])))
        stored = {tuple(r[k] for k in keys): r["row_hash"] for r in existing.to_pylist()}
        mask, n_new, n_changed = [], 0, 0
        for r in data.select(list(keys) + ["row_hash"]).to_pylist():
            h = stored.get(tuple(r[k] for k in keys))
            if h is None:
                n_new += 1
            elif h != r["row_hash"]:
                n_changed += 1
            mask.append(h != r["row_hash"])
        return data.filter(pa.array(mask, pa.bool_())), n_new, n_changed

    def write_arrays(self, table: str, arrays: Mapping[str, Any]) -> BlobRef:
        """Store large arrays as a content-addressed file beside ``table``; return URI and hash."""
        _check_table(table)
        self.check()
        return write_blob(self.root, table, dict(arrays), self.s3, self.timeout_s)

    def read_arrays(self, uri: str, sha256: str | None = None) -> dict:
        """Load a blob written by ``write_arrays`` (verified against ``sha256`` when given); an
        ``s3://`` blob is read with this lake's endpoint and credentials."""
        s3 = None
        if is_s3(uri):
            self.check()
            s3 = S3Target.parse(uri, self.storage_options)
        return read_blob(uri, sha256, s3, self.timeout_s)

    # ---------------------------------------------------------------- reads
    def read(self, table: str, columns: list[str] | None = None, filters: Mapping[str, Any] | None = None) -> pa.Table:
        """The table's current rows as an Arrow table (an empty one with the schema if absent).

        ``filters``: column -> value (or list of values) equality filters, ANDed.
        """
        _check_table(table)
        dt = self._open(table, create=False)
        schema = SCHEMAS[table]
        if dt is None:
            t = schema.empty_table()
            return t.select(columns) if columns else t
        filters = dict(filters or {})
        for col in filters:
            if col not in schema.names:
                raise LucidInputError("filters", f"{table} has no column {col!r}")
        need = None if columns is None else list(dict.fromkeys(list(columns) + list(filters)))
        t = _scan(dt, table, need)
        for col, val in filters.items():
            vals = list(val) if isinstance(val, (list, tuple, set)) else [val]
            t = t.filter(pc.is_in(t.column(col), value_set=pa.array(vals, schema.field(col).type)))
        return t.select(columns) if columns is not None else t

    def get(self, table: str, **key: Any) -> dict | None:
        """The row with this key as a dict, or None."""
        _check_table(table)
        if set(key) != set(KEYS[table]):
            raise LucidInputError("key", f"{table} is keyed on {KEYS[table]}, got {sorted(key)}")
        rows = self.read(table, filters=key).to_pylist()
        return rows[0] if rows else None

    def count(self, table: str, version: int | None = None) -> int:
        """Exact number of rows of ``table`` (at Delta ``version`` when given; 0 if absent)."""
        _check_table(table)
        if version is None:
            return self.read(table, columns=[KEYS[table][0]]).num_rows
        from deltalake import DeltaTable

        self.check()
        dt = DeltaTable(self.table_uri(table), version=version, storage_options=self.storage_options)
        return _scan(dt, table, [KEYS[table][0]]).num_rows

    def version(self, table: str) -> int | None:
        """Current Delta version of ``table`` (None if it does not exist yet)."""
        dt = self._open(table, create=False)
        return None if dt is None else dt.version()


def _scan(dt, table: str, columns: list[str] | None) -> pa.Table:
    """The table's rows (``columns`` or all) with the schema's own types, sorted by key.

    Read with delta-rs's own DataFusion engine, never through ``to_pyarrow_dataset()``: threads
    of pyarrow's dataset scanner can outlive the interpreter and abort a short process at exit
    (SIGABRT, "terminate called without an active exception") after it printed the right answer;
    the DataFusion scan is finished and joined when this call returns. Its string columns come
    back as string_view; they are cast to the schema's types. DataFusion does not promise a row
    order, so rows are sorted by the table key: readers see one deterministic order.
    """
    schema = SCHEMAS[table]
    names = list(columns) if columns is not None else list(schema.names)
    # a table written before a column was added to its schema reads that column as nulls (the
    # next upsert adds it: merges run with merge_schema=True)
    stored = set(dt.schema().to_arrow().names)
    present = [n for n in names if n in stored]
    t = dt.to_pyarrow_table(columns=present, engine="datafusion")
    for n in names:
        if n not in stored:
            t = t.append_column(n, pa.nulls(t.num_rows, schema.field(n).type))
    t = t.select(names).cast(pa.schema([schema.field(n) for n in names]))
    keys = [k for k in KEYS[table] if k in names]
    if keys and t.num_rows > 1:
        t = t.sort_by([(k, "ascending") for k in keys])
    return t


def _check_table(table: str) -> None:
    if table not in SCHEMAS:
        raise LucidInputError("table", f"unknown lake table {table!r}; known: {', '.join(SCHEMAS)}")


def _is_conflict(e: Exception) -> bool:
    msg = str(e).lower()
    return any(m in msg for m in _CONFLICT_MARKERS)


def _jsonable(v: Any) -> Any:
    if isinstance(v, datetime):
        return v.isoformat()
    return v


def dumps(obj: Any) -> str:
    """Canonical JSON for ``*_json`` columns (sorted keys, so equal content hashes equal)."""
    return json.dumps(obj, sort_keys=True, default=json_default)


def json_default(o: Any) -> Any:
    """``json.dumps(default=...)`` for numpy scalars/arrays and pydantic models (else ``TypeError``)."""
    import numpy as np

    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if hasattr(o, "model_dump"):
        return o.model_dump(mode="json")
    if isinstance(o, datetime):  # created_at of a row: ISO 8601, UTC
        return o.isoformat()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
