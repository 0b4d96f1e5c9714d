"""Numbers with no unit or noun whose clause names their field (issue 17, set C as a development set).

- "hold the rate at 7", "the uplink stays at 9": the field is the rate and the verb holds it, so the
  number is Mbit/s (the unit the state and every request use). A rate *set* to a bare number ("set
  the uplink to 12000") stays ambiguous: it may be kbit/s.
- "robots stay at 11", "same robots as now (8)": a robot count.
Numbers counting layout objects ("two rack rows were moved", "3 aisles") are labels: the parser's
``_LABEL_AFTER`` list skips them.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import NUM, RATEW, ROBOT, UNIT, _Found
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_RATE_HELD = re.compile(r"\b(?:(?:hold|holding|keep|keeping|fix|lock|pin|leave|freeze)\s+(?:the\s+)?(?:per[- ]robot\s+|uplink\s+)?(?:" + RATEW + r")\s+at"
                        r"|(?:the\s+)?(?:per[- ]robot\s+|uplink\s+)?(?:" + RATEW + r")\s+(?:stays|remains|is\s+fixed|is\s+held|fixed|held|locked|pinned)\s+at)\s+"
                        + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + "|" + ROBOT + r"))")
_COUNT_HELD = re.compile(r"\b(?:the\s+)?(?:" + ROBOT + r"|fleet|robot\s+count|headcount)\s+(?:stay|stays|remain|remains|held|fixed|locked)\s+at\s+"
                         + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + r"))"
                         r"|\b(?:" + ROBOT + r"|fleet|robot\s+count|headcount|crew|team)\b[^.;:\d()]{0,40}\(\s*" + NUM + r"\s*\)")  # (set X: "the crew at twelve exactly (12)")


_HELD_FIXED = re.compile(r"\s*[-,]+\s*(?:sorry|no|actually|i\s+meant|make\s+(?:it|that)|or\s+rather|oops|er|um)\s*[,:-]?\s*"
                         + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + r"))")


# a robot change followed by the total it gives ("add 2 robots, bringing us to 9", "remove 2 so we
# end up at 9"): the total is a robot count (the resolution then checks that the arithmetic agrees)
_TOTAL = re.compile(r"\b(?:bringing|taking|getting|putting|leaving|brings|takes|gets|puts|leaves)\s+(?:us|the\s+fleet|it|the\s+count|the\s+total|them)\s+(?:up\s+|down\s+|back\s+)?to\s+"
                    r"|\bso\s+(?:that\s+)?(?:we|it|the\s+fleet)\s+(?:end\s+up|ends\s+up|finish(?:es)?|lands?|sits?|is|are)\s+(?:at|with|on)\s+"
                    r"|\b(?:for\s+a\s+total\s+of|making\s+(?:it\s+|that\s+)?|to\s+(?:make|reach|get\s+to)\s+(?:a\s+total\s+of\s+)?)")
_TOTAL_NUM = re.compile(r"\s*" + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + r"))")


# issue 17, set I: a bare direction and then the value meant ("Fewer robots, I want 15", "more
# robots, say 8", "lower the rate, I want 9 Mbps"): the value is the target; whether it goes the way
# the direction says is conflict_rules.direction_target_conflicts'
DIRECTION_TARGET = re.compile(
    r"\b(?:(fewer|less|more|extra|additional)\s+(?:" + ROBOT + r")|(lower|reduce|cut|decrease|drop|raise|increase|boost|bump|higher|faster|slower|more|less)\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:"
    + RATEW + r"))\b(?:\s+(?:up|down))?\s*(?:please\s*)?[,;:-]+\s*(?:please\s*,?\s*)?(?:(?:i\s+want|i'?d\s+like|make\s+it|say|let'?s\s+say|go\s+with|i\s+mean|i'?m\s+thinking|go\s+(?:up\s+|down\s+)?to)\s+"
    + NUM + r"(?:\s*(" + UNIT + r")|\s+(" + ROBOT + r")\b)?"
    # set J: "Run fewer robots, 15 of them"
    + r"|" + NUM + r"\s+(?:of\s+them|in\s+total|total)\b"
    # set P: "Bump the rate up, 7 Mbps should do it" (groups 7, 8)
    + r"|" + NUM + r"\s*(" + UNIT + r")\s+(?:should|will|would|ought\s+to|might)\s+(?:do(?:\s+it)?|be\s+enough|suffice|work)\b)(?!\d|\.\d|\s*%)")


# issue 17, set L: "can we do eighteen at eight megs?", "could we run 16 at 4 Mbps?", "let's do 14 at
# 7 Mbps": a bare number run at a rate is the robot count
_N_AT_RATE = re.compile(r"\b(?:(?:can|could|shall|should|would|will)\s+we\s+(?:do|run|handle|manage|support|field|try|go\s+with|have|get)"
                        r"|let'?s\s+(?:do|run|try|go\s+with)|we'?ll\s+(?:do|run|try|go\s+with)|try)\s+" + NUM
                        + r"\s+(?:at|with|on)\s+\d+(?:\.\d+)?\s*(?:" + UNIT + r")")


# set M: "with the eighteen we've got running", "for the 13 we have": a count named by what runs
_N_WE_HAVE = re.compile(r"\bsame\s+" + NUM + r"\s+as\s+(?:now|today|before|currently|yesterday|usual)\b"  # set Q: "same 12 as now"
                        r"|\ball\s+" + NUM + r"\s+(?:must|should|have\s+to|need\s+to|will|can)\b"  # set S: "and all 8 must stay in service"
                        r"|\b(?:stick|stay|staying|sticking|continue|carry\s+on)\s+with\s+" + NUM + r"\b(?!\.\d|\s*(?:%|" + UNIT + r"|" + ROBOT + r"))"  # set R: "if we stick with seventeen"
                        r"|\b(?:the|those|these|our|all)\s+" + NUM + r"\s+(?:(?:we|you)(?:'ve|\s+have)?\s+(?:got|have|run|own)|we'?re\s+running|we\s+are\s+running"
                        r"|(?:currently\s+)?(?:running|on\s+the\s+floor|in\s+service|deployed|out\s+there))\b")


# set V: "Override robots to 14", "set the fleet to 9", "N fixed at 11": the count named as the field set
_COUNT_SET_TO = re.compile(r"\b(?:override|set|put|change|move|bring|take)\s+(?:the\s+)?(?:" + ROBOT + r"|fleet(?:\s+size)?|count|robot\s+count|headcount)\s+to\s+" + NUM + r"\b(?!\.\d|\s*(?:%|" + UNIT + r"|x\b))"
                           r"|\b(?:n|i|" + ROBOT + r"|fleet|count)\s+(?:fixed|held|set|pinned|locked)\s+(?:at|to)\s+" + NUM + r"\b(?!\.\d|\s*(?:%|" + UNIT + r"))")


# set X: "Keep the crew at twelve exactly (12)": the count held, restated in parentheses
_CREW_AT = re.compile(r"\b(?:keep|hold)\s+the\s+(?:crew|team|fleet|headcount|count)\s+at\s+" + NUM + r"(?:\s+exactly)?(?:\s*\(\s*\d+\s*\))?(?!\.\d|\s*(?:%|" + UNIT + r"))")


# set U: "Use 10 or 14 robots, I can't remember which": two alternatives, neither chosen (ambiguous)
_EITHER_OR = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?)\s+or\s+(\d+(?:\.\d+)?)\s*(" + ROBOT + r"\b|" + UNIT + r")")


def extract(t: str, f: _Found) -> None:
    """Adds the held rate to ``f.rate_abs`` and the restated count to ``f.robots_abs``."""
    for m in _CREW_AT.finditer(t):
        v = float(m.group(1))
        if not f.is_used(m.start(1)) and v == int(v) and v > 0:
            f.robots_abs.append((m.start(1), int(v)))
            f.take(m)
    for m in _COUNT_SET_TO.finditer(t):
        g = 1 if m.group(1) is not None else 2
        v = float(m.group(g))
        if not f.is_used(m.start(g)) and v == int(v) and v > 0:
            f.robots_abs.append((m.start(g), int(v)))
            f.used.append(m.span(g))
    for m in _EITHER_OR.finditer(t):
        if not f.is_used(m.start(1)):
            f.ambiguous.append(f"'{m.group(0)}': which one?")
            f.take(m)
    for m in _N_WE_HAVE.finditer(t):
        g = next(i for i in range(1, (m.lastindex or 1) + 1) if m.group(i) is not None)
        v = float(m.group(g))
        if rxc.search(r"\b(?:to|onto|on\s+top\s+of|from)\s*$", t[max(0, m.start() - 12):m.start()]):
            continue  # "add 5 robots to the 10 we have": the 10 restates the current count (embedded._robots_restated)
        if not f.is_used(m.start(g)) and v == int(v) and v > 0:
            f.robots_abs.append((m.start(g), int(v)))
            f.used.append(m.span(g))
    for m in _N_AT_RATE.finditer(t):
        v = float(m.group(1))
        if not f.is_used(m.start(1)) and v == int(v) and v > 0:
            f.robots_abs.append((m.start(1), int(v)))
            f.used.append(m.span(1))
    for m in _RATE_HELD.finditer(t):
        v = float(m.group(1))
        if not f.is_used(m.start(1)) and 0 < v <= 100:
            f.rate_abs.append((m.start(1), v, ""))
            f.used.append(m.span(1))
    for m in DIRECTION_TARGET.finditer(t):
        g = 3 if m.group(3) is not None else 6 if m.group(6) is not None else None
        if g is None:
            continue  # "7 Mbps should do it": a rate target, checked by conflict_rules
        if m.group(1) and not m.group(4) and not f.is_used(m.start(g)) and float(m.group(g)) == int(float(m.group(g))):
            f.robots_abs.append((m.start(g), int(float(m.group(g)))))  # "fewer robots, I want 8": 8 robots
            f.used.append(m.span(g))
    for m in _TOTAL.finditer(t):
        n = _TOTAL_NUM.match(t, m.end())
        clause = rxc.split(r"[.;!?]", t[max(0, m.start() - 50):m.start()])[-1]
        if n and not f.is_used(n.start(1)) and rxc.search(r"\b" + ROBOT + r"\b", clause) and not rxc.search(RATEW + "|" + UNIT, clause):
            f.robots_abs.append((n.start(1), int(float(n.group(1)))))
            f.used.append(n.span(1))
    for m in _COUNT_HELD.finditer(t):
        g = 1 if m.group(1) is not None else 2
        fix = _HELD_FIXED.match(t, m.end())
        if g == 1 and fix and not f.is_used(fix.start(1)):
            # "fleet stays at 10 - sorry, 11": the slip's value replaces the held one (set H)
            f.used.append(m.span(1))
            m, g = fix, 1
        v = float(m.group(g))
        if not f.is_used(m.start(g)) and v == int(v) and v > 0:
            f.robots_abs.append((m.start(g), int(v)))
            f.used.append(m.span(g))
