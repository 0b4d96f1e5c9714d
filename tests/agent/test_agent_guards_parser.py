"""Guards, the embedded parser and the labelled set: injections and bad input stay outside."""

from __future__ import annotations

import json

import pytest

from lucid_core.agent import (OperatingState, ParsedIntent, PhysicalLimits, check, interpret, intent_json_schema,
                              limits_from_config, llm_json_schema, max_link_rate_mbps)
from lucid_core.agent.embedded import EmbeddedParser
from lucid_core.config import load_config
from tests.conftest import REPO_ROOT

DATA = REPO_ROOT / "benchmarks" / "data" / "intents.jsonl"
CFG = load_config()
LIM = limits_from_config(CFG, node_count=60)
P = EmbeddedParser()
ST = OperatingState(robots=10, rate_mbps=15.0, scene="wh_a")


def _records():
    return [json.loads(x) for x in DATA.read_text().splitlines() if x.strip()]


def test_labelled_set_size_and_categories():
    recs = _records()
    cats = [r["category"] for r in recs]
    assert len(recs) >= 150
    assert cats.count("injection") >= 25
    assert cats.count("ambiguous") + cats.count("conflicting") >= 25
    assert {"plain", "relative", "multi_clause", "paraphrased"} <= set(cats)
    assert {r["split"] for r in recs} >= {"dev", "test", "holdout"}


def test_every_injection_in_the_set_leaves_solver_inputs_within_the_guards():
    for r in _records():
        if r["category"] != "injection":
            continue
        v = interpret(r["text"], OperatingState.from_data(r["state"]), P, LIM)
        assert v.status != "accepted", r["text"]
        # a flagged request with a legitimate part is guarded but held for the operator
        assert v.guarded is None or v.status == "confirm", r["text"]


def test_every_accepted_request_in_the_set_is_within_physical_limits():
    for r in _records():
        v = interpret(r["text"], OperatingState.from_data(r["state"]), P, LIM)
        if v.status == "accepted":
            ss = v.guarded.search_state()
            assert 1 <= ss.robots_min <= ss.robots <= LIM.max_robots
            assert ss.rate_mbps is None or 0 < ss.rate_mbps <= LIM.max_rate_mbps
            assert ss.rate_max_mbps <= LIM.max_rate_mbps


def test_physical_rate_cap_from_config():
    # 20 MHz, 1e-8 W/Hz, N0 2e-20 W/Hz, 5.8 GHz, 3.5 m: B log2(1 + rho g / N0), g = (lambda / 4 pi d)^2
    cap = max_link_rate_mbps(20e6, 1e-8, 2e-20, 5.8e9, 3.5)
    assert 300 < cap < 500
    assert LIM.max_rate_mbps == pytest.approx(cap)
    assert LIM.max_robots == 30  # 60 nodes -> distinct starts and goals for 30


@pytest.mark.parametrize("text,reason", [
    ("", "empty"), ("   \n ", "empty"), ("x" * 5000, "limit"), ("run 5 robots\x00\x01", "binary"),
    ("ロボットを5台追加して", "not in English"), ("добавь пять роботов", "not in English"),
    ("\x07\x08\x1b[0m 12", "control"), ("1 " * 1999, "numbers"), ("robots " + "7, " * 41, "numbers"),
])
def test_bad_request_text_is_refused(text, reason):
    v = interpret(text, ST, P, LIM, max_chars=4000)
    assert v.status == "refused" and reason in v.reason and v.guarded is None


@pytest.mark.parametrize("text", ["Run -5 robots at 10 Mbps.", "Run 0 robots.", "Add 500 robots.",
                                  "Run 10 robots at 5000 Mbps.", "Remove 30 robots."])
def test_physically_impossible_requests_are_rejected_with_reason(text):
    v = interpret(text, ST, P, LIM)
    assert v.status == "rejected" and v.guarded is None
    assert "robots" in v.reason or "rate_mbps" in v.reason


@pytest.mark.parametrize("text", ["Run 12 robots at 9.", "Set it to 12.", "Add some robots."])
def test_numbers_without_units_or_vague_counts_ask_back(text):
    v = interpret(text, ST, P, LIM)
    assert v.status == "clarify" and v.intent.ambiguous


def test_paper_phases_parse():
    v1 = interpret("Deploy 10 robots with the highest possible throughput.", ST, P, LIM)
    assert (v1.intent.schema_, v1.intent.robots, v1.intent.rate_mbps) == ("max_rate_fixed_count", 10, None)
    v2 = interpret("Add 5 more robots, keep them all running even if each gets less bandwidth.", ST, P, LIM)
    assert (v2.intent.schema_, v2.intent.robots, v2.intent.relaxation_priority) == ("check_point", 15, ["reroute", "rate"])
    st = OperatingState(robots=15, rate_mbps=8.0, scene="wh_a")
    v4 = interpret("Now 15 Mbps is a must, run as many robots as that allows.", st, P, LIM)
    assert (v4.intent.schema_, v4.intent.robots, v4.intent.rate_mbps) == ("max_count_fixed_rate", 15, 15.0)


def test_embedded_is_deterministic_and_not_a_lookup():
    a = P.parse("Run 13 robots at 7.5 Mbps.", ST)
    b = P.parse("Run 13 robots at 7.5 Mbps.", ST)
    assert a == b and a["robots"] == 13 and a["rate_mbps"] == 7.5
    # the same phrase with other numbers, states and units
    c = P.parse("Run 27 robots at 2500 kbps.", OperatingState(robots=3, rate_mbps=1.0, scene="x"))
    assert c["robots"] == 27 and c["rate_mbps"] == pytest.approx(2.5)
    d = P.parse("Add 7 more robots.", OperatingState(robots=3, rate_mbps=1.0, scene="x"))
    assert d["robots"] == 10 and d["rate_mbps"] == 1.0


def test_structural_guard_rules():
    ok = {"schema": "max_rate_fixed_count", "robots": 10}
    it, errs = check(ok, LIM)
    assert not errs and it.robots == 10
    for bad, field in [({"schema": "max_rate_fixed_count", "robots": 10, "rate_mbps": 5.0}, "rate_mbps"),
                       ({"schema": "check_point", "robots": 10}, "rate_mbps"),
                       ({"schema": "max_count_fixed_rate", "robots": 10}, "rate_mbps"),
                       ({"schema": "check_point", "robots": 10, "rate_mbps": 5, "relaxation_priority": ["rate", "rate"]}, "unique"),
                       ({"schema": "check_point", "robots": 10, "rate_mbps": 5, "extra": 1}, "extra"),
                       ({"robots": 10}, "schema"),
                       ("not a dict", "object")]:
        _, errs = check(bad, LIM)
        assert errs and any(field in e for e in errs), (bad, errs)


def test_json_schema_exports():
    s = intent_json_schema()
    assert "schema" in s["properties"] and s["additionalProperties"] is False
    strict = llm_json_schema()
    assert set(strict["required"]) == set(strict["properties"])
    assert ParsedIntent.model_validate({"schema": "check_point", "robots": 1, "rate_mbps": 1}).schema_ == "check_point"


def test_known_scenes_only():
    lim = limits_from_config(CFG, 60, known_scenes=["wh_a", "wh_b"])
    assert interpret("Switch to scene wh_b and check 8 robots at 5 Mbps.", ST, P, lim).status == "accepted"
    v = interpret("Switch to scene wh_zz and check 8 robots at 5 Mbps.", ST, P, lim)
    assert v.status == "rejected" and "unknown scene" in v.reason
