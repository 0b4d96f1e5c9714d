"""``lucid twin build`` is atomic (issue 13): a build that fails part-way leaves the twin folder
exactly as it was (before the fix the height map and nav graph of the failed build were already
written into it)."""

from __future__ import annotations

import hashlib
import shutil

from typer.testing import CliRunner

from flows.cli.main import app


def _snap(d):
    return {str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(d.rglob("*")) if p.is_file()}


def test_failed_build_leaves_the_twin_folder_untouched(small_twin, session_tmp, tmp_path):
    src, _ = small_twin
    twin = tmp_path / "twin"
    shutil.copytree(src, twin)
    (twin / "twin.json").write_text('{"old": "build"}')
    (twin / "height_map.npz").write_bytes(b"old height map")
    before = _snap(twin)
    res = CliRunner().invoke(app, ["twin", "build", str(twin), "--bs", "500,1,4",
                                   "--set", f"pipeline.data_dir={session_tmp / 'twin_data'}",
                                   "--set", "nav.heightmap_cell_m=0.5", "--set", "radio.samples_per_tx=1000"])
    assert res.exit_code == 2 and "outside the scene" in res.output.replace("\n", " "), res.output
    assert _snap(twin) == before
    assert not [p.name for p in tmp_path.iterdir() if p.name.startswith(".twin.")]
