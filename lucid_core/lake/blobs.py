"""Large arrays stored as files beside the Delta tables, addressed by content.

A blob is an ``.npz`` of named numpy arrays written to ``<lake root>/_files/<table>/<sha>.npz``;
the table row keeps its URI and SHA-256. Content addressing makes writes idempotent (the same
arrays land at the same path, a retried write rewrites nothing) and lets a reader verify what it
loaded. An ``s3://`` lake stores them through boto3 with the lake's own endpoint and credentials
(``objstore.S3Target``; one PUT is atomic, so no temporary name is needed); other paths go through
``pyarrow.fs``, so a local folder and other object stores (``gs://``, ...) behave alike.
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
from lucid_core.lake.objstore import S3Target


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


def write_blob(root: str, table: str, arrays: dict[str, np.ndarray], s3: S3Target | None = None,
               timeout_s: float = 10.0) -> BlobRef:
    """Write ``arrays`` as one ``.npz`` under ``root`` for ``table``; return its URI and hash.

    Idempotent: if a file with the same content hash exists it is not written again.
    Local writes go to a temporary name first and are renamed, so a crash leaves no partial blob.
    ``s3``: the lake's object store when ``root`` is ``s3://`` (``timeout_s``: its time-out, s).
    """
    if not arrays:
        raise LucidInputError("arrays", "a blob needs at least one array")
    data = _encode(arrays)
    sha = bytes_hash(data)
    base = root.rstrip("/")
    uri = f"{base}/_files/{table}/{sha[:2]}/{sha}.npz"
    if s3 is not None:
        _s3_put(s3, uri, data, timeout_s)
        return BlobRef(uri, sha)
    fs, path = _fs(uri)
    if fs.get_file_info(path).type == pafs.FileType.File:
        return BlobRef(uri if "://" in root else os.path.abspath(uri), sha)
    fs.create_dir(path.rsplit("/", 1)[0], recursive=True)
    tmp = f"{path}.{uuid.uuid4().hex}.tmp"
    with fs.open_output_stream(tmp) as f:
        f.write(data)
    fs.move(tmp, path)
    return BlobRef(uri if "://" in root else os.path.abspath(uri), sha)


def read_blob(uri: str, sha256: str | None = None, s3: S3Target | None = None,
              timeout_s: float = 10.0) -> dict[str, np.ndarray]:
    """Load the arrays of a blob; if ``sha256`` is given the bytes must match it. ``s3``: the
    object store of an ``s3://`` blob (``timeout_s``: its time-out, s)."""
    if s3 is not None:
        data = _s3_get(s3, uri, timeout_s)
    else:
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


def _s3_put(s3: S3Target, uri: str, data: bytes, timeout_s: float) -> None:
    from botocore.exceptions import ClientError

    client, key = s3.client(timeout_s), s3.key(uri)
    try:
        # create-only: the key is the content hash, so an object already there holds these bytes.
        # One conditional PUT, no HEAD first: AWS answers a HEAD on a missing key with 403, not 404,
        # when the policy grants Get/Put but not List.
        client.put_object(Bucket=s3.bucket, Key=key, Body=data, IfNoneMatch="*")
    except ClientError as e:
        status = e.response.get("ResponseMetadata", {}).get("HTTPStatusCode")
        if status == 412:  # PreconditionFailed: already there
            return
        if status == 409:  # ConditionalRequestConflict: a concurrent PUT of the same bytes won
            return
        if status == 403:
            raise LucidInputError("pipeline.lake_root", f"access denied writing {uri}") from None
        raise


def _s3_get(s3: S3Target, uri: str, timeout_s: float) -> bytes:
    from botocore.exceptions import ClientError

    try:
        return s3.client(timeout_s).get_object(Bucket=s3.bucket, Key=s3.key(uri))["Body"].read()
    except ClientError as e:
        status = e.response.get("ResponseMetadata", {}).get("HTTPStatusCode")
        if status == 404:
            raise LucidInputError("uri", f"no such blob: {uri}") from None
        if status == 403:  # a missing key without List rights, or no Get rights
            raise LucidInputError("uri", f"access denied or no such blob: {uri}") from None
        raise
