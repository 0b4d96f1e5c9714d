"""MLflow as a tracking server: ``mlflow server`` over a SQL store, artifacts on the object store.

The server (``lucid mlflow --server``) keeps runs and the model registry in
``mlflow.backend_store_uri`` (SQLite file by default, any SQLAlchemy URL) and *proxies* artifacts
to ``mlflow.artifact_root`` (``--artifacts-destination``; a local folder or ``s3://bucket/prefix``),
so clients need only ``mlflow.tracking_uri = "http://host:port"`` and no object-store keys. For an
``s3://`` artifact root the server gets ``MLFLOW_S3_ENDPOINT_URL`` (``mlflow.s3_endpoint_url`` or
the lake's endpoint) and the lake's keys, and the bucket is probed before the server starts.
It listens on 127.0.0.1 only.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request
from dataclasses import dataclass

from lucid_core.errors import LucidInputError
from lucid_core.lake.objstore import S3Target, is_s3, option, probe


def is_server_uri(uri: str) -> bool:
    """Whether a tracking URI names a tracking server (http/https) rather than a local store."""
    return uri.startswith(("http://", "https://"))


def check_reachable(uri: str, timeout_s: float) -> None:
    """That the MLflow server at ``uri`` answers ``/health`` within ``timeout_s`` seconds, else
    ``LucidInputError`` naming the URI."""
    try:
        with urllib.request.urlopen(f"{uri.rstrip('/')}/health", timeout=timeout_s) as r:
            if r.status == 200:
                return
            why = f"HTTP {r.status}"
    except urllib.error.HTTPError as e:
        why = f"HTTP {e.code}"
    except (urllib.error.URLError, OSError) as e:  # refused, time-out, DNS
        why = type(getattr(e, "reason", e)).__name__
    raise LucidInputError("mlflow.tracking_uri", f"MLflow server {uri} is unreachable (time-out {timeout_s:g} s, "
                          f"mlflow.timeout_s): {why}")


def server_command(cfg, port: int | None = None) -> tuple[list[str], dict[str, str]]:
    """The ``mlflow server`` argv and environment for the config ``cfg`` (``LucidConfig``) on
    127.0.0.1:``port`` (default ``mlflow.port``). Local paths are made absolute and created; an
    ``s3://`` artifact root is probed (``pipeline.store_timeout_s``)."""
    m = cfg.mlflow
    art = m.artifact_root
    env = dict(os.environ)
    # MLflow 3's job executor (GenAI scorers, Huey workers) is unused by LUCID and costs start-up time
    env.setdefault("MLFLOW_SERVER_ENABLE_JOB_EXECUTION", "false")
    if is_s3(art):
        opts = dict(cfg.pipeline.lake_storage_options)
        if m.s3_endpoint_url:
            opts["AWS_ENDPOINT_URL"] = m.s3_endpoint_url
        target = S3Target.parse(art, opts)
        probe(target, cfg.pipeline.store_timeout_s, field="mlflow.artifact_root")
        env["MLFLOW_S3_ENDPOINT_URL"] = target.endpoint
        for var, names in (("AWS_ACCESS_KEY_ID", ("access_key_id",)), ("AWS_SECRET_ACCESS_KEY", ("secret_access_key",)),
                           ("AWS_SESSION_TOKEN", ("session_token", "token")), ("AWS_DEFAULT_REGION", ("region",))):
            v = option(opts, *names)
            if v:
                env[var] = v
    elif "://" not in art:
        art = os.path.abspath(art)
        os.makedirs(art, exist_ok=True)
    store = m.backend_store_uri  # after the probe: a bad artifact root creates nothing
    if store.startswith("sqlite:///"):
        path = os.path.abspath(store.removeprefix("sqlite:///"))
        os.makedirs(os.path.dirname(path), exist_ok=True)
        store = "sqlite:///" + path
    p = m.port if port is None else port
    argv = [sys.executable, "-m", "mlflow", "server", "--backend-store-uri", store, "--serve-artifacts",
            "--artifacts-destination", art, "--host", "127.0.0.1", "--port", str(p), "--workers", "1"]
    return argv, env


@dataclass
class MlflowServer:
    """A running ``mlflow server`` process and its tracking URI; ``stop()`` ends it."""

    proc: subprocess.Popen
    uri: str

    def stop(self, timeout_s: float = 20) -> None:
        """End the server and its workers (its own process group) and wait for it."""
        if self.proc.poll() is not None:
            return
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                return
            try:
                self.proc.wait(timeout_s)
                return
            except subprocess.TimeoutExpired:
                continue

    def __enter__(self) -> "MlflowServer":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def wait_ready(self, timeout_s: float = 120) -> "MlflowServer":
        """Wait (at most ``timeout_s`` s) until the server answers ``/health``; stop it and raise
        ``RuntimeError`` if it exits or does not answer in time."""
        t0 = time.monotonic()
        while time.monotonic() - t0 < timeout_s:
            if self.proc.poll() is not None:
                raise RuntimeError(f"mlflow server for {self.uri} exited with code {self.proc.returncode}")
            try:
                check_reachable(self.uri, 2)
                return self
            except LucidInputError:
                time.sleep(0.5)
        self.stop()
        raise RuntimeError(f"mlflow server on {self.uri} not ready after {timeout_s:g} s")
