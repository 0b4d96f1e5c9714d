"""Percent changes in any word order (issue 17, set E as a development set): "take the fleet down
by 25 %", "bring the robot count down 10 percent", "the rate, down 30 %", "put 20 % on top of the
rate". The earlier rules read a percent only after a verb and its field; here a percent left over
is tied to the field noun nearest to it in its clause and to the direction word nearest to it
("down", "more", "on top", "off", ...). A percent "of" something ("25 % of them") is a share, not
a change, and is left alone.
"""

from __future__ import annotations

import bisect
import re

from lucid_core.agent.parse_vocab import NUM, RATEW, _Found

_PCT = re.compile(NUM + r"\s*(?:%|percent|per\s+cent)(?!\s+of\b)")
_CLAUSE = re.compile(r"[.;!?]|,\s*(?:and|then|but)\b|\band\s+(?:then\s+)?(?:tell|check|find|give|show|let)\b")
_RATE_N = re.compile(r"\b(?:" + RATEW + r"|speed)\b")
_COUNT_N = re.compile(r"\b(?:fleet|robots?|amrs?|bots?|robot\s+count|count|headcount)\b")
_UPW = re.compile(r"\b(?:up|raise\w*|increase\w*|add\w*|more|extra|on\s+top|grow\w*|boost\w*|plus|higher|bump\w*|expand\w*|lift\w*)\b")
_DOWNW = re.compile(r"\b(?:down|lower\w*|reduc\w*|cut\w*|less|fewer|off|trim\w*|shrink\w*|minus|knock\w*|decreas\w*|drop\w*|slash\w*)\b")


def _nearest(rx: re.Pattern, s: str, pos: int):
    best = None
    for m in rx.finditer(s):
        d = abs(m.start() - pos)
        if best is None or d < best[0]:
            best = (d, m)
    return best


def extract(t: str, f: _Found) -> None:
    """Adds a factor to ``f.rate_ops`` / ``f.robots_ops`` for each percent no earlier rule took."""
    cuts = [(c.start(), c.end()) for c in _CLAUSE.finditer(t)]  # once: a long request stays linear
    for m in _PCT.finditer(t):
        if f.is_used(m.start(1)):
            continue
        i = bisect.bisect_left(cuts, (m.start(), -1))
        a = cuts[i - 1][1] if i else 0
        j = bisect.bisect_left(cuts, (m.end(), -1))
        b = cuts[j][0] if j < len(cuts) else len(t)
        s, p = t[a:b], m.start() - a
        rate, count = _nearest(_RATE_N, s, p), _nearest(_COUNT_N, s, p)
        up, down = _nearest(_UPW, s, p), _nearest(_DOWNW, s, p)
        if not (rate or count) or not (up or down):
            continue
        is_rate = bool(rate) and (not count or rate[0] <= count[0])
        sign = 1 if up and (not down or up[0] < down[0]) else -1
        x = 1 + sign * float(m.group(1)) / 100
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", x))
        f.take(m)
