"""What every LUCID task shares: content-hash cache keys, retries, the lake, the data folder.

``lucid_task`` wraps a plain function as a Prefect task whose cache key is a SHA-256 over
(the task's name, the hash of its source, and the *content* of its inputs as chosen by ``key``).
The default cache policy of Prefect 3 never hits across flow runs; an explicit key does, so an
unchanged scene is never converted, and an unchanged twin never ray-traced, twice. Results are
persisted (Prefect's local result storage, under ``data/`` when run through the ``lucid`` CLI).

The code part of the key covers only what the task depends on: the first-party modules its own
module imports, transitively (``module_closure``: static, ast over every import statement,
function-local ones included, and the parent packages an import runs). An edit elsewhere in
``lucid_core`` leaves the key, and the cached result, alone. ``code=`` names packages instead.
"""

from __future__ import annotations

import ast
import functools
import importlib.util
import inspect
import sys
import threading
from pathlib import Path
from typing import Any, Callable

from prefect import task

from lucid_core.lake import Lake, content_hash


def _source_hash(fn: Callable) -> str:
    try:
        return content_hash(inspect.getsource(fn), length=16)
    except (OSError, TypeError):
        return fn.__qualname__


@functools.lru_cache(maxsize=None)
def code_hash(packages: tuple[str, ...]) -> str:
    """SHA-256 over the Python sources of ``packages`` (e.g. ``("lucid_core.scene",)``).

    Part of every cache key, so upgrading the code behind a stage recomputes it instead of
    serving a result the new code would not produce.
    """
    parts = []
    for pkg in sorted(packages):
        spec = importlib.util.find_spec(pkg)
        if spec is None or not spec.origin:
            parts.append(pkg)
            continue
        root = Path(spec.origin).parent if spec.submodule_search_locations else Path(spec.origin)
        files = sorted(root.rglob("*.py")) if root.is_dir() else [root]
        parts.extend((str(f.relative_to(root)), f.read_bytes().hex()) for f in files)
    return content_hash(*parts, length=16)


FIRST_PARTY = ("lucid_core", "tasks")
"""Packages whose modules join a task's code hash when its module imports them (the rest is
third-party, pinned by the lock file)."""

def _module_file(mod: str, root: Path) -> Path | None:
    """The source file of module ``mod`` under ``root`` (the folder holding the top packages)."""
    base = root.joinpath(*mod.split("."))
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    return base.with_suffix(".py") if base.with_suffix(".py").is_file() else None


def _imported(path: Path, mod: str) -> set[str]:
    """Every module name an import statement anywhere in ``path`` may load (``from a import b``
    gives both ``a`` and ``a.b``: b may be a submodule; names that are no file drop out later)."""
    tree = ast.parse(path.read_bytes(), filename=str(path))
    pkg = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the package, one level up per extra dot
                base = pkg
                for _ in range(node.level - 1):
                    base = base.rpartition(".")[0]
                base = f"{base}.{node.module}" if node.module else base
            else:
                base = node.module or ""
            out.add(base)
            out.update(f"{base}.{a.name}" for a in node.names if a.name != "*")
    # importing a.b.c runs a/__init__.py and a/b/__init__.py first
    return {".".join(m.split(".")[:k]) for m in out for k in range(1, m.count(".") + 2)}


def module_closure(start: Path, start_mod: str, root: Path,
                   first_party: tuple[str, ...] = FIRST_PARTY) -> dict[str, Path]:
    """Module name -> source file of ``start`` (module ``start_mod``) and of every first-party
    module it imports, transitively. Static: nothing is imported, so a module's import-time code
    and an import inside a function count the same."""
    seen: dict[str, Path] = {start_mod: start}
    todo = [(start_mod, start)]
    while todo:
        mod, path = todo.pop()
        for name in sorted(_imported(path, mod)):
            if name in seen or name.split(".")[0] not in first_party:
                continue
            f = _module_file(name, root)
            if f is not None:
                seen[name] = f
                todo.append((name, f))
    return seen


def files_hash(files: dict[str, Path]) -> str:
    """SHA-256 over (module name, source bytes) of ``files`` (``module_closure``'s answer)."""
    return content_hash(*((m, files[m].read_bytes().hex()) for m in sorted(files)), length=16)


_CLOSURE_LOCK = threading.Lock()


def closure_hash(module: str) -> str:
    """``files_hash`` of the ``module_closure`` of an imported module (cached per process, as
    ``code_hash``: the sources do not change under a running worker). Serialised: tasks submitted
    together compute their keys in threads, and ``ast.parse`` is not thread-safe in CPython 3.11
    ("AST constructor recursion depth mismatch"), which made Prefect skip caching a result."""
    with _CLOSURE_LOCK:
        return _closure_hash(module)


@functools.lru_cache(maxsize=None)
def _closure_hash(module: str) -> str:
    m = sys.modules[module]
    src = inspect.getsourcefile(m) if getattr(m, "__file__", None) else None
    if src is None:  # no source file (an interactive session): the whole package, as before
        return code_hash(("lucid_core",))
    start = Path(src)
    spec = importlib.util.find_spec("lucid_core")
    root = Path(spec.origin).parent.parent  # the folder that holds lucid_core/ and tasks/
    return files_hash(module_closure(start, module, root))


def lucid_task(*, name: str, key: Callable[[dict], Any] | None = None, retries: int = 0,
               retry_delay_s: float = 2.0, cache: bool = True,
               code: tuple[str, ...] | None = None, **task_kw: Any):
    """Decorator: a Prefect task with a content-hash cache key (``key(params)`` picks the inputs).

    ``key`` returns the JSON-like value whose hash identifies the work (e.g. a file hash and a
    config section); by default every parameter is hashed. ``code``: the packages whose source
    joins the key; by default (None) the task's module and the first-party modules it imports,
    transitively (``module_closure``). ``cache=False``: never cached.
    """

    def deco(fn: Callable) -> Any:
        src = _source_hash(fn)
        mod = fn.__module__

        def cache_key(_ctx: Any, params: dict) -> str:
            ch = code_hash(tuple(code)) if code is not None else closure_hash(mod)
            return f"{name}-" + content_hash(name, src, ch, key(params) if key else params, length=40)

        opts: dict[str, Any] = dict(name=name, retries=retries, retry_delay_seconds=retry_delay_s,
                                    persist_result=True, **task_kw)
        if cache:
            opts["cache_key_fn"] = cache_key
        else:
            from prefect.cache_policies import NO_CACHE

            opts["cache_policy"] = NO_CACHE
        return task(**opts)(fn)

    return deco


def lake_of(cfg: Any) -> Lake:
    """The lake of a config."""
    return Lake.from_config(cfg)


def data_path(cfg: Any, *parts: str) -> Path:
    """A path under the config's data folder (created)."""
    p = Path(cfg.pipeline.data_dir, *parts)
    p.mkdir(parents=True, exist_ok=True)
    return p


def run_cached(t: Any, *args: Any, valid: Callable[[Any], bool] | None = None, **kwargs: Any) -> Any:
    """Call task ``t``; if its (possibly cached) result fails ``valid`` (e.g. the files it names
    were deleted), run it again with a refreshed cache. Keeps flows honest about their artefacts."""
    out = t(*args, **kwargs)
    if valid is not None and not valid(out):
        out = t.with_options(refresh_cache=True)(*args, **kwargs)
    return out
