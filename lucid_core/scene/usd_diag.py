"""pxr's C++ diagnostics, captured and reduced to one line; missing referenced files.

pxr reports problems in two ways: ``Tf.ErrorException`` (a Python exception whose text is one
``Error in '<C++ function>' at line N in file <C++ file> : '<message>'`` block per posted error)
and warnings that TfDiagnosticMgr prints straight to stderr ("Warning: in _ReportErrors at line
3326 of .../stage.cpp -- ..."). ``captured()`` installs a ``UsdUtils.CoalescingDiagnosticDelegate``
for the duration of a block, so nothing reaches stderr behind the CLI's back, and hands the
warnings back as one-line strings; ``one_line_error`` turns an exception's text into one line that
names the file and keeps only pxr's own message (no C++ function names, source lines or paths of
the USD build).
"""

from __future__ import annotations

import re
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

_BLOCK = re.compile(r"Error in '[^']*' at line \d+ in file \S+ : '(.*?)'\s*(?=(?:Error in ')|\Z)", re.S)
_GENERIC = ("Failed to open layer", "Failed to open stage", "Cannot open")
# pxr appends "(instantiating stage on stage @file@ <0x...>)" and similar: noise for a user
_TAIL = re.compile(r"\s*\((?:instantiating|recomposing) stage on stage @[^@]*@ <0x[0-9a-f]+>\)\s*$")


def _squash(text: str) -> str:
    return " ".join(str(text).split())


def pxr_messages(text: str) -> list[str]:
    """The messages of a ``Tf.ErrorException`` text (or of any pxr diagnostic), one line each."""
    found = [_squash(m) for m in _BLOCK.findall(str(text))]
    if not found:
        s = _squash(text)
        return [s] if s else []
    return [m for m in found if m]


def one_line_error(path: Path | str, text: str) -> str:
    """``cannot open FILE: REASON`` from a pxr error text: the most specific message (a parser's
    ``file:line:col: what``, a crate reader's complaint) in preference to the generic "Failed to
    open layer", with the file's own path prefix removed from the message."""
    p = str(path)
    msgs = pxr_messages(text)
    specific = [m for m in msgs if not m.startswith(_GENERIC)]
    if specific:
        reason = specific[0]
        for pre in (p + ":", str(Path(p).resolve()) + ":"):
            if reason.startswith(pre):
                reason = "line " + reason[len(pre):].lstrip()
                break
    else:
        reason = "not a readable USD file (invalid, truncated or corrupt)"
    reason = reason.replace(" in </>", "")
    if len(reason) > 200:
        reason = reason[:197] + "..."
    return f"cannot open {p}: {reason}"


@dataclass
class Captured:
    """Warnings and status messages pxr posted inside a ``captured()`` block, one line each."""

    messages: list[str]


@contextmanager
def captured() -> Iterator[Captured]:
    """Route pxr diagnostics posted inside the block to a list instead of stderr. Errors still
    raise ``Tf.ErrorException`` as usual; warnings land in ``Captured.messages``."""
    from pxr import UsdUtils

    out = Captured([])
    delegate = UsdUtils.CoalescingDiagnosticDelegate()
    try:
        yield out
    finally:
        for d in delegate.TakeUncoalescedDiagnostics():
            msg = _TAIL.sub("", _squash(d.commentary))
            if msg:
                out.messages.append(msg)
        del delegate


@contextmanager
def stderr_to(lines: list[str]) -> Iterator[None]:
    """Redirect the process's file descriptor 2 for the block and append what C++ wrote there
    (pxr's crate reader prints some complaints, e.g. ``failed call to posix_madvise``, straight to
    stderr, past TfDiagnosticMgr) to ``lines``. Use it around short native calls only: anything
    else writing to stderr meanwhile (a progress bar) is captured too."""
    import os
    import sys
    import tempfile

    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no usable fd 2 (embedded interpreters): nothing to capture
        yield
        return
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            text = tmp.read(65536).decode("utf-8", "replace")
            lines.extend(_squash(ln) for ln in text.splitlines() if ln.strip())


_MISSING = re.compile(r"Could not open asset @([^@]*)@ for (\w+) introduced by @[^@]*@<([^>]*)>")
_SUBLAYER = re.compile(r"Could not load sublayer @([^@]*)@ of layer @([^@]*)@")


def missing_assets(stage) -> list[dict]:
    """The referenced, payloaded or sublayered files of ``stage`` that could not be opened:
    ``[{"prim": "/World/A", "path": "/abs/file.usda", "arc": "reference"}]``, from the stage's
    composition errors (``PcpErrorInvalidAssetPath`` and kin), sorted, without duplicates."""
    seen: dict[tuple, dict] = {}
    for err in stage.GetCompositionErrors():
        text = _squash(str(err))
        m = _MISSING.search(text)
        if m:
            rec = {"prim": m.group(3) or "/", "path": m.group(1), "arc": m.group(2)}
        else:
            m = _SUBLAYER.search(text)
            if not m and "InvalidSublayer" not in type(err).__name__ and "InvalidAssetPath" not in type(err).__name__:
                continue
            rec = {"prim": "/", "path": m.group(1) if m else text, "arc": "sublayer"}
        seen[(rec["prim"], rec["path"], rec["arc"])] = rec
    return [seen[k] for k in sorted(seen)]
