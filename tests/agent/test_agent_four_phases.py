"""The four-phase session of docs/agent_four_phases.md (its exact requests) on synthetic scenes.

The real-twin run lives in the doc (minutes of wireless CBS); this checks in seconds that the same
four lines carry the state (count, rate, scene) from turn to turn and map to the paper's schemas,
with Phase III re-optimising the rate on the new scene (up or down, whatever the new scene gives).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from flows.cli.main import app

R = CliRunner()
PHASES = [
    "Deploy 10 robots with the highest possible throughput.",
    "Add 5 more robots, keep them all running even if each gets less bandwidth.",
    "The scene changed to wh_b (rack row 2 was moved); keep all robots running at the highest rate it allows.",
    "Now 15 Mbps is a must, run as many robots as that allows.",
]


def _run(tmp_path: Path, cap_a: float, cap_b: float) -> list[dict]:
    reqs = tmp_path / "phases.txt"
    reqs.write_text("\n".join(PHASES) + "\n")
    r = R.invoke(app, ["agent", "--json", "--scene", f"wh_a=synthetic:{cap_a:g}", "--scene",
                       f"wh_b=synthetic:{cap_b:g}", "--input", str(reqs)])
    assert r.exit_code == 0, r.output
    return [json.loads(x) for x in r.stdout.strip().splitlines() if x.startswith("{")]


@pytest.mark.parametrize("cap_b, phase3, phase4", [
    (120.0, (15, 8.0), (8, 15.0)),    # the new layout degrades the channel: the rate drops further
    (180.0, (15, 12.0), (12, 15.0)),  # the new layout helps: the rate goes back up
])
def test_four_phases_carry_state_and_reoptimise_on_the_new_scene(tmp_path, cap_b, phase3, phase4):
    turns = _run(tmp_path, 140.0, cap_b)
    assert [t["intent"]["verdict"] for t in turns] == ["accepted"] * 4
    assert [t["intent"]["schema"] for t in turns] == [
        "max_rate_fixed_count", "check_point", "max_rate_fixed_count", "max_count_fixed_rate"]
    chosen = [(t["search"]["robots"], t["search"]["rate_mbps"]) for t in turns]
    # cap 140 on wh_a: 10 robots -> 14 Mbps; 15 robots keep the count -> 9 Mbps (9.5 x 15 > 140)
    assert chosen[:2] == [(10, 14.0), (15, 9.0)]
    assert chosen[2] == phase3 and chosen[3] == phase4
    # the state each turn is read against is the previous turn's result
    for prev, cur in zip(turns, turns[1:]):
        assert cur["state_before"] == prev["state_after"]
    assert turns[2]["intent"]["robots"] == 15 and turns[2]["intent"]["scene"] == "wh_b"
    assert [t["state_after"]["scene"] for t in turns] == ["wh_a", "wh_a", "wh_b", "wh_b"]
    assert turns[3]["intent"]["robots"] == 15  # count searched downwards from the carried 15


@pytest.mark.parametrize("text", [
    "The scene changed to wh_b (rack rows 1 and 2 were moved); keep all robots running at the highest rate it allows.",
    "Racks 3, 4 and 5 moved, we are on scene wh_b now; keep all robots running at the highest rate it allows.",
])
def test_numbered_places_in_a_scene_change_are_labels_not_quantities(tmp_path, text):
    st = tmp_path / "state.json"
    st.write_text(json.dumps({"robots": 15, "rate_mbps": 9.0, "scene": "wh_a"}))
    r = R.invoke(app, ["intent", "--parse-only", "--json", "--state", str(st), "--scene", "wh_a=synthetic:1",
                       "--scene", "wh_b=synthetic:1", text])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout.strip().splitlines()[-1])
    assert (d["verdict"], d["schema"], d["robots"], d["scene"], d["ambiguous"]) == \
        ("accepted", "max_rate_fixed_count", 15, "wh_b", False)


def test_a_bare_number_after_a_scene_change_is_still_ambiguous(tmp_path):
    st = tmp_path / "state.json"
    st.write_text(json.dumps({"robots": 15, "rate_mbps": 9.0, "scene": "wh_a"}))
    r = R.invoke(app, ["intent", "--parse-only", "--json", "--state", str(st), "--scene", "wh_a=synthetic:1",
                       "--scene", "wh_b=synthetic:1", "rack row 2 moved to scene wh_b, run 12"])
    d = json.loads(r.stdout.strip().splitlines()[-1])
    assert d["verdict"] == "clarify" and d["ambiguous"]
