"""The ``evaluate_intent`` flow under Prefect's test harness on the stand-in scene
``synthetic:CAPACITY_MBPS`` (feasible iff robots x rate <= capacity): seconds, no twin."""

from __future__ import annotations

import json

import pytest

from lucid_core.lake import Lake


@pytest.fixture()
def sets(tmp_path):
    return [f"pipeline.data_dir={tmp_path / 'data'}", f"pipeline.lake_root={tmp_path / 'lake'}"]


def test_evaluate_intent_flow_synthetic(prefect_harness, sets, tmp_path):
    from flows.evaluate_intent import evaluate_intent

    state = {"robots": 10, "rate_mbps": 5.0, "scene": "synthetic:150"}
    out = evaluate_intent(request="Deploy 10 robots with the highest possible throughput.",
                          radio_map_id="synthetic:150", state=state, sets=sets)
    assert out["verdict"]["verdict"] == "accepted"
    assert (out["search"]["robots"], out["search"]["rate_mbps"]) == (10, 15.0)  # 10 x 15 <= 150 < 10 x next
    assert out["state"] == {"robots": 10, "rate_mbps": 15.0, "scene": "synthetic:150"}
    lake = Lake(str(tmp_path / "lake"))
    row = lake.get("intents", intent_id=out["intent_id"])
    assert row["guard_verdict"] == "accepted" and json.loads(row["parsed_json"])["verdict"] == "accepted"
    # a rerun archives the same intent once (same content, same id)
    again = evaluate_intent(request="Deploy 10 robots with the highest possible throughput.",
                            radio_map_id="synthetic:150", state=state, sets=sets)
    assert again["intent_id"] == out["intent_id"] and lake.count("intents") == 1


def test_evaluate_intent_flow_refused_request(prefect_harness, sets, tmp_path):
    from flows.evaluate_intent import evaluate_intent

    out = evaluate_intent(request="Deploy 100000 robots.", radio_map_id="synthetic:150", sets=sets)
    assert out["search"] is None and out["verdict"]["verdict"] != "accepted"
    assert Lake(str(tmp_path / "lake")).get("intents", intent_id=out["intent_id"])["guard_verdict"] != "accepted"


def test_evaluate_intent_flow_bad_synthetic_spec(prefect_harness, sets):
    from flows.evaluate_intent import evaluate_intent
    from lucid_core.errors import LucidInputError

    with pytest.raises(LucidInputError, match="radio_map_id"):
        evaluate_intent(request="Deploy 10 robots.", radio_map_id="synthetic:lots", sets=sets)
