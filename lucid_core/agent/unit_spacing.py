"""Units written apart or with a direction word, folded to one unit token before the rules run.

Set G: "3 mega bit per second" was a bare 3 (asked back), and "fourteen bots ... push 8 megs up"
read "up" as a raise by 8 (14 Mbit/s). Here "mega bit(s)", "mega byte(s)", "mbit per second"
become the unit the vocabulary knows, and "megs up" / "mbps up" / "mbps upstream" become the unit
plus "uplink" (a direction of the link, not a change).
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import Rewrites

# only the spaced or hyphenated forms: "megabit" alone is the vocabulary's own unit word
_SPACED = Rewrites([
    (re.compile(r"\bmega(?:\s+|\s*-\s*)bits?(?:\s*(?:/\s*s|per\s+sec(?:ond)?|a\s+second|each\s+second|ps))?\b"), "mbps"),
    (re.compile(r"\bmega(?:\s+|\s*-\s*)bytes?(?:\s*(?:/\s*s|per\s+sec(?:ond)?|a\s+second|ps))?\b"), "megabytes per second"),
    (re.compile(r"\bm\s?bits?\s+(?:per|a)\s+sec(?:ond)?\b"), "mbps"),
    (re.compile(r"\bgiga(?:\s+|\s*-\s*)bits?(?:\s*(?:/\s*s|per\s+sec(?:ond)?|ps))?\b"), "gbps"),
    (re.compile(r"\bkilo(?:\s+|\s*-\s*)bits?(?:\s*(?:/\s*s|per\s+sec(?:ond)?|ps))?\b"), "kbps"),
])
# "8 megs up", "6 mbps upstream": the direction of the link; "up by 2 Mbps" / "up to 8" stay
_UP = re.compile(r"(\d(?:\.\d+)?\s*(?:megs?|mbps|mbit/s|mb/s|mbits?))\s+(?:up(?:stream|link|load)?|upwards)\b(?!\s+(?:by|to|from)\b)")


def fold(t: str) -> str:
    """``t`` (lower case) with spaced units joined and "megs up" read as an uplink rate."""
    if "mega" not in t and "giga" not in t and "kilo" not in t and " up" not in t and "bit" not in t:
        return t
    return _UP.sub(r"\1 uplink", _SPACED.apply(t))
