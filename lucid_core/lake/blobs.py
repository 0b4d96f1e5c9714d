"""Large arrays stored as files beside the Delta tables, addressed by content.

A blob is an ``.npz`` of named numpy arrays written to ``<lake root>/_files/<table>/<sha>.npz``;
the table row keeps its URI and SHA-256. Content addressing makes writes idempotent (the same
arrays land at the same path, a retried write rewrites nothing) and lets a reader verify what it
loaded. Paths go through ``pyarrow.fs`` so a local folder and an object store (``s3://``,
``gs://``, ...) behave alike.
"""

from __future__ import annotations

import io
import os
import uuid
from dataclasses import dataclass

import numpy as np
import pyarrow.fs as pafs

from lucid_core.errors import LucidInputError
from lucid_core.lake.hashing import bytes_hash


@dataclass(frozen=True)
class BlobRef:
    """Where a blob lives and its SHA-256 (hex) over the file bytes."""

    uri: str
    sha256: str


def _fs(uri: str) -> tuple[pafs.FileSystem, str]:
    if "://" not in uri:
        return pafs.LocalFileSystem(), os.path.abspath(uri)
    return pafs.FileSystem.from_uri(uri)


def _encode(arrays: dict[str, np.ndarray]) -> bytes:
    buf = io.BytesIO()
    # Uncompressed, fixed member order: identical arrays give identical bytes (and hash).
    np.savez(buf, **{k: np.asarray(arrays[k]) for k in sorted(arrays)})
    return buf.getvalue()


def write_blob(root: str, table: str, arrays: dict[str, np.ndarray]) -> BlobRef:
    """Write ``arrays`` as one ``.npz`` under ``root`` for ``table``; return its URI and hash.

    Idempotent: if a file with the same content hash exists it is not written again.
    Local writes go to a temporary name first and are renamed, so a crash leaves no partial blob.
    """
    if not arrays:
        raise LucidInputError("arrays", "a blob needs at least one array")
    data = _encode(arrays)
    sha = bytes_hash(data)
    base = root.rstrip("/")
    uri = f"{base}/_files/{table}/{sha[:2]}/{sha}.npz"
    fs, path = _fs(uri)
    if fs.get_file_info(path).type == pafs.FileType.File:
        return BlobRef(uri if "://" in root else os.path.abspath(uri), sha)
    fs.create_dir(path.rsplit("/", 1)[0], recursive=True)
    tmp = f"{path}.{uuid.uuid4().hex}.tmp"
    with fs.open_output_stream(tmp) as f:
        f.write(data)
    fs.move(tmp, path)
    return BlobRef(uri if "://" in root else os.path.abspath(uri), sha)


def read_blob(uri: str, sha256: str | None = None) -> dict[str, np.ndarray]:
    """Load the arrays of a blob; if ``sha256`` is given the bytes must match it."""
    fs, path = _fs(uri)
    try:
        with fs.open_input_stream(path) as f:
            data = f.read()
    except FileNotFoundError:
        raise LucidInputError("uri", f"no such blob: {uri}") from None
    if sha256 is not None and bytes_hash(data) != sha256:
        raise LucidInputError("sha256", f"blob {uri} does not match its recorded hash")
    with np.load(io.BytesIO(data), allow_pickle=False) as z:
        return {k: z[k] for k in z.files}
