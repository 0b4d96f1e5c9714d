"""Bad paths given to the CLI: a one-line message and exit 2, never a traceback."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from flows.cli.main import app

runner = CliRunner()


@pytest.mark.parametrize("argv_of", [
    lambda d, b: ["rrm", "check", str(d)],
    lambda d, b: ["rrm", "check", str(b)],
    lambda d, b: ["mapf", "solve", "--map", str(d), "--scen", str(d), "-k", "2"],
    lambda d, b: ["mapf", "solve", "--map", str(b), "--scen", str(b), "-k", "2"],
    lambda d, b: ["config", "show", "--config", str(b)],
])
def test_directory_or_binary_input_is_a_one_line_error(tmp_path, argv_of):
    binary = tmp_path / "blob.bin"
    binary.write_bytes(b"\xd0\xff\x00\x81" * 16)
    res = runner.invoke(app, argv_of(tmp_path, binary))
    text = res.output + (res.stderr if res.stderr_bytes else "")
    assert res.exit_code == 2, (text, res.exception)
    assert "error:" in text and "Traceback" not in text
    assert not isinstance(res.exception, (OSError, UnicodeDecodeError))


def test_input_error_survives_a_process_boundary():
    # raised in a multiprocessing worker, it must come back intact (an unpicklable error kills the
    # pool's result thread and the parent waits for ever)
    import multiprocessing as mp
    import pickle

    from lucid_core.errors import LucidInputError

    e = pickle.loads(pickle.dumps(LucidInputError("radio.bs_positions", "outside the scene", index=(2, 1))))
    assert isinstance(e, LucidInputError) and str(e) == "radio.bs_positions[2, 1]: outside the scene"
    assert (e.field, e.index, e.message) == ("radio.bs_positions", (2, 1), "outside the scene")
    with mp.get_context("spawn").Pool(1) as pool:
        try:
            pool.apply(_raise_input_error)
        except LucidInputError as err:
            assert err.field == "scene.retain"
        else:
            raise AssertionError("no error came back")


def _raise_input_error():
    from lucid_core.errors import LucidInputError

    raise LucidInputError("scene.retain", "face ratio must be in (0, 1]")
