"""Test-session environment: telemetry off, offline models, Dr.Jit on LLVM 19, isolated homes.

Set before any test module imports Prefect, MLflow or Dr.Jit. ``prefect_harness`` is a lazy
session fixture: only tests that ask for it start Prefect's temporary server (once per session).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest

from flows.cli.common import RUNTIME_ENV

_SESSION_TMP = Path(tempfile.mkdtemp(prefix="lucid-tests-"))

# The CLI's runtime defaults (telemetry off, offline models), forced on, then the test-only ones.
os.environ.update(RUNTIME_ENV)
os.environ.update(
    {
        "PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS": "90",
        # A temporary PREFECT_HOME: cached task results must not leak between test runs.
        "PREFECT_HOME": str(_SESSION_TMP / "prefect_home"),
        "PREFECT_LOCAL_STORAGE_PATH": str(_SESSION_TMP / "prefect_home" / "storage"),
    }
)
os.environ.setdefault("DRJIT_LIBLLVM_PATH", "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1")
os.environ.setdefault("DRJIT_CACHE_DIR", str(_SESSION_TMP / "drjit_cache"))
os.environ.pop("PREFECT_API_URL", None)

REPO_ROOT = Path(__file__).resolve().parents[1]
SHARED_BENCHMARKS = REPO_ROOT.parent / "shared" / "benchmarks"


@pytest.fixture(scope="session")
def session_tmp() -> Path:
    """A temporary folder shared by the whole test session."""
    return _SESSION_TMP


@pytest.fixture(scope="session")
def prefect_harness():
    """Prefect's test harness (temporary database and API server), started once per session."""
    from prefect.testing.utilities import prefect_test_harness

    with prefect_test_harness(server_startup_timeout=90):
        yield


@pytest.fixture(scope="session")
def s3_server():
    """moto's S3 server on 127.0.0.1 in its own process (``tests/s3_server.py``), once per session."""
    from s3_server import S3Server

    srv = S3Server().start()
    yield srv
    srv.stop()


@pytest.fixture(params=["local", "s3"])
def lake_root(request, tmp_path):
    """A fresh lake root: a local folder, or a new bucket on the session's moto S3 server."""
    from s3_server import LakeAt

    if request.param == "local":
        return LakeAt("local", str(tmp_path / "lake"), None)
    srv = request.getfixturevalue("s3_server")
    return LakeAt("s3", f"s3://{srv.new_bucket()}/lake", srv.storage_options())
