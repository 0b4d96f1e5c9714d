"""The Prefect UI as an operator's console, under Prefect's test harness (no Sionna: a grid twin).

- every deployment's run form: each parameter described, internal ones hidden, no ``null`` types;
- ``evaluate_config`` logs its stages at INFO and publishes its point as a table artifact and its
  radio map with trajectories as a markdown artifact (an embedded PNG);
- a bad parameter fails the run with the one-line reason once at ERROR and no traceback at ERROR,
  while a direct call still raises the ``LucidInputError``.
"""

from __future__ import annotations

import asyncio
import base64

import pytest

from lucid_core.errors import LucidInputError

from ui_fixtures import write_grid_radio_map

pytestmark = pytest.mark.slow


def test_every_deployment_form_is_described_and_hides_internals():
    from flows.deployments import DEPLOYMENTS, HIDDEN, build_deployments
    from lucid_core.config import load_config

    deps = build_deployments(load_config(None, []), config="conf/lucid.toml", sets=["planner.time_limit_s=5"])
    assert {d.name for d in deps} >= {"evaluate-config", "scenario", "build-twin", "convert-scene", "compare-designs"}
    assert len(deps) == len(DEPLOYMENTS)
    for d in deps:
        schema = d._parameter_openapi_schema.model_dump(exclude_unset=True)
        props = schema["properties"]
        assert not set(HIDDEN) & set(props), d.name
        assert d.parameters["sets"] == ["planner.time_limit_s=5"]  # the served config still reaches each run
        for name, p in props.items():
            assert p.get("description"), (d.name, name)
            assert "anyOf" not in p or all(a.get("type") != "null" for a in p["anyOf"]), (d.name, name)
            assert p.get("type") != "null" and not ("default" in p and p["default"] is None), (d.name, name)
    ev = next(d for d in deps if d.name == "evaluate-config")._parameter_openapi_schema
    assert ev.properties["robots"]["type"] == "integer" and "robots" not in ev.required
    assert ev.required == ["radio_map_id"]
    assert "lucid twin list" in ev.properties["radio_map_id"]["description"]


async def _read_back(flow_run_id):
    from prefect.client.orchestration import get_client
    from prefect.client.schemas.filters import ArtifactFilter, ArtifactFilterFlowRunId, LogFilter, LogFilterFlowRunId

    async with get_client() as client:
        logs = await client.read_logs(log_filter=LogFilter(flow_run_id=LogFilterFlowRunId(any_=[flow_run_id])))
        arts = await client.read_artifacts(
            artifact_filter=ArtifactFilter(flow_run_id=ArtifactFilterFlowRunId(any_=[flow_run_id])))
    return logs, arts


def _read_back_settled(flow_run_id, want_logs: int = 1, tries: int = 120):
    """Logs reach the API from a background worker, in batches: poll until the flow run's own last
    log ("Finished in state ...", no task run) has arrived. A task run's "Finished in state" line is not
    enough: CI once settled on it and missed the flow's later lines."""
    import time

    for _ in range(tries):
        logs, arts = asyncio.run(_read_back(flow_run_id))
        flow_done = any(lg.task_run_id is None and lg.message.startswith("Finished in state") for lg in logs)
        if len(logs) >= want_logs and flow_done:
            return logs, arts
        time.sleep(0.25)
    return logs, arts


def test_evaluate_config_logs_stages_and_publishes_artifacts(prefect_harness, tmp_path):
    from flows.evaluate_config import evaluate_config

    rid = write_grid_radio_map(str(tmp_path / "lake"))
    sets = [f"pipeline.lake_root={tmp_path / 'lake'}", f"pipeline.data_dir={tmp_path / 'data'}"]
    state = evaluate_config(radio_map_id=rid, robots=2, rate_mbps=3.0, planner="wcbs", seed=0, sets=sets,
                            return_state=True)
    out = state.result()
    assert out["verified"] and out["evaluation_id"]
    logs, arts = _read_back_settled(state.state_details.flow_run_id, want_logs=4)
    info = [lg.message for lg in logs if lg.level == 20]
    assert any("2 robots at 3 Mbit/s with wcbs" in m for m in info), info
    assert any(m.startswith("evaluated: verified") for m in info), info
    assert any(out["evaluation_id"][:12] in m and "archived" in m for m in info), info
    assert not [lg for lg in logs if lg.level >= 30], [lg.message for lg in logs if lg.level >= 30]

    by_type = {a.type: a for a in arts}
    assert set(by_type) == {"table", "markdown"}, [a.type for a in arts]
    table = by_type["table"].data
    table = __import__("json").loads(table) if isinstance(table, str) else table
    assert len(table) == 1
    row = table[0]
    assert row["verified"] is True and row["robots"] == 2 and row["rate_mbps"] == 3.0 and row["planner"] == "wcbs"
    assert row["evaluation_id"] == out["evaluation_id"] and row["mean_power_dbm"] < 30
    md = by_type["markdown"].data
    assert out["evaluation_id"] in md
    png = base64.b64decode(md.split("data:image/png;base64,", 1)[1].split(")", 1)[0])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and 2_000 < len(png) < 200_000
    assert (tmp_path / "data" / "figures" / "evaluations" / f"{out['evaluation_id']}.png").is_file()


def test_bad_parameter_fails_with_one_line_once(prefect_harness, tmp_path):
    from flows.evaluate_config import evaluate_config

    write_grid_radio_map(str(tmp_path / "lake"))
    sets = [f"pipeline.lake_root={tmp_path / 'lake'}", f"pipeline.data_dir={tmp_path / 'data'}"]
    state = evaluate_config(radio_map_id="no-such-map", robots=2, sets=sets, return_state=True)
    assert state.is_failed()
    assert state.message.startswith("radio_map_id: no twin or radio map named 'no-such-map'")
    with pytest.raises(LucidInputError, match="no twin or radio map named 'no-such-map'"):
        state.result()
    logs, arts = _read_back_settled(state.state_details.flow_run_id, want_logs=2)
    errors = [lg.message for lg in logs if lg.level >= 40]
    assert errors == [state.message], errors
    assert not any("Traceback" in m for m in errors)
    assert arts == []
    with pytest.raises(LucidInputError, match="radio_map_id"):  # a direct call raises, as before
        evaluate_config(radio_map_id="no-such-map", sets=sets)
