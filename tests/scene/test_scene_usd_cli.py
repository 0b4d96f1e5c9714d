"""Third-party USD through the CLI: missing referenced files (info, tag, convert; --allow-missing),
pxr's C++ diagnostics reduced to one line, review marks and --overrides of ``lucid scene tag``,
--no-payloads, and the lake rows of a conversion with missing assets."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from flows.cli.main import app

runner = CliRunner()

BOX = """
def Xform "Box" {
    def Mesh "Geom" {
        int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]
        int[] faceVertexIndices = [0, 1, 3, 2, 4, 6, 7, 5, 0, 4, 5, 1, 2, 3, 7, 6, 0, 2, 6, 4, 1, 5, 7, 3]
        point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1), (1, 1, 1)]
        uniform token subdivisionScheme = "none"
    }
}
"""


def _w(p: Path, text: str) -> Path:
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text("#usda 1.0\n" + text)
    return p


def _one_line(res) -> str:
    """The command's error, whatever the console width did to it (wrapping is flows/cli/common's)."""
    return " ".join(res.output.split())


def _flat(res) -> str:
    """The output without any whitespace (a wrapped path is whole again)."""
    return "".join(res.output.split())


@pytest.fixture()
def missing_stage(tmp_path) -> Path:
    _w(tmp_path / "lib" / "crate.usda", '(\n defaultPrim = "Box"\n upAxis = "Z"\n metersPerUnit = 1\n)\n' + BOX)
    return _w(tmp_path / "scene.usda", """(
 upAxis = "Z"
 metersPerUnit = 1
)
def Xform "W" {
    def Xform "Crate" (prepend references = @./lib/crate.usda@) {}
    def Xform "Pallet" (prepend references = @./lib/gone/pallet.usda@) {}
}
""")


@pytest.mark.parametrize("cmd", ["info", "tag", "convert"])
def test_missing_reference_fails_with_one_line_naming_prim_and_path(missing_stage, tmp_path, cmd):
    args = ["scene", cmd, str(missing_stage)] + (["--out", str(tmp_path / "twin")] if cmd == "convert" else [])
    res = runner.invoke(app, args)
    assert res.exit_code == 2, res.output
    line = _one_line(res)
    assert line.startswith("error: SRC: /W/Pallet: referenced file not found: ") and "lib/gone/pallet.usda" in _flat(res)
    assert "--allow-missing" in line and "Traceback" not in res.output and "Warning: in" not in res.output
    assert not (tmp_path / "twin").exists()


def test_allow_missing_warns_goes_on_and_records(missing_stage, tmp_path):
    info = runner.invoke(app, ["scene", "info", str(missing_stage), "--allow-missing", "--json"])
    assert info.exit_code == 0, info.output
    d = json.loads(info.stdout.strip().splitlines()[-1])
    assert d["faces"] == 12 and d["missing"] == 1 and d["missing_assets"][0]["prim"] == "/W/Pallet"
    assert "warning: SRC: /W/Pallet: referenced file not found:" in _one_line(info)
    ov = tmp_path / "ov.toml"
    ov.write_text('"crate.usda" = "wood"\n')
    out = tmp_path / "twin"
    res = runner.invoke(app, ["scene", "convert", str(missing_stage), "--out", str(out), "--allow-missing",
                              "--retain", "1", "--set", f"scene.tag_overrides={json.dumps(str(ov))}"])
    assert res.exit_code == 0, res.output
    assert "warning: SRC: /W/Pallet: referenced file not found:" in _one_line(res)
    rep = json.loads((out / "report.json").read_text())
    miss = rep["ingest"]["missing_assets"]
    assert [(m["prim"], Path(m["path"]).name, m["arc"]) for m in miss] == [("/W/Pallet", "pallet.usda", "reference")]
    assert rep["before"]["faces"] == 12 and rep["tags"]["lib/crate.usda"]["backend"] == "override"


def test_missing_assets_reach_the_lake(missing_stage, tmp_path):
    """The ``scenes`` row of a conversion records the missing files (and the assets rows the
    review mark and the override's source), through the same records the convert flow writes."""
    from lucid_core.config import load_config
    from lucid_core.lake import Lake, conversion_records
    from lucid_core.scene.convert import convert_stage

    ov = tmp_path / "ov.toml"
    ov.write_text('"crate.usda" = "wood"\n')
    cfg = load_config(None, ["scene.allow_missing=true", "scene.retain=1.0", f"scene.tag_overrides={json.dumps(str(ov))}"])
    res = convert_stage(missing_stage, tmp_path / "twin", cfg, tag_cache_dir=None)
    rows = conversion_records("s1", missing_stage, res, twin_uri=str(tmp_path / "twin"), xml_sha256="x",
                              scene_params={}, frequency_hz=5.8e9)
    import pyarrow as pa
    from deltalake import DeltaTable

    from lucid_core.lake.schemas import SCHEMAS

    # a lake whose assets table predates the review columns gains them on the next upsert
    old = pa.schema([f for f in SCHEMAS["assets"] if f.name not in ("needs_review", "tag_source")])
    DeltaTable.create(str(tmp_path / "lake" / "assets"), old, name="assets")
    lake = Lake(str(tmp_path / "lake"))
    lake.upsert("scenes", [rows["scene_row"]])
    lake.upsert("assets", rows["asset_rows"])
    params = json.loads(lake.get("scenes", scene_id="s1")["params_json"])
    assert [m["prim"] for m in params["missing_assets"]] == ["/W/Pallet"]
    a = lake.get("assets", scene_id="s1", asset_path="lib/crate.usda")
    assert a["material"] == "wood" and a["needs_review"] is False and a["tag_source"].endswith("ov.toml:crate.usda")


@pytest.mark.parametrize("name,content", [
    ("trunc.usdc", None),
    ("junk.usdc", b"PXR-USDC" + b"\x00" * 8 + b"\xff" * 200),
    ("junk.usdz", b"PK\x03\x04" + b"\x00" * 100),
    ("bad.usda", b"#usda 1.0\n(\n what\n"),
    ("binary.usda", b"\xff\xfe\x00garbage"),
])
def test_corrupt_usd_gives_one_line_naming_the_file(tmp_path, name, content):
    p = tmp_path / name
    if content is None:  # a real crate file cut in half
        from pxr import Usd, UsdGeom

        s = Usd.Stage.CreateNew(str(tmp_path / "good.usdc"))
        UsdGeom.Cube.Define(s, "/C")
        s.GetRootLayer().Save()
        b = (tmp_path / "good.usdc").read_bytes()
        content = b[: len(b) // 2]
    p.write_bytes(content)
    res = runner.invoke(app, ["scene", "info", str(p)])
    assert res.exit_code == 2
    line = _one_line(res)
    assert line.startswith(f"error: SRC: cannot open {p}: ")
    for noise in ("pxrInternal", "stage.cpp", "Error in", "Traceback", "Warning: in"):
        assert noise not in line
    assert len(line) < 320


def test_tag_review_marks_and_overrides(tmp_path):
    _w(tmp_path / "lib" / "chess" / "pawn.usda", '(\n defaultPrim = "Box"\n)\n' + BOX)
    _w(tmp_path / "lib" / "chess" / "king.usda", '(\n defaultPrim = "Box"\n)\n' + BOX)
    st = _w(tmp_path / "chess.usda", """(
 upAxis = "Z"
 metersPerUnit = 1
)
def Xform "Board" {
    def Xform "Pawn" (prepend references = @./lib/chess/pawn.usda@) {}
    def Xform "King" (prepend references = @./lib/chess/king.usda@) {
        double3 xformOp:translate = (3, 0, 0)
        uniform token[] xformOpOrder = ["xformOp:translate"]
    }
}
""")
    ov = tmp_path / "ov.toml"
    ov.write_text('[materials]\n"lib/chess/pawn*" = "marble"\n')
    res = runner.invoke(app, ["scene", "tag", str(st), "--json", "--cache", str(tmp_path / "c"), "--overrides", str(ov),
                              "--set", "scene.tag_review_below=1.0"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout.strip().splitlines()[-1])
    by = {a["asset"]: a for a in d["assets"]}
    assert by["lib/chess/pawn.usda"]["material"] == "marble" and by["lib/chess/pawn.usda"]["backend"] == "override"
    assert by["lib/chess/pawn.usda"]["needs_review"] is False
    assert by["lib/chess/pawn.usda"]["source"] == f"{ov}:lib/chess/pawn*"
    assert by["lib/chess/king.usda"]["needs_review"] is True and by["lib/chess/king.usda"]["backend"] != "override"
    assert d["summary"]["needs_review"] == 1 and d["summary"]["overridden"] == 1
    saved = json.loads((tmp_path / "chess.tags.json").read_text())
    assert saved["overrides"] == str(ov) and {a["asset"]: a["needs_review"] for a in saved["assets"]} == {
        "lib/chess/pawn.usda": False, "lib/chess/king.usda": True}
    table = runner.invoke(app, ["scene", "tag", str(st), "--cache", str(tmp_path / "c"),
                                "--set", "scene.tag_review_below=1.0"])
    assert table.exit_code == 0 and "needs_review" in table.output and "--overrides" in _one_line(table)
    ov.write_text('"lib/chess/king.usda" = "kryptonite"\n')
    bad = runner.invoke(app, ["scene", "tag", str(st), "--overrides", str(ov)])
    assert bad.exit_code == 2 and "unknown ITU material 'kryptonite'" in _one_line(bad)


def test_no_payloads_flag(tmp_path):
    _w(tmp_path / "lib" / "crate.usda", '(\n defaultPrim = "Box"\n)\n' + BOX)
    st = _w(tmp_path / "p.usda", '(\n upAxis = "Z"\n metersPerUnit = 1\n)\ndef Xform "W" {\n'
            ' def Xform "A" (prepend payload = @./lib/crate.usda@) {}\n'
            ' def Xform "B" (prepend references = @./lib/crate.usda@) {\n double3 xformOp:translate = (5, 0, 0)\n'
            ' uniform token[] xformOpOrder = ["xformOp:translate"]\n }\n}\n')
    full = json.loads(runner.invoke(app, ["scene", "info", str(st), "--json"]).stdout.strip().splitlines()[-1])
    light = json.loads(runner.invoke(app, ["scene", "info", str(st), "--json", "--no-payloads"]).stdout.strip().splitlines()[-1])
    assert full["faces"] == 24 and light["faces"] == 12
    assert light["bbox"] == [[5.0, 0.0, 0.0], [6.0, 1.0, 1.0]]


def test_native_stderr_is_captured_not_leaked(capfd):
    """What C++ prints straight to fd 2 while a stage opens (the crate reader's posix_madvise
    complaints on corrupt offsets) is kept as lines, not shown."""
    import os

    from lucid_core.scene.usd_diag import stderr_to

    lines: list[str] = []
    with stderr_to(lines):
        os.write(2, b"failed call to posix_madvise(1, 2)ret=12\n  second   line \n")
    assert lines == ["failed call to posix_madvise(1, 2)ret=12", "second line"]
    assert "posix_madvise" not in capfd.readouterr().err
