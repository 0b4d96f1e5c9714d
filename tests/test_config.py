"""Config loading, overrides and errors."""

import json
import subprocess
import sys

import pytest

from lucid_core.config import LucidConfig, load_config
from lucid_core.errors import LucidInputError


def test_default_file_matches_model_defaults():
    cfg = load_config()
    assert isinstance(cfg, LucidConfig)
    assert cfg.rrm.k_init == 5
    assert cfg.radio.frequency_hz == pytest.approx(5.8e9)


def test_overrides_are_typed():
    cfg = load_config(overrides=["rrm.k_init=3", "rrm.method=paper", "radio.bs_positions=[[1,2,3]]"])
    assert cfg.rrm.k_init == 3
    assert cfg.rrm.method == "paper"
    assert cfg.radio.bs_positions == [[1.0, 2.0, 3.0]]


@pytest.mark.parametrize(
    "override, field",
    [("rrm.k_init=-1", "rrm.k_init"), ("rrm.nope=1", "rrm.nope"), ("rrm.bandwidth_hz=0", "rrm.bandwidth_hz")],
)
def test_bad_overrides_name_the_field(override, field):
    with pytest.raises(LucidInputError, match=field.replace(".", r"\.")):
        load_config(overrides=[override])


def test_malformed_override():
    with pytest.raises(LucidInputError, match="--set"):
        load_config(overrides=["k_init"])


def test_missing_file(tmp_path):
    with pytest.raises(LucidInputError, match="no such file"):
        load_config(tmp_path / "none.toml")


def test_cli_config_show_json():
    r = subprocess.run(
        [sys.executable, "-m", "flows.cli.main", "config", "show", "--json", "--set", "rrm.l_max=7"],
        capture_output=True,
        text=True,
        check=True,
    )
    data = json.loads(r.stdout)
    assert data["rrm"]["l_max"] == 7


def test_cli_bad_set_exits_2():
    r = subprocess.run(
        [sys.executable, "-m", "flows.cli.main", "config", "show", "--set", "rrm.k_init=abc"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2
    assert "rrm.k_init" in r.stderr
    assert "Traceback" not in r.stderr
