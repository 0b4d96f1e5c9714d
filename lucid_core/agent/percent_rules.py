"""Percent and fraction changes in any word order (issue 17, set E as a development set): "take the
fleet down by 25 %", "bring the robot count down 10 percent", "the rate, down 30 %", "put 20 % on top
of the rate". The earlier rules read a percent only after a verb and its field; here a percent left
over is tied to the field noun nearest to it in its clause and to the direction word nearest to it
("down", "more", "on top", "off", ...). A percent "of" something ("25 % of them") is a share, not
a change, and is left alone.

Fractions left over by the verb-first rules get the same treatment (sixth stop, sets Z12-Z17 as
development sets): "the fleet down by a sixth", "a quarter less rate" are changes (1 -/+ the
fraction); "go down to two-thirds of that", "run 3/4 of the fleet" are shares (the fraction of the
current value), and "lose two-thirds of the rate" a change again (the verb before "of" gives the
direction).
"""

from __future__ import annotations

import bisect
import re

from lucid_core.agent.parse_vocab import _FR, NUM, RATEW, _Found, _frac

_PCT = re.compile(NUM + r"\s*(?:%|percent|per\s+cent)(?!\s+of\b)")
_CLAUSE = re.compile(r"[.;!?]|,\s*(?:and|then|but)\b|\band\s+(?:then\s+)?(?:tell|check|find|give|show|let)\b")
_RATE_N = re.compile(r"\b(?:" + RATEW + r"|speed)\b")
_COUNT_N = re.compile(r"\b(?:fleet|robots?|amrs?|bots?|robot\s+count|count|headcount)\b")
_UPW = re.compile(r"\b(?:up|raise\w*|increase\w*|add\w*|more|extra|on\s+top|grow\w*|boost\w*|plus|higher|bump\w*|expand\w*|lift\w*)\b")
_DOWNW = re.compile(r"\b(?:down|lower\w*|reduc\w*|cut\w*|less|fewer|off|trim\w*|shrink\w*|minus|knock\w*|decreas\w*|drop\w*|slash\w*)\b")


# a fraction: the words "_FR" knows ("a third", "2 thirds" once normalised) or digits "3/4"
_FRAC = re.compile(r"(?<![\w./])(?:" + _FR + r"|(\d)\s*/\s*(\d{1,2}))(?![\w/])")
# "F of <the field>" is a share unless a change verb stands right before it ("cut a third of the fleet")
_OF_FIELD = re.compile(r"\s+of\s+(?:that|this|it|them|those|the\s+\w+|our\s+\w+|what\s+we)\b")
_SHARE_CHANGE_BEFORE = re.compile(r"\b(?:(up|raise\w*|increase\w*|add\w*|grow\w*|boost\w*|bump\w*|expand\w*|lift\w*)"
                                  r"|(lower\w*|reduc\w*|cut\w*|trim\w*|shrink\w*|knock\w*|decreas\w*|drop\w*|slash\w*|los[ei]\w*"
                                  r"|remov\w*|bench\w*|park\w*|take\s+away|sacrific\w*|give\s+up))\s+(?:another\s+|only\s+|just\s+|about\s+|roughly\s+)?$")
# the field named right after the fraction (group 1: the rate)
_FIELD_AFTER = re.compile(r"\s+(?:of\s+)?(?:more\s+|less\s+|fewer\s+|extra\s+|lower\s+|higher\s+)?(?:the\s+|our\s+|their\s+|its\s+)?(?:current\s+|present\s+)?"
                          r"(?:per[- ]robot\s+)?(?:(" + RATEW + r"|speed)|fleet|robots?|amrs?|bots?|robot\s+count|count|headcount)\b")
_RUNNING_N = re.compile(r"\b(?:running|run|have|got)\s+\d+\b")


def _nearest(rx: re.Pattern, s: str, pos: int):
    best = None
    for m in rx.finditer(s):
        d = abs(m.start() - pos)
        if best is None or d < best[0]:
            best = (d, m)
    return best


def extract(t: str, f: _Found) -> None:
    """Adds a factor to ``f.rate_ops`` / ``f.robots_ops`` for each percent and each fraction (a half,
    here) no earlier rule took."""
    cuts = [(c.start(), c.end()) for c in _CLAUSE.finditer(t)]  # once: a long request stays linear
    _percents(t, f, cuts)
    _fractions(t, f, cuts)


def extract_fractions(t: str, f: _Found) -> None:
    """Adds a factor to ``f.rate_ops`` / ``f.robots_ops`` for each fraction no earlier rule took. Runs
    before the robot-count rules, which would read the "2" of "2 thirds of the robots" as a count."""
    _fractions(t, f, [(c.start(), c.end()) for c in _CLAUSE.finditer(t)], skip_half=True)


def _clause(t: str, cuts: list, m: re.Match) -> tuple[str, int]:
    """The clause around ``m`` and ``m``'s position in it."""
    i = bisect.bisect_left(cuts, (m.start(), -1))
    a = cuts[i - 1][1] if i else 0
    j = bisect.bisect_left(cuts, (m.end(), -1))
    b = cuts[j][0] if j < len(cuts) else len(t)
    return t[a:b], m.start() - a


def _percents(t: str, f: _Found, cuts: list) -> None:
    for m in _PCT.finditer(t):
        if f.is_used(m.start(1)):
            continue
        s, p = _clause(t, cuts, m)
        rate, count = _nearest(_RATE_N, s, p), _nearest(_COUNT_N, s, p)
        up, down = _nearest(_UPW, s, p), _nearest(_DOWNW, s, p)
        if not (rate or count) or not (up or down):
            continue
        is_rate = bool(rate) and (not count or rate[0] <= count[0])
        sign = 1 if up and (not down or up[0] < down[0]) else -1
        x = 1 + sign * float(m.group(1)) / 100
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", x))
        f.take(m)


def _fraction_value(m: re.Match) -> float:
    if m.group(2):
        den = int(m.group(3))
        return int(m.group(2)) / den if den else 0.0
    return _frac(m.group(1))


def _fractions(t: str, f: _Found, cuts: list, skip_half: bool = False) -> None:
    """``skip_half``: leave "half" to the robot and rate rules of its own ("cut the fleet in half",
    "half the rate")."""
    for m in _FRAC.finditer(t):
        if any(f.is_used(p) for p in range(m.start(), m.end())):
            continue
        if skip_half and m.group(1) and m.group(1).replace(" ", "") in ("half", "ahalf"):
            continue
        x = _fraction_value(m)
        if not 0 < x < 10:
            continue
        share = _OF_FIELD.match(t, m.end())
        after = _FIELD_AFTER.match(t, m.end())  # "a quarter less rate", "2 thirds of the fleet"
        if after:
            is_rate = bool(after.group(1))
        elif share:
            # "we're running 20, go down to 2 thirds of that": "that" is what the text before named
            before = t[:m.start()]
            rate = _nearest(_RATE_N, before, len(before))
            count = _nearest(_COUNT_N, before, len(before)) or _nearest(_RUNNING_N, before, len(before))
            if not (rate or count):
                continue
            is_rate = bool(rate) and (not count or rate[1].start() > count[1].start())
        else:
            s, p = _clause(t, cuts, m)
            rate, count = _nearest(_RATE_N, s, p), _nearest(_COUNT_N, s, p)
            if not (rate or count):
                continue
            is_rate = bool(rate) and (not count or rate[0] <= count[0])
        ops = f.rate_ops if is_rate else f.robots_ops
        if share:
            verb = _SHARE_CHANGE_BEFORE.search(t[max(0, m.start() - 40):m.start()])
            if verb:  # "lose 2 thirds of the rate", "cut a third of the fleet": a change
                ops.append((m.start(), "mul", 1 + x if verb.group(1) else 1 - x))
            else:  # "2 thirds of that", "run 3/4 of the fleet": a share
                ops.append((m.start(), "mul", x))
            f.take(m)
            continue
        s, p = _clause(t, cuts, m)
        up, down = _nearest(_UPW, s, p), _nearest(_DOWNW, s, p)
        if not (up or down):
            continue
        sign = 1 if up and (not down or up[0] < down[0]) else -1
        ops.append((m.start(), "mul", 1 + sign * x))
        f.take(m)
