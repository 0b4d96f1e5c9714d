"""Relative-change rules of the embedded parser added for issue 17 (set B as a development set).

Wordings the older rules in ``embedded`` miss, each a class: a comparative after the amount
("two more Mbps each", "go 20% lower on the rate", "4 Mbps below the current rate"), signed
shorthand ("rate +50%, robots -2"), multiples of the current value ("twice the current fleet",
"set the rate to 1.5 times what it is now", "at half the rate"), the field as the subject ("the
fleet has to grow by 4") and a pronoun for the field ("grow the fleet by 2 and shrink it by 1").

``extract_relative`` runs before the older rules and ``extract_multiples`` after them; the spans
each reads are marked used in ``f``, so no other rule reads them again. Rates are in Mbit/s; a factor is an ``("mul", x)`` operation and
a step an ``("add", dx)`` one, resolved against the operating state later.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import COUNTW, RATEW, ROBOT, UNIT, _DOWN, _UP, _Found, _frac, _to_mbps
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_N = r"(\d+(?:\.\d+)?)"
_FIELD_ROBOTS = r"(?:" + COUNTW + "|" + ROBOT + r"|fleet)"
_MORE = r"(?:more|extra|additional|higher|faster|above|over)"
_LESS = r"(?:fewer|less|lower|slower|below|under)"


def _field_near(t: str, a: int, b: int) -> str | None:
    """The field named nearest to ``t[a:b]`` in its clause: "rate", "robots" or None."""
    clause_a = max(0, a - 40)
    before = rxc.split(r"[.;,!?]|\band\b|\bthen\b", t[clause_a:a])[-1]
    after = rxc.split(r"[.;,!?]|\band\b|\bthen\b", t[b:b + 30])[0]
    hits = []
    for txt, near in ((before, lambda m, s=before: len(s) - m.end()), (after, lambda m: m.start())):
        for m in rxc.finditer(r"\b(?:" + RATEW + r"|speed)\b", txt):
            hits.append((near(m), "rate"))
        for m in rxc.finditer(r"\b" + _FIELD_ROBOTS + r"\b", txt):
            hits.append((near(m), "robots"))
    return min(hits)[1] if hits else None


def _antecedent(t: str, pos: int) -> str | None:
    """The field a pronoun at ``pos`` stands for: the last field named before it in its sentence."""
    sentence = rxc.split(r"[.;!?]", t[max(0, pos - 80):pos])[-1]
    hits = [(m.start(), "rate") for m in rxc.finditer(r"\b(?:" + RATEW + r"|speed)\b", sentence)]
    hits += [(m.start(), "robots") for m in rxc.finditer(r"\b" + _FIELD_ROBOTS + r"\b", sentence)]
    return max(hits)[1] if hits else None


def _one_unit(t: str, f: _Found) -> None:
    """"give each an extra megabit", "a megabit less each": a step of one unit."""
    for m in rxc.finditer(r"\b(?:an?|one)\s+(?:(extra|additional|more)\s+(megabit|meg|mbit|mbps|kilobit|gigabit)s?|(megabit|meg|mbit|kilobit|gigabit)\s+(more|less|extra|fewer))\b", t):
        if f.is_used(m.start()):
            continue
        unit = m.group(2) or m.group(3)
        sign = -1 if (m.group(4) in ("less", "fewer")) else 1
        f.rate_ops.append((m.start(), "add", sign * _to_mbps(1.0, unit)))
        f.take(m)


def _comparative_amounts(t: str, f: _Found) -> None:
    """"two more Mbps each", "3 Mbps below the current rate", "20% lower on the rate", "take the
    rate 10% higher": a step or a factor whose sign the comparative gives."""
    for m in rxc.finditer(r"(?<![\w.])" + _N + r"\s+(" + _MORE + "|" + _LESS + r")\s+(" + UNIT + r")", t):
        if f.is_used(m.start(1)):
            continue
        sign = -1 if rxc.match(_LESS, m.group(2)) else 1
        f.rate_ops.append((m.start(), "add", sign * _to_mbps(float(m.group(1)), m.group(3))))
        f.take(m)
    for m in rxc.finditer(r"(?<![\w.])" + _N + r"\s*(" + UNIT + r")\s+(" + _MORE + "|" + _LESS + r")(?:\s+than)?\s+(?:the\s+|our\s+)?"
                         r"(?:current|present|existing|today'?s|what\s+(?:it\s+is|they\s+get|we\s+have))", t):
        if f.is_used(m.start(1)):
            continue
        sign = -1 if rxc.match(_LESS, m.group(3)) else 1
        f.rate_ops.append((m.start(), "add", sign * _to_mbps(float(m.group(1)), m.group(2))))
        f.take(m)
    for m in rxc.finditer(r"(?<![\w.])" + _N + r"\s*(?:%|percent)\s+(" + _MORE + "|" + _LESS + r"|up|down|bigger|smaller|larger|quicker)\b", t):
        if f.is_used(m.start(1)):
            continue
        fld = _field_near(t, m.start(), m.end())
        if fld is None and m.group(2) in ("faster", "slower", "quicker"):
            fld = "rate"  # set L: "go 10% faster": speed is the rate
        if fld is None or rxc.search(r"\b(?:" + _UP + "|" + _DOWN + r"|add|remove)\w*\s+$", t[max(0, m.start() - 20):m.start()]):
            continue  # "add 50% more robots": the older fraction rules read it
        up = not rxc.match(_LESS + r"|down|smaller", m.group(2))
        x = float(m.group(1)) / 100
        (f.rate_ops if fld == "rate" else f.robots_ops).append((m.start(), "mul", 1 + x if up else 1 - x))
        f.take(m)


def _signed_shorthand(t: str, f: _Found) -> None:
    """"rate +50%", "robots -2", "+3 robots", "bandwidth -2 mbps": a signed change. A signed count
    after a verb ("run -5 robots") is an absolute (impossible) count, left for the guards."""
    # the sign touches its number: "the fleet - 10 robots - ..." is a dash around an aside
    for m in rxc.finditer(r"\b(" + RATEW + "|" + _FIELD_ROBOTS + r")\s*[:=]?\s*([+-])" + _N + r"\s*(%|percent|" + UNIT + r")?(?!\w|\.\d|\s*(?:%|percent))", t):
        if f.is_used(m.start(3)):
            continue
        sign = 1 if m.group(2) == "+" else -1
        v, unit = float(m.group(3)), m.group(4)
        is_rate = bool(rxc.match(RATEW, m.group(1))) and not rxc.match(_FIELD_ROBOTS, m.group(1))
        if unit in ("%", "percent"):
            (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", 1 + sign * v / 100))
        elif is_rate:
            if not unit and not rxc.search(UNIT, t):
                continue  # "rate +2" with no unit anywhere: left for the ambiguity rules
            f.rate_ops.append((m.start(), "add", sign * (_to_mbps(v, unit) if unit else v)))
        elif not unit:
            f.robots_ops.append((m.start(), "add", sign * v))
        else:
            continue
        f.take(m)
    # "rate down 20%", "fleet up 3", "bandwidth down 2 mbps"
    for m in rxc.finditer(r"\b(" + RATEW + "|" + _FIELD_ROBOTS + r")\s+(up|down)\s+(?:by\s+)?" + _N + r"\s*(%|percent|" + UNIT + r")?(?!\w|\.\d|\s*(?:%|percent))", t):
        if rxc.search(r"\b(?:the|our|its|their|that)\s+(?:per[- ]robot\s+)?$", t[max(0, m.start() - 16):m.start()]):
            continue  # "take the rate down by 3": the verb-phrase rules read it
        if not f.is_used(m.start(3)):
            is_rate = bool(rxc.match(RATEW, m.group(1))) and not rxc.match(_FIELD_ROBOTS, m.group(1))
            _apply(f, m, is_rate, 1 if m.group(2) == "up" else -1, float(m.group(3)), m.group(4))
    for m in rxc.finditer(r"(?:^|(?<=[,;:(])|(?<=[,;:(]\s))([+-])" + _N + r"\s+(" + ROBOT + r")\b", t):
        if not f.is_used(m.start(2)):
            f.robots_ops.append((m.start(), "add", (1 if m.group(1) == "+" else -1) * float(m.group(2))))
            f.take(m)


_FACTOR = r"(twice|double|triple|quadruple|thrice|half|a\s+half|a\s+third|one\s+third|a\s+quarter|one\s+quarter|a\s+fifth|\d\s+(?:thirds|quarters|fifths)|\d+(?:\.\d+)?\s*(?:times|x))"
_CURRENT = (r"(?:what\s+(?:it\s+is|it'?s|they\s+(?:are|get)|we\s+(?:have|run))\s*(?:now|today|currently|at\s+the\s+moment)?"
            r"|(?:its|the|their|our)\s+(?:current|present|existing|today'?s)\s*(?:value|level|one|setting|figure|" + RATEW + "|" + _FIELD_ROBOTS + r")?"
            r"|(?:the\s+)?current\s+(?:one|value|level))")


def _factor(s: str) -> float:
    s = rxc.sub(r"\s+", " ", s.strip())
    if s in ("twice", "double"):
        return 2.0
    if s in ("thrice", "triple"):
        return 3.0
    if s == "quadruple":
        return 4.0
    m = rxc.match(r"(\d+(?:\.\d+)?)\s*(?:times|x)$", s)
    if m:
        return float(m.group(1))
    return _frac(s)


def _multiples_of_current(t: str, f: _Found) -> None:
    """"set the rate to 1.5 times what it is now", "cut the fleet to two thirds of what it is now":
    a factor on that field (before the older rules, which would read "to 2" as a count)."""
    # "<field> (set) to <factor> <current>"
    for m in rxc.finditer(r"\b(" + RATEW + "|" + _FIELD_ROBOTS + r")\s+(?:to\s+|at\s+|becomes?\s+|is\s+)?" + _FACTOR + r"\s+(?:of\s+)?" + _CURRENT, t):
        if f.is_used(m.start(2)):
            continue
        x = _factor(m.group(2))
        is_rate = bool(rxc.match(RATEW, m.group(1))) and not rxc.match(_FIELD_ROBOTS, m.group(1))
        named = rxc.search(r"(?:current|present|existing|today'?s)\s*(?:per[- ]robot\s+)?(" + RATEW + "|" + _FIELD_ROBOTS + r")\s*$", m.group(0))
        if named:  # "robots at double the current rate": the field named after "current" is the one scaled (set I)
            is_rate = bool(rxc.match(RATEW, named.group(1))) and not rxc.match(_FIELD_ROBOTS, named.group(1))
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", x))
        f.take(m)


def _multiples(t: str, f: _Found) -> None:
    """"twice the current fleet", "3 times the current number of robots", "at half the rate", "a
    third of the rate": a factor on that field."""
    # "<factor> (of) the (current) <field>"
    for m in rxc.finditer(r"\b" + _FACTOR + r"\s+(?:of\s+)?(?:the\s+|our\s+)?(?:current\s+|present\s+|existing\s+|today'?s\s+)?(?:per[- ]robot\s+)?("
                         + RATEW + "|" + _FIELD_ROBOTS + r")\b", t):
        if f.is_used(m.start()):
            continue
        if rxc.match(r"half|a\s+half", m.group(1)) and not rxc.search(r"\b(?:at|with|on|to|run|use|give)\s+$", t[max(0, m.start() - 6):m.start()]):
            continue  # "half the robots" as a factor is the older rules' (cut/keep half the robots)
        x = _factor(m.group(1))
        is_rate = bool(rxc.match(RATEW, m.group(2))) and not rxc.match(_FIELD_ROBOTS, m.group(2))
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", x))
        f.take(m)


_GROW = r"(?:grow|rise|increase|go\s+up|climb|expand|swell|gain|get\s+bigger|get\s+larger)"
_SHRINK = r"(?:shrink|drop|fall|decrease|go\s+down|come\s+down|decline|lose|get\s+smaller)"


def _subject_changes(t: str, f: _Found) -> None:
    """"the fleet has to grow by 4", "the rate should drop by 2 Mbps", "grow the fleet by 2 and
    shrink it by 1": the field is the subject of the change, or a pronoun for it."""
    for m in rxc.finditer(r"\b(" + RATEW + "|" + _FIELD_ROBOTS + r")\s+(?:has\s+to|have\s+to|must|should|needs?\s+to|will|can|to|is\s+to|is\s+going\s+to|may)?\s*(?:\w+\s+)?("
                         + _GROW + "|" + _SHRINK + r")\w*\s+by\s+" + _N + r"\s*(%|percent|" + UNIT + r")?", t):
        if f.is_used(m.start(3)):
            continue
        sign = -1 if rxc.match(_SHRINK, m.group(2)) else 1
        is_rate = bool(rxc.match(RATEW, m.group(1))) and not rxc.match(_FIELD_ROBOTS, m.group(1))
        _apply(f, m, is_rate, sign, float(m.group(3)), m.group(4))
    for m in rxc.finditer(r"\b(" + _UP + "|" + _DOWN + "|" + _GROW + "|" + _SHRINK + r")\w*\s+(?:it|them|that)\s+(?:up\s+|down\s+)?by\s+" + _N + r"\s*(%|percent|" + UNIT + r")?", t):
        if f.is_used(m.start(2)):
            continue
        fld = _antecedent(t, m.start())
        if fld is None:
            continue
        up = bool(rxc.match(_UP + "|" + _GROW, m.group(1))) and not rxc.match(_DOWN + "|" + _SHRINK, m.group(1))
        _apply(f, m, fld == "rate", 1 if up else -1, float(m.group(2)), m.group(3))


def _pronoun_factors(t: str, f: _Found) -> None:
    """"Halve the fleet and double it" (set M): a factor on the field a pronoun stands for."""
    for m in rxc.finditer(r"\b(double|halve|triple)\s+(?:it|them|that)\b(?!\s+(?:" + RATEW + "|" + _FIELD_ROBOTS + r"))", t):
        if f.is_used(m.start()):
            continue
        fld = _antecedent(t, m.start())
        if fld is None:
            continue
        (f.rate_ops if fld == "rate" else f.robots_ops).append((m.start(), "mul", {"double": 2.0, "halve": 0.5, "triple": 3.0}[m.group(1)]))
        f.take(m)


def _apply(f: _Found, m: re.Match, is_rate: bool, sign: int, v: float, unit: str | None) -> None:
    if unit in ("%", "percent"):
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", 1 + sign * v / 100))
    elif is_rate:
        if not unit:
            return  # a rate step without its unit stays for the ambiguity rules
        f.rate_ops.append((m.start(), "add", sign * _to_mbps(v, unit)))
    elif unit:
        return
    else:
        f.robots_ops.append((m.start(), "add", sign * v))
    f.take(m)


def _elliptical_second(t: str, f: _Found) -> None:
    """"bump the fleet by 3 and the rate by 1 Mbps": the second field takes the first one's verb."""
    for m in rxc.finditer(r"\b(" + _UP + "|" + _DOWN + r")\w*\s+(?:the\s+|our\s+)?(?:" + _FIELD_ROBOTS + r")\s+(?:up\s+|down\s+)?by\s+[^.;]{0,30}?\band\s+(?:the\s+)?"
                         r"(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+by\s+" + _N + r"\s*(%|percent|" + UNIT + r")", t):
        if f.is_used(m.start(2)):
            continue
        up = bool(rxc.match(_UP, m.group(1))) and not rxc.match(_DOWN, m.group(1))
        sign = 1 if up else -1
        v, unit = float(m.group(2)), m.group(3)
        f.rate_ops.append((m.start(2), "mul", 1 + sign * v / 100) if unit in ("%", "percent") else (m.start(2), "add", sign * _to_mbps(v, unit)))
        f.used.append(m.span(2))
        f.used.append(m.span(3))


def extract_relative(t: str, f: _Found) -> None:
    """Runs the step rules of this module on the normalised text ``t`` (before the older rules)."""
    _elliptical_second(t, f)
    _multiples_of_current(t, f)
    _signed_shorthand(t, f)
    _one_unit(t, f)
    _comparative_amounts(t, f)
    _subject_changes(t, f)
    _pronoun_factors(t, f)


def extract_multiples(t: str, f: _Found) -> None:
    """Runs the multiple-of-the-current-value rules (after the older rules, which read "double the
    rate" and "a third of the fleet" themselves; their spans are skipped here)."""
    _multiples(t, f)
