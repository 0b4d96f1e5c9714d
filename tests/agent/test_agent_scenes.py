"""``lucid_core.agent.scenes.SceneSet``: scene name -> spec -> evaluator (synthetic, grid, twin)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from lucid_core.agent.scenes import SceneSet, parse_scene_args
from lucid_core.config import load_config
from lucid_core.errors import LucidInputError
from lucid_core.eval.environment import grid_environment

MAP = Path(__file__).parents[1] / "planning" / "assets" / "warehouse_small.map"


def test_synthetic_scene_is_the_capacity_stand_in():
    sc = SceneSet.from_args(load_config(None, []), ["a=synthetic:100", "b=synthetic:40"])
    assert sc.names == ["a", "b"] and sc.any_synthetic and sc.node_count() is None
    ev = sc.evaluator()
    assert ev("a", 10, 10.0, True).feasible and not ev("b", 10, 10.0, True).feasible
    out = ev("b", 10, 10.0, False)
    assert (out.failure_mode, out.culprit, out.slot, out.outcome) == ("capacity", 9, 0, "synthetic_infeasible")


def test_grid_scene_is_the_mapf_environment():
    cfg = load_config(None, ["planner.analytic_wall_loss_db=5.0", "nav.cell_size_m=1.0"])
    sc = SceneSet(cfg, {"wh": f"grid:{MAP}@0:13,0:14"})
    env = sc.environment("wh")
    ref = grid_environment(cfg, MAP, (0, 13, 0, 14))
    assert env.channel.wall_loss_db == 5.0 and sc.node_count() == len(ref.graph.positions)
    pos = ref.graph.positions[::7]
    np.testing.assert_array_equal(env.channel.gains(pos), ref.channel.gains(pos))
    sc.prime(4)
    assert sc.evaluator()("wh", 2, 0.5, True).feasible  # two robots at 0.5 Mbit/s on a 13 x 14 floor


def test_bad_specs_name_the_field(tmp_path):
    cfg = load_config(None, [f"pipeline.lake_root={tmp_path / 'lake'}"])
    for items, msg in ((["nospec"], "NAME=SPEC"), (["a="], "empty"), (["a=synthetic:lots"], "number"),
                       (["a=synthetic:0"], "> 0")):
        with pytest.raises(LucidInputError, match=msg) as e:
            SceneSet.from_args(cfg, items).node_count()
        assert e.value.field == "--scene"
    with pytest.raises(LucidInputError, match="not found"):
        SceneSet(cfg, {"g": f"grid:{tmp_path}/none.map"}).node_count()
    with pytest.raises(LucidInputError) as e:  # not a grid, not synthetic: a twin in the (empty) lake
        SceneSet(cfg, {"t": "0123456789abcdef"}).node_count()
    assert e.value.field == "--scene" and "lake" in str(e.value)
    assert parse_scene_args([" a = synthetic:1 "]) == {"a": "synthetic:1"}
