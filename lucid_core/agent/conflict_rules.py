"""Conflict rules of the embedded parser that need the resolved values (issue 17, set B as a
development set): one field both fixed and changed, opposite changes of one field, a change whose
direction contradicts its target ("increase the rate to 5 Mbps, down from 10"), and a stated end
state the change contradicts ("double the fleet, but stay below what we have now").

Each function reads the normalised text ``t`` and what extraction found (``f``: a ``_Found``) and
appends a one-line reason to ``f.conflicts``; none changes a value.
"""

from __future__ import annotations

import re
from typing import Any, Optional

from lucid_core.agent.parse_vocab import COUNTW, NUM, RATEW, ROBOT, UNIT, _DOWN, _UP, _Found, _to_mbps
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

# "from the current 10", "down from 10 Mbps": the value a change starts from
_FROM_BASE = re.compile(r"\b(?:(up|down)\s+)?from\s+(?:the\s+|our\s+)?(?:current|present|existing|today'?s|old)?\s*"
                        + NUM + r"(?:\s*(" + UNIT + r"))?(?!\s*(?:%|percent|" + ROBOT + r"))\b(?!\s+to\b)")
_TO_TARGET = re.compile(r"\b(" + _UP + "|" + _DOWN + r"|bring|take|move|get|scale|ramp|set)\w*\s+(?:the\s+|our\s+)?(?:per[- ]robot\s+|uplink\s+)?(?:(" + RATEW + r")|(?:"
                        + COUNTW + "|" + ROBOT + r"))\s+(up\s+|down\s+)?to\s+" + NUM + r"(?![\d.]*\s*(?:%|percent|per\s+cent))(?:\s*(" + UNIT + r"))?")  # (R39: "to 70%" is a share)


_TO_N_FIELD = re.compile(r"\b(" + _UP + "|" + _DOWN + r")(?:s|es|ed|d|ing)?\s+(?:it\s+|them\s+|things\s+)?(?:up\s+|down\s+)?to\s+" + NUM + r"\s*(?:(" + UNIT + r")|(?:" + ROBOT + r")\b)")


def consume_bases(t: str, f: _Found, state: Any = None) -> None:
    """Marks the stated base of a change ("down from the current 10") used, so it is not read as
    a second value or a unit-less number, and records it in ``f.bases`` with the field of the
    clause (the rate when a rate word or unit is near, else the robot count). With ``state``, a
    sentence that only restates the current count ("Five robots now; ...") is a base too."""
    if state is not None:
        # seventh stop (set Z32): "Five robots now; fix 4.5 Mbps and find the largest fleet up to 9"
        for m in rxc.finditer(r"(?:^|(?<=[.;:!?])\s*)" + NUM + r"\s+(?:" + ROBOT + r")\s+(?:now|currently|today|at\s+present|right\s+now|at\s+the\s+moment|running(?:\s+now)?)\s*(?=[.;,:]|$)", t):
            if not f.is_used(m.start(1)) and float(m.group(1)) == state.robots:
                f.used.append((m.start(1), m.end()))
    for m in rxc.finditer(r"(?<=[(,])\s*" + NUM + r"\s+(?:now|currently|today|at\s+present|at\s+the\s+moment)\b(?!\s*(?:%|percent|" + UNIT + "|" + ROBOT + r"))", t):
        if not f.is_used(m.start(1)):  # "(fourteen now, 25 at most)": the current value restated
            f.used.append(m.span(1))
    # sixth stop (set Z10): "fleet goes 10 -> 13": from the first to the second, the second is the count
    for m in rxc.finditer(r"\b(?:fleet(?:\s+size)?|robots|robot\s+count|count|headcount|amrs)\s*(?::|goes|go|moves|from)?\s*" + NUM + r"\s*(?:->|=>|→|-+>)\s*" + NUM + r"\b(?!\.\d|\s*(?:%|" + UNIT + r"))", t):
        if not f.is_used(m.start(1)) and not f.is_used(m.start(2)):
            f.used.append(m.span(1))
            f.robots_abs.append((m.start(2), int(float(m.group(2)))))
            f.used.append(m.span(2))
    # sixth stop (set Z14): "override the earlier 20-robot plan": a withdrawn plan's size is no value
    for m in rxc.finditer(r"\b(?:earlier|previous|prior|old|original|last|former|yesterday'?s|first)\s+" + NUM
                          + r"\s*-?\s*(?:robot|bot|amr|unit|mbps|meg)s?\s+(?:plan|setup|set-up|config\w*|run|test|point|scenario|proposal|idea|target)\b", t):
        f.used.append(m.span(1))
    for m in _FROM_BASE.finditer(t):
        if f.is_used(m.start(2)):
            continue
        clause = rxc.split(r"[.;!?]", t[max(0, m.start() - 60):m.start()])[-1]
        if not (m.group(1) or rxc.search(r"\b(?:current|present|existing|today'?s|old)\b", m.group(0))
                or rxc.search(r"\b(?:" + COUNTW + "|" + RATEW + r")\s*$", t[max(0, m.start() - 30):m.start()])):
            continue  # "from 10 to 15 robots" is a range (the range rules read it)
        is_rate = bool(m.group(3)) or bool(rxc.search(r"\b" + RATEW + r"\b|" + UNIT, clause[-40:]))
        v = _to_mbps(float(m.group(2)), m.group(3)) if (is_rate and m.group(3)) else float(m.group(2))
        f.bases.append((m.start(), "rate" if is_rate else "robots", v))
        f.used.append(m.span())
        if not is_rate and not rxc.search(r"\b(?:" + _UP + "|" + _DOWN + r")\w*\b", clause) or (
                not is_rate and rxc.search(r"\b(?:don'?t|do\s+not|never|not)\s+\w+\s+(?:the\s+)?(?:" + COUNTW + r")\s*$", clause)):
            f.robots_abs.append((m.start(), int(v)))  # "don't reduce the fleet from 13": the count is 13


def direction_conflicts(t: str, f: _Found, state: Any) -> None:
    """"Raise the rate to 5 Mbps" from 10 (the state, or a stated "from 10"), "reduce the fleet to
    14" from 10: the verb's direction contradicts the target."""
    for m in _TO_N_FIELD.finditer(t):
        # "increase to 6 robots", "lower to 9 Mbps": the field named after the target
        up = bool(rxc.match(_UP, m.group(1))) and not rxc.match(_DOWN, m.group(1))
        is_rate = bool(m.group(3))
        target = _to_mbps(float(m.group(2)), m.group(3)) if is_rate else float(m.group(2))
        base = state.rate_mbps if is_rate else state.robots
        if base is not None and ((up and target < base) or (not up and target > base)):
            f.conflicts.append(f"'{m.group(0)}' {'raises' if up else 'lowers'} the {'rate' if is_rate else 'count'} to {target:g}, but it is {base:g} now")
            return
    for m in _TO_TARGET.finditer(t):
        if m.group(3):
            up = m.group(3).strip() == "up"  # "bring the robot count down to 12": the particle gives the direction
        elif rxc.match(_UP, m.group(1)) or rxc.match(_DOWN, m.group(1)):
            up = bool(rxc.match(_UP, m.group(1))) and not rxc.match(_DOWN, m.group(1))
        else:
            continue  # "set the rate to 10 Mbps": no direction stated
        is_rate = bool(m.group(2)) or bool(m.group(5))
        if is_rate and not m.group(5):
            continue  # set H: "push the rate to 9" has no unit: ambiguous (asked back), not a wrong direction
        target = _to_mbps(float(m.group(4)), m.group(5)) if m.group(5) else float(m.group(4))
        base = state.rate_mbps if is_rate else state.robots
        stated = [v for p, fld, v in f.bases if fld == ("rate" if is_rate else "robots") and 0 < p - m.end() < 60]
        if stated:
            base = stated[0]
        if base is None:
            continue
        if (up and target < base) or (not up and target > base):
            word = "raises" if up else "lowers"
            f.conflicts.append(f"'{m.group(0)}' {word} the {'rate' if is_rate else 'count'} to {target:g}, "
                               f"but it is {base:g} now")


_HOLD_RATE = re.compile(r"\b(?:hold|keep|fix|lock|pin|freeze)\w*\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r"\s+(?:steady\s+|fixed\s+|constant\s+)?at\s+)?\d+(?:\.\d+)?\s*" + UNIT
                        + r"|\b(?:" + RATEW + r")\s+(?:(?:stays|remains|is)\s+)?(?:unchanged|fixed|locked|frozen|the\s+same|as\s+(?:it\s+)?is)\b")


_HOLD_IT = re.compile(r"\b(?:hold|keep|fix|lock|pin|freeze)\w*\s+(?:it|that|the\s+rate|the\s+" + RATEW + r")\s+(?:fixed\s+|steady\s+|constant\s+)?at\s+(?:exactly\s+)?\d+(?:\.\d+)?\s*" + UNIT
                      # set H: "with the rate fixed at 6 Mbps", "rate locked at 5 Mbps"
                      + r"|\b(?:" + RATEW + r")\s+(?:is\s+|stays\s+|being\s+)?(?:fixed|locked|pinned|frozen|held)\s+at\s+(?:exactly\s+)?\d+(?:\.\d+)?\s*" + UNIT
                      # set L: "but the rate must stay at 8 Mbps"
                      + r"|\b(?:" + RATEW + r")\s+(?:must|has\s+to|needs\s+to|should|shall|will)\s+(?:stay|remain|be\s+kept|be\s+held)\s+at\s+(?:exactly\s+)?\d+(?:\.\d+)?\s*" + UNIT)


def fixed_and_maximised(t: str, f: _Found, max_rate: bool) -> None:
    """"Maximise the rate but keep it at 8 Mbps": the rate asked highest and held at a value."""
    m = _HOLD_IT.search(t) if max_rate else None
    if m:
        f.conflicts.append(f"asks for the highest rate but holds it ('{m.group(0).strip()}')")


def fixed_and_changed(t: str, f: _Found) -> None:
    """The rate held ("hold the rate at 10 Mbps", "rate unchanged") and changed ("cut the rate by
    20%") in one request."""
    for m in _HOLD_RATE.finditer(t):
        ops = [p for p, _, _ in f.rate_ops if not (m.start() <= p < m.end())]
        if ops:
            f.conflicts.append(f"holds the rate ('{m.group(0).strip()}') but also changes it")
            return


_SEQUENCE = re.compile(r"\b(?:then|after\s+that|afterwards|next|followed\s+by|later)\b")


def opposite_changes(t: str, f: _Found) -> None:
    """"Add 3 robots but shrink the fleet by 2": two changes of one field in opposite directions.
    Steps in sequence ("add 2 robots, then remove 1") are one net change, not a conflict."""
    for name, ops in (("robot count", f.robots_ops), ("rate", f.rate_ops)):
        ups = [p for p, op, v in ops if (op == "add" and v > 0) or (op == "mul" and v > 1)]
        downs = [p for p, op, v in ops if (op == "add" and v < 0) or (op == "mul" and v < 1)]
        if ups and downs:
            a, b = sorted((min(ups), min(downs)))
            if not _SEQUENCE.search(t, a, b):
                f.conflicts.append(f"raises and lowers the {name} in one request")


_END_STATE = re.compile(
    r"\b(?:(total|fleet(?:\s+size)?|count|number\s+of\s+(?:robots|amrs|units)|robot\s+count|headcount|" + RATEW + r")|end\s+up|come\s+out|finish)\b[^.;]{0,25}?\b"
    r"(below|under|above|over|less\s+than|more\s+than|fewer\s+than|smaller\s+than|larger\s+than|bigger\s+than|lower\s+than|higher\s+than)\s+"
    r"(?:what\s+(?:we|it|they)\s+(?:have|has|is|are|get)\s*(?:now|today|currently|at\s+the\s+moment)?|the\s+current\s+(?:\w+)?|now\b|today\b|the\s+present\s+\w+|it\s+is\s+now)")


def end_state_conflicts(t: str, f: _Found, state: Any, robots: Optional[int], rate: Optional[float]) -> None:
    """"Double the fleet, but the total must stay below what we have now": the stated end state
    contradicts the resolved value."""
    for m in _END_STATE.finditer(t):
        if rxc.search(r"\d\s*$", t[max(0, m.start() - 4):m.start()]):
            continue  # "2 Mbps above the current rate" is a relative change, not an end state
        down = bool(rxc.match(r"below|under|less|fewer|smaller|lower", m.group(2)))
        subject = m.group(1) or ""
        is_rate = bool(rxc.match(RATEW, subject)) if subject else not rxc.search(ROBOT + r"|fleet|count", m.group(0))
        new, old = (rate, state.rate_mbps) if is_rate else (robots, state.robots)
        if new is None or old is None:
            continue
        if (down and new >= old) or (not down and new <= old):
            f.conflicts.append(f"'{m.group(0)}' contradicts the requested {'rate' if is_rate else 'count'} ({new:g})")
            return


# ---- issue 17, set C as a development set: contradictions stated in words --------------------
_KEEP_N_RUN_M = re.compile(r"\b(?:keep|hold|retain)\s+(?:the\s+fleet\s+at\s+|the\s+count\s+at\s+)?(\d+)\s+" + ROBOT + r"\b[^.;]{0,30}?\b(?:run|use|deploy|go\s+with|check)\s+(\d+)\b(?!\s*(?:%|percent|" + UNIT + r"))")
_RATE_MAX = re.compile(r"\b(?:highest|maximum|max(?:imi[sz]e)?|top|fastest)\s+(?:the\s+)?(?:possible\s+)?(?:per[- ]robot\s+)?" + RATEW + r"\b")
_RATE_MIN = re.compile(r"\b(?:lowest|minimum|minimi[sz]e|slowest)\s+(?:the\s+)?(?:possible\s+)?(?:per[- ]robot\s+)?" + RATEW + r"\b(?!\s*(?:of\s+|at\s+|is\s+)?\d)"
                       r"|\b(?:maximi[sz](?:e|ing)|max\s+out|push)\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b[^.;]{0,25}?\b(?:while|and(?:\s+also)?|but(?:\s+also)?)\s+(?:also\s+)?minimi[sz](?:e|ing)\s+(?:it|that)\b"  # (set Z37: "maximise the rate while minimising it")
                       r"|\b(?:" + RATEW + r")\s+as\s+(?:low|small|little|slow)\s+as\s+(?:possible|we\s+can|it\s+(?:can|goes))\b")
_COUNT_MIN = re.compile(r"\bas\s+few\s+(?:" + ROBOT + r"\s+)?as\s+possible\b|\bfewest\s+(?:" + ROBOT + r")\b|\b(?:and|but)\s+(?:also\s+)?the\s+(?:fewest|smallest)\b|\bminimi[sz](?:e|ing)\s+the\s+(?:number\s+of\s+" + ROBOT + r"|fleet|robot\s+count|count)\b"
                       # set K: "and also the smallest fleet at 7 Mbps" (not "a minimum fleet of 8", a bound)
                       r"|\bas\s+few\s+(?:" + ROBOT + r"\s+)?as\s+(?:we|you)\s+(?:can|could)(?:\s+get\s+away\s+with)?\b"  # set L
                       r"|\band\s+(?:also\s+)?minimi[sz](?:e|ing)\s+(?:it|that|them)\b"  # set W: "maximize the number of robots and also minimize it"
                       r"|\b(?:fleet(?:\s+size)?|robot\s+count|number\s+of\s+" + ROBOT + r"|count)\s+as\s+(?:small|low|few)\s+as\s+(?:possible|we\s+can|you\s+can)\b"  # set M
                       r"|\b(?:the\s+)?fewest\s+(?:possible\s+)?(?:" + ROBOT + r")\b(?=[^.;]{0,60}\b(?:most|max(?:imum)?|largest|biggest)\b)|\b(?:most|max(?:imum)?|largest)\b[^.;]{0,40}\band\s+(?:the\s+)?fewest\b|\bfewest\s+and\s+(?:the\s+)?(?:most|max(?:imum)?|largest)\b"  # (R42: "find the fewest and the most robots")
                       r"|\b(?:smallest|minimum|minimal)\s+(?:possible\s+)?(?:fleet(?:\s+size)?|number\s+of\s+" + ROBOT + r"|robot\s+count)\b(?!\s*(?:of\s+|is\s+|at\s+)?\d+(?!\.?\d*\s*" + UNIT + r"))")
_UNCHANGED = r"(?:(?:must|should|can|may|will|shall)\s*(?:not|n'?t|never)\s+change|(?:stays?|remains?)\s+(?:unchanged|the\s+same|as\s+(?:it\s+)?is))"
_RATE_UNCHANGED = re.compile(r"\b(?:" + RATEW + r")\s+" + _UNCHANGED + r"|\b(?:don'?t|do\s+not|never)\s+(?:change|touch)\s+the\s+(?:" + RATEW + r")\b"
                             # set M: "Keep the current rate and set it to 10 Mbps"
                             r"|\bkeep\s+the\s+(?:current|present|existing)\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\b(?!\s+(?:at|of)\s+\d)"
                             # seventh stop (set Z34): "same rate as now, but at 9 Mbps" (at 6 Mbps)
                             r"|\bsame\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+as\s+(?:now|today|currently|before|we\s+have|it\s+is)\b")
# set L: "Same rate, but increase the rate", "keep the rate as it is, but raise the rate": a field
# held and changed with no amount (the change alone would be vague; with the hold it contradicts it)
_RATE_SAME = re.compile(r"\bsame\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\b(?!\s+as\s+(?:before|yesterday))|\bkeep\s+the\s+(?:" + RATEW + r")\s+(?:as\s+it\s+is|as\s+is|where\s+it\s+is|unchanged|the\s+same)\b")
_RATE_VAGUE_CHANGE = re.compile(r"\b(?:raise|increase|boost|bump|lift|lower|reduce|cut|drop|decrease|change)\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b(?!\s+(?:up\s+|down\s+)?(?:by|to)\b)(?!\s*\d)")
_COUNT_UNCHANGED = re.compile(r"\b(?:don'?t|do\s+not|never)\s+(?:change|touch|alter)\s+the\s+(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots)\b"  # set R
                              r"|\b(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots)\s+" + _UNCHANGED
                              + r"|\bsame\s+(?:fleet|robots|number\s+of\s+robots|robot\s+count|count)\s+as\s+(?:now|today|before|currently|we\s+have)\b"  # set J
                              r"|\bkeep\s+the\s+same\s+(?:count|fleet(?:\s+size)?|number(?:\s+of\s+robots)?|robot\s+count|headcount)\b(?!\s+(?:as|at)\b)")  # set W


def stated_contradictions(t: str, f: _Found, state: Any, max_count: bool) -> None:
    """"Keep 10 robots and run 14"; the highest and the lowest rate (or as many and as few robots);
    a field said to stay unchanged and changed in the same request."""
    # seventh stop (set Z36): "keep the current fleet (14)" with 10 running: the count said to be today's is not
    m = rxc.search(r"\b(?:current|present|existing|today'?s)\s+(?:fleet(?:\s+size)?|count|robot\s+count|number\s+of\s+robots|headcount)\s*\(\s*(\d+)\s*(?:robots?)?\s*\)", t)
    if m and state.robots is not None and int(m.group(1)) != state.robots:
        f.conflicts.append(f"'{m.group(0)}' is not the current fleet ({state.robots} robots now)")
    for m in _KEEP_N_RUN_M.finditer(t):
        if m.group(1) != m.group(2):
            f.conflicts.append(f"'{m.group(0)}': two robot counts")
    hi, lo = _RATE_MAX.search(t), _RATE_MIN.search(t)
    # "the highest rate; if even the lowest rate fails, ...": a fallback, not a second objective
    if hi and lo and not rxc.search(r"\b(?:if|when|even|unless)\b", t[min(hi.end(), lo.end()):max(hi.start(), lo.start())]):
        f.conflicts.append("asks for the highest and the lowest rate")
    if max_count and _COUNT_MIN.search(t):
        f.conflicts.append("asks for as many and as few robots as possible")
    # set P: "Maximise the number of robots while keeping the fleet at 8"
    if max_count and rxc.search(r"\b(?:keep|hold|fix|lock|pin)\w*\s+(?:the\s+)?(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots)\s+(?:at|to)\s+\d", t):
        f.conflicts.append("holds the fleet at a count and maximises it")
    # set P: "Keep everything exactly as it is and double the fleet"
    if rxc.search(r"\bkeep\s+everything\s+(?:exactly\s+)?(?:as\s+it\s+is|as\s+is|the\s+same|unchanged|where\s+it\s+is)\b", t) \
            and (f.robots_ops or f.rate_ops or any(v != state.robots for _, v in f.robots_abs)
                 or any(abs(v - state.rate_mbps) > 1e-9 for _, v, _ in f.rate_abs)):
        f.conflicts.append("keeps everything as it is and changes it")
    ru = _RATE_UNCHANGED.search(t)
    # round 29 (set Z3): "run 12 robots at 11 Mbps? Drop robots if you have to, but don't touch the
    # rate": after a relaxation, "don't touch the rate" keeps the stated rate from giving; only a
    # relative change of the rate contradicts it
    touch = ru and rxc.match(r"(?:don'?t|do\s+not|never)\s", ru.group(0)) and rxc.search(r"\bif\s+(?:you\s+|we\s+)?(?:have\s+to|must|need\s+to|needed|necessary)\b[^.;]{0,12}$", t[:ru.start()])
    if ru and not in_fallback(t, ru.start()) and (f.rate_ops or (not touch and any(abs(v - state.rate_mbps) > 1e-9 for _, v, _ in f.rate_abs))):
        f.conflicts.append("says the rate stays unchanged and changes it")
    if _COUNT_UNCHANGED.search(t) and (f.robots_ops or any(v != state.robots for _, v in f.robots_abs)):
        f.conflicts.append("says the fleet stays unchanged and changes it")
    same = _RATE_SAME.search(t)
    if same and not in_fallback(t, same.start()):
        ch = _RATE_VAGUE_CHANGE.search(t, same.end())
        # "same rate, ..., lower bandwidth if needed": a conditional relaxation, not a change
        if ch and not in_fallback(t, ch.start()) and not rxc.match(r"[^.;!?]{0,20}?\b(?:if|when|should|unless|in\s+case)\b", t[ch.end():]) \
                and not rxc.search(r"\bif\s+(?:needed|necessary|required|need\s+be|it\s+comes\s+to\s+that)\b[^.;]{0,10}$", t[:ch.start()]):  # set W
            f.conflicts.append("keeps the rate the same and changes it")


def change_with_target(t: str, f: _Found, state: Any) -> None:
    """"Cut the rate in half, down to 6 Mbps": a rate change followed, in its sentence, by the value
    it should give. The arithmetic agrees: the target stands and the change is dropped (it is
    already in the target); it disagrees: a conflict."""
    if not f.rate_ops:
        return
    o = min(p for p, _, _ in f.rate_ops)
    for p, v, q in f.rate_abs:
        if q or p <= o or rxc.search(r"[.;!?]", t[o:p]) or not rxc.search(r"(?:,|\b(?:down|up|back|so|i\.?e\.?|that\s+is|making\s+it|giving|meaning))\s*(?:to\s+)?$|\bto\s+$", t[max(0, p - 14):p]):
            continue
        cur = state.rate_mbps
        for _, op, x in sorted(f.rate_ops):
            cur = cur * x if op == "mul" else cur + x
        if abs(cur - v) > 1e-6:
            f.conflicts.append(f"the change gives {cur:g} Mbps, not the stated {v:g} Mbps")
        else:
            f.rate_ops.clear()
        return


# ---- issue 17, set D as a development set: a field left as it is and changed ------------------
_AS_IT_IS = (r"(?:exactly\s+|just\s+|right\s+)?(?:where\s+(?:it|they)\s+(?:is|are)|as\s+(?:it\s+)?is|unchanged|untouched|the\s+same|constant|steady|alone"
             r"|at\s+(?:its|the)\s+current\s+(?:value|level|size|setting|number))")
_LEFT_AS_IS = re.compile(r"\b(?:keep|keeping|leave|leaving|hold|holding)\s+(?:the\s+|our\s+)?(?:(" + RATEW + r")|(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots|" + ROBOT + r"))\s+"
                         + _AS_IT_IS + r"(?=\s*(?:[.,;!]|$|and\b|but\b|while\b|then\b))")


def left_as_is_and_changed(t: str, f: _Found) -> None:
    """"Keep the rate exactly where it is and raise it by 2 Mbps", "leave the fleet unchanged and
    add 3 robots": a field kept as it is and changed in the same request."""
    for m in _LEFT_AS_IS.finditer(t):
        ops = f.rate_ops if m.group(1) else f.robots_ops
        if any(not (m.start() <= p < m.end()) for p, _, _ in ops):
            f.conflicts.append(f"'{m.group(0).strip()}' but also changes it")
            return


# ---- issue 17, set H as a development set: a strong hold and a change of the same field ---------
_RATE_STRONG_HOLD = re.compile(r"\b(?:don'?t|do\s+not|never)\s+(?:touch|change|alter)\s+the\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"
                               r"|\b(?:leave|keep)\s+the\s+(?:" + RATEW + r")\s+(?:alone|untouched|unchanged)\b"
                               r"|\b(?:" + RATEW + r")\s+(?:must|has\s+to|shall|needs\s+to)\s+(?:stay|remain|be)\s+(?:at\s+)?exactly\b"
                               r"|\b(?:keep|hold)\s+the\s+(?:" + RATEW + r")\s+at\s+exactly\b"
                               r"|\b(?:keep|hold)\s+the\s+(?:" + RATEW + r")\s+(?:fixed|locked|pinned|frozen)\b"  # set F: "keep the rate fixed at 8 and double it"
                               # set K: "the rate can't move / mustn't budge"
                               r"|\b(?:" + RATEW + r")\s+(?:can'?t|cannot|can\s+not|mustn'?t|must\s+not|may\s+not|won'?t|will\s+not)\s+(?:move|budge|shift|change)\b"
                               # set L: "the rate is sacred", "never touch it"
                               r"|\b(?:" + RATEW + r")\s+is\s+(?:sacred|untouchable|off[- ]limits|set\s+in\s+stone)\b|\bnever\s+touch\s+(?:it|the\s+(?:" + RATEW + r"))\b")
_CHANGE_PRONOUN = re.compile(r"\b(?:raise|increase|lower|reduce|cut|bump|boost|drop|trim|shave|slash|halve|double|triple)\s+(?:it|the\s+(?:per[- ]robot\s+)?(?:" + RATEW + r"))\b")
# seventh stop (R39): "keep the rate and cut it by half", "hold the fleet but double it": the field kept is
# the one the pronoun changes
_KEEP_THEN_CHANGE_IT = re.compile(r"\b(?:keep|hold)\s+the\s+(?:per[- ]robot\s+)?(?:(" + RATEW + r")|fleet(?:\s+size)?|robot\s+count|count)\s*,?\s*(?:and|but)\s+(?:then\s+|also\s+)?"
                                  r"(?:raise|increase|lower|reduce|cut|bump|boost|drop|trim|shave|slash|halve|double|triple|shrink|grow)\s+it\b")
_KEEP_ALL_COUNT = re.compile(r"\b(?:keep|keeping|retain)\s+(?:the\s+current|all(?:\s+the)?|all\s+of\s+the|every\s+one\s+of\s+the)\s+(\d+)(?:\s+" + ROBOT + r")?\b(?!\s*(?:" + UNIT + r"|%))")
# set J: "Keep all sixteen, drop four": a bare removal right after the keep
_BARE_REMOVAL = re.compile(r"\s*[,;]\s*(?:and\s+|but\s+)?(?:drop|remove|cut|lose|bench|park|take\s+away|take\s+off)\s+(\d+)\b(?!\.\d|\s*(?:" + UNIT + r"|%))")
# "if it fails, drop robots but don't touch the rate": the hold is a fallback's keep, not a value
_FALLBACK = re.compile(r"\bif\s+(?:it|that|this|the\s+point|the\s+(?:radio|network|system|floor|cell))?\s*(?:still\s+|then\s+|also\s+|even\s+then\s+)?(?:fails?|doesn'?t|does\s+not|won'?t|isn'?t|is\s+not|can'?t|cannot)\b|\botherwise\b|\bif\s+not\b|\bif\s+(?:it'?s\s+|it\s+is\s+|that'?s\s+)?(?:infeasible|too\s+much|not\s+feasible|a\s+no-go)\b")


def in_fallback(t: str, pos: int) -> bool:
    """Whether ``pos`` lies in a clause that says what to do when the point fails."""
    sentence = rxc.split(r"[.!?]\s", t[:pos])[-1]
    return bool(_FALLBACK.search(sentence))


def strong_hold_and_changed(t: str, f: _Found, state: Any) -> None:
    """"Don't touch the rate, just cut it by half", "the rate must stay at exactly 7 Mbps ... and
    lower it if it doesn't fit", "keep the current 13 robots and remove 4 of them": a field held
    outright and changed, or given up, in the same request (a conflict)."""
    m = _KEEP_THEN_CHANGE_IT.search(t)
    if m and not in_fallback(t, m.start()):
        f.conflicts.append(f"keeps the {'rate' if m.group(1) else 'count'} and changes it ('{m.group(0).strip()}')")
        return
    for m in _RATE_STRONG_HOLD.finditer(t):
        if in_fallback(t, m.start()):
            continue
        if _CHANGE_PRONOUN.search(t, m.end()) or f.rate_ops:
            f.conflicts.append(f"holds the rate ('{m.group(0).strip()}') and changes it")
            return
    for m in _KEEP_ALL_COUNT.finditer(t):
        if int(m.group(1)) == state.robots and _BARE_REMOVAL.match(t, m.end()):
            f.conflicts.append(f"keeps every robot ('{m.group(0).strip()}') and removes some")
            return
        if int(m.group(1)) == state.robots and any(p > m.end() and ((op == "add" and v < 0) or (op == "mul" and v < 1)) for p, op, v in f.robots_ops):
            f.conflicts.append(f"keeps every robot ('{m.group(0).strip()}') and removes some")
            return


def direction_target_conflicts(t: str, f: _Found, state: Any) -> None:
    """"Fewer robots, I want 15" with 12 running, "lower the rate, I want 9 Mbps" at 6 Mbps: the
    value meant goes against the direction stated (a conflict)."""
    from lucid_core.agent.bare_count_rules import DIRECTION_TARGET

    for m in DIRECTION_TARGET.finditer(t):
        word = (m.group(1) or m.group(2)).lower()
        down = word in ("fewer", "less", "lower", "reduce", "cut", "decrease", "drop", "slower")
        value = next(v for v in (m.group(3), m.group(6), m.group(7)) if v is not None)
        unit = m.group(4) or m.group(8)
        if m.group(1):
            new, old, what = float(value), state.robots, "robot count"
        elif unit:
            new, old, what = _to_mbps(float(value), unit), state.rate_mbps, "rate"
        else:
            continue  # a rate with no unit is asked back
        if old is not None and ((down and new >= old) or (not down and new <= old)):
            f.conflicts.append(f"'{m.group(0).strip()}' goes against the stated direction of the {what} ({old:g} now)")
            return


# sixth stop (sets Z16, Z17): "add robots until we're at 12", "add robots so we end up at 12", "remove
# robots until 15 are left": an unquantified change of the count and the total it should reach
_DIRECTION_UNTIL = re.compile(
    r"\b(?:(add|adding|more|deploy|bring\s+in|grow|increase|expand|scale\s+up)|(remove|removing|drop|dropping|fewer|cut|cutting|bench|benching|park|parking|shrink|reduce|decrease|scale\s+down|take\s+out|pull))"
    r"\s+(?:some\s+|more\s+)?(?:the\s+)?(?:" + ROBOT + r"|fleet|count)\b[^.;\d]{0,12}?"
    r"\b(?:until|till|so\s+(?:that\s+)?(?:we|it|the\s+fleet)\s+(?:end\s+up|ends\s+up|are|is|get|gets|land|lands|sit|sits)|to\s+(?:reach|get\s+to|end\s+up))\s+"
    r"(?:we'?re\s+|we\s+are\s+|it'?s\s+|there\s+are\s+|we\s+have\s+|we\s+hit\s+)?(?:at\s+|with\s+|on\s+)?(?:exactly\s+)?(\d+)\b(?!\.\d|\s*(?:%|" + UNIT + r"))")


def direction_until_target(t: str, f: _Found, state: Any) -> None:
    """"Add robots until we're at 12" with 18 running: the total goes against the change (a
    conflict). A total on the change's side is the count and is read by the count rules."""
    m = _DIRECTION_UNTIL.search(t)
    if m is None or state.robots is None:
        return
    n, up = int(m.group(3)), bool(m.group(1))
    if (up and n <= state.robots) or (not up and n >= state.robots):
        f.conflicts.append(f"'{m.group(0).strip()}' goes against the stated direction of the robot count ({state.robots} now)")


# "push the rate as high as it goes, but also keep it as low as possible": the rate maximised and
# minimised through a pronoun or an ellipsis
_MIN_IT = re.compile(r"\b(?:keep|get|make|push|hold|have)\w*\s+(?:it|the\s+(?:per[- ]robot\s+)?(?:" + RATEW + r"))\s+as\s+(?:low|small|little|slow)\s+as\s+(?:possible|we\s+can|you\s+can|it\s+(?:can|goes))\b"
                     r"|\bas\s+(?:high|fast|much)\s+as\s+possible\s+and\s+as\s+(?:low|small|little)\s+as\s+possible\b")


def maximised_and_minimised(t: str, f: _Found, max_rate: bool) -> None:
    """The rate asked highest and, through "it" or an ellipsis, lowest (a conflict)."""
    if max_rate and _MIN_IT.search(t):
        f.conflicts.append("asks for the highest and the lowest rate")
        return
    # set K: "push the rate as high as it'll go ..., but I also want the rate as low as possible"
    # (a fallback "if even the lowest rate fails" is no second objective)
    lo = _RATE_MIN.search(t)
    if max_rate and lo and not rxc.search(r"\b(?:if|when|even|unless|otherwise|else)\b", t[max(0, lo.start() - 30):lo.start()]):
        f.conflicts.append("asks for the highest and the lowest rate")


# ---- issue 17, set N as a development set: two "X rather than Y" orders that swap the fields ------
_RATHER_PAIR = re.compile(r"\b(?:drop|lower|cut|reduce|trim|sacrifice|shed|give\s+up|lose)\w*\s+(?:the\s+|some\s+)?(rate|bandwidth|throughput|robots|fleet|bots)\s+"
                          r"(?:rather\s+than|before|instead\s+of|over)\s+(?:dropping\s+|lowering\s+|cutting\s+|losing\s+|reducing\s+|touching\s+)?(?:the\s+|any\s+)?(rate|bandwidth|throughput|robots|fleet|bots)\b")


def swapped_orders(t: str, f: _Found) -> None:
    """"Drop the rate rather than robots, and drop robots rather than the rate": a conflict."""
    def field(w: str) -> str:
        return "rate" if w in ("rate", "bandwidth", "throughput") else "robots"
    pairs = {(field(m.group(1)), field(m.group(2))) for m in _RATHER_PAIR.finditer(t)}
    if any((b, a) in pairs for a, b in pairs if a != b):
        f.conflicts.append("two relaxation orders that swap the rate and the robots")


# ---- issue 17, set O as a development set: a value held and, through "it", moved to another ----
_HOLD_THEN_MOVE = re.compile(r"\b(?:hold|keep|fix|lock|pin|freeze)\w*\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:fixed\s+|steady\s+)?at\s+(\d+(?:\.\d+)?)\s*(?:" + UNIT + r")?"
                             r"[^.;]{0,30}?\b(?:raise|lower|increase|reduce|cut|bump|change|set|move|drop|push|bring)\s+it\s+(?:up\s+|down\s+)?to\s+(\d+(?:\.\d+)?)\b")


def held_then_moved(t: str, f: _Found) -> None:
    """"Hold the rate at 9 Mbps and raise it to 12": a conflict (not a bare 12 to ask about)."""
    m = _HOLD_THEN_MOVE.search(t)
    if m and float(m.group(1)) != float(m.group(2)) and not in_fallback(t, m.start(2)):
        f.conflicts.append(f"holds the rate at {m.group(1)} and moves it to {m.group(2)}")


# set R: "Keep 10 robots fixed and add 3 more robots": a count held fixed and changed
_KEEP_N_FIXED = re.compile(r"\b(?:keep|hold)\w*\s+(?:the\s+)?(\d+)\s+" + ROBOT + r"\s+(?:fixed|locked|pinned|frozen|exactly|constant)\b")


def fixed_count_changed(t: str, f: _Found) -> None:
    """A count held fixed and then changed by a step (a conflict)."""
    m = _KEEP_N_FIXED.search(t)
    if m and any(p > m.end() for p, _, _ in f.robots_ops) and not in_fallback(t, m.end()):
        f.conflicts.append(f"holds {m.group(1)} robots fixed and changes the count")


# set S: "Drop 3 robots but keep all of them running": a removal and a keep of every robot
_KEEP_ALL_THEM = re.compile(r"\bkeep\s+(?:all\s+of\s+them|them\s+all|every\s+one\s+of\s+them|everyone|everybody|all\s+(?:the\s+)?(?:" + ROBOT + r")|(?:every|each)\s+(?:single\s+)?(?:robot|bot|amr|unit))\b(?:\s+(?:running|on|going|active|working))?")


def removed_and_all_kept(t: str, f: _Found) -> None:
    """A removal of robots and a keep of all of them, neither in a fallback (a conflict)."""
    m = _KEEP_ALL_THEM.search(t)
    if m and not in_fallback(t, m.start()) and any((op == "add" and v < 0) or (op == "mul" and v < 1) for _, op, v in f.robots_ops):
        f.conflicts.append(f"removes robots and keeps all of them ('{m.group(0)}')")


# set X: "Remove 3 robots but grow the fleet", "Add 2 robots but reduce the fleet": a counted step and
# a fleet change the other way with no amount (a conflict)
_FLEET_UP = re.compile(r"\b(?:grow|expand|increase|enlarge|scale\s+up)\s+(?:the\s+)?(?:fleet(?:\s+size)?|robot\s+count|number\s+of\s+robots)\b(?!\s+(?:by|to|up\s+to)\b)")
_FLEET_DOWN = re.compile(r"\b(?:shrink|reduce|decrease|scale\s+down|cut)\s+(?:the\s+)?(?:fleet(?:\s+size)?|robot\s+count|number\s+of\s+robots)\b(?!\s+(?:by|to|in\s+half|down\s+to)\b)")


def step_against_direction(t: str, f: _Found) -> None:
    """A counted robot step against an unquantified fleet change in the other direction."""
    ups = any((op == "add" and v > 0) or (op == "mul" and v > 1) for _, op, v in f.robots_ops)
    downs = any((op == "add" and v < 0) or (op == "mul" and v < 1) for _, op, v in f.robots_ops)
    for rx, against in ((_FLEET_UP, downs), (_FLEET_DOWN, ups)):
        m = rx.search(t)
        if m and against and not in_fallback(t, m.start()) and not f.is_used(m.start()):
            f.conflicts.append(f"changes the count one way and '{m.group(0)}' the other")
            return


# ---- issue 17, round 29 (sets Z, Z2, Z3 as development sets) ------------------------------------
# "maximise the rate ... but also keep the rate at 6", "max out the rate while keeping the rate
# unchanged": the rate searched and held (a bare value or "unchanged" after a hold verb)
_RATE_HELD_PLAIN = re.compile(r"\b(?:keep|keeping|hold|holding|fix|fixing|lock|pin)\s+(?:the\s+|our\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+"
                              r"(?:at\s+(?:exactly\s+)?\d+(?:\.\d+)?\b(?!\s*(?:%|or\s+(?:more|above|higher)|at\s+least|minimum))|unchanged|the\s+same|where\s+it\s+is|as\s+it\s+is|as\s+is|constant|steady)"
                              # round 32 (set Z6): "push the rate as high as it will go, fixed at 5 Mbps"
                              r"|(?:^|[,;]\s*)(?:fixed|locked|pinned|held|frozen)\s+at\s+(?:exactly\s+)?\d+(?:\.\d+)?\s*(?:" + UNIT + r")"
                              # sixth stop (sets Z12-Z15): "keep the rate fixed", "keep every robot's uplink at the minimum",
                              # "as high as possible and also cut it to 5 Mbps"
                              r"|\b(?:keep|keeping|hold|holding)\s+(?:the\s+|our\s+)?(?:(?:every|each)\s+robot'?s\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+"
                              r"(?:fixed|frozen|locked|at\s+(?:the|its|their)\s+(?:minimum|lowest)|minimal)\b"
                              r"|\b(?:and\s+)?also\s+(?:cut|lower|drop|reduce|set|put|bring)\s+it\s+(?:down\s+)?to\s+\d+(?:\.\d+)?\s*(?:" + UNIT + r")")
# "find the largest fleet ..., the fleet must stay at exactly 10": the count searched and held
_COUNT_HELD = re.compile(r"\b(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots|headcount)\s+(?:must|has\s+to|needs\s+to|should|shall|will)\s+(?:stay|remain|be\s+kept|be\s+held)\s+(?:exactly\s+)?(?:at\s+)?(?:exactly\s+)?\d+\b(?!\s*(?:or|and|%)\b)"
                         r"|\b(?:fleet(?:\s+size)?|robot\s+count|count)\s+(?:fixed|locked|pinned|frozen)\s+at\s+exactly\s+\d+"
                         # round 30 (set Z4): "while keeping the fleet size unchanged", "but leave the fleet as it is"
                         r"|\b(?:keep|keeping|leave|leaving|hold|holding)\s+(?:the\s+|our\s+)?(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots|headcount)\s+(?:exactly\s+)?(?:unchanged|as\s+it\s+is|as\s+is|the\s+same|where\s+it\s+is|constant|untouched)\b"
                         # seventh stop (set Z34): "maximise the robot count and keep it at the current size"
                         r"|\b(?:keep|keeping|hold|holding|leave|leaving)\s+it\s+(?:at\s+(?:the\s+)?(?:current|present|same)\s+(?:size|level|count|number)|as\s+it\s+is|unchanged|the\s+same(?:\s+size)?)\b"
                         # sixth stop (set Z17): "find the maximum robot count at 5 Mbps, and keep the count at exactly 16"
                         r"|\b(?:keep|keeping|hold|holding|pin|lock)\s+(?:the\s+|our\s+)?(?:fleet(?:\s+size)?|robot\s+count|count|number\s+of\s+robots|headcount|it)\s+at\s+exactly\s+\d+\b")  # (set Z22: "... but keep it at exactly 7")
# "add robots but run fewer robots overall": an unquantified rise and fall of the count
_MORE_THEN_FEWER = re.compile(r"\b(?:add|adding)\s+(?:more\s+|some\s+)?(?:" + ROBOT + r")\b[^.;]{0,30}?\b(?:fewer|less)\s+(?:" + ROBOT + r")\b"
                              r"|\b(?:remove|removing|drop|dropping|cut|cutting)\s+(?:some\s+)?(?:" + ROBOT + r")\b[^.;]{0,30}?\bmore\s+(?:" + ROBOT + r")\s+(?:overall|in\s+total|altogether|than\s+now)\b")
# "don't change anything, but bump the rate by 2": nothing changed and something changed
_NOTHING_CHANGED = re.compile(r"\b(?:don'?t|do\s+not|never)\s+change\s+(?:anything|a\s+thing)\b|\bchange\s+nothing\b|\bleave\s+everything\s+(?:as\s+it\s+is|as\s+is|alone|unchanged)\b")
# "keep the rate exactly where it is, and lower it if needed": a strict hold and its relaxation
_RATE_STRICT_HOLD = re.compile(r"\b(?:keep|hold|leave)\s+the\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:exactly|precisely|strictly)\s+(?:where\s+it\s+is|as\s+it\s+is|as\s+is|unchanged)\b")
# "maximize robots and minimize robots": the count asked highest and lowest
_COUNT_MINIMISED = re.compile(r"\bminimi[sz]e\s+(?:the\s+)?(?:number\s+of\s+)?(?:" + ROBOT + r"|fleet(?:\s+size)?|robot\s+count|count)\b")
# "speed up each robot to 4 Mbps" at 9 Mbps: a target against the direction of "speed up/slow down"
_SPEED_TO = re.compile(r"\b(speed|slow)\s+(?:up\s+|down\s+)?(?:each\s+robot|every\s+robot|the\s+robots|them|the\s+fleet|each\s+one)\s+(up|down)?\s*to\s+" + NUM + r"\s*(" + UNIT + r")"
                       r"|\b(speed|slow)\s+(?:each\s+robot|every\s+robot|the\s+robots|them|the\s+fleet)\s+(up|down)\s+to\s+" + NUM + r"\s*(" + UNIT + r")")


def searched_and_held(t: str, f: _Found, max_rate: bool, max_count: bool) -> None:
    """The rate (count) asked highest and also held at a value or left unchanged (a conflict)."""
    m = _RATE_HELD_PLAIN.search(t) if max_rate else None
    if m and not in_fallback(t, m.start()):
        f.conflicts.append(f"asks for the highest rate but holds it ('{m.group(0).strip()}')")
        return
    m = _COUNT_HELD.search(t) if max_count else None
    if m:
        f.conflicts.append(f"asks for the largest fleet but holds it ('{m.group(0).strip()}')")


def vague_both_ways(t: str, f: _Found, state: Any, max_rate: bool, max_count: bool, relax_q: list) -> None:
    """Round 29's other contradictions: robots added and fewer run, nothing changed and a change,
    a strict hold of the rate and its relaxation, the count maximised and minimised, and "speed up
    to" a lower rate (or "slow down to" a higher one)."""
    m = _MORE_THEN_FEWER.search(t)
    if m:
        f.conflicts.append(f"raises and lowers the robot count ('{m.group(0)}')")
        return
    m = _NOTHING_CHANGED.search(t)
    if m and rxc.match(r"\s+(?:if|when|unless|in\s+case|should)\b", t[m.end():]):
        m = None  # set A: "don't change anything if it fails": a fallback, not a hold
    if m and not in_fallback(t, m.start()) and (f.robots_ops or f.rate_ops or any(v != state.robots for _, v in f.robots_abs)
              or any(abs(v - state.rate_mbps) > 1e-9 for _, v, _ in f.rate_abs)):
        f.conflicts.append(f"'{m.group(0)}' but changes a value")
        return
    m = _RATE_STRICT_HOLD.search(t)
    if m and (any(p > m.end() for p, _ in relax_q) or rxc.search(r"\b(?:lower|reduce|drop|cut|trim|relax)\s+it\s+(?:if|when|should)\b", t[m.end():])):
        f.conflicts.append(f"'{m.group(0)}' and lowers it if needed")
        return
    if max_count and _COUNT_MINIMISED.search(t):
        f.conflicts.append("asks for the largest and the smallest fleet")
        return
    for m in _SPEED_TO.finditer(t):
        g = m.groups()
        word, part, value, unit = (g[0], g[1], g[2], g[3]) if g[0] else (g[4], g[5], g[6], g[7])
        up = word == "speed" if not part else part == "up"
        target = _to_mbps(float(value), unit)
        if state.rate_mbps is not None and ((up and target < state.rate_mbps) or (not up and target > state.rate_mbps)):
            f.conflicts.append(f"'{m.group(0)}' goes the other way from {state.rate_mbps:g} Mbps")
            return


# round 32 (set Z6): "hold the rate at 6 Mbps and lower it by 2" (held, then changed through "it"),
# "double the robots to 30" at 20 running (the factor and the target disagree)
_HELD_THEN_IT = re.compile(r"\b(?:hold|keep|fix|lock|pin|freeze)\w*\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:steady\s+|fixed\s+)?at\s+\d+(?:\.\d+)?\s*(?:" + UNIT + r")\s*,?\s*and\s+(?:then\s+)?"
                           r"(?:raise|lower|increase|reduce|cut|bump|drop|change|decrease|boost|trim)\s+it\b")
_FACTOR_TO = re.compile(r"\b(double|triple|quadruple|halve)\s+(?:the\s+)?(?:fleet|robots|robot\s+count|count|number\s+of\s+robots)\s+to\s+(\d+)\b(?!\.\d|\s*(?:%|" + UNIT + r"))")


def factor_and_target(t: str, f: _Found, state: Any) -> None:
    """A held rate changed through "it", or a count factor whose stated result is another number."""
    m = _HELD_THEN_IT.search(t)
    if m:
        f.conflicts.append(f"holds the rate and changes it ('{m.group(0)}')")
        return
    m = _FACTOR_TO.search(t)
    if m and state.robots is not None:
        x = {"double": 2, "triple": 3, "quadruple": 4, "halve": 0.5}[m.group(1)]
        if abs(state.robots * x - int(m.group(2))) > 0.5:
            f.conflicts.append(f"'{m.group(0)}' gives {state.robots * x:g}, not {m.group(2)}")
