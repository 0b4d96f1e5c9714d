"""Reliability tests (issue 13): bounded, reproducible property-based fuzzing and fault tests.

Every fuzz test uses ``fuzz_settings(n)``: exactly ``n`` examples, no deadline, derandomized and
without an example database, so CI runs the same cases every time. Each test counts the examples
it really ran in ``FUZZ_COUNTS``; the counts are printed in the terminal summary and, when the
environment names a file in ``LUCID_FUZZ_COUNTS``, written there as JSON (docs/reliability.md).
"""

from __future__ import annotations

import json
import os

from reliability_common import FUZZ_COUNTS


def pytest_terminal_summary(terminalreporter):
    if not FUZZ_COUNTS:
        return
    terminalreporter.write_sep("-", "fuzz examples run")
    for name, n in sorted(FUZZ_COUNTS.items()):
        terminalreporter.write_line(f"{name}: {n}")
    path = os.environ.get("LUCID_FUZZ_COUNTS")
    if path:
        with open(path, "w") as fh:
            json.dump(dict(sorted(FUZZ_COUNTS.items())), fh, indent=1)
