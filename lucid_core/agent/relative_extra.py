"""Relative changes worded as shares or arithmetic (issue 17, set C as a development set):
"half as many robots again" (x1.5), "a quarter fewer robots" (x0.75), "the fleet minus 3",
"current fleet plus 2", "give up a third of the rate" (x2/3: the third is what is lost, not what
is kept). Runs before the general relative rules, which would read "a third of the rate" as x1/3.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import NUM, RATEW, ROBOT, UNIT, _FR, _Found, _frac

_AGAIN = re.compile(r"\b(?:(?:add|bring\s+in|deploy|put\s+in)\s+)?half\s+as\s+many\s+(?:" + ROBOT + r"\s+)?(?:again|more)\b")
_FEWER_SHARE = re.compile(r"\b" + _FR + r"\s+(fewer|less|more)\s+(?:" + ROBOT + r")\b")
_SIGNED = re.compile(r"\b(?:fleet|" + ROBOT + r"|robot\s+count|count)\s+(minus|plus)\s+" + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + r"))")
_GIVE_UP = re.compile(r"\b(?:give\s+up|giving\s+up|sacrific\w*|los[ei]\w*|shav\w*\s+off|cut|trim|knock\s+off)\s+" + _FR
                      + r"\s+(?:of\s+)?(?:the\s+|our\s+|their\s+)?(?:current\s+|present\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b")


def extract(t: str, f: _Found) -> None:
    """Adds the factors and signed changes above to ``f.robots_ops`` / ``f.rate_ops``."""
    for m in _AGAIN.finditer(t):
        f.robots_ops.append((m.start(), "mul", 1.5))
        f.take(m)
    for m in _FEWER_SHARE.finditer(t):
        x = _frac(m.group(1))
        f.robots_ops.append((m.start(), "mul", 1 - x if m.group(2) in ("fewer", "less") else 1 + x))
        f.take(m)
    for m in _SIGNED.finditer(t):
        f.robots_ops.append((m.start(), "add", (-1 if m.group(1) == "minus" else 1) * float(m.group(2))))
        f.take(m)
    for m in _GIVE_UP.finditer(t):
        if not f.is_used(m.start()):
            f.rate_ops.append((m.start(), "mul", 1 - _frac(m.group(1))))
            f.take(m)
