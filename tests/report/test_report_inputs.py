"""``lucid report``'s bad input (one line, exit 2, nothing written) and its empty sections (each
says why it is empty and which command fills it; none is dropped)."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.report.expected import EXPECTED


def _one_line_exit_2(res, field: str) -> str:
    lines = [ln for ln in res.output.splitlines() if ln.strip()]
    assert res.exit_code == 2, res.output
    assert len(lines) == 1 and lines[0].startswith(f"error: {field}:"), res.output
    return lines[0]


def test_a_lake_without_evaluations_is_refused_and_writes_nothing(tmp_path):
    out = tmp_path / "report"
    res = CliRunner().invoke(app, ["report", "--out", str(out), "--set", f'pipeline.data_dir="{tmp_path / "d"}"'])
    line = _one_line_exit_2(res, "lake")
    assert "no evaluations" in line and "lucid demo" in line
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".report")]


@pytest.mark.parametrize("make", ["under_a_file", "a_file", "foreign_folder", "read_only_fs"])
def test_an_unwritable_or_foreign_out_is_refused(tmp_path, make):
    f = tmp_path / "file.txt"
    f.write_text("x")
    if make == "under_a_file":
        out = f / "report"
    elif make == "a_file":
        out = f
    elif make == "foreign_folder":  # replacing it whole would delete someone's files
        out = tmp_path / "docs"
        out.mkdir()
        (out / "notes.md").write_text("keep me")
    else:
        out = "/proc/lucid-report"  # no one, not even root, can make a folder here
    res = CliRunner().invoke(app, ["report", "--out", str(out), "--set", f'pipeline.data_dir="{tmp_path / "d"}"'])
    _one_line_exit_2(res, "--out")
    assert f.read_text() == "x"
    if make == "foreign_folder":
        assert (out / "notes.md").read_text() == "keep me"


def test_a_missing_results_folder_is_refused(tmp_path):
    res = CliRunner().invoke(app, ["report", "--out", str(tmp_path / "r"), "--results", str(tmp_path / "none"),
                                   "--set", f'pipeline.data_dir="{tmp_path / "d"}"'])
    _one_line_exit_2(res, "--results")


def test_every_expected_result_without_a_file_says_why_and_how(tmp_path):
    from lucid_core.report.from_results import result_sections
    from lucid_core.report.render import page_html

    secs = result_sections(tmp_path / "results", tmp_path / "out")
    assert [s.title for s in secs] == [e.title for e in EXPECTED]
    for s, e in zip(secs, EXPECTED):
        assert s.empty and e.refresh in s.empty and not s.tables and not s.figures
    html = page_html("t", [], secs)
    assert html.count('class="empty"') == len(EXPECTED)


def test_a_result_file_is_shown_with_its_provenance_and_the_papers_values(tmp_path):
    from lucid_core.eval.results import write_result
    from lucid_core.report.from_results import result_sections
    from lucid_core.report.render import page_html

    res = tmp_path / "results"
    write_result("surrogate_loto", [{"held_out": "twin-a", "accuracy": 0.91234567, "f1": 0.88}],
                 title="LOTO", command="lucid surrogate loto", out_dir=res, twin_ids=["abc123"],
                 figures=["missing.png"], paper={"accuracy": 0.9905, "f1": 0.9822})
    write_result("zz_extra", [{"a": 1}], title="an extra <table>", command="x", out_dir=res)
    secs = {s.key: s for s in result_sections(res, tmp_path / "out")}
    s = secs["result-surrogate-loto"]
    assert s.empty is None and s.source["command"] == "lucid surrogate loto" and s.source["git_rev"]
    assert s.tables[0].rows == [["twin-a", "0.91234567", "0.88"]] and s.paper == {"accuracy": 0.9905, "f1": 0.9822}
    assert any("missing.png" in n for n in s.notes) and not s.figures  # never a broken <img>
    assert secs["result-zz-extra"].group == "other"  # an unexpected result is shown too, after the others
    html = page_html("t", [], list(secs.values()))
    assert "0.9123" in html and "0.9905" in html and "abc123" in html and "an extra &lt;table&gt;" in html


def test_the_configuration_shown_masks_uri_credentials_and_keys(tmp_path):
    from lucid_core.config import load_config
    from lucid_core.report.redact import redacted_config

    cfg = load_config(None, ['mlflow.backend_store_uri="postgresql://lucid:s3cret@db.example:5432/mlflow"',
                             'mlflow.tracking_uri="http://bob:hunter2@mlflow.example:5000"',
                             'pipeline.lake_storage_options={AWS_SECRET_ACCESS_KEY = "topsecret"}'])
    text = str(redacted_config(cfg))
    for secret in ("s3cret", "hunter2", "topsecret", "lucid:", "bob:"):
        assert secret not in text
    assert "postgresql://***@db.example:5432/mlflow" in text and "http://***@mlflow.example:5000" in text


def test_a_malformed_result_file_is_a_one_line_input_error(tmp_path):
    from lucid_core.errors import LucidInputError
    from lucid_core.eval.results import read_result, write_result

    res_dir = tmp_path / "results"
    write_result("broken", [{"a": 1}], title="t", command="c", out_dir=res_dir)
    assert read_result("broken", res_dir)[0] == [{"a": "1"}]
    for bad in ("{not json", "[1, 2]"):
        (res_dir / "broken.meta.json").write_text(bad)
        with pytest.raises(LucidInputError, match="broken.meta.json"):
            read_result("broken", res_dir)
