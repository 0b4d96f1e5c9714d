"""Shared helpers of the reliability tests: fuzz settings, example counters, subprocess runs."""

from __future__ import annotations

import os
import subprocess
import sys
from collections import Counter
from pathlib import Path

from hypothesis import HealthCheck, settings

REPO_ROOT = Path(__file__).resolve().parents[2]
FUZZ_COUNTS: Counter = Counter()


def fuzz_settings(n: int):
    """Exactly ``n`` reproducible examples: derandomized, no database, no deadline."""
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=list(HealthCheck), print_blob=False)


def count(name: str) -> None:
    FUZZ_COUNTS[name] += 1


def run_py(code: str, *args: str, timeout: float = 120, env: dict | None = None) -> subprocess.CompletedProcess:
    """Run ``python -c code`` in a fresh interpreter (the repo on sys.path)."""
    e = dict(os.environ)
    e["PYTHONPATH"] = str(REPO_ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    return subprocess.run([sys.executable, "-c", code, *args], cwd=REPO_ROOT, capture_output=True,
                          text=True, timeout=timeout, env=e)


def lucid(*args: str, timeout: float = 300, env: dict | None = None, input: str | None = None,
          cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run the ``lucid`` CLI of this tree in a subprocess."""
    e = dict(os.environ)
    e["PYTHONPATH"] = str(REPO_ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "flows.cli.main", *args], cwd=cwd or REPO_ROOT,
                          capture_output=True, text=True, timeout=timeout, env=e, input=input)


def one_line_error(p: subprocess.CompletedProcess) -> str:
    """Assert ``p`` failed as bad input: exit 2, one ``error:`` line on stderr, no traceback."""
    assert p.returncode == 2, (p.returncode, p.stdout[-2000:], p.stderr[-2000:])
    assert "Traceback" not in p.stderr and "Traceback" not in p.stdout, p.stderr[-3000:]
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr[-3000:]
    return lines[0]
