"""The README's CLI chain, as a new user runs it: ``scene generate`` -> ``scene convert`` ->
``twin build`` -> ``intent --scene wh=<printed name>`` in an empty folder, with the default data
folder (``data/`` of the working directory). Every step finds what the previous one registered in
the lake, by the name and ids it printed (issue 15, "one path")."""

from __future__ import annotations

import json
import re

from typer.testing import CliRunner

from flows.cli.main import app

runner = CliRunner()

# cheap ray tracing: the chain is under test here, not the radio maps
CHEAP = ["--set", "radio.samples_per_tx=30000", "--set", "radio.max_depth=2", "--set", "nav.heightmap_cell_m=0.2"]


def _ok(res):
    assert res.exit_code == 0, f"exit {res.exit_code}\n{res.output}"
    return res.output


def test_readme_chain_generate_convert_build_intent(tmp_path, monkeypatch):
    from lucid_core.config import load_config
    from lucid_core.lake import Lake

    monkeypatch.chdir(tmp_path)
    _ok(runner.invoke(app, ["scene", "generate", "--out", "wh", "--size", "small"]))
    text = _ok(runner.invoke(app, ["scene", "convert", "wh/warehouse.usda", "--out", "twin", "--retain", "0.3"]))
    m = re.search(r"\(twin (\S+), id ([0-9a-f]{12})\)", text)
    assert m, text
    name, short_id = m.groups()
    assert name == "warehouse"  # the stage file's stem
    text = _ok(runner.invoke(app, ["twin", "build", name, *CHEAP]))
    rm_short = re.search(r"radio maps ([0-9a-f]{12})", text).group(1)
    assert f"--scene wh={name}" in text
    # the listing prints exactly the ids the other commands accept
    listing = _ok(runner.invoke(app, ["twin", "list", "--json"]))
    rows = json.loads(listing)
    assert [r["name"] for r in rows] == [name] and rows[0]["twin_id"].startswith(short_id)
    assert rows[0]["radio_map_id"].startswith(rm_short)
    text = _ok(runner.invoke(app, ["intent", "Fix 8 robots and give them the highest uplink rate",
                                   "--scene", f"wh={name}", *CHEAP]))
    assert "max_rate_fixed_count" in text and re.search(r"chosen: 8 robots at [\d.]+ Mbps", text), text
    # the printed prefixes resolve too, and the lake holds what every step produced
    _ok(runner.invoke(app, ["intent", "Can 4 robots each get 3 Mbps?", "--scene", f"wh={rm_short}", *CHEAP]))
    lake = Lake.from_config(load_config(None, []))
    assert lake.root == str(tmp_path / "data" / "lake")
    assert lake.count("scenes") == 1 and lake.count("twins") == 1 and lake.count("radio_maps") == 1
    evs = lake.read("evaluations", columns=["radio_map_id", "source"]).to_pylist()
    assert len(evs) >= 2 and {e["radio_map_id"][:12] for e in evs} == {rm_short}  # every searched point


def test_unknown_and_ambiguous_names_list_the_candidates(tmp_path, monkeypatch):
    from lucid_core.config import load_config
    from lucid_core.lake import Lake

    monkeypatch.chdir(tmp_path)
    lake = Lake.from_config(load_config(None, []))
    base = {"scene_id": None, "twin_uri": None, "xml_sha256": "x", "n_faces_in": 1, "n_faces_out": 1,
            "materials": [], "params_json": "{}"}
    lake.upsert("twins", [{**base, "twin_id": "abc111" + "0" * 58, "name": "north"},
                          {**base, "twin_id": "abc222" + "0" * 58, "name": "south"}])
    table = _ok(runner.invoke(app, ["twin", "list"]))
    assert "abc111000000" in table and "north" in table and "south" in table  # one line per twin, 12-char ids
    assert "scenes in" in _ok(runner.invoke(app, ["scene", "list"]))  # an empty lake lists nothing, exit 0
    res = runner.invoke(app, ["twin", "stats", "nowhere"])
    assert res.exit_code == 2 and res.output.count("\n") == 1, res.output
    assert "error: TWIN: no twin named 'nowhere'" in res.output and "north, south" in res.output
    res = runner.invoke(app, ["twin", "build", "abc"])
    assert res.exit_code == 2 and "ambiguous" in res.output and "abc111000000 (north)" in res.output, res.output
    # a unique prefix and a name resolve; a twin without radio maps says how to build them
    res = runner.invoke(app, ["intent", "Run 4 robots at 3 Mbps", "--scene", "wh=abc2"])
    assert res.exit_code == 2 and "twin south" in res.output and "lucid twin build south" in res.output, res.output


def test_a_folder_the_lake_does_not_know_is_registered_once(tmp_path):
    import json as _json

    from lucid_core.lake import Lake
    from lucid_core.stages import twin_for

    folder = tmp_path / "copied_twin"
    (folder / "meshes").mkdir(parents=True)
    (folder / "scene.xml").write_text('<scene version="2.1.0"></scene>\n')
    (folder / "report.json").write_text(_json.dumps({"source": "/elsewhere/north_hall.usda",
                                                     "before": {"faces": 10}, "after": {"faces": 4}}))
    lake = Lake(str(tmp_path / "lake"))
    row = twin_for(lake, str(folder))
    assert row["name"] == "north_hall" and row["n_faces_out"] == 4 and row["twin_uri"] == str(folder.resolve())
    assert twin_for(lake, str(folder))["twin_id"] == row["twin_id"] and lake.count("twins") == 1
    assert twin_for(lake, "north_hall")["twin_id"] == row["twin_id"]  # now by name
    assert twin_for(lake, row["twin_id"][:5])["twin_id"] == row["twin_id"]  # and by any unique prefix


def test_stage_exports_stay_functions_after_every_stage_module_loaded():
    import importlib
    import inspect

    import lucid_core.stages as stages

    for mod in set(stages._EXPORTS.values()):
        importlib.import_module(f"lucid_core.stages.{mod}")
    assert not [n for n in stages.__all__ if inspect.ismodule(getattr(stages, n))]
