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


# sixth stop (sets Z12-Z17 as development sets): how far the rate goes, asked with a verb ("what rate
# can the network carry for 4 robots, tops?", "where does the radio side top out per robot?", "what's
# the highest we can promise", "rate: whatever the max is", "push the rate to whatever they can
# sustain"); read only where the request names the rate or a per-robot share
_RATE_CEILING = re.compile(
    r"\b(?:top|tops|topping|max|maxes|maxing)\s+out\b"
    r"|\bwhat\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:can|could|will|would)\s+(?:the\s+|our\s+|we\s+|they\s+|it\s+)?(?:\w+\s+){0,3}?(?:carry|sustain|handle|support|deliver|give|take|manage|do|get)\b"
    r"|\bwhat'?s\s+the\s+(?:max|maximum|highest|most|best|top)\s+(?:we|you|they|it)\s+(?:can|could)\b"
    r"|\b(?:" + RATEW + r")\s*[:=-]\s*(?:whatever\s+(?:the\s+)?)?(?:max|maximum|highest|best)\b"
    r"|\bto\s+whatever\s+(?:they|it|we|each|the\s+\w+)\s+(?:can|could)\s+(?:sustain|handle|take|carry|support|manage|do|get)\b"
    r"|\bwhat\s+can\s+(?:the\s+)?(?:network|radio|system|cells?|link|uplink|wifi|5g)\s+(?:give|deliver|offer|provide|carry|sustain|handle)\b"
    r"|,\s*tops\s*\?")
_RATE_NAMED = re.compile(r"\b(?:" + RATEW + r"|thruput|radio|network|per\s+(?:robot|amr|bot|unit)|each\s+of\s+the|each\s+(?:robot|amr|bot|unit))\b")
# "the max # of AMRs", "Ops wants the fleet maxed out": the count searched
_COUNT_CEILING = re.compile(r"\b(?:max|maximum|most|largest|biggest)\s+#\s*(?:of\s+)?(?:" + ROBOT + r")\b|\bfleet\s+(?:maxed|maxxed)\s+out\b")


def question_objectives(t: str) -> tuple[list[int], list[int]]:
    """(max-rate cue positions, max-count cue positions) of the question forms in ``t``."""
    mr, mc = [], []
    if not _COUNT_GIVEN.search(t):
        mc = [m.start() for m in _COUNT_Q.finditer(t)]
    mc += [m.start() for m in _COUNT_CEILING.finditer(t)]
    if not _RATE_GIVEN.search(t):
        mr = [m.start() for rx in (_RATE_Q, _RATE_Q_ADJ) for m in rx.finditer(t)]
        if _RATE_NAMED.search(t):
            mr += [m.start() for m in _RATE_CEILING.finditer(t)]
    return mr, mc
