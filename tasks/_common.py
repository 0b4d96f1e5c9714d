"""What every LUCID task shares: content-hash cache keys, retries, the lake, the data folder.

``lucid_task`` wraps a plain function as a Prefect task whose cache key is a SHA-256 over
(the task's name, the hash of its source, and the *content* of its inputs as chosen by ``key``).
The default cache policy of Prefect 3 never hits across flow runs; an explicit key does, so an
unchanged scene is never converted, and an unchanged twin never ray-traced, twice. Results are
persisted (Prefect's local result storage, under ``data/`` when run through the ``lucid`` CLI).
"""

from __future__ import annotations

import functools
import importlib.util
import inspect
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


def lucid_task(*, name: str, key: Callable[[dict], Any] | None = None, retries: int = 0,
               retry_delay_s: float = 2.0, cache: bool = True,
               code: tuple[str, ...] = ("lucid_core",), **task_kw: Any):
    """Decorator: a Prefect task with a content-hash cache key (``key(params)`` picks the inputs).

    ``key`` returns the JSON-like value whose hash identifies the work (e.g. a file hash and a
    config section); by default every parameter is hashed. ``code``: the packages whose source
    joins the key (narrow it for expensive stages). ``cache=False``: never cached.
    """

    def deco(fn: Callable) -> Any:
        src = _source_hash(fn)

        def cache_key(_ctx: Any, params: dict) -> str:
            return f"{name}-" + content_hash(name, src, code_hash(tuple(code)),
                                             key(params) if key else params, length=40)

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
