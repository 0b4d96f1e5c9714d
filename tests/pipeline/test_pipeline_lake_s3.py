"""Bad input of an S3 lake: an unreachable or silent endpoint, refused credentials and a missing
bucket each fail within ``pipeline.store_timeout_s`` with one line naming the endpoint, and write
nothing. Against moto's S3 server on 127.0.0.1 (``s3_server`` fixture)."""

from __future__ import annotations

import socket
import time

import pytest

from lucid_core.errors import LucidInputError
from lucid_core.lake import Lake
from lucid_core.lake.objstore import delta_options

ROW = {"intent_id": "i1", "request": "add 2 robots"}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _fails_fast(lake: Lake, match: str, within_s: float) -> str:
    t0 = time.monotonic()
    with pytest.raises(LucidInputError, match=match) as ei:
        lake.upsert("intents", [ROW])
    took = time.monotonic() - t0
    assert took < within_s, f"took {took:.1f} s"
    msg = str(ei.value)
    assert "\n" not in msg and lake.s3.endpoint in msg, msg
    return msg


def test_s3_unreachable_endpoint(s3_server):
    dead = f"http://127.0.0.1:{_free_port()}"  # nothing listens there
    lake = Lake("s3://bucket/lake", s3_server.storage_options(AWS_ENDPOINT_URL=dead), timeout_s=2)
    _fails_fast(lake, "unreachable", 4)


def test_s3_silent_endpoint_times_out(s3_server):
    """A server that accepts the connection and never answers: the time-out, not a hang."""
    with socket.socket() as srv:
        srv.bind(("127.0.0.1", 0))
        srv.listen(8)
        silent = f"http://127.0.0.1:{srv.getsockname()[1]}"
        lake = Lake("s3://bucket/lake", s3_server.storage_options(AWS_ENDPOINT_URL=silent), timeout_s=1.5)
        msg = _fails_fast(lake, "unreachable", 1.5 + 2.5)
    assert "1.5 s" in msg


def test_s3_wrong_credentials_write_nothing(s3_server):
    bucket = s3_server.new_bucket()
    lake = Lake(f"s3://{bucket}/lake", s3_server.storage_options(AWS_SECRET_ACCESS_KEY="wrong"), timeout_s=3)
    _fails_fast(lake, "refused the credentials", 5)
    bad_key = Lake(f"s3://{bucket}/lake", s3_server.storage_options(AWS_ACCESS_KEY_ID="AKIANOSUCHKEY0000000"))
    with pytest.raises(LucidInputError, match="refused the credentials"):
        bad_key.write_arrays("radio_maps", {"g": [1.0]})
    assert s3_server.client().list_objects_v2(Bucket=bucket).get("KeyCount", 0) == 0  # no partial write


def test_s3_missing_bucket_writes_nothing(s3_server):
    lake = Lake("s3://no-such-bucket-lucid/lake", s3_server.storage_options(), timeout_s=3)
    _fails_fast(lake, "bucket 'no-such-bucket-lucid' does not exist", 5)
    names = [b["Name"] for b in s3_server.client().list_buckets()["Buckets"]]
    assert "no-such-bucket-lucid" not in names


def test_s3_commit_protocol_is_conditional_put():
    assert delta_options({}, 10)["conditional_put"] == "etag"
    assert delta_options({}, 2.5)["connect_timeout"] == "2s"
    # a user's explicit choice stands (e.g. a store without conditional writes, one writer)
    opts = delta_options({"AWS_S3_ALLOW_UNSAFE_RENAME": "true"}, 10)
    assert "conditional_put" not in opts
    with pytest.raises(LucidInputError, match="AWS_ALLOW_HTTP"):
        Lake("s3://b/lake", {"AWS_ENDPOINT_URL": "http://127.0.0.1:9"})


def test_s3_cli_bad_store_is_one_line(s3_server):
    """``lucid lake count`` on a missing bucket: exit 2, one ``error:`` line naming the endpoint."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    from s3_server import LakeAt

    repo = Path(__file__).resolve().parents[2]
    at = LakeAt("s3", "s3://no-such-bucket-lucid/lake", s3_server.storage_options())
    sets = [x for s_ in at.sets() + ["pipeline.store_timeout_s=3"] for x in ("--set", s_)]
    p = subprocess.run([sys.executable, "-m", "flows.cli.main", "lake", "count", "intents", *sets], cwd=repo,
                       capture_output=True, text=True, timeout=120, env={**os.environ, "PYTHONPATH": str(repo)})
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert p.returncode == 2 and len(lines) == 1 and lines[0].startswith("error: "), (p.returncode, p.stderr[-2000:])
    assert "does not exist" in lines[0] and s3_server.endpoint in lines[0] and "Traceback" not in p.stdout
