"""`lucid scene convert` on a generated warehouse and `lucid twin build` on the result (real Sionna RT)."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from flows.cli.main import app

runner = CliRunner()


def explain(res) -> str:
    """Everything a failed CLI call printed (stdout + stderr), its exit code and any traceback, so an
    assertion message shows why (a bare one-line error is not enough to diagnose a flaky run)."""
    import traceback

    parts = [f"exit code {res.exit_code}", f"output:\n{res.output}"]
    try:
        parts.append(f"stderr:\n{res.stderr}")
    except (ValueError, AttributeError):  # stderr mixed into output (click < 8.2)
        pass
    if res.exc_info and not isinstance(res.exception, SystemExit):
        parts.append("".join(traceback.format_exception(*res.exc_info)))
    return "\n".join(parts)


def flat(text: str) -> str:
    """Rich wraps long messages at the console width (which depends on the terminal running the
    tests): compare with whitespace collapsed, or a phrase split over two lines fails by chance."""
    return " ".join(text.split())


@pytest.fixture(scope="module")
def converted(session_tmp, twin_cfg):
    from lucid_core.scene.generator import generate_warehouse

    src = session_tmp / "cli_wh"
    generate_warehouse(src, size="small", seed=0)
    out = session_tmp / "cli_twin"
    sets = ["--set", f"pipeline.data_dir={session_tmp / 'twin_data'}"]
    res = runner.invoke(app, ["scene", "convert", str(src / "warehouse.usda"), "--out", str(out), "--retain", "0.3",
                              *sets])
    assert res.exit_code == 0, explain(res)
    return out, res.output, sets


def test_convert_writes_twin_and_report(converted):
    out, text, _ = converted
    assert (out / "scene.xml").is_file() and list((out / "meshes").glob("*.ply"))
    rep = json.loads((out / "report.json").read_text())
    assert rep["before"]["faces"] > rep["after"]["faces"] > 0
    assert abs(rep["decimation"]["retained_ratio"] / 0.3 - 1) <= 0.05
    assert "before:" in text and "after:" in text


def test_convert_bad_ratio(session_tmp):
    res = runner.invoke(app, ["scene", "convert", "nowhere.usda", "--out", str(session_tmp / "x"), "--retain", "1.5"])
    assert res.exit_code == 2 and "(0, 1]" in flat(res.output), explain(res)


def test_twin_build(converted, session_tmp):
    out, _, sets = converted
    args = ["twin", "build", str(out), "--bs", "10,10,4;30,18,4", "--json", *sets,
            "--set", "radio.samples_per_tx=30000", "--set", f"radio.drjit_cache_dir={session_tmp / 'drjit_cache'}"]
    res = runner.invoke(app, args)
    assert res.exit_code == 0, explain(res)
    summary = json.loads(res.stdout.strip().splitlines()[-1])
    assert summary["radio_map_shape"][0] == 2 and summary["nav_nodes"] > 20
    for f in summary["figures"]:
        assert f.endswith(".png")
    assert (out / "figures" / "path_gain_bs1.png").is_file() and (out / "figures" / "nav_graph.png").is_file()
    bad = runner.invoke(app, ["twin", "build", str(out), "--bs", "500,1,4", *sets])
    assert bad.exit_code == 2 and "outside the scene" in flat(bad.output), explain(bad)
