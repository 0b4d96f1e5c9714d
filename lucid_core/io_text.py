"""Reading a user's text file (``.map``, ``.scen``, TOML, JSONL): every failure names the file.

``read_user_text(path, field)`` returns the file's text or raises ``LucidInputError(field, ...)``
whose message holds the path and what is wrong (missing, a folder, unreadable, not UTF-8 with
the byte offset). Readers call it instead of ``Path.read_text`` so that a binary file given by
mistake is reported as ``error: FIELD: PATH: not UTF-8 text (...)``, not as a bare decode error.
"""

from __future__ import annotations

from pathlib import Path

from lucid_core.errors import LucidInputError


def read_user_text(path: str | Path, field: str, what: str = "text") -> str:
    """UTF-8 text of ``path`` (a leading BOM is dropped); ``what`` names the expected format."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise LucidInputError(field, f"no such file: {p}") from None
    except IsADirectoryError:
        raise LucidInputError(field, f"{p} is a folder, expected a {what} file") from None
    except PermissionError:
        raise LucidInputError(field, f"cannot read {p}: permission denied") from None
    except OSError as e:
        raise LucidInputError(field, f"cannot read {p}: {e.strerror or e}") from None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise LucidInputError(field, f"{p}: not UTF-8 {what} ({e.reason} at byte {e.start})") from None
