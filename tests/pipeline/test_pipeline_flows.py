"""Flows end to end on a small generated warehouse, under Prefect's test harness.

One module-scoped run of generate -> convert -> build twin (Sionna RT) -> scenario; the tests
then check the lake, that a second run executes no task body (every task run "Cached"), that
bad input fails the flow with a clear message and writes nothing, and that a flow that crashes
midway commits nothing and its rerun loses or duplicates no rows.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from lucid_core.errors import LucidInputError
from lucid_core.lake import Lake

pytestmark = pytest.mark.slow

TABLES = ("scenes", "assets", "twins", "radio_maps", "evaluations")


@pytest.fixture(scope="module")
def pipe(prefect_harness, tmp_path_factory):
    from flows._states import run_flow
    from flows.build_twin import build_twin
    from flows.convert_scene import convert_scene, generate_scene
    from flows.scenario import scenario

    root = tmp_path_factory.mktemp("pipe")
    sets = [f"pipeline.data_dir={root / 'data'}", f"pipeline.lake_root={root / 'lake'}",
            "radio.samples_per_tx=20000", "radio.cell_size_m=1.0", f"radio.drjit_cache_dir={root / 'drjit'}",
            "planner.time_limit_s=20"]
    runs = {}

    def run_all():
        out = {}
        out["gen"] = run_flow(generate_scene, out_dir=str(root / "scene"), size="small", seed=0, sets=sets)
        out["conv"] = run_flow(convert_scene, scene=out["gen"][0]["stage"], sets=sets)
        out["twin"] = run_flow(build_twin, twin_id=out["conv"][0]["twin_id"], sets=sets)
        out["scen"] = run_flow(scenario, radio_map_id=out["twin"][0]["radio_map_id"], planners=["cbs", "wcbs"],
                               robots=[4], rates_mbps=[3.0, 12.0], sets=sets)
        return out

    runs["first"] = run_all()
    lake = Lake(str(root / "lake"))
    runs["versions_after_first"] = {t: lake.version(t) for t in TABLES}
    runs["counts_after_first"] = {t: lake.count(t) for t in TABLES}
    runs["second"] = run_all()
    return {"root": root, "sets": sets, "lake": lake, **runs}


def test_flow_end_to_end_writes_every_table(pipe):
    lake = pipe["lake"]
    c = pipe["counts_after_first"]
    assert c["scenes"] == 1 and c["twins"] == 1 and c["radio_maps"] == 1
    assert c["assets"] >= 5
    assert c["evaluations"] == 4
    rm = lake.get("radio_maps", radio_map_id=pipe["first"]["twin"][0]["radio_map_id"])
    assert len(rm["bs_positions_m"]) == 4 and rm["n_nodes"] > 20
    assert lake.read_arrays(rm["tensor_uri"], rm["tensor_sha256"])["path_gain"].shape[0] == 4
    ev = lake.read("evaluations").to_pylist()
    assert {e["planner"] for e in ev} == {"cbs", "wcbs"}
    for e in ev:
        assert e["outcome"] in ("verified", "rrm_infeasible", "planner_failed")
        if e["planner"] == "wcbs" and e["outcome"] == "verified":
            assert e["rrm_infeasible_slots"] == 0
        if e["n_slots"]:
            arr = lake.read_arrays(e["rrm_uri"], e["rrm_sha256"])
            assert arr["power_psd"].shape == (e["n_slots"], 4)
    metrics = pipe["first"]["scen"][0]
    assert len(metrics) == 4 and all("rrm_infeasible_share" in m for m in metrics)


def test_second_run_executes_no_cached_task_body(pipe):
    for stage in ("gen", "conv", "twin", "scen"):
        first, second = pipe["first"][stage][1], pipe["second"][stage][1]
        assert sum(first.values()) > 0 and first.get("Completed", 0) > 0, (stage, first)
        assert set(second) == {"Cached"}, (stage, second)
        assert pipe["first"][stage][0] == pipe["second"][stage][0]
    lake = pipe["lake"]
    # Nothing was written twice: same row counts, not even a new table version.
    assert {t: lake.version(t) for t in TABLES} == pipe["versions_after_first"]
    assert {t: lake.count(t) for t in TABLES} == pipe["counts_after_first"]


def test_bad_input_fails_clearly_and_writes_nothing(pipe):
    from flows.convert_scene import convert_scene
    from flows.evaluate_config import evaluate_config

    lake, sets = pipe["lake"], pipe["sets"]
    before = {t: lake.version(t) for t in TABLES}
    with pytest.raises(LucidInputError, match="no such scene file"):
        convert_scene(scene=str(pipe["root"] / "missing.usda"), sets=sets)
    rid = pipe["first"]["twin"][0]["radio_map_id"]
    with pytest.raises(LucidInputError, match=r"problem.robots: cannot place 100000 robots"):
        evaluate_config(radio_map_id=rid, robots=100000, sets=sets)
    with pytest.raises(LucidInputError, match="radio_map_id"):
        evaluate_config(radio_map_id="nope", sets=sets)
    with pytest.raises(LucidInputError, match="rrm.rho_max"):
        evaluate_config(radio_map_id=rid, sets=sets + ["rrm.rho_max=-1"])
    assert {t: lake.version(t) for t in TABLES} == before


def test_crash_midway_then_rerun_no_duplicates_no_losses(pipe):
    from flows.scenario import scenario

    lake, sets = pipe["lake"], pipe["sets"]
    rid = pipe["first"]["twin"][0]["radio_map_id"]
    n0 = lake.count("evaluations")
    # The second evaluation cannot run (unknown planner): the flow fails after the first one ran.
    with pytest.raises(LucidInputError, match="planner"):
        scenario(radio_map_id=rid, planners=["cbs", "no-such-planner"], robots=[3], rates_mbps=[6.0], sets=sets)
    assert lake.count("evaluations") == n0  # all-or-nothing
    out = scenario(radio_map_id=rid, planners=["cbs", "wcbs"], robots=[3], rates_mbps=[6.0], sets=sets)
    ids = lake.read("evaluations", columns=["evaluation_id"]).column(0).to_pylist()
    assert len(ids) == len(set(ids)) == n0 + 2
    assert {m["evaluation_id"] for m in out} <= set(ids)
    scenario(radio_map_id=rid, planners=["cbs", "wcbs"], robots=[3], rates_mbps=[6.0], sets=sets)
    assert lake.count("evaluations") == n0 + 2


def test_evaluate_intent_on_the_twin_archives_intent_and_evaluations(pipe):
    from flows.evaluate_intent import evaluate_intent

    lake, sets = pipe["lake"], pipe["sets"]
    rid = pipe["first"]["twin"][0]["radio_map_id"]
    n0 = lake.count("evaluations")
    out = evaluate_intent(request="Can 3 robots each get 4 Mbps?", radio_map_id=rid,
                          state={"robots": 3, "rate_mbps": 4.0, "scene": rid}, sets=sets)
    assert out["verdict"]["verdict"] == "accepted", out["verdict"]
    assert out["search"]["n_evaluations"] >= 1
    assert lake.get("intents", intent_id=out["intent_id"])["guard_verdict"] == "accepted"
    rows = lake.read("evaluations", filters={"intent_id": out["intent_id"]}).to_pylist()
    assert len(rows) == out["search"]["n_evaluations"] and lake.count("evaluations") == n0 + len(rows)
    assert all(r["source"] == "evaluate_intent" for r in rows)
