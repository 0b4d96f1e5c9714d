"""LUCID's Delta Lake: explicit table schemas, idempotent upserts, readers, array files.

    lake = Lake.from_config(cfg)              # cfg.pipeline.lake_root: path or object-store URI
    lake.upsert("evaluations", [row, ...])    # merge on evaluation_id; retried on commit conflicts
    lake.read("evaluations", filters={"planner": "wcbs"})   # -> pyarrow.Table
    ref = lake.write_arrays("radio_maps", {"gain": g})       # -> BlobRef(uri, sha256)
"""

from lucid_core.lake.blobs import BlobRef, read_blob, write_blob
from lucid_core.lake.hashing import bytes_hash, content_hash, file_hash
from lucid_core.lake.schemas import KEYS, SCHEMAS, TABLES, content_columns
from lucid_core.lake.store import Lake, UpsertResult, dumps, json_default
from lucid_core.lake.records import conversion_records, evaluation_id, evaluation_record, intent_record

__all__ = [
    "KEYS", "SCHEMAS", "TABLES", "BlobRef", "Lake", "UpsertResult", "bytes_hash", "content_columns",
    "content_hash", "conversion_records", "dumps", "evaluation_id", "evaluation_record", "file_hash", "intent_record", "json_default", "read_blob",
    "write_blob",
]
