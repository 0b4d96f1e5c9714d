"""The operator's console through the REST API the Prefect UI uses (issue 15, "Must show").

A real Prefect server on 127.0.0.1 (``lucid server``, temporary PREFECT_HOME, free port) and
``lucid serve --only evaluate_config`` against a lake holding a tiny grid twin (no Sionna). The
test presses the UI's Run button (``POST /api/deployments/{id}/create_flow_run``), waits for the
run, and reads back what the UI shows: the run form's parameter schema (descriptions, no internal
parameters), the run's INFO logs and its result artifacts; then a run with a bad parameter, whose
logs carry the one-line reason exactly once at ERROR and no traceback at ERROR.
"""

from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

import httpx
import pytest

from test_pipeline_deploy import LUCID, _create_flow_run, _final_state, _free_port, _start_server, _stop, _wait
from ui_fixtures import write_grid_radio_map

REPO = Path(__file__).parents[2]


def _logs(api: str, run_id: str) -> list[dict]:
    body = {"logs": {"flow_run_id": {"any_": [run_id]}}, "sort": "TIMESTAMP_ASC", "limit": 200}
    return httpx.post(f"{api}/logs/filter", json=body, timeout=10).json()


def _settled_logs(api: str, run_id: str) -> list[dict]:
    """The run's logs once the flow engine's last record ("Finished in state ...", no task run) has
    arrived. A task run's own "Finished in state" line comes earlier and is not enough."""
    def flow_done(lg: list[dict]) -> bool:
        return any(x.get("task_run_id") is None and x["message"].startswith("Finished in state") for x in lg)

    return _wait(lambda: (lambda lg: lg if flow_done(lg) else None)(_logs(api, run_id)), 30, f"logs of {run_id}")


@pytest.mark.slow
def test_operator_console_over_rest(tmp_path):
    port = _free_port()
    api = f"http://127.0.0.1:{port}/api"
    rid = write_grid_radio_map(str(tmp_path / "lake"))
    env = dict(os.environ)
    env.update({"PREFECT_HOME": str(tmp_path / "prefect_home"), "PREFECT_RUNNER_POLL_FREQUENCY": "1",
                "PREFECT_LOCAL_STORAGE_PATH": str(tmp_path / "prefect_home" / "results"),
                "PREFECT_SERVER_ANALYTICS_ENABLED": "false", "PREFECT_SERVER_DATABASE_TIMEOUT": "60",
                "PREFECT_API_DATABASE_TIMEOUT": "60"})
    env.pop("PREFECT_API_URL", None)
    env.pop("PREFECT_LOGGING_LEVEL", None)  # the CLI's own default (INFO to the API) is under test
    sets = ["--set", f"pipeline.server_port={port}", "--set", f"pipeline.data_dir={tmp_path / 'data'}",
            "--set", f"pipeline.lake_root={tmp_path / 'lake'}"]
    logs_dir = tmp_path / "logs"
    logs_dir.mkdir()
    server = _start_server(sets, env, tmp_path, logs_dir / "server.log", port)
    serve = None
    try:
        # the UI page must ask this server's API, not the default port's
        assert httpx.get(f"http://127.0.0.1:{port}/ui-settings", timeout=5).json()["api_url"] == api
        serve = subprocess.Popen(LUCID + ["serve", "--only", "evaluate_config"] + sets, env=dict(env, PREFECT_API_URL=api),
                                 cwd=REPO, stdout=open(logs_dir / "serve.log", "w"), stderr=subprocess.STDOUT,
                                 start_new_session=True)

        def deployment():
            r = httpx.get(f"{api}/deployments/name/evaluate_config/evaluate-config", timeout=10)
            return r.json() if r.status_code == 200 else None

        dep = _wait(deployment, 120, "evaluate-config deployment", serve)
        # The run form: every parameter described, internal ones hidden, Optional ones typed.
        props = dep["parameter_openapi_schema"]["properties"]
        assert {"radio_map_id", "robots", "rate_mbps", "planner", "seed", "starts", "goals"} == set(props)
        assert all(p.get("description") for p in props.values()), props
        assert props["robots"]["type"] == "integer" and "default" not in props["robots"]
        # the served config travels as deployment defaults, outside the form
        assert f"pipeline.lake_root={tmp_path / 'lake'}" in dep["parameters"]["sets"], dep["parameters"]

        run = _create_flow_run(api, dep["id"], {"parameters": {"radio_map_id": rid, "robots": 2, "rate_mbps": 3.0,
                                                               "planner": "wcbs"}})
        st = _final_state(api, run["id"])
        assert st["type"] == "COMPLETED", (st, (logs_dir / "serve.log").read_text()[-3000:])
        logs = _settled_logs(api, run["id"])
        info = [lg["message"] for lg in logs if lg["level"] == 20]
        assert any("2 robots at 3 Mbit/s with wcbs" in m for m in info), info
        assert any(m.startswith("evaluated: verified") for m in info), info
        arts = httpx.post(f"{api}/artifacts/filter", json={"artifacts": {"flow_run_id": {"any_": [run["id"]]}}},
                          timeout=10).json()
        by_type = {a["type"]: a for a in arts}
        assert set(by_type) == {"table", "markdown"}, arts
        table = by_type["table"]["data"]
        table = __import__("json").loads(table) if isinstance(table, str) else table
        assert table[0]["verified"] is True and table[0]["robots"] == 2 and table[0]["rate_mbps"] == 3.0
        assert "data:image/png;base64," in by_type["markdown"]["data"]
        assert by_type["table"]["key"] == "evaluate-config"

        # A bad parameter from the UI: the one-line reason once at ERROR, no traceback at ERROR.
        bad = _create_flow_run(api, dep["id"], {"parameters": {"radio_map_id": "no-such-map", "robots": 2}})
        st = _final_state(api, bad["id"])
        assert st["type"] == "FAILED" and st["message"].startswith("radio_map_id: no twin or radio map named 'no-such-map'"), st
        errors = [lg["message"] for lg in _settled_logs(api, bad["id"]) if lg["level"] >= 40]
        assert errors == [st["message"]], errors
    finally:
        if serve is not None:
            _stop(serve)
        _stop(server)
    assert server.poll() is not None and (serve is None or serve.poll() is not None)
