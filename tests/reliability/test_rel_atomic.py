"""Atomic output folders (issue 13): interrupted, failed, concurrent and crashed writers.

Promises under test (``lucid_core.io_atomic``): a run that stops early leaves the old folder or
none; a non-empty target is refused without ``--force`` and replaced whole with it; concurrent
writers leave exactly one complete folder; a SIGKILLed writer's leftovers are cleaned by the next
run. And the twin hash reads only what ``scene.xml`` references.
"""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.errors import LucidInputError
from reliability_common import REPO_ROOT, one_line_error

runner = CliRunner()


def snapshot(d: Path) -> dict[str, str]:
    """Relative path -> sha256 of every file under ``d`` (the folder's whole visible state)."""
    return {str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(d.rglob("*")) if p.is_file()}


def leftovers(d: Path) -> list[str]:
    return sorted(p.name for p in d.parent.iterdir() if p.name.startswith(f".{d.name}."))


def box_mesh(lo, hi):
    import trimesh

    m = trimesh.creation.box(bounds=[lo, hi])
    return SimpleNamespace(vertices=np.asarray(m.vertices, np.float64), faces=np.asarray(m.faces, np.int64),
                           normals=np.asarray(m.vertex_normals, np.float64))


def write_tiny_stage(path: Path) -> Path:
    """A one-room USD stage: a concrete floor slab and a metal rack box, meshes only."""
    from pxr import Gf, Usd, UsdGeom

    st = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(st, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(st, 1.0)
    for name, lo, hi in (("ConcreteFloor", (0, 0, -0.2), (10, 8, 0)), ("MetalRack", (2, 2, 0), (3, 6, 2))):
        b = box_mesh(lo, hi)
        m = UsdGeom.Mesh.Define(st, f"/World/{name}")
        m.CreatePointsAttr([Gf.Vec3f(*map(float, v)) for v in b.vertices])
        m.CreateFaceVertexCountsAttr([3] * len(b.faces))
        m.CreateFaceVertexIndicesAttr([int(i) for i in b.faces.ravel()])
    st.GetRootLayer().Save()
    return path


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    from lucid_core.config import load_config

    d = tmp_path_factory.mktemp("atomic")
    stage = write_tiny_stage(d / "room.usda")
    cfg = load_config(None, ["scene.retain=1.0"])
    return d, stage, cfg


def test_twin_hash_reads_only_what_scene_xml_references(tmp_path):
    from lucid_core.scene.mitsuba_export import export_scene, twin_hash

    out = tmp_path / "twin"
    ex = export_scene({"concrete": box_mesh((0, 0, 0), (1, 1, 1)), "metal": box_mesh((2, 0, 0), (3, 1, 1))}, out)
    assert twin_hash(out) == ex.twin_id
    (out / "meshes" / "wood.ply").write_bytes(b"ply\nstale from an older conversion\n")
    (out / "notes.txt").write_text("operator notes")
    assert twin_hash(out) == ex.twin_id  # stray files do not change the twin id
    (out / "meshes" / "metal.ply").unlink()
    with pytest.raises(LucidInputError, match="metal.ply"):
        twin_hash(out)


def test_convert_refuses_a_non_empty_folder_and_force_replaces_it_whole(tiny, tmp_path):
    from lucid_core.scene.convert import convert_stage

    d, stage, cfg = tiny
    out = tmp_path / "twin"
    (out / "meshes").mkdir(parents=True)
    (out / "meshes" / "glass.ply").write_bytes(b"stale")
    with pytest.raises(LucidInputError, match="--force"):
        convert_stage(stage, out, cfg, tag_cache_dir=d / "tags")
    assert snapshot(out) == {"meshes/glass.ply": hashlib.sha256(b"stale").hexdigest()}
    res = convert_stage(stage, out, cfg, tag_cache_dir=d / "tags", force=True)
    assert not (out / "meshes" / "glass.ply").exists() and (out / "report.json").is_file()
    assert str(res.export.xml_path) == str(out.absolute() / "scene.xml") or res.export.xml_path == out / "scene.xml"
    fresh = tmp_path / "fresh"
    again = convert_stage(stage, fresh, cfg, tag_cache_dir=d / "tags")
    assert again.twin_id == res.twin_id  # the same scene gives the same twin id, old folder or not
    assert leftovers(out) == [] and leftovers(fresh) == []


def test_interrupted_convert_leaves_the_old_folder(tiny, tmp_path, monkeypatch):
    """KeyboardInterrupt while the second PLY is written: the previous twin stays as it was."""
    import lucid_core.scene.mitsuba_export as mx
    from lucid_core.scene.convert import convert_stage

    d, stage, cfg = tiny
    out = tmp_path / "twin"
    convert_stage(stage, out, cfg, tag_cache_dir=d / "tags")
    before = snapshot(out)
    real = mx.write_ply
    calls = []

    def flaky(path, *a, **k):
        calls.append(path)
        if len(calls) == 2:
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            Path(path).write_bytes(b"")  # the 0-byte PLY the issue saw
            raise KeyboardInterrupt
        return real(path, *a, **k)

    monkeypatch.setattr(mx, "write_ply", flaky)
    with pytest.raises(KeyboardInterrupt):
        convert_stage(stage, out, cfg, tag_cache_dir=d / "tags", force=True)
    assert len(calls) == 2
    assert snapshot(out) == before and leftovers(out) == []
    calls.clear()
    with pytest.raises(KeyboardInterrupt):  # a first conversion interrupted: nothing at all
        convert_stage(stage, tmp_path / "new", cfg, tag_cache_dir=d / "tags")
    assert not (tmp_path / "new").exists() and leftovers(tmp_path / "new") == []


_SLOW_WRITER = r"""
import sys, time
from pathlib import Path
from lucid_core.io_atomic import atomic_dir
target, tag, n, hold = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
with atomic_dir(target, force=True) as tmp:
    for i in range(n):
        (tmp / f"part{i:03d}.txt").write_text(tag * 100)
    print("ready", flush=True)
    time.sleep(hold)
"""


def _writer(target: Path, tag: str, n: int, hold: float) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT)}
    return subprocess.Popen([sys.executable, "-c", _SLOW_WRITER, str(target), tag, str(n), str(hold)],
                            stdout=subprocess.PIPE, text=True, env=env)


def test_sigkilled_writer_leaves_the_old_folder_and_the_rerun_cleans_up(tmp_path):
    from lucid_core.io_atomic import atomic_dir

    target = tmp_path / "out"
    with atomic_dir(target) as t:
        (t / "old.txt").write_text("old")
    p = _writer(target, "k", 20, 60.0)
    assert p.stdout.readline().strip() == "ready"
    p.send_signal(signal.SIGKILL)
    p.wait(30)
    assert snapshot(target) == {"old.txt": hashlib.sha256(b"old").hexdigest()}
    assert len(leftovers(target)) == 1  # the dead writer's hidden temporary sibling
    with atomic_dir(target, force=True) as t:  # crash and rerun
        (t / "new.txt").write_text("new")
    assert sorted(snapshot(target)) == ["new.txt"] and leftovers(target) == []


def test_a_crash_between_the_two_renames_is_repaired_by_the_next_run(tmp_path):
    from lucid_core.io_atomic import atomic_dir, recover

    target = tmp_path / "out"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    backup = tmp_path / f".out.old-{dead.pid}-deadbeef"
    backup.mkdir()
    (backup / "old.txt").write_text("old")  # the old folder, moved aside; the new never arrived
    recover(target)
    assert snapshot(target) == {"old.txt": hashlib.sha256(b"old").hexdigest()} and leftovers(target) == []
    with atomic_dir(target, force=True) as t:
        (t / "x").write_text("x")
    assert sorted(snapshot(target)) == ["x"]


def test_concurrent_writers_leave_one_complete_folder(tmp_path):
    target = tmp_path / "out"
    procs = [_writer(target, tag, 40, 0.0) for tag in "abcdefgh"]
    for p in procs:
        assert p.wait(120) == 0
    snap = snapshot(target)
    assert len(snap) == 40  # one writer's complete set, never a mix or a part
    tags = {(target / name).read_text()[0] for name in snap}
    assert len(tags) == 1 and leftovers(target) == []


@pytest.mark.parametrize("argv", [
    lambda src, out: ["scene", "generate", "--out", str(out), "--size", "small"],
    lambda src, out: ["scene", "edit", str(src), "--out", str(out), "--remove-boxes", "0,0,5,5"],
])
def test_cli_refuses_a_non_empty_output_folder_without_force(tmp_path, argv):
    src = tmp_path / "wh"
    src.mkdir()
    (src / "warehouse.usda").write_text("#usda 1.0\n")
    out = tmp_path / "dst"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    res = runner.invoke(app, argv(src, out))
    assert res.exit_code == 2 and "--force" in res.output, res.output
    assert (out / "keep.txt").read_text() == "mine"


def test_generate_force_replaces_the_folder_whole(tmp_path):
    out = tmp_path / "wh"
    out.mkdir()
    (out / "stale.usda").write_text("#usda 1.0\n")
    res = runner.invoke(app, ["scene", "generate", "--out", str(out), "--size", "small", "--force"])
    assert res.exit_code == 0, res.output
    assert (out / "warehouse.usda").is_file() and not (out / "stale.usda").exists() and leftovers(out) == []


def test_convert_cli_refusal_is_one_line_and_costs_nothing(tiny, tmp_path):
    d, stage, _ = tiny
    out = tmp_path / "t"
    out.mkdir()
    (out / "x").write_text("x")
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "flows.cli.main", "scene", "convert", str(stage), "--out", str(out)],
                       cwd=REPO_ROOT, capture_output=True, text=True, timeout=300,
                       env={**os.environ, "PYTHONPATH": str(REPO_ROOT)})
    line = one_line_error(p)
    assert "--out" in line and "--force" in line and time.perf_counter() - t0 < 60


def test_force_never_replaces_the_source_or_the_working_directory(tiny, tmp_path, monkeypatch):
    from lucid_core.io_atomic import check_target
    from lucid_core.scene.convert import convert_stage

    d, stage, cfg = tiny
    with pytest.raises(LucidInputError, match="holds the source stage"):
        convert_stage(stage, d, cfg, tag_cache_dir=d / "tags", force=True)
    assert stage.is_file()
    work = tmp_path / "work"
    (work / "sub").mkdir(parents=True)
    (work / "sub" / "mine.txt").write_text("keep")
    monkeypatch.chdir(work / "sub")
    for t in (work / "sub", work):
        with pytest.raises(LucidInputError, match="refusing to replace .* holds the working directory"):
            check_target(t, force=True)
    assert (work / "sub").is_dir()
    res = runner.invoke(app, ["scene", "edit", str(d), "--out", str(d.parent), "--remove-boxes", "0,0,1,1",
                              "--force"])
    assert res.exit_code == 2 and stage.is_file(), res.output
