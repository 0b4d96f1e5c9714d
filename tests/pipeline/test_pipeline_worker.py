"""``lucid deploy`` + ``lucid worker``: deployments on a Prefect process work pool, run by a worker.

The test starts its own Prefect server on 127.0.0.1 (temporary PREFECT_HOME), registers the
``generate-samples`` deployment to a work pool with ``lucid deploy``, starts ``lucid worker`` on
that pool, triggers a run through the REST API and finds its rows in the lake; then it stops both
processes. Also: ``lucid deploy`` without a server fails with one line naming the URL.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import httpx
import pytest
from test_pipeline_deploy import LUCID, _create_flow_run, _final_state, _free_port, _start_server, _stop
from ui_fixtures import write_grid_radio_map

from lucid_core.lake import Lake

REPO = Path(__file__).parents[2]


def _env(tmp_path: Path) -> dict:
    env = dict(os.environ)
    env.update({"PREFECT_HOME": str(tmp_path / "prefect_home"),
                "PREFECT_LOCAL_STORAGE_PATH": str(tmp_path / "prefect_home" / "results"),
                "PREFECT_WORKER_QUERY_SECONDS": "1", "PREFECT_SERVER_ANALYTICS_ENABLED": "false",
                "PREFECT_SERVER_DATABASE_TIMEOUT": "60", "PREFECT_API_DATABASE_TIMEOUT": "60"})
    env.pop("PREFECT_API_URL", None)
    return env


def test_deploy_without_server_names_the_url(tmp_path):
    port = _free_port()
    r = subprocess.run(LUCID + ["deploy", "--set", f"pipeline.server_port={port}",
                                "--set", f"pipeline.data_dir={tmp_path / 'data'}"],
                       env=_env(tmp_path), cwd=REPO, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr[-2000:]
    assert f"no Prefect server at http://127.0.0.1:{port}/api" in r.stdout + r.stderr


@pytest.mark.slow
def test_worker_runs_a_deployment_from_the_pool(tmp_path):
    port = _free_port()
    api = f"http://127.0.0.1:{port}/api"
    env = _env(tmp_path)
    rid = write_grid_radio_map(str(tmp_path / "lake"))
    sets = ["--set", f"pipeline.server_port={port}", "--set", f"pipeline.data_dir={tmp_path / 'data'}",
            "--set", f"pipeline.lake_root={tmp_path / 'lake'}", "--set", "pipeline.work_pool=lucid-test",
            "--set", "surrogate.samples.robots_min=2", "--set", "surrogate.samples.robots_max=3"]
    logs = tmp_path / "logs"
    logs.mkdir()
    server = _start_server(sets, env, tmp_path, logs / "server.log", port)
    worker = None
    try:
        env_api = dict(env, PREFECT_API_URL=api)
        r = subprocess.run(LUCID + ["deploy", "--json", "--only", "generate_samples"] + sets,
                           env=env_api, cwd=REPO, capture_output=True, text=True, timeout=180)
        assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
        assert '"generate_samples/generate-samples"' in r.stdout and '"lucid-test"' in r.stdout
        dep = httpx.get(f"{api}/deployments/name/generate_samples/generate-samples", timeout=10).json()
        assert dep["work_pool_name"] == "lucid-test"
        # nothing of the deploying machine's file system: the worker's own cwd and PYTHONPATH apply
        assert dep["job_variables"] == {"working_dir": "."}, dep["job_variables"]
        pool = httpx.get(f"{api}/work_pools/lucid-test", timeout=10).json()
        assert pool["type"] == "process"
        # the worker starts elsewhere (cwd: tmp_path): it imports the flows by module path
        worker = subprocess.Popen(LUCID[:1] + ["-m", "flows.cli.main", "worker", "--limit", "1"] + sets,
                                  env=dict(env_api, PYTHONPATH=str(REPO)), cwd=tmp_path,
                                  stdout=open(logs / "worker.log", "w"), stderr=subprocess.STDOUT,
                                  start_new_session=True)
        run = _create_flow_run(api, dep["id"], body={"parameters": {"radio_map_ids": [rid], "n": 4}})
        st = _final_state(api, run["id"], timeout=240)
        assert st["type"] == "COMPLETED", (st, (logs / "worker.log").read_text()[-3000:])
        assert Lake(str(tmp_path / "lake")).count("evaluations") == 4
    finally:
        if worker is not None:
            _stop(worker)
        _stop(server)
    assert server.poll() is not None and (worker is None or worker.poll() is not None)
