"""The S3-compatible object store behind an ``s3://`` lake: its options, a probe, a client.

One set of options serves delta-rs (tables) and boto3 (array files and the probe): the
``pipeline.lake_storage_options`` dict, with keys as delta-rs / ``object_store`` name them
(``AWS_ENDPOINT_URL``, ``AWS_ACCESS_KEY_ID``, ``AWS_SECRET_ACCESS_KEY``, ``AWS_REGION``,
``AWS_ALLOW_HTTP``, ...; any case, with or without the ``AWS_`` prefix).

Concurrent writers: a Delta commit is a put-if-absent of ``_delta_log/<version>.json``. delta-rs
1.x does it with S3 conditional writes (``If-None-Match: *``; ``conditional_put = "etag"`` also
enables ``If-Match`` updates), which AWS S3, MinIO, R2 and moto's server implement; it dropped
the DynamoDB locking provider. ``delta_options`` sets ``conditional_put = "etag"`` explicitly
unless the user chose a commit protocol, so a change of library default cannot silently turn it
into an unsafe rename.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Mapping
from urllib.parse import urlparse

from lucid_core.errors import LucidInputError

S3_SCHEMES = ("s3", "s3a")
# options that choose how a commit is made atomic; if any is set, the user's choice stands
# (not the old aws_s3_locking_provider: delta-rs 1.x dropped the DynamoDB lock, so that key alone
# must not switch conditional put off)
_COMMIT_KEYS = ("conditional_put", "aws_conditional_put", "aws_s3_allow_unsafe_rename",
                "allow_unsafe_rename", "aws_copy_if_not_exists", "copy_if_not_exists")


def is_s3(uri: str) -> bool:
    """Whether ``uri`` names an S3(-compatible) location (``s3://`` or ``s3a://``)."""
    return urlparse(uri).scheme in S3_SCHEMES


def option(opts: Mapping[str, str], *names: str) -> str | None:
    """The first of ``names`` set in ``opts`` (any case, with or without ``aws_``), else None."""
    low = {k.lower(): v for k, v in opts.items()}
    for n in names:
        for k in (n, f"aws_{n}"):
            if low.get(k) not in (None, ""):
                return str(low[k])
    return None


@dataclass(frozen=True)
class S3Target:
    """Where an ``s3://`` URI lives: endpoint URL, bucket, key prefix, region and credentials."""

    endpoint: str
    bucket: str
    prefix: str
    region: str | None
    access_key: str | None
    secret_key: str | None
    session_token: str | None

    @classmethod
    def parse(cls, uri: str, opts: Mapping[str, str] | None) -> "S3Target":
        """The target of ``uri`` under delta-rs-style ``opts`` (no endpoint: AWS S3 of the region)."""
        u = urlparse(uri)
        if u.scheme not in S3_SCHEMES or not u.netloc:
            raise LucidInputError("pipeline.lake_root", f"{uri!r} is not an s3://bucket/prefix URI")
        opts = dict(opts or {})
        region = option(opts, "region", "default_region")
        endpoint = option(opts, "endpoint_url", "endpoint") or f"https://s3.{region or 'us-east-1'}.amazonaws.com"
        if endpoint.startswith("http://") and (option(opts, "allow_http") or "false").lower() != "true":
            raise LucidInputError("pipeline.lake_storage_options",
                                  f"endpoint {endpoint} is plain HTTP: set AWS_ALLOW_HTTP = \"true\" to allow it")
        return cls(endpoint.rstrip("/"), u.netloc, u.path.strip("/"), region, option(opts, "access_key_id"),
                   option(opts, "secret_access_key"), option(opts, "session_token", "token"))

    def client(self, timeout_s: float, attempts: int = 3) -> Any:
        """A boto3 S3 client for this target: ``timeout_s`` (s) to connect and per read, at most
        ``attempts`` tries per request. Cached: building one costs tens of ms, and they are
        thread-safe."""
        return _client(self, float(timeout_s), int(attempts))

    def key(self, uri: str) -> str:
        """The object key of ``uri`` (which must be in this target's bucket)."""
        u = urlparse(uri)
        if u.netloc != self.bucket:
            raise LucidInputError("uri", f"{uri} is not in bucket {self.bucket!r} of the lake")
        return u.path.lstrip("/")


@lru_cache(maxsize=32)
def _client(t: S3Target, timeout_s: float, attempts: int) -> Any:
    import boto3
    from botocore.config import Config

    cfg = Config(connect_timeout=timeout_s, read_timeout=timeout_s,
                 retries={"total_max_attempts": attempts, "mode": "standard"})
    return boto3.client("s3", endpoint_url=t.endpoint, region_name=t.region or "us-east-1",
                        aws_access_key_id=t.access_key, aws_secret_access_key=t.secret_key,
                        aws_session_token=t.session_token, config=cfg)


def delta_options(opts: Mapping[str, str] | None, timeout_s: float) -> dict[str, str]:
    """delta-rs storage options for an S3 lake: ``opts`` plus the commit protocol
    (``conditional_put = "etag"`` unless one was chosen) and time-outs of ``timeout_s`` seconds
    to connect and for retries (``connect_timeout``, ``retry_timeout``) unless given."""
    out = {str(k): str(v) for k, v in (opts or {}).items()}
    low = {k.lower() for k in out}
    if not low & set(_COMMIT_KEYS):
        out["conditional_put"] = "etag"
    for k in ("connect_timeout", "retry_timeout"):
        if k not in low:
            out[k] = f"{max(1, round(timeout_s))}s"
    return out


def probe(target: S3Target, timeout_s: float, field: str = "pipeline.lake_root") -> None:
    """Check within ``timeout_s`` seconds that the bucket exists and the credentials may read it;
    otherwise raise ``LucidInputError`` with one line naming the endpoint (``field``: the config
    key of the location; credentials are always ``pipeline.lake_storage_options``)."""
    from botocore.exceptions import (BotoCoreError, ClientError, ConnectionClosedError, EndpointConnectionError,
                                     NoCredentialsError, ReadTimeoutError, ConnectTimeoutError)

    where = f"object store {target.endpoint}"
    try:
        target.client(timeout_s, attempts=1).head_bucket(Bucket=target.bucket)
    except (EndpointConnectionError, ConnectTimeoutError, ReadTimeoutError, ConnectionClosedError) as e:
        raise LucidInputError(field, f"{where} is unreachable (time-out {timeout_s:g} s, "
                              f"pipeline.store_timeout_s): {type(e).__name__}") from None
    except NoCredentialsError:
        raise LucidInputError("pipeline.lake_storage_options", f"no credentials for {where}: set "
                              "AWS_ACCESS_KEY_ID and AWS_SECRET_ACCESS_KEY") from None
    except ClientError as e:
        code = str(e.response.get("Error", {}).get("Code", "")) or "?"
        status = e.response.get("ResponseMetadata", {}).get("HTTPStatusCode")
        if status == 404 or code in ("404", "NoSuchBucket"):
            raise LucidInputError(field, f"bucket {target.bucket!r} does not exist at {where}") from None
        if status in (401, 403) or code in ("403", "InvalidAccessKeyId", "SignatureDoesNotMatch", "AccessDenied"):
            raise LucidInputError("pipeline.lake_storage_options", f"{where} refused the credentials for bucket "
                                  f"{target.bucket!r} (HTTP {status}): check AWS_ACCESS_KEY_ID and "
                                  "AWS_SECRET_ACCESS_KEY") from None
        raise LucidInputError(field, f"{where} answered HTTP {status} ({code}) for bucket "
                              f"{target.bucket!r}") from None
    except BotoCoreError as e:
        raise LucidInputError(field, f"{where}: {type(e).__name__}: {e}") from None
