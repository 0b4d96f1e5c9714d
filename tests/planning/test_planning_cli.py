"""``lucid mapf solve``: JSON shape, grid coordinates, and bad input as exit code 2."""

import json

from typer.testing import CliRunner

from flows.cli.main import app

runner = CliRunner()


def _solve(assets, *extra):
    return runner.invoke(app, ["mapf", "solve", "--map", str(assets / "warehouse_small.map"), "--scen",
                               str(assets / "warehouse_small.scen"), *extra])


def test_solve_json(assets):
    r = _solve(assets, "--agents", "6", "--method", "ecbs", "--w", "1.2", "--json")
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert out["solved"] is True and out["reason"] is None
    for k in ("sum_of_costs", "makespan", "runtime_s", "expanded", "paths"):
        assert k in out
    lines = (assets / "warehouse_small.scen").read_text().splitlines()[1:7]
    for p, line in zip(out["paths"], lines):
        f = line.split("\t")
        assert p[0] == [int(f[4]), int(f[5])] and p[-1] == [int(f[6]), int(f[7])]
        assert len(p) == out["makespan"] + 1


def test_solve_wireless_json(assets):
    r = _solve(assets, "--agents", "5", "--method", "wcbs", "--bs", "5.5,6;17.5,6", "--rate-mbps", "50",
               "--cell-size", "1.0", "--set", "planner.analytic_wall_loss_db=3.0", "--json")
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert out["solved"] and out["validator_calls"] >= 2


def test_bad_input_exit_2(assets):
    r = _solve(assets, "--agents", "40", "--method", "cbs")
    assert r.exit_code == 2 and "only 12 agents" in r.output
    r = _solve(assets, "--agents", "2", "--method", "wcbs", "--bs", "1;2")
    assert r.exit_code == 2 and "bs[0]" in r.output
    r = runner.invoke(app, ["mapf", "solve", "--map", str(assets / "bad_char.map"), "--scen",
                            str(assets / "warehouse_small.scen"), "--agents", "1"])
    assert r.exit_code == 2 and "line 6" in r.output
