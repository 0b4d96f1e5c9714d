"""``lucid scene generate|edit|tag|info`` end to end through the CLI."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from flows.cli.main import app

runner = CliRunner()


def _json(res):
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout.strip().splitlines()[-1])


def test_generate_info_tag_edit(tmp_path, small_scene):
    out = tmp_path / "wh"
    g = _json(runner.invoke(app, ["scene", "generate", "--out", str(out), "--size", "small", "--seed", "3", "--json"]))
    assert g["assets"] > 20 and (out / "warehouse.usda").exists()
    info = _json(runner.invoke(app, ["scene", "info", str(out / "warehouse.usda"), "--json"]))
    assert set(info) == {"prims", "meshes", "vertices", "faces", "assets", "bbox", "implicit_gprims", "point_instances",
                         "instancers", "missing", "missing_assets"}
    assert info["implicit_gprims"] == {} and info["point_instances"] == 0 and info["missing"] == 0
    assert info["assets"] == g["assets"] and len(info["bbox"]) == 2 and info["bbox"][1][2] > 7
    tags = _json(runner.invoke(app, ["scene", "tag", str(out / "warehouse.usda"), "--json", "--cache", str(tmp_path / "c"),
                                     "--set", "scene.tagger=embedded"]))
    gt = json.loads((out / "ground_truth.json").read_text())["assets"]
    assert {a["asset"] for a in tags["assets"]} == set(gt)
    a0 = tags["assets"][0]
    assert set(a0) == {"asset", "material", "confidence", "backend", "prims", "needs_review", "source"}
    # the warehouse vocabulary is what the tagger knows: (almost) nothing asks for review
    assert sum(a["needs_review"] for a in tags["assets"]) <= 0.05 * len(gt)
    assert sum(a["material"] == gt[a["asset"]] for a in tags["assets"]) / len(gt) >= 0.95
    assert (out / "warehouse.tags.json").exists() and (out / "warehouse.tags.usda").exists()
    e = _json(runner.invoke(app, ["scene", "edit", str(out), "--move-rack", "1", "-0.5", "0", "--out", str(tmp_path / "e"),
                                  "--json"]))
    assert e["row"] == 1
    r = _json(runner.invoke(app, ["scene", "edit", str(out), "--remove-boxes", "0,0,12,18", "--out", str(tmp_path / "r"),
                                  "--json"]))
    assert r["removed"] >= 0


def test_bad_input_exit_2(tmp_path, small_scene):
    for args in (["scene", "info", str(tmp_path / "nope.usda")],
                 ["scene", "generate", "--out", str(tmp_path / "x"), "--size", "huge"],
                 ["scene", "generate", "--out", str(tmp_path / "x"), "--layout", '{"aisle": 1.0}'],
                 ["scene", "edit", str(small_scene), "--out", str(tmp_path / "y")],
                 ["scene", "edit", str(small_scene), "--remove-boxes", "1,2,3", "--out", str(tmp_path / "y")],
                 ["scene", "tag", str(small_scene), "--backend", "magic"]):
        res = runner.invoke(app, args)
        assert res.exit_code == 2, (args, res.output)
        assert "error:" in res.output


def test_generate_detail_levels(tmp_path):
    # same layout and placements, more render detail per asset (the fidelity study's --detail)
    faces = {}
    for d in (0, 1):
        out = tmp_path / f"d{d}"
        g = _json(runner.invoke(app, ["scene", "generate", "--out", str(out), "--size", "small", "--detail", str(d),
                                      "--json"]))
        gt = json.loads((out / "ground_truth.json").read_text())
        assert gt["detail"] == d
        faces[d] = _json(runner.invoke(app, ["scene", "info", str(out / "warehouse.usda"), "--json"]))["faces"]
        placements = g["placements"]
    assert faces[1] > 2 * faces[0] and placements > 100
    bad = runner.invoke(app, ["scene", "generate", "--out", str(tmp_path / "x"), "--detail", "3"])
    assert bad.exit_code != 0 and "detail" in bad.output
