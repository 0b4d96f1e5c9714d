"""Phase III for real: a generated warehouse (two short rack rows) converted and ray-traced, then a
requests file whose second phase moves a rack row. The edit is applied to the twin's source
stage, converted and traced again (cheap ray tracing), registered in the lake, and cached: a
second derivation recomputes nothing. The baselines plan on the old twin, run on the new one.
(The slow test of this module: about a minute on two idle cores.)"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from lucid_core.errors import LucidInputError

LAYOUT = {"width": 26, "depth": 16, "rows": 2, "bays": 3, "levels": 1, "staging_blocks": 0, "office": [5, 4, 3]}
CHEAP = ["radio.samples_per_tx=30000", "radio.max_depth=2", "nav.heightmap_cell_m=0.2", "eval.plan_time_limit_s=10",
         "planner.time_limit_s=10", "rrm.bandwidth_hz=5e6"]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    from lucid_core.config import load_config
    from lucid_core.lake import Lake
    from lucid_core.scene.generator import generate_warehouse
    from lucid_core.stages import build_twin, convert_scene, register

    root = tmp_path_factory.mktemp("phases_edit")
    generate_warehouse(root / "wh", size="small", seed=0, layout=LAYOUT)
    cfg = load_config(None, [f"pipeline.data_dir={root / 'data'}", *CHEAP])
    lake = Lake.from_config(cfg)
    conv = convert_scene(cfg, root / "wh" / "warehouse.usda", root / "twin", name="tiny")
    register(lake, conv.rows)
    built = build_twin(cfg, lake, root / "twin", twin_id=conv.twin_id, scene_id=conv.scene_id)
    register(lake, built.rows)
    return cfg, lake, built.row


def test_phase_three_edits_reconverts_retraces_and_caches(tiny):
    from lucid_core.eval.phases import parse_requests, run_phases
    from lucid_core.eval.phases.edited_twin import derive_edited_twin

    cfg, lake, base = tiny
    reqs = parse_requests("Deploy 3 robots with the highest possible throughput.\n"
                          "[edit move-rack 2 2 0] The scene changed to {scene} (rack row 2 was moved); keep all "
                          "robots running at the highest rate it allows.\n")
    run = run_phases(cfg, "tiny", reqs)
    assert len(run.scenes) == 2
    (n0, rid0), (n1, rid1) = run.scenes.items()
    assert rid0 == base["radio_map_id"] and rid1 != rid0
    new = lake.get("radio_maps", radio_map_id=rid1)
    assert new["twin_id"] != base["twin_id"] and new["bs_positions_m"] == base["bs_positions_m"]  # APs stay
    twin = lake.get("twins", twin_id=new["twin_id"])
    scene = lake.get("scenes", scene_id=twin["scene_id"])
    gt = json.loads((Path(scene["source_uri"]).parent / "ground_truth.json").read_text())
    assert gt["edits"] == [{"op": "move_rack", "row": 2, "dx": 2.0, "dy": 0.0}]  # a real edit of the stage
    t2 = json.loads(run.turns[1]["parsed_json"])
    # the state already moved to the edited twin before the request was read, so naming it names the
    # current scene: null by the blind sets' convention ("naming the current scene is null"); the turn
    # and the state after it are on the edited twin either way
    assert t2["scene"] in (None, n1) and run.turns[1]["scene"] == n1
    assert json.loads(run.turns[1]["state_after_json"])["scene"] == n1
    by = {r["design"]: r for r in run.rows if r["phase"] == 2}
    assert by["lucid"]["plan_radio_map_id"] == rid1 and by["lucid"]["radio_map_id"] == rid1
    for d in ("separated", "fixed"):  # no scene update: the old plan, executed on the new channel
        assert by[d]["plan_radio_map_id"] == rid0 and by[d]["radio_map_id"] == rid1
    first = {r["design"]: r for r in run.rows if r["phase"] == 1}
    # Separated keeps the old twin's operating point in the edit phase
    assert (by["separated"]["chosen_robots"], by["separated"]["chosen_rate_mbps"]) == \
        (first["lucid"]["chosen_robots"], first["lucid"]["chosen_rate_mbps"])
    # same inputs: the edited stage, the twin and its radio maps are reused, nothing recomputed
    said: list[str] = []
    twins, maps = lake.count("twins"), lake.count("radio_maps")
    again = derive_edited_twin(cfg, lake, base, list(reqs[1].edits), say=said.append)
    assert again["radio_map_id"] == rid1 and lake.count("twins") == twins and lake.count("radio_maps") == maps
    assert any("cached twin" in s for s in said) and any("radio maps: cached" in s for s in said)


def test_an_impossible_edit_is_refused_naming_the_requests(tiny):
    from lucid_core.eval.phases import parse_requests, run_phases

    cfg, _, _ = tiny
    with pytest.raises(LucidInputError, match="--requests: edit move-rack 9"):
        run_phases(cfg, "tiny", parse_requests("[edit move-rack 9 1 0] The scene changed.\n"))
