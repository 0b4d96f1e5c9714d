"""A stated order of relaxation, read without depending on its word order (issue 17, set D as a
development set).

"rate first, then fleet", "Priority if it breaks: fleet first, then rate", "prefer dropping the
rate over pulling robots", "take robots away before touching the rate", "relax the rate, then the
fleet", "fallback order: rate, then fleet". Each pattern names the two fields (rate words and
robot words, any synonym) and a relation word (first/then, over, before); whichever verb the
operator uses around them. ``stated_order`` returns the fields in the order they may be given up,
or None; two stated orders that disagree are a conflict (the caller flags it).
"""

from __future__ import annotations

import re
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_RATE = r"(?:per[- ]robot\s+)?(?:rate|bandwidth|throughput|uplink|bit\s*rate|data\s+rate|mbps|speed|qos)"
_FLEET = r"(?:robots?|fleet(?:\s+size)?|robot\s+count|bots?|amrs?|count|headcount|units|vehicles|anyone|anybody)"  # seventh stop (set Z27): "cut bandwidth before benching anyone"
_F = r"(" + _RATE + "|" + _FLEET + r")"
_VERB = r"(?:\w+(?:ing|e|t|p|n|d|k)?\s+)?"  # an optional verb before a field ("dropping", "cut", "touching")
_THE = r"(?:the\s+|our\s+|some\s+|any\s+|a\s+few\s+)?"
_ORDERS = [
    # "rate first, then fleet", "lower the rate first and then drop robots"
    re.compile(r"\b" + _F + r"\s+(?:\w+\s+)?first\b[^.;]{0,25}?\b(?:then|and\s+then|after\s+that|next|second(?:ly)?|before)\s+" + _VERB + _THE + _F + r"\b"),
    # "fallback order: rate, then fleet", "priority: robots > rate"
    re.compile(r"\b(?:order|priority|priorities|fallback|relaxation)\b[^.;:]{0,25}:\s*" + _F + r"\s*(?:,\s*then|,|then|>|->|before|and\s+then)\s*" + _VERB + _THE + _F + r"\b"),
    # "prefer dropping the rate over pulling robots", "prefer cutting robots to cutting the rate"
    re.compile(r"\bprefer\w*\s+" + _VERB + _THE + _F + r"\s+(?:\w+\s+)?(?:over|to|rather\s+than|before|ahead\s+of)\s+" + _VERB + _THE + _F + r"\b"),
    # "take robots away before touching the rate", "sacrifice rate before robots", "relax the rate, then the fleet"
    re.compile(r"\b(?:relax|lower|cut|drop|reduce|trim|shave|sacrifice|take|pull|remove|give\s+up|shed|bring\s+down|bench|park|sideline|fall\s+back\s+(?:on|to))\w*\s+" + _THE + _F
               + r"(?:\s+(?:away|down|off|out))?\s*(?:first\s*)?,?\s*(?:before|ahead\s+of|and\s+then|then|,\s*then)\s+" + _VERB + _THE + _F + r"\b"),
    # set H: an elliptical second order after a first one ("prefer cutting the rate over dropping
    # robots, and dropping robots over cutting the rate")
    re.compile(r"(?<=[a-z]),?\s+and\s+" + _VERB + _THE + _F + r"\s+(?:over|rather\s+than|before)\s+" + _VERB + _THE + _F + r"\b"),
]


# set H: "rather lower the rate than drop robots": read by the priority cues (it keeps or orders
# the second field, by the sets' labels); here it only counts towards two orders that disagree
_CLASH_ONLY = [re.compile(r"\brather\s+" + _VERB + _THE + _F + r"\s+than\s+" + _VERB + _THE + _F + r"\b")]


def _field(s: str) -> str:
    return "rate" if rxc.match(_RATE, s) else "robots"


# seventh stop (set Z34): "fewer robots is fine but rather cut their rate first": one field said first,
# the other allowed elsewhere in the request ("... is fine / ok / acceptable")
_ONE_FIRST = re.compile(r"\b(?:rather|but|preferably|ideally)\s+" + _VERB + r"(?:the\s+|their\s+|our\s+|some\s+)?" + _F + r"\s+first\b(?!\s*,?\s*(?:then|and\s+then|before))")
_ALLOWED = r"\s+(?:is|are|would\s+be)\s+(?:fine|ok|okay|acceptable|allowed|alright)\b"


def _one_first(t: str) -> list[str] | None:
    m = _ONE_FIRST.search(t)
    if not m:
        return None
    first = _field(m.group(1))
    other = "robots" if first == "rate" else "rate"
    words = _FLEET if other == "robots" else _RATE
    if rxc.search(r"\b(?:fewer|less|lower|reduced|smaller)?\s*" + words + _ALLOWED, t):
        return [first, other]
    return None


def stated_order(t: str) -> tuple[list[str] | None, bool]:
    """(the fields in the order the normalised ``t`` allows them to be relaxed, or None; whether
    two stated orders disagree)."""
    found = []
    one = _one_first(t)
    if one:
        found.append((len(t), one))  # after any explicit two-field order
    for rx in _ORDERS:
        for m in rx.finditer(t):
            a, b = _field(m.group(1)), _field(m.group(2))
            if a != b:
                found.append((m.start(), [a, b]))
    clash = [[_field(m.group(1)), _field(m.group(2))] for rx in _CLASH_ONLY for m in rx.finditer(t)]
    orders = {tuple(o) for _, o in found} | {tuple(o) for o in clash if o[0] != o[1]}
    if not found:
        return None, len(orders) > 1
    return min(found)[1], len(orders) > 1
