"""The design comparison on a small analytic warehouse: exported LUCID trials re-checked without
the project's planner, bad requests refused before anything is written."""

import json
from pathlib import Path

import numpy as np
import pytest

from lucid_core.channel import AnalyticChannel
from lucid_core.config import load_config
from lucid_core.errors import LucidInputError
from lucid_core.eval.compare import check_request, run_comparison
from lucid_core.nav import NavGraph, load_movingai_map
from lucid_core.problem import Environment
from lucid_core.rrm import solve_slot

ASSETS = Path(__file__).parents[1] / "planning" / "assets"


@pytest.fixture(scope="module")
def env():
    m = load_movingai_map(ASSETS / "warehouse_small.map")
    g = NavGraph.from_grid(m.free, 1.0)
    ch = AnalyticChannel(np.array([[6.0, 6.5], [18.0, 6.5]]), blocked=~m.free, cell_size=1.0, wall_loss_db=3.0)
    return Environment(graph=g, channel=ch, env_id="analytic-warehouse-small")


@pytest.fixture(scope="module")
def cfg(tmp_path_factory):
    lake = tmp_path_factory.mktemp("lake")
    return load_config(None, [f'pipeline.lake_root="{lake}"', "eval.plan_time_limit_s=5.0", 'planner.branching="lns"',
                              "nav.d_min_m=1.0"])


@pytest.fixture(scope="module")
def exported(env, cfg, tmp_path_factory):
    out = tmp_path_factory.mktemp("exp") / "trials"
    res = run_comparison(cfg, "", ["separated", "lucid"], [6], [20.0, 40.0], 2, export_dir=out, record=False, env=env)
    return res, [json.loads(p.read_text()) for p in sorted(out.glob("*.json"))]


def rates_eq2(gains, a, beta, p, n0):
    """Eq. (2) written out: beta_i log2(1 + rho_i g_{i,a_i} / (sum_{j: a_j != a_i} rho_j g_{j,a_i} + N0))."""
    out = []
    for i in range(len(a)):
        interf = sum(p[j] * gains[j][a[i]] for j in range(len(a)) if j != i and a[j] != a[i])
        out.append(beta[i] * np.log2(1 + p[i] * gains[i][a[i]] / (interf + n0)))
    return np.array(out)


def test_every_exported_lucid_trial_passes_rrm_and_keeps_distance(exported):
    res, files = exported
    lucid = [f for f in files if f["design"] == "lucid"]
    assert lucid and len(files) == 8
    for f in files:
        assert set(f) >= {"design", "robots", "rate_mbps", "seed", "committed", "d_min_m", "slot_s", "goals",
                          "max_step_m", "metrics", "slots"}
    for f in lucid:
        assert f["slots"], "a LUCID trial that timed out has nothing to check"
        for s in f["slots"]:
            inst, al = s["instance"], s["allocation"]
            assert all(s["served"]), "LUCID's verified plan left a robot unserved"
            gains = np.asarray(inst["gains"])
            r = solve_slot(gains, np.asarray(inst["rates_bps"]), bandwidth_hz=inst["bandwidth_hz"],
                           rho_max=inst["rho_max"], noise_psd=inst["noise_psd"])
            assert r.feasible
            got = rates_eq2(inst["gains"], al["association"], al["bandwidth_hz"], al["power_psd"], inst["noise_psd"])
            assert np.all(got >= np.asarray(inst["rates_bps"]) * (1 - 1e-9))
            assert max(al["power_psd"]) <= inst["rho_max"] * (1 + 1e-9)
            xy = np.asarray(s["positions"])
            d = np.linalg.norm(xy[:, None] - xy[None], axis=2) + np.eye(len(xy)) * 1e9
            assert d.min() >= f["d_min_m"] - 1e-9, "vertex conflict or d_min violation"
        steps = np.diff(np.asarray([s["positions"] for s in f["slots"]]), axis=0)
        assert np.linalg.norm(steps, axis=2).max() <= f["max_step_m"] + 1e-9
        assert f["metrics"]["goal_reaching_ratio"] == 1.0 and f["metrics"]["rrm_failure_rate"] == 0.0


def test_summary_rows_cover_every_cell(exported):
    res, _ = exported
    cells = {(r["robots"], r["rate_mbps"], r["design"]) for r in res["summary"]}
    assert cells == {(6, r, d) for r in (20.0, 40.0) for d in ("separated", "lucid")}


@pytest.mark.parametrize("kw,field", [
    (dict(designs=["magic"]), "designs"),
    (dict(robots=[10_000]), "robots"),
    (dict(rates=[0.0]), "rates"),
    (dict(rates=[-3.0]), "rates"),
    (dict(seeds=0), "seeds"),
])
def test_bad_requests_are_refused(env, kw, field):
    args = dict(designs=["lucid"], robots=[4], rates=[3.0], seeds=1, d_min_m=1.0)
    args.update(kw)
    with pytest.raises(LucidInputError) as e:
        check_request(env, **args)
    assert e.value.field == field


def test_export_to_a_file_and_bad_input_write_nothing(env, cfg, tmp_path):
    from lucid_core.lake import Lake

    f = tmp_path / "file.json"
    f.write_text("{}")
    with pytest.raises(LucidInputError) as e:
        run_comparison(cfg, "", ["lucid"], [4], [3.0], 1, export_dir=f, env=env)
    assert e.value.field == "export"
    with pytest.raises(LucidInputError):
        run_comparison(cfg, "", ["lucid"], [4], [-1.0], 1, env=env)
    assert not Lake.from_config(cfg).exists("trials")


def test_trials_go_to_the_lake(env, cfg):
    from lucid_core.lake import Lake

    res = run_comparison(cfg, "", ["separated"], [4], [3.0], 1, env=env)
    lake = Lake.from_config(cfg)
    row = lake.get("trials", trial_id=res["trials"][0].trial_id)
    assert row["design"] == "separated" and row["robots"] == 4 and json.loads(row["metrics_json"])["requested"] == 4


@pytest.mark.parametrize("extra,field", [
    ([], "twin"),                                  # no such radio map in the (empty) lake
    (["--rates", "3,x"], "rates"),
    (["--robots", "8,many"], "robots"),
])
def test_cli_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path, extra, field):
    from typer.testing import CliRunner

    from flows.cli.main import app
    from lucid_core.lake import Lake

    lake = tmp_path / "lake"
    res = CliRunner().invoke(app, ["eval", "compare", "--twin", "abcdef123456", *extra,
                                   "--set", f'pipeline.lake_root="{lake}"'])
    text = res.output  # stdout and stderr as a terminal shows them
    assert res.exit_code == 2, text
    lines = [ln for ln in text.splitlines() if ln.strip()]
    assert lines == [lines[0]] and lines[0].startswith(f"error: {field}:"), text
    assert not Lake(str(lake)).exists("trials")
