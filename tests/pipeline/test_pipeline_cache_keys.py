"""Task cache keys hash only the modules the task imports (``tasks._common.module_closure``): an
edit outside the closure keeps the key, an edit inside changes it."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tasks._common import files_hash, lucid_task, module_closure

REPO = Path(__file__).resolve().parents[2]


def _write(root: Path, rel: str, text: str) -> Path:
    p = root / rel
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return p


def test_closure_follows_local_relative_and_parent_imports(tmp_path):
    _write(tmp_path, "lucid_core/__init__.py", "")
    _write(tmp_path, "lucid_core/sub/__init__.py", "from .inner import X\n")
    _write(tmp_path, "lucid_core/sub/inner.py", "import numpy\nX = 1\n")
    _write(tmp_path, "lucid_core/sub/used.py", "def f():\n    from lucid_core import lazy\n    return lazy\n")
    _write(tmp_path, "lucid_core/lazy.py", "Y = 2\n")
    _write(tmp_path, "lucid_core/unused.py", "Z = 3\n")
    task = _write(tmp_path, "tasks/t.py", "def run():\n    from lucid_core.sub.used import f\n    return f()\n")
    c = module_closure(task, "tasks.t", tmp_path)
    assert set(c) == {"tasks.t", "lucid_core", "lucid_core.sub", "lucid_core.sub.inner", "lucid_core.sub.used",
                      "lucid_core.lazy"}  # no numpy (third party), no lucid_core.unused, no tasks/__init__
    before = files_hash(c)
    _write(tmp_path, "lucid_core/unused.py", "Z = 4\n")
    assert files_hash(module_closure(task, "tasks.t", tmp_path)) == before
    _write(tmp_path, "lucid_core/lazy.py", "Y = 3\n")
    assert files_hash(module_closure(task, "tasks.t", tmp_path)) != before


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    """A copy of the repository's lucid_core/ and tasks/ (sources only) to edit."""
    root = tmp_path_factory.mktemp("tree")
    for pkg in ("lucid_core", "tasks"):
        shutil.copytree(REPO / pkg, root / pkg, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return root


def test_evaluate_key_ignores_the_agent_and_follows_the_rrm(tree):
    task = tree / "tasks" / "evaluate.py"
    c = module_closure(task, "tasks.evaluate", tree)
    files = {p.relative_to(tree).as_posix() for p in c.values()}
    assert "lucid_core/rrm/power.py" in files and "lucid_core/planning/wireless.py" in files
    # the config's agent.backend check reads the backend registry (lucid_core.agent.backends), but
    # no parser, guard or surrogate module is in the closure
    assert not any(f.startswith("lucid_core/surrogate/") for f in files)
    assert not any(f.startswith("lucid_core/agent/") and f not in ("lucid_core/agent/__init__.py",
                                                                   "lucid_core/agent/backends.py") for f in files)
    before = files_hash(c)
    outside = tree / "lucid_core" / "agent" / "base.py"
    outside.write_bytes(outside.read_bytes() + b"\n# an edit\n")
    assert files_hash(module_closure(task, "tasks.evaluate", tree)) == before
    inside = tree / "lucid_core" / "rrm" / "power.py"
    inside.write_bytes(inside.read_bytes() + b"\n# an edit\n")
    assert files_hash(module_closure(task, "tasks.evaluate", tree)) != before


def test_code_override_and_default_key(monkeypatch):
    import tasks._common as common

    def f(x: int) -> int:
        return x

    seen = {}
    monkeypatch.setattr(common, "closure_hash", lambda m: seen.setdefault("closure", m) and "C")
    monkeypatch.setattr(common, "code_hash", lambda pk: seen.setdefault("code", pk) and "P")
    default = lucid_task(name="t")(f)
    narrowed = lucid_task(name="t", code=("lucid_core.rrm",))(f)
    k1 = default.cache_key_fn(None, {"x": 1})
    k2 = narrowed.cache_key_fn(None, {"x": 1})
    assert seen == {"closure": __name__, "code": ("lucid_core.rrm",)} and k1 != k2
