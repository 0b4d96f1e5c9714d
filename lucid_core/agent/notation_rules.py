"""Key-value and notation forms rewritten into the prose the number rules read (issue 17, set E as a
development set).

Operators paste fields ("robots=7, rate=14 Mbit/s", "Robots: 11. Rate: 8", "N_max = 20", "I=10",
"R_i", "QoS target 4 Mbps/UE") and state bounds as a keyword and a bare number ("Cap the search at
20", "Limit 12", "We only own 17"). Each form is rewritten by its structure, whatever the key's
spelling, to "7 robots", "rate 8 mbps", "at most 20 robots"; a numbered list of priorities
("1) reroute, 2) lower rate") loses its list numbers, which are no counts.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import ROBOT, UNIT
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_NUM = r"(\d+(?:\.\d+)?)"
_SEP = r"\s*(?:=|:|:=|->)\s*"
# count keys: a robot noun, or the paper's symbols for the count (N, I, N_AMR, n_robots)
_COUNT_KEY = r"(?:" + ROBOT + r"|robot\s+count|fleet(?:\s+size)?|count|n|i|n_\w*|num_\w*|#\s*robots?)"
# rate keys: the rate words and the per-robot rate symbols (R, R_i, r_ue)
_RATE_KEY = r"(?:(?:target\s+|uplink\s+|data\s+)?rate|uplink|throughput|bandwidth|qos(?:\s+target)?|r|r_\w+|rate_\w+)"
# bound keys: N_max, max robots, cap, limit
_BOUND_KEY = r"(?:n_?max|max_?n|max(?:imum)?\s+(?:" + ROBOT + r"|count|fleet)|cap|limit|upper\s+(?:bound|limit))"
_NO_UNIT = r"(?!\.\d)(?!\s*(?:" + UNIT + r"|%|percent|" + ROBOT + r"))"

_KV_BOUND = re.compile(r"\b" + _BOUND_KEY + _SEP + _NUM + r"\b" + _NO_UNIT)
_KV_COUNT = re.compile(r"(?<![\w/])" + _COUNT_KEY + _SEP + r"(?:(?:try|test|use|check|go\s+with|make\s+it|set\s+to)\s+)?" + _NUM + r"\b" + _NO_UNIT)
_KV_RATE_UNIT = re.compile(r"(?<![\w/])" + _RATE_KEY + _SEP + _NUM + r"\s*(" + UNIT + r")")
_KV_RATE_BARE = re.compile(r"(?<![\w/])" + _RATE_KEY + _SEP + _NUM + r"\b" + _NO_UNIT)
# symbols used as nouns in prose ("maximise N_AMR", "sweep R_i upward")
_SYM_COUNT = re.compile(r"\b(?:n_(?:amr|robots?|ue|max)?s?|num_robots)\b(?!\s*[=:])")
_SYM_RATE = re.compile(r"\b(?:r_i|r_ue|r_amr|r_robot)\b(?!\s*[=:])")
# per-unit rate notation: "4 mbps/ue", "5 mbit/s/robot"
_PER_UNIT = re.compile(r"(" + UNIT + r")\s*/\s*(?:ue|robot|amr|agv|bot|unit)\b")
# a bound keyword followed directly by a bare number ("limit 12", "cap the search at 20",
# "stop the search at 13", "not more than 15", "we only own 17", "we have 16 in total")
_BOUND_BARE = re.compile(
    r"\b(?:(?:cap|limit|stop|end|bound|restrict)\w*\s+(?:the\s+|our\s+)?(?:search|sweep|count|fleet|it|robot\s+count|number)\s+(?:at|to)"
    r"|(?:search\s+|count\s+|fleet\s+)?(?:cap|limit|ceiling|upper\s+bound|max|tops|n_?max)(?:\s+(?:is|of|at))?"
    # round 29 (set Z2): "wouldn't want more than 17 though"
    r"|(?:we\s+|i\s+)?(?:wouldn'?t|would\s+not|won'?t|will\s+not)\s+(?:want|like|need)\s+(?:any\s+)?(?:more\s+than|over|above|beyond)"
    r"|(?:not|no)\s+more\s+than|never\s+more\s+than"
    # round 30 (set Z4): "sweep the count upward ..., stop at 18"
    r"|stop(?:ping)?\s+at|end(?:ing)?\s+at"
    # round 32 (set Z6): "don't let the search go beyond two dozen"
    r"|(?:don'?t|do\s+not|never)\s+let\s+(?:the\s+)?(?:search|sweep|count|fleet|it)\s+(?:go|get|climb|run|grow)\s+(?:past|beyond|above|over)"
    # round 34 (set Z8): "keep it at or below 12"
    r"|(?:keep\s+(?:it|the\s+(?:fleet|count)|them)\s+)?at\s+or\s+(?:below|under)"
    # round 33 (set Z7): "don't evaluate more than 20"
    r"|(?:don'?t|do\s+not|never)\s+(?:evaluate|test|check|try|plan\s+for|consider|search|look\s+at)\s+(?:more\s+than|beyond|above|over|past)"
    # set K: "don't go past 17", "do not go beyond 15"
    r"|(?:do\s+not|don'?t|dont|never)\s+(?:go|search|sweep|count|climb|look|step)\s+(?:past|beyond|above|over)|nothing\s+(?:above|over|beyond|past|more\s+than)|never\s+(?:beyond|past|above|over)|(?:don'?t|do\s+not)\s+want\s+(?:more\s+than|over|above|beyond)|(?:we|i)\s+(?:won'?t|will\s+not|wouldn'?t|don'?t)\s+(?:go|want\s+to\s+go)\s+(?:above|over|beyond|past)|(?:but\s+)?not\s+(?:beyond|past|above|over)|(?:bound|cap|limit)\s+it\s+(?:at|to))\s+" + _NUM + r"\b" + _NO_UNIT
    # round 33 (set Z7): "with twenty the hard ceiling"
    + r"|\bwith\s+" + _NUM + r"\s+(?:as\s+)?the\s+(?:absolute\s+|hard\s+|upper\s+|physical\s+)?(?:limit|ceiling|cap|max(?:imum)?)\b"
    # set K: "20 is the hard ceiling", "19 is the absolute limit"
    + r"|(?<![\w.])" + _NUM + r"\s+is\s+(?:the|our)\s+(?:absolute\s+|hard\s+|upper\s+|physical\s+)?(?:limit|ceiling|cap|max(?:imum)?)\b"
    # set M: "fifteen is the most I want out there"
    + r"|(?<![\w.])" + _NUM + r"\s+is\s+the\s+most\b"
    # set L: "12 total at most"
    + r"|(?<![\w.])" + _NUM + r"\s+(?:in\s+)?total\s+at\s+(?:the\s+)?most\b")
_OWN_BARE = re.compile(r"\bwe\s+(?:only\s+|just\s+|physically\s+|actually\s+)?(?:own|have|got|possess)\s+" + _NUM + r"\b(?:\s+in\s+total|\s+total|\s+altogether)?" + _NO_UNIT)
# the request searches the count: the bare number after a bound keyword is then its upper bound
COUNT_SEARCH = re.compile(r"\bhow\s+(?:many|big|large|far)\b|\b(?:fleet|count)\s+(?:can|may|could)\s+(?:grow|go|expand|rise)\s+(?:up\s+)?to\b|\bfleet(?:\s+size)?\s*:?\s*as\s+(?:big|large|high)\s+as\b|\bscale\s+(?:out|up)\b|\bgrow\s+the\s+fleet\s+as\s+far\b|\bsearch\s+(?:upward|upwards|up\s+to)\b|\bmax(?:imum)?\s+headcount\b|\b(?:headcount|fleet\s+size)\s+(?:ceiling|limit|upper\s+bound)\b|\bdensest\b|\bfill\s+(?:up\s+)?the\s+floor\b|\bfleet\s+size\s+that\b|\bas\s+many\b|\bwhat\s+fleet\s+size\b|\bhow\s+(?:crowded|packed|full|busy|dense)\b|\bwhat\s+(?:fleet\s+size|robot\s+count|headcount)\s+can\s+(?:we|you)\b|\bhow\s+(?:dense|big|large)\s+(?:we|you)\s+(?:can|could)\s+make\b|\b(?:fleet|robot|count|headcount)\s+headroom\b|\bpopulation\s+(?:max(?:imum)?|ceiling|limit|capacity)\b|\bcapacity\s+(?:probe|scan|test|sweep|search)\b|\b(?:fill|pack|load|flood)\s+(?:up\s+)?the\s+(?:warehouse|floor|site|hall)\s+with\b|\b(?:ceiling|cap|upper\s+limit)\s+on\s+(?:the\s+)?(?:robot\s+count|fleet|count)\b"
                          r"|\b(?:sweep|step|ramp)\s+(?:the\s+)?(?:robot\s+count|fleet(?:\s+size)?|count)\s+(?:upward|upwards|up)\b|\b(?:max(?:imum)?|largest|biggest|greatest|highest|most)\s+(?:quantity|number|count|fleet|"
                          + ROBOT + r")\b|\bupper\s+limit\s+(?:of|on|for)\s+(?:the\s+)?(?:" + ROBOT + r"|fleet|count)\b|\bmaximi[sz](?:e|ing)\w*\s+(?:the\s+)?(?:n_\w+|"
                          + ROBOT + r"|fleet|count|number)\b")
# issue 17, set F: the set-size notation "|I|" (the number of robots), its bounds ("|I| <= 20",
# "|I| < 21": at most 20), a fleet's size as "15-strong" / "13 strong", and a rate symbol qualified
# as shared by all ("the common R_i"), which is the rate itself
_CARD_LE = re.compile(r"\|\s*[in]\s*\|\s*(?:<=|=<|≤|⩽)\s*" + _NUM)
_CARD_LT = re.compile(r"\|\s*[in]\s*\|\s*<\s*(\d+)\b")
_CARD = re.compile(r"\|\s*[in]\s*\|")
_STRONG = re.compile(r"\b(\d+)\s*-?\s*strong\b")
_COMMON_RATE = re.compile(r"\b(?:common|shared|uniform|per-robot)\s+(?=r_\w+)")
_LIST_ITEM = re.compile(r"(?:(?<=[\s:;,(])|^)([1-9])\s*[).]\s+(?=[a-z])")


def _strip_list_numbers(t: str) -> str:
    """Removes "1) ", "2) ", ... when they run 1, 2, ... (a numbered list); lone "5. Then" stays."""
    items = list(_LIST_ITEM.finditer(t))
    run = []
    for m in items:
        if int(m.group(1)) == len(run) + 1:
            run.append(m)
    if len(run) < 2:
        return t
    for m in reversed(run):
        t = t[:m.start()] + " " + t[m.end():]
    return t


# set H: a chat timestamp ("[09:14] dana.k: ...", "14:02 sam: ...") is no value
_CLOCK = re.compile(r"\[?\b(?:[01]?\d|2[0-3]):[0-5]\d(?::[0-5]\d)?\b\]?")


# set I: "Robots 7, rate 11 Mb/s": a field named as a key without a colon, opening the request or a
# list item, followed by its bare count and a separator
_KEY_NO_COLON = re.compile(r"(^|[.;,]\s*)robots\s+(\d+)(?=\s*(?:[,;.]|$))")


def rewrite(t: str) -> str:
    """``t`` (normalised lower case) with notation forms as prose. When the request asks for the
    largest count, a bare number after a bound keyword is the search's upper bound."""
    t = _CLOCK.sub(" ", t)
    t = _KEY_NO_COLON.sub(r"\1\2 robots", t)
    t = _CARD_LE.sub(r" at most \1 robots ", t)
    t = _CARD_LT.sub(lambda m: f" at most {int(m.group(1)) - 1} robots ", t)
    t = _CARD.sub(" i ", t)  # "|I| = 14" -> "i = 14" (a count key); "max |I|" -> "max robots" below
    t = rxc.sub(r"\b(max(?:imi[sz]e)?|largest|biggest)\s+i\b(?!\s*[=:])", r"\1 robots", t)
    t = _STRONG.sub(r"\1 robots", t)
    t = _COMMON_RATE.sub("", t)
    count_search = bool(COUNT_SEARCH.search(t))
    t = _strip_list_numbers(t)
    t = _PER_UNIT.sub(r"\1 per robot", t)
    t = _KV_BOUND.sub(r" at most \1 robots ", t)
    t = _KV_RATE_UNIT.sub(r" rate \1 \2 ", t)
    t = _KV_RATE_BARE.sub(r" rate \1 mbps ", t)  # a rate field named with a bare number is Mbit/s
    t = _KV_COUNT.sub(r" \1 robots ", t)
    t = rxc.sub(r"\b(?:n_?max|max_?n)\s+(\d+)\b" + _NO_UNIT, r" at most \1 robots ", t)  # round 29 (set Z2): "N_max 16"
    t = _SYM_COUNT.sub(" robots ", t)
    t = _SYM_RATE.sub(" rate ", t)
    if count_search:
        t = _BOUND_BARE.sub(lambda m: f" at most {next(g for g in m.groups() if g)} robots ", t)
        t = _OWN_BARE.sub(r" at most \1 robots ", t)
    return t
