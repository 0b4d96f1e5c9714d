"""MLflow as a tracking server (issue 19): ``lucid mlflow --server`` on 127.0.0.1 with a SQLite
backend store and artifacts on S3 (moto's server, ``s3_server`` fixture). Train a tiny
FastConfigNet, register it, set @champion and load it by alias, all through the server; the test
process holds no S3 keys (the server proxies artifacts). An unreachable server fails within
``mlflow.timeout_s`` with one line naming the URI."""

from __future__ import annotations

import os
import socket
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import featurize
from lucid_core.surrogate.mlflow_server import MlflowServer
from lucid_core.surrogate.synthetic import grid_twin

from surrogate_helpers import random_candidates, tiny_cfg

torch.set_num_threads(1)
REPO = Path(__file__).resolve().parents[2]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def mlflow_server(s3_server, tmp_path_factory):
    """``lucid mlflow --server`` (the CLI itself) on a free port; yields (server, bucket, db path)."""
    tmp = tmp_path_factory.mktemp("mlflow_server")
    bucket = s3_server.new_bucket()
    db = tmp / "server.db"
    opts = "{" + ", ".join(f'{k} = "{v}"' for k, v in s3_server.storage_options().items()) + "}"
    port = _free_port()
    sets = [f'mlflow.backend_store_uri="sqlite:///{db}"', f'mlflow.artifact_root="s3://{bucket}/mlartifacts"',
            f"pipeline.lake_storage_options={opts}", f'pipeline.data_dir="{tmp}"']
    argv = [sys.executable, "-m", "flows.cli.main", "mlflow", "--server", "--port", str(port)]
    argv += [x for s in sets for x in ("--set", s)]
    log = open(tmp / "server.log", "wb")
    proc = subprocess.Popen(argv, cwd=REPO, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                            env={**os.environ, "PYTHONPATH": str(REPO)})
    srv = MlflowServer(proc, f"http://127.0.0.1:{port}")
    try:
        srv.wait_ready(150)
    except RuntimeError:
        pytest.fail(f"server did not start: {(tmp / 'server.log').read_text()[-3000:]}")
    yield srv, bucket, db
    srv.stop()
    assert proc.poll() is not None


def _samples(n: int, seed: int):
    _, senv = grid_twin("ms", shape=(10, 12), n_bs=2)
    return [featurize(senv, c) for c in random_candidates(senv, n, seed=seed, label_fn=lambda i, r: i * r > 120e6)]


def test_mlflow_server_train_register_alias_load(mlflow_server, s3_server, tmp_path):
    from lucid_core.surrogate.registry import champion_version, load_registered
    from lucid_core.surrogate.retrain import train_log_promote

    srv, bucket, db = mlflow_server
    secrets = ("AWS_ACCESS_KEY_ID", "AWS_SECRET_ACCESS_KEY", "AWS_SESSION_TOKEN", "MLFLOW_S3_ENDPOINT_URL")
    assert not any(k in os.environ for k in secrets)  # this process holds no object-store keys
    cfg = tiny_cfg(None, [f'mlflow.tracking_uri="{srv.uri}"', f'pipeline.data_dir="{tmp_path}"'])
    assert load_registered(cfg.mlflow) is None  # empty registry through the server
    samples = _samples(48, 0)
    out = train_log_promote(samples, cfg)
    assert out["decision"] == "promoted" and out["reason"] == "no champion yet"
    reg = load_registered(cfg.mlflow)  # models:/fastconfignet@champion, downloaded through the server
    assert reg is not None and reg.version == out["version"] == str(champion_version(cfg.mlflow).version)
    assert np.allclose(reg.net.predict_failure(samples), out["_model"].predict_failure(samples), atol=1e-6)

    # the run, the version and the alias are rows of the server's SQLite store ...
    with sqlite3.connect(db) as con:
        assert con.execute("SELECT name FROM registered_models").fetchall() == [(cfg.mlflow.model_name,)]
        assert con.execute("SELECT alias, version FROM registered_model_aliases").fetchall() == [
            (cfg.mlflow.alias, int(out["version"]))]
    # ... and the model's files are objects in the bucket
    keys = [o["Key"] for o in s3_server.client().list_objects_v2(Bucket=bucket)["Contents"]]
    assert all(k.startswith("mlartifacts/") for k in keys)
    assert any(k.endswith("/state_dict.pt") for k in keys) and any(k.endswith("/MLmodel") for k in keys)
    assert any(k.endswith("test_ids.json") for k in keys)
    assert not (tmp_path / "mlartifacts").exists()  # nothing written locally by the client


def test_mlflow_server_unreachable_is_one_line(tmp_path):
    from lucid_core.surrogate.registry import load_registered

    dead = f"http://127.0.0.1:{_free_port()}"
    with socket.socket() as silent:  # accepts and never answers: the time-out, not a hang
        silent.bind(("127.0.0.1", 0))
        silent.listen(8)
        mute = f"http://127.0.0.1:{silent.getsockname()[1]}"
        for uri in (dead, mute):
            cfg = tiny_cfg(None, [f'mlflow.tracking_uri="{uri}"', "mlflow.timeout_s=1.5"])
            t0 = time.monotonic()
            with pytest.raises(LucidInputError, match="unreachable") as ei:
                load_registered(cfg.mlflow)
            assert time.monotonic() - t0 < 4
            assert uri in str(ei.value) and "\n" not in str(ei.value) and ei.value.field == "mlflow.tracking_uri"


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "flows.cli.main", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=180, env={**os.environ, "PYTHONPATH": str(REPO)})


def _one_line(p: subprocess.CompletedProcess) -> str:
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert p.returncode == 2 and len(lines) == 1 and lines[0].startswith("error: "), (p.returncode, p.stderr[-2000:])
    assert "Traceback" not in p.stdout
    return lines[0]


def test_mlflow_server_cli_bad_endpoints_are_one_line(s3_server, tmp_path):
    """``lucid surrogate predict`` against a dead tracking server: exit 2, one line naming the URI.
    ``lucid mlflow --server`` with an artifact bucket that does not exist fails before a server
    starts or a store is created (the core call, to spare a second CLI process)."""
    from lucid_core.surrogate.mlflow_server import server_command

    dead = f"http://127.0.0.1:{_free_port()}"
    (tmp_path / "c.json").write_text("{}")
    line = _one_line(_cli("surrogate", "predict", str(tmp_path / "c.json"), "--set", f'mlflow.tracking_uri="{dead}"',
                          "--set", "mlflow.timeout_s=2"))
    assert dead in line and "unreachable" in line
    cfg = tiny_cfg(None, ['mlflow.artifact_root="s3://no-such-bucket-lucid/ml"', f'pipeline.data_dir="{tmp_path}"'])
    cfg.pipeline.lake_storage_options = s3_server.storage_options()
    with pytest.raises(LucidInputError, match="no-such-bucket-lucid") as ei:
        server_command(cfg, _free_port())
    assert s3_server.endpoint in str(ei.value)
    assert not (tmp_path / "mlflow.db").exists()
