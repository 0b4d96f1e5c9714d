"""Objectives worded as a question or a noun phrase (issue 17, set E as a development set).

"How big a fleet can live on 3.5 Mbps apiece?", "maximum quantity of robot we can operate",
"upper limit of robots @ 12 Mb/s" search the count; "what is the best rate for the 14 AMRs",
"how fast can each of them go", "ceiling on the rate" search the rate. The structure: a size or
superlative head ("how many / big / large / far", "maximum quantity", "upper limit", "largest
number", "best", "top", "ceiling", "how fast / much") followed closely by the field's noun. A
question that gives the other field's value too is a point to check, not a search, so a count
head needs no stated count and a rate head no stated rate.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import RATEW, ROBOT, UNIT

_COUNT_HEAD = (r"\b(?:how\s+(?:many|big|large|far)|(?:maximum|max|largest|biggest|greatest|highest)\s+(?:possible\s+)?(?:quantity|number|amount|count|size)"
               r"|upper\s+(?:limit|bound)|ceiling|limit|most)\b")
_RATE_HEAD = (r"\b(?:best|highest|(?<!on\s)top|max(?:imum)?|ceiling|upper\s+(?:limit|bound)|limit|peak|how\s+(?:fast|much|high|quick(?:ly)?))\b")
_COUNT_Q = re.compile(_COUNT_HEAD + r"(?:\s+(?:a|an|the|of|on|for|our|in|can|could|is|would|will|we|you|i|\w+ing|scale|grow|expand|stretch|push|take|up))*\s+(?:" + ROBOT + r"|fleet|count)\b")
_RATE_Q = re.compile(_RATE_HEAD + r"(?:\s+(?:a|an|the|of|on|for|our|per[- ]robot|uplink|achievable|possible|can|could|is|would|will|each|every|one|robot'?s?|"
                     r"of\s+them|they|it))*\s+(?:" + RATEW + r"|speed|go|get|run|stream|upload)\b")
# a superlative head may carry a few adjectives before the rate ("the maximum uniform uplink rate")
_RATE_Q_ADJ = re.compile(r"\b(?:best|highest|(?<!on\s)top|maximum|max|ceiling|upper\s+(?:limit|bound)|peak)(?:\s+(?!to\b|if\b|you\b|we\b|not\b|and\b|or\b|but\b)[a-z-]+){1,3}?\s+(?:"
                         + RATEW + r")\b")
_RATE_GIVEN = re.compile(r"\d\s*(?:" + UNIT + r")")
_COUNT_GIVEN = re.compile(r"(?<!most\s)(?<!max\s)(?<!than\s)(?<!over\s)(?<!cap\s)(?<!limit\s)\b\d+\s+(?:" + ROBOT + r")\b")


def question_objectives(t: str) -> tuple[list[int], list[int]]:
    """(max-rate cue positions, max-count cue positions) of the question forms in ``t``."""
    mr, mc = [], []
    if not _COUNT_GIVEN.search(t):
        mc = [m.start() for m in _COUNT_Q.finditer(t)]
    if not _RATE_GIVEN.search(t):
        mr = [m.start() for rx in (_RATE_Q, _RATE_Q_ADJ) for m in rx.finditer(t)]
    return mr, mc
