"""``lucid server`` + ``lucid serve``: a deployment triggered through the Prefect REST API.

The test starts its own Prefect server on 127.0.0.1 (temporary PREFECT_HOME), serves LUCID's
deployments against it, presses the UI's Run button (``POST /api/deployments/{id}/create_flow_run``)
and waits for the run's final state; then it stops both processes.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

LUCID = [sys.executable, "-m", "flows.cli.main"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait(fn, timeout: float, what: str, proc=None):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if proc is not None and proc.poll() is not None:
            raise AssertionError(f"{what}: process exited with {proc.returncode}")
        try:
            out = fn()
            if out:
                return out
        except httpx.HTTPError:
            pass
        time.sleep(0.5)
    raise AssertionError(f"timed out waiting for {what}")


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.terminate()
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()


def _start_server(sets: list[str], env: dict, cwd: Path, log_path: Path, port: int) -> subprocess.Popen:
    """`lucid server` on 127.0.0.1:``port`` in its own session (``_stop`` ends it), output to
    ``log_path``; returns once ``/api/health`` answers (at most 120 s)."""
    log = open(log_path, "w")
    proc = subprocess.Popen(LUCID + ["server"] + sets, env=env, cwd=cwd, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)
    log.close()  # the child holds its own copy
    try:
        _wait(lambda: httpx.get(f"http://127.0.0.1:{port}/api/health", timeout=5).status_code == 200, 120,
              "server health", proc)
    except BaseException:
        _stop(proc)
        raise
    return proc


def _final_state(api: str, run_id: str, timeout: float = 150.0) -> dict:
    def done():
        fr = httpx.get(f"{api}/flow_runs/{run_id}", timeout=10).json()
        st = fr.get("state") or {}
        return st if st.get("type") in ("COMPLETED", "FAILED", "CRASHED", "CANCELLED") else None

    return _wait(done, timeout, f"flow run {run_id}")


def _create_flow_run(api: str, deployment_id: str, body: dict | None = None, timeout: float = 90.0) -> dict:
    """POST create_flow_run; a 503 (the SQLite database busy while `serve` writes) is retried."""
    end = time.monotonic() + timeout
    while True:
        resp = httpx.post(f"{api}/deployments/{deployment_id}/create_flow_run", json=body or {}, timeout=30)
        if resp.status_code in (200, 201):
            return resp.json()
        if resp.status_code != 503 or time.monotonic() > end:
            raise AssertionError(f"create_flow_run: {resp.status_code} {resp.text[:2000]}")
        time.sleep(1.0)


@pytest.mark.slow
def test_deployment_triggered_through_rest_api(tmp_path):
    port = _free_port()
    api = f"http://127.0.0.1:{port}/api"
    env = dict(os.environ)
    env.update({
        "PREFECT_HOME": str(tmp_path / "prefect_home"),
        "PREFECT_LOCAL_STORAGE_PATH": str(tmp_path / "prefect_home" / "results"),
        "PREFECT_RUNNER_POLL_FREQUENCY": "1",
        "PREFECT_SERVER_ANALYTICS_ENABLED": "false",
        # SQLite under a loaded 2-core CI machine: give busy transactions time instead of a 503.
        "PREFECT_SERVER_DATABASE_TIMEOUT": "60",
        "PREFECT_API_DATABASE_TIMEOUT": "60",
    })
    env.pop("PREFECT_API_URL", None)
    sets = ["--set", f"pipeline.server_port={port}", "--set", f"pipeline.data_dir={tmp_path / 'data'}",
            "--set", f"pipeline.lake_root={tmp_path / 'lake'}", "--set", f"pipeline.inbox_dir={tmp_path / 'inbox'}"]
    logs = tmp_path / "logs"
    logs.mkdir()
    server = subprocess.Popen(LUCID + ["server"] + sets, env=env, cwd=tmp_path,
                              stdout=open(logs / "server.log", "w"), stderr=subprocess.STDOUT,
                              start_new_session=True)
    serve = None
    try:
        _wait(lambda: httpx.get(f"{api}/health", timeout=5).status_code == 200, 120, "server health", server)
        env_serve = dict(env, PREFECT_API_URL=api)
        serve = subprocess.Popen(LUCID + ["serve"] + sets, env=env_serve, cwd=Path(__file__).parents[2],
                                 stdout=open(logs / "serve.log", "w"), stderr=subprocess.STDOUT,
                                 start_new_session=True)

        def deployment():
            r = httpx.get(f"{api}/deployments/name/convert_inbox/batch-convert", timeout=10)
            return r.json() if r.status_code == 200 else None

        dep = _wait(deployment, 120, "batch-convert deployment", serve)
        crons = [s["schedule"].get("cron") for s in dep.get("schedules", [])]
        assert "*/30 * * * *" in crons  # pipeline.convert_cron
        # Every flow LUCID ships is deployed, runnable from the UI.
        # `serve` registers the deployments one after another: wait for all of them.
        def names():
            got = {d["name"] for d in httpx.post(f"{api}/deployments/filter", json={}, timeout=10).json()}
            return got if {"batch-convert", "convert-scene"} <= got else None

        assert _wait(names, 120, "every deployment", serve)

        # The UI's Run button.
        run = _create_flow_run(api, dep["id"])
        st = _final_state(api, run["id"])
        assert st["type"] == "COMPLETED", (st, (logs / "serve.log").read_text()[-3000:])
        assert (tmp_path / "inbox").is_dir()  # the run used the served config

        # Bad input from the UI: a malformed config override fails the run with a clear message.
        bad = _create_flow_run(api, dep["id"], body={"parameters": {"sets": ["pipeline.no_such_key=1"]}})
        st = _final_state(api, bad["id"])
        assert st["type"] == "FAILED"
        assert "no_such_key" in (st.get("message") or "") + (logs / "serve.log").read_text()
    finally:
        if serve is not None:
            _stop(serve)
        _stop(server)
    assert server.poll() is not None and (serve is None or serve.poll() is not None)
