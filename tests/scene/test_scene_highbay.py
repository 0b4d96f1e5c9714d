"""The ``highbay`` generator profile: registry, rack dimensions, AP deployment, fire wall, and the
APs' way from the stage metadata into the twin build (docs/twin_highbay.md)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.errors import LucidInputError
from lucid_core.scene.generator import generate_warehouse, get_profile, profile_names, register_profile
from lucid_core.scene.generator.highbay import PRESETS, access_points, make_highbay_layout

# a reduced small high-bay warehouse: 3 aisles of 3 bays, every other dimension as the preset
FAST = {"aisles": 3, "bays": 3}


@pytest.fixture(scope="module")
def hb_scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("hb") / "wh"
    gt = generate_warehouse(out, size="small", seed=0, profile="highbay", layout=FAST)
    return out, gt


def test_registry_lists_and_rejects():
    assert {"standard", "highbay"} <= set(profile_names())
    assert get_profile(None).name == "standard"
    with pytest.raises(LucidInputError, match="unknown generator profile 'castle'"):
        get_profile("castle")
    with pytest.raises(LucidInputError, match="sizes"):
        generate_warehouse("/tmp/never-written", size="paper", profile="highbay")


def test_a_profile_is_one_registered_function(tmp_path):
    calls = []

    @register_profile("unit_test_profile", sizes=("tiny",), description="test")
    def _gen(out_dir, size, seed, layout, progress, detail):
        calls.append((size, seed))
        return {"profile": "unit_test_profile"}

    assert generate_warehouse(tmp_path, size="tiny", seed=7, profile="unit_test_profile") == {"profile": "unit_test_profile"}
    assert calls == [("tiny", 7)]


@pytest.mark.parametrize("size", sorted(PRESETS))
def test_rack_heights_and_clearances_in_documented_range(size):
    lay = make_highbay_layout(size)
    # docs/twin_highbay.md: selective racking 9-12 m, beam pitch 1.5-2 m, 0.5-1 m between top load
    # and the roof structure, reach-truck aisle 2.8-3.5 m
    assert 9.0 <= lay.upright_height <= 12.0
    assert 9.0 <= lay.top_load <= 12.0
    assert 1.5 <= lay.level_pitch <= 2.0
    assert 0.5 <= lay.structure_z - lay.top_load <= 1.0
    assert 2.8 <= lay.aisle <= 3.5


@pytest.mark.parametrize("size", sorted(PRESETS))
def test_fewer_aps_than_aisles_mounted_over_aisles_above_the_load(size):
    lay = make_highbay_layout(size)
    aps = access_points(lay)
    storage = [a for a in aps if a["zone"] == "storage"]
    assert 1 <= len(storage) < lay.aisles and len(aps) < lay.aisles
    ys = lay.aisle_y()
    for a in storage:
        x, y, z = a["xyz"]
        assert y == pytest.approx(ys[a["aisle"]])          # over an aisle centre line
        assert lay.rack_x0 < x < lay.rack_x1
        assert lay.top_load < z < lay.structure_z        # above the load, under the roof structure
    xy = np.array([a["xyz"][:2] for a in storage])
    if len(xy) > 1:
        d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
        assert d[np.triu_indices(len(xy), 1)].min() >= 10.0


def test_bad_layout_is_a_one_line_error():
    with pytest.raises(LucidInputError, match="layout.level_pitch"):
        make_highbay_layout("small", {"level_pitch": 1.4})
    with pytest.raises(LucidInputError, match="layout.frobnicate"):
        make_highbay_layout("small", {"frobnicate": 1})


def test_generated_highbay_scene(hb_scene):
    from pxr import Sdf

    out, gt = hb_scene
    assert gt["profile"] == "highbay" and (out / "warehouse.usda").exists()
    mats = set(gt["assets"].values())
    assert {"metal", "chipboard", "glass", "plasterboard", "wood", "plywood", "vinyl_tile", "concrete"} <= mats
    for p in gt["assets"]:
        assert (out / p).exists(), p
    lay = make_highbay_layout("small", FAST)
    # rack frames are as tall as documented: read the frame asset's points back with Sdf
    frame = next(p for p in gt["assets"] if "RackFrame" in p)
    lay_f = Sdf.Layer.FindOrOpen(str(out / frame))
    z = max(max(v[2] for v in m.attributes["points"].default) for m in lay_f.rootPrims[0].nameChildren)
    assert z == pytest.approx(lay.upright_height, abs=0.01) and 9.0 <= z <= 12.0
    # a fire wall across the building, full height, concrete, with shutter openings
    walls = gt["layout"]["walls"]
    fw = next(w for w in walls if w["kind"] == "fire_wall")
    assert fw["material"] == "concrete" and fw["y_m"] == [0.0, gt["layout"]["building"]["depth"]]
    assert fw["height_m"] == pytest.approx(gt["layout"]["building"]["height"]) and len(fw["openings"]) == 2
    stage = Sdf.Layer.FindOrOpen(str(out / "warehouse.usda"))
    panels = stage.GetPrimAtPath("/World/Structure/FireWall").nameChildren
    wall_refs = {c.referenceList.prependedItems[0].assetPath for c in panels if c.name.startswith("Panel_")}
    assert wall_refs and all(gt["assets"][r[2:]] == "concrete" for r in wall_refs)
    assert len([c for c in panels if c.name.startswith("Panel_")]) == int(round(fw["y_m"][1] / 5.0))
    # the APs are in the stage metadata, as in the ground truth
    aps = [list(v) for v in stage.customLayerData["lucid:accessPoints"]]
    assert np.allclose(aps, [a["xyz"] for a in gt["access_points"]])
    # deterministic
    assert gt["goods_positions"]["cartons"] > 0 and sum(gt["goods_positions"].values()) > 50


def test_access_points_flow_from_stage_to_twin_build(hb_scene, tmp_path):
    from lucid_core.radio.bs_layout import choose_bs_positions, twin_access_points
    from lucid_core.scene.usd_io import ingest_stage, stage_access_points

    out, gt = hb_scene
    aps = stage_access_points(ingest_stage(out / "warehouse.usda"))
    assert np.allclose(aps, [a["xyz"] for a in gt["access_points"]])
    (tmp_path / "report.json").write_text(json.dumps({"access_points": aps}))
    assert np.allclose(twin_access_points(tmp_path), aps)
    # order: --bs, then radio.bs_positions, then the scene's own APs, then the automatic layout
    assert choose_bs_positions([[1, 2, 3]], [[4, 5, 6]], tmp_path) == ([[1, 2, 3]], "--bs")
    assert choose_bs_positions(None, [[4, 5, 6]], tmp_path) == ([[4, 5, 6]], "radio.bs_positions")
    assert choose_bs_positions(None, [], tmp_path)[1] == "report.json access_points"
    assert choose_bs_positions(None, [], tmp_path / "nowhere") == (None, "auto")


def test_cli_profile_option(tmp_path):
    r = CliRunner().invoke(app, ["scene", "generate", "--out", str(tmp_path / "x"), "--profile", "castle"])
    assert r.exit_code == 2 and "error: --profile: unknown generator profile 'castle'" in r.output
    r = CliRunner().invoke(app, ["scene", "generate", "--out", str(tmp_path / "x"), "--profile", "highbay",
                                 "--size", "paper"])
    assert r.exit_code == 2 and "error: --size:" in r.output
    r = CliRunner().invoke(app, ["scene", "generate", "--out", str(tmp_path / "y"), "--profile", "highbay",
                                 "--layout", json.dumps(FAST), "--json"])
    assert r.exit_code == 0, r.output
    s = json.loads(r.stdout.strip().splitlines()[-1])
    assert s["profile"] == "highbay" and len(s["access_points"]) == 2
