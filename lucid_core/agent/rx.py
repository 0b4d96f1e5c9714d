"""The ``re`` module functions the intent parser uses, over a compile cache with no size limit.

The parser's rules are several hundred regular expressions, many written inline. ``re`` keeps only the
last 512 compiled patterns, so a request that reaches rules evicted by earlier requests compiled them
again: measured on the blind sets, single requests took 80-270 ms against a median of 3 ms (issue 17's
budget is 50 ms a request). Here every pattern is compiled once per process and kept. Same signatures
and results as ``re``.
"""

from __future__ import annotations

import functools
import re


@functools.lru_cache(maxsize=None)
def _compiled(pattern: str, flags: int) -> re.Pattern:
    return re.compile(pattern, flags)


def _rx(pattern, flags: int = 0) -> re.Pattern:
    return pattern if isinstance(pattern, re.Pattern) else _compiled(pattern, flags)


def compile(pattern, flags: int = 0) -> re.Pattern:  # noqa: A001 (the name ``re`` uses)
    return _rx(pattern, flags)


def search(pattern, string: str, flags: int = 0):
    return _rx(pattern, flags).search(string)


def match(pattern, string: str, flags: int = 0):
    return _rx(pattern, flags).match(string)


def fullmatch(pattern, string: str, flags: int = 0):
    return _rx(pattern, flags).fullmatch(string)


def finditer(pattern, string: str, flags: int = 0):
    return _rx(pattern, flags).finditer(string)


def findall(pattern, string: str, flags: int = 0):
    return _rx(pattern, flags).findall(string)


def split(pattern, string: str, maxsplit: int = 0, flags: int = 0):
    return _rx(pattern, flags).split(string, maxsplit)


def sub(pattern, repl, string: str, count: int = 0, flags: int = 0) -> str:
    return _rx(pattern, flags).sub(repl, string, count)

