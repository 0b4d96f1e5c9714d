"""Common typos of the few words the rules key on (issue 17, set D as a development set).

Operators type fast ("set 16 robtos, chek feasibility"); a misspelt noun leaves its number without
a field and the request turns ambiguous. Only misspellings that are no other English word are
mapped, each to the one word it stands for, so a correct request is never changed.
"""

from __future__ import annotations

import re

_TYPOS = [
    (r"\b(?:robtos?|rboots?|rbots?|robts?|roobts?|robost|rootbs?|robtos|orbots?|robotos|robtots?|rboot)\b", "robots"),
    (r"\b(?:chek|chekc|chcek|cehck|chekk|chck|checl|chekcing|cheking)\b", "check"),
    (r"\b(?:feasiblity|feasability|feasibilty|fesibility|feasibillity)\b", "feasibility"),
    (r"\b(?:mpbs|mbsp|mbpss|mpbs)\b", "mbps"),
    (r"\b(?:maximze|maximse|maxmise|maxmize|maximsie)\b", "maximise"),
    (r"\b(?:raet|rtae)\b", "rate"),
    (r"\b(?:fleeet|flet)\b", "fleet"),
]
_TYPOS_RE = [(re.compile(p), w) for p, w in _TYPOS]


def fix_typos(t: str) -> str:
    """``t`` (lower case) with the misspellings above replaced by their word."""
    for rx, w in _TYPOS_RE:
        t = rx.sub(w, t)
    return t
