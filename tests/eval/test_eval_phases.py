"""The multi-phase scenario (``lucid eval phases``, the ``multi_phase`` flow).

Fast checks on the MovingAI warehouse with the analytic channel (``--twin grid:...``): the state
carries from phase to phase, each phase has the three designs at the points the paper assigns
them, the rows and the transcript land in the lake once, the flow writes the same rows as the CLI,
and bad input is one line with exit 2. The real Phase III edit (a moved rack row, converted and
ray-traced again, cached) runs in ``test_eval_phases_edit.py``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.errors import LucidInputError
from lucid_core.eval.phases import MAX_PHASES, PhaseRequest, parse_requests

R = CliRunner()
GRID = "grid:" + str(Path(__file__).parents[1] / "planning" / "assets" / "warehouse_small.map")
REQUESTS = ["Deploy 4 robots with the highest possible throughput.",
            "Add 2 more robots, keep them all running even if each gets less bandwidth."]
FAST = ["eval.plan_time_limit_s=5", "planner.time_limit_s=5", "rrm.bandwidth_hz=2e6"]


def _sets(lake: Path) -> list[str]:
    out = ["--set", f"pipeline.lake_root={lake}", "--set", f"pipeline.data_dir={lake.parent / 'data'}"]
    for s in FAST:
        out += ["--set", s]
    return out


def _one_line_exit_2(res, *words):
    assert res.exit_code == 2, res.output
    lines = [x for x in res.output.strip().splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), res.output
    for w in words:
        assert w in lines[0], res.output


def test_requests_file_edit_lines_and_limits():
    ph = parse_requests("Deploy 10 robots.\n# a comment\n[edit move-rack 2 -5 0; remove-boxes 0,0,40,25] "
                        "The scene changed to {scene}.\n")
    assert [p.text for p in ph] == ["Deploy 10 robots.", "The scene changed to {scene}."]
    assert [e.label() for e in ph[1].edits] == ["move-rack 2 -5 0", "remove-boxes 0,0,40,25"]
    assert PhaseRequest.from_dict(ph[1].to_dict()) == ph[1]
    with pytest.raises(LucidInputError, match="line 2 is empty"):
        parse_requests("a\n\nb\n")
    with pytest.raises(LucidInputError, match=f"at most {MAX_PHASES}"):
        parse_requests("\n".join(["Deploy 4 robots."] * (MAX_PHASES + 1)))
    parse_requests("\n".join(["Deploy 4 robots."] * MAX_PHASES))
    for bad, why in (("[edit move-rack two 1 0] x", "ROW must be an integer"), ("[edit spin 3] x", "unknown edit"),
                     ("[edit move-rack 1 1 0]", "needs the phase's request"), ("[edit remove-boxes 1,2,3] x", "4 numbers")):
        with pytest.raises(LucidInputError, match=why):
            parse_requests(bad)


def test_bad_inputs_are_one_line_exit_2(tmp_path):
    sets = _sets(tmp_path / "lake")
    empty = tmp_path / "empty_line.txt"
    empty.write_text("Deploy 4 robots.\n\nAdd 2 more robots.\n")
    many = tmp_path / "many.txt"
    many.write_text("\n".join(["Deploy 4 robots."] * 21) + "\n")
    _one_line_exit_2(R.invoke(app, ["eval", "phases", "--twin", "nosuchtwin", *sets]), "--twin")
    _one_line_exit_2(R.invoke(app, ["eval", "phases", "--twin", GRID, "--requests", str(empty), *sets]),
                     "--requests", "line 2 is empty")
    _one_line_exit_2(R.invoke(app, ["eval", "phases", "--twin", GRID, "--requests", str(many), *sets]),
                     "--requests", "21 phases")
    _one_line_exit_2(R.invoke(app, ["eval", "phases", "--twin", GRID, "--requests", str(tmp_path / "none.txt"),
                                    *sets]), "--requests", "no such file")
    _one_line_exit_2(R.invoke(app, ["eval", "transcript", "abcdef0", *sets]), "RUN")
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    _one_line_exit_2(R.invoke(app, ["eval", "phases", "--twin", GRID, "--result-dir", str(a_file), *sets]),
                     "--result-dir", "is not a folder")
    _one_line_exit_2(R.invoke(app, ["eval", "phases", "--twin", GRID, "--figure", str(a_file / "t.png"), *sets]),
                     "--figure", "is not a folder")
    assert not (tmp_path / "lake" / "phases").exists()  # nothing was written


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("phases_cli")
    req = d / "requests.txt"
    req.write_text("\n".join(REQUESTS) + "\n")
    args = ["eval", "phases", "--twin", GRID, "--requests", str(req), "--figure", str(d / "t.png"), *_sets(d / "lake")]
    res = R.invoke(app, [*args, "--json"])
    assert res.exit_code == 0, res.output
    return d, args, json.loads(res.stdout.strip().splitlines()[-1])


def test_phases_carry_state_and_run_the_three_designs(cli_run):
    d, _, out = cli_run
    rows = out["rows"]
    assert [(r["phase"], r["design"]) for r in rows] == [(1, "lucid"), (1, "separated"), (1, "fixed"),
                                                        (2, "lucid"), (2, "separated"), (2, "fixed")]
    turns = out["turns"]
    assert [json.loads(t["parsed_json"])["schema"] for t in turns] == ["max_rate_fixed_count", "check_point"]
    s1, s2 = (json.loads(t["search_json"]) for t in turns)
    assert s1["feasible"] and s1["robots"] == 4
    # "2 more" is read against the 4 of phase I, at the rate phase I chose
    assert json.loads(turns[1]["state_before_json"]) == json.loads(turns[0]["state_after_json"])
    assert json.loads(turns[1]["parsed_json"])["robots"] == 6
    by = {(r["phase"], r["design"]): r for r in rows}
    for k, s in ((1, s1), (2, s2)):
        lucid, sep, fixed = by[(k, "lucid")], by[(k, "separated")], by[(k, "fixed")]
        assert (lucid["chosen_robots"], lucid["chosen_rate_mbps"]) == (s["robots"], s["rate_mbps"])
        assert (sep["chosen_robots"], sep["chosen_rate_mbps"]) == (s["robots"], s["rate_mbps"])  # LUCID's point
        assert (fixed["chosen_robots"], fixed["chosen_rate_mbps"]) == (10, 15.0)
        for r in (lucid, sep, fixed):
            assert 0.0 <= r["goal_ratio"] <= 1.0 and r["job_throughput"] >= 0.0
    # the verified point executes as verified: every LUCID robot reaches its goal
    assert by[(1, "lucid")]["goal_ratio"] == 1.0 and by[(1, "lucid")]["outcome"] == "completed"
    rejected = [e for e in s2["evaluations"] if not e["feasible"]]
    assert all(e["failure_mode"] for e in rejected)
    assert (d / "t.png").stat().st_size > 10_000


def test_rows_and_transcript_in_the_lake_once(cli_run):
    from lucid_core.config import load_config
    from lucid_core.lake import Lake

    d, args, out = cli_run
    lake = Lake.from_config(load_config(None, [a for a in args if "=" in a and not a.startswith("--")]))
    assert lake.count("phases") == 6 and lake.count("phase_turns") == 2 and lake.count("intents") >= 2
    v = lake.version("phases")
    res = R.invoke(app, args)  # a rerun of the same scenario: same run id, nothing written twice
    assert res.exit_code == 0, res.output
    assert lake.count("phases") == 6 and lake.version("phases") == v
    shown = R.invoke(app, ["eval", "transcript", out["run_id"][:10], *_sets(d / "lake")])
    assert shown.exit_code == 0, shown.output
    text = " ".join(shown.output.split())
    assert REQUESTS[1] in text
    assert "Phase II: > Add 2 more robots" in text and "chosen: 6 robots" in text


def test_flow_writes_the_same_rows_as_the_cli(cli_run, prefect_harness, tmp_path):
    from flows.multi_phase import multi_phase
    from lucid_core.config import load_config
    from lucid_core.lake import Lake

    _, _, out = cli_run
    lake = tmp_path / "lake"
    sets = [f"pipeline.lake_root={lake}", f"pipeline.data_dir={tmp_path / 'data'}", *FAST]
    rows = multi_phase(radio_map_id=GRID, requests=REQUESTS, figure=str(tmp_path / "f.png"), sets=sets)
    strip = lambda rs: sorted(({k: v for k, v in r.items() if k not in ("row_hash", "created_at")} for r in rs),  # noqa: E731
                              key=lambda r: (r["phase"], r["design"]))
    assert strip(rows) == strip(out["rows"])
    stored = Lake.from_config(load_config(None, sets)).read("phases").to_pylist()
    assert strip(stored) == strip(out["rows"])
    assert (tmp_path / "f.png").is_file()


def test_run_id_is_the_scenario_not_where_it_is_stored():
    from lucid_core.config import load_config
    from lucid_core.eval.phases import read_requests, run_id_of

    reqs = read_requests(None)
    a, b = (load_config(None, [f"pipeline.data_dir=/tmp/{x}/data", f"pipeline.lake_root=/tmp/{x}/lake"]) for x in "ab")
    assert run_id_of("rm", reqs, a) == run_id_of("rm", reqs, b)
    assert run_id_of("rm", reqs, a) != run_id_of("rm", reqs[:3], a)
    assert run_id_of("rm", reqs, a) != run_id_of("rm", reqs, load_config(None, ["rrm.bandwidth_hz=5e6"]))
