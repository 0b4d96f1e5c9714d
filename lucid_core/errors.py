"""Exceptions shared across LUCID.

``LucidInputError`` is the one a user sees for bad input: it names the offending field (and the
index where one applies) so the CLI can print it and exit with code 2 instead of a traceback.
"""

from __future__ import annotations


class LucidError(Exception):
    """Base class of LUCID's own errors."""


class LucidInputError(LucidError, ValueError):
    """Bad user input: the message names the field and, where it applies, the offending index."""

    def __init__(self, field: str, message: str, index: int | tuple[int, ...] | None = None):
        self.field = field
        self.index = index
        self.message = message
        where = field if index is None else f"{field}[{_fmt_index(index)}]"
        super().__init__(f"{where}: {message}")

    def __reduce__(self):
        # picklable with its own arguments: an error raised in a worker process (multiprocessing
        # pools, Prefect task runners) must reach the parent intact, not kill the pool's result thread
        return (type(self), (self.field, self.message, self.index))


def _fmt_index(index: int | tuple[int, ...]) -> str:
    if isinstance(index, tuple):
        return ", ".join(str(i) for i in index)
    return str(index)
