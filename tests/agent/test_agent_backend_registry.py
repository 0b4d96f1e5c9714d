"""The backend registry: one ``register`` call makes a backend usable by the config, the parser
factory and the CLI (its ``--backend`` check and help)."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from lucid_core.agent.backends import BACKENDS, Backend, make_parser, register
from lucid_core.config import load_config
from lucid_core.errors import LucidInputError


@pytest.fixture
def seven():
    register(Backend("seven", "tests.agent.backend_fixture:SevenParser", doc="test backend"))
    yield
    BACKENDS.pop("seven")


def test_registered_backend_is_usable_everywhere(seven):
    from flows.cli.main import app

    cfg = load_config(None, ["agent.backend=seven"])
    assert make_parser(cfg.agent).name == "seven"
    r = CliRunner().invoke(app, ["intent", "--backend", "seven", "--parse-only", "--json", "anything"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert (d["robots"], d["rate_mbps"], d["verdict"]) == (7, 3.0, "accepted")


def test_unknown_backend_names_the_registered_ones():
    from flows.cli.main import app

    with pytest.raises(LucidInputError, match="embedded, openai, anthropic"):
        load_config(None, ["agent.backend=gpt9"])
    r = CliRunner().invoke(app, ["intent", "--backend", "gpt9", "--parse-only", "x"])
    assert r.exit_code == 2
    assert r.stderr.strip().splitlines() == ["error: --backend: unknown backend 'gpt9'; one of embedded, openai, anthropic, rules"]


def test_builtin_backends_and_their_key_variables():
    assert list(BACKENDS)[:3] == ["embedded", "openai", "anthropic"]
    assert [BACKENDS[b].api_key_env for b in ("embedded", "openai", "anthropic")] == ["", "OPENAI_API_KEY",
                                                                                      "ANTHROPIC_API_KEY"]
    for b in ("embedded", "openai", "anthropic"):
        assert make_parser(load_config(None, [f"agent.backend={b}"]).agent).name == b
