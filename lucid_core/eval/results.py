"""Measured results as files the report reads: ``<dir>/<name>.csv`` plus ``<name>.meta.json``.

Benchmarks and evaluation commands that produce a table for ``lucid report`` write it here, so
the report never parses a Markdown doc or re-runs a benchmark. The default folder is
``docs/results/`` of the repository: those files are committed, so a fresh clone's report shows
the last measured numbers, each dated and with the command that refreshes it.

The meta file holds: ``name``, ``title``, ``command`` (the exact command line that refreshes the
table), ``created_utc`` (ISO 8601), ``git_rev``, ``versions`` (package versions), ``twin_ids``,
``figures`` (PNG file names beside the CSV), ``paper`` (the paper's values, free-form dict, where
it gives one), ``notes`` and any ``extra`` keys. Both files are written atomically.
"""

from __future__ import annotations

import csv
import io
import json
import subprocess
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any, Iterable

from lucid_core.errors import LucidInputError
from lucid_core.io_atomic import atomic_write_text

REPO = Path(__file__).resolve().parents[2]
DEFAULT_DIR = REPO / "docs" / "results"
VERSION_PACKAGES = ("lucid", "numpy", "scipy", "sionna-rt", "mitsuba", "drjit", "torch", "torch-geometric",
                    "lightning", "prefect", "deltalake", "pyarrow", "mlflow", "usd-core")


def package_versions(packages: Iterable[str] = VERSION_PACKAGES) -> dict[str, str]:
    """Installed version of each package (``"absent"`` when not installed)."""
    out = {}
    for p in packages:
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            out[p] = "absent"
    return out


def git_rev(repo: Path = REPO) -> str:
    """The checkout's short commit id, ``"unknown"`` outside a git checkout."""
    try:
        return subprocess.run(["git", "-C", str(repo), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                              text=True, timeout=10).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def write_result(name: str, rows: list[dict[str, Any]], *, title: str, command: str, out_dir: Path | None = None,
                 twin_ids: Iterable[str] = (), figures: Iterable[str] = (), paper: dict | None = None,
                 notes: str = "", extra: dict | None = None) -> Path:
    """Write ``rows`` (one dict per row, same keys) as ``<out_dir>/<name>.csv`` and its meta file.

    Returns the CSV path. Columns follow the first row's key order; later rows may add keys.
    """
    out_dir = Path(out_dir) if out_dir is not None else DEFAULT_DIR
    out_dir.mkdir(parents=True, exist_ok=True)
    cols: list[str] = []
    for r in rows:
        cols += [k for k in r if k not in cols]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: r.get(k, "") for k in cols})
    meta = {"name": name, "title": title, "command": command,
            "created_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"), "git_rev": git_rev(),
            "versions": package_versions(), "twin_ids": list(twin_ids), "figures": list(figures),
            "paper": paper or {}, "notes": notes, **(extra or {})}
    path = out_dir / f"{name}.csv"
    atomic_write_text(path, buf.getvalue())
    atomic_write_text(out_dir / f"{name}.meta.json", json.dumps(meta, indent=2, sort_keys=False) + "\n")
    return path


def read_result(name: str, out_dir: Path | None = None) -> tuple[list[dict[str, str]], dict] | None:
    """``(rows, meta)`` of a written result (values as strings), or None when either file is missing;
    a meta file that is not a JSON object raises ``LucidInputError`` naming it."""
    out_dir = Path(out_dir) if out_dir is not None else DEFAULT_DIR
    path, meta_path = out_dir / f"{name}.csv", out_dir / f"{name}.meta.json"
    if not (path.is_file() and meta_path.is_file()):
        return None
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    try:
        meta = json.loads(meta_path.read_text())
    except (ValueError, UnicodeDecodeError) as e:
        raise LucidInputError("--results", f"{meta_path}: not JSON ({e})") from None
    if not isinstance(meta, dict):
        raise LucidInputError("--results", f"{meta_path}: expected a JSON object, got {type(meta).__name__}")
    return rows, meta
