"""Relative changes worded as shares or arithmetic (issue 17, set C as a development set):
"half as many robots again" (x1.5), "a quarter fewer robots" (x0.75), "the fleet minus 3",
"current fleet plus 2", "give up a third of the rate" (x2/3: the third is what is lost, not what
is kept). Runs before the general relative rules, which would read "a third of the rate" as x1/3.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import NUM, RATEW, ROBOT, UNIT, _FR, _Found, _frac, _to_mbps
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_AGAIN = re.compile(r"\b(?:(?:add|bring\s+in|deploy|put\s+in)\s+)?half\s+as\s+many\s+(?:" + ROBOT + r"\s+)?(?:again|more)\b"
                    r"|\b(?:(?:add|bring\s+in|deploy|put\s+in)\s+)?half\s+again\s+as\s+many(?:\s+(?:" + ROBOT + r"))?\b")  # set I
_SHARE_AGAIN = re.compile(r"\b" + _FR + r"\s+again\s+as\s+many(?:\s+(?:" + ROBOT + r"))?\b")
_FEWER_SHARE = re.compile(r"\b(?:(?:add|bring\s+in|deploy|put\s+in|remove|drop|take\s+away|pull|cut)\s+)?" + _FR + r"\s+(fewer|less|more)\s+(?:" + ROBOT + r")\b")
_SIGNED = re.compile(r"\b(?:fleet|" + ROBOT + r"|robot\s+count|count)\s+(minus|plus)\s+" + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + r"))")
_GIVE_UP = re.compile(r"\b(?:give\s+up|giving\s+up|sacrific\w*|los[ei]\w*|shav\w*\s+off|cut|trim|knock\s+off)\s+" + _FR
                      + r"\s+(?:of\s+)?(?:the\s+|our\s+|their\s+)?(?:current\s+|present\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b")


# Issue 17, set D as a development set: shares and bounds worded against the current value
_UPW = r"(?:raise|increase|boost|bump|lift|push|grow|bring|take|put|scale|expand)"  # (set V: "scale the fleet up by a third")
_DOWNW = r"(?:lower|reduce|decrease|cut|drop|trim|shrink|bring|take|slash)"
_BY_SHARE = re.compile(r"\b(" + _UPW + "|" + _DOWNW + r")\w*\s+(?:the\s+|our\s+)?(?:per[- ]robot\s+)?(" + RATEW + r"|fleet|" + ROBOT
                       + r"|robot\s+count)\s+(up\s+|down\s+)?by\s+" + _FR + r"\b")
_CURRENT_WORDS = (r"(?:what\s+we\s+(?:have|run|'ve\s+got)(?:\s+(?:now|today|running))?|what'?s\s+(?:running|there|out\s+there)(?:\s+now)?|what\s+is\s+running(?:\s+now)?"
                  r"|(?:the\s+)?current\s+(?:fleet|count|number)|the\s+fleet\s+we\s+have|now|today|currently|current(?!\s+(?:rate|bandwidth|throughput)))")


# Issue 17, set H: a share of the fleet taken offline ("take a quarter of the fleet offline": x3/4,
# not a quarter of it kept), and the rate as the subject of a share with no verb ("rate down by a
# third", "rate up by half", "the rate down 10 %")
_SHARE_OFFLINE = re.compile(r"\b(?:take|taking|put|putting|send|sending|switch|pull|bring|knock|move)\s+(?:" + _FR + r"|" + NUM + r"\s*(?:%|percent))\s+of\s+(?:the\s+|our\s+)?(?:fleet|" + ROBOT
                            + r"|them)\s+(?:offline|off(?:\s+line)?|out(?:\s+of\s+service)?|down|to\s+(?:the\s+)?charg\w*)\b"
                            r"|\b" + _FR + r"\s+of\s+(?:the\s+|our\s+)?(?:fleet|" + ROBOT + r")\s+(?:goes|go|is\s+going|are\s+going|will\s+go|went)\s+(?:offline|off(?:\s+line)?|down)\b")
_SHARE_OFF = re.compile(r"\b(?:trim|take|cut|knock|shave|chop)\s+" + _FR + r"\s+off\s+(?:of\s+)?(?:the\s+|our\s+)?(?:fleet|" + ROBOT + r"|robot\s+count)\b")  # set J
_RATE_SUBJECT_SHARE = re.compile(r"\b(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(up|down)\s+(?:by\s+)?(?:" + _FR + r"|" + NUM + r"\s*(?:%|percent))")


# set F (development): a signed percent before its field ("+50% rate"; "-3 robots" and "rate +50%" are
# relative_rules' shorthand) and a multiplied field ("rate x1.5"); the
# sign touches its number (" - 10 robots - " is a dash around an aside) and opens the request or a
# list item ("Run -5 robots" is a negative count, refused by the guards)
_SIGNED_NOTATION = re.compile(r"(?:^|(?<=[,;(])|(?<=[,;(]\s))(?P<s>[+-])(?P<v>\d+(?:\.\d+)?)\s*(?:%|percent)\s+(?:on\s+the\s+|to\s+the\s+)?(?:per[- ]robot\s+)?"
                              r"(?P<fld>" + RATEW + r"|fleet|" + ROBOT + r")\b")
_TIMES_NOTATION = re.compile(r"\b(" + RATEW + r"|fleet|" + ROBOT + r")\s*[x×*]\s*(\d+(?:\.\d+)?)\b(?![\d.])(?!\s*(?:" + UNIT + r"|%))"
                             r"|\b(" + RATEW + r"|fleet)\s+(\d+(?:\.\d+)?)\s*[x×](?![\w.])(?!\s*\d)")  # set M: "rate 1.5x"


# set I: the rate with a signed amount ("rate minus 1.5 Mbps, robots plus 2"), a field that grows or
# shrinks by a share as its subject ("if the fleet grows by a quarter"), a rate as a percent of today's
_RATE_SIGNED = re.compile(r"\b(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(minus|plus)\s+" + NUM + r"\s*(" + UNIT + r")")
_SUBJECT_SHARE = re.compile(r"\b(?:the\s+|our\s+)?(fleet|" + ROBOT + r"|robot\s+count|" + RATEW + r")\s+(grows?|grew|growing|increases?|rises?|goes\s+up|shrinks?|shrank|decreases?|drops?|falls?|goes\s+down"
                            r"|(?:being\s+)?(?:cut|reduced|lowered|trimmed|decreased|raised|increased|boosted|bumped|upped)|went\s+(?:up|down)|rose|fell)\s+by\s+(?:"
                            + _FR + r"|" + NUM + r"\s*(?:%|percent))")
_PCT_OF_TODAY = re.compile(r"\b" + NUM + r"\s*(?:%|percent)\s+of\s+(?:today'?s|(?:the|its|their|each\s+robot'?s|our)\s+(?:current|present|existing)|current|what\s+(?:it\s+is|they\s+get)(?:\s+now)?|the\s+present|now)(?:\s+(?:(" + RATEW + r")|value|level|one|(size|count|fleet(?:\s+size)?|headcount|number)))?")


def rewrite(t: str) -> str:
    """Wordings of a share or a bound turned into the forms the rules read: "twice as many robots"
    -> "twice the current fleet"; "bring the fleet down to half" -> "the fleet to half of what it
    is now"; "no more than 5 above what we have" -> "no more than 5 more than now"; a bare "half
    the rate" in a list -> "at half the rate"."""
    t = rxc.sub(r"\b(twice|double|triple|half|\d+(?:\.\d+)?\s*times)\s+as\s+many\s+(?:" + ROBOT + r")\b(?:\s+as\s+(?:now|today|we\s+have|before))?(?!\s+(?:again|more)\b)", r"\1 the current fleet", t)
    t = rxc.sub(r"\b((?:" + ROBOT + r"|fleet|robot\s+count|" + RATEW + r"))\s+(?:down\s+|up\s+)?to\s+(half|a\s+third|a\s+quarter|a\s+fifth|\d\s+(?:thirds|quarters|fifths))"
               r"(?:\s+(?:of\s+)?(?:its\s+size|what\s+it\s+is(?:\s+now)?|the\s+current(?:\s+\w+)?|it))?\b", r"\1 to \2 of what it is now", t)
    t = rxc.sub(r"\b(\d+)\s+(?:robots?\s+)?(?:above|over|more\s+than|beyond)\s+" + _CURRENT_WORDS + r"\b", r"\1 more than now", t)
    t = rxc.sub(r"(^|[,;]\s*|\band\s+)(half|a\s+third|a\s+quarter)\s+(?:of\s+)?the\s+(" + RATEW + r")\b", r"\1at \2 the \3", t)
    # seventh stop (R39): "shrink the fleet to 70%", "reduce the robots to 80 percent of now": a share of
    # the current fleet, not a count of 70
    t = rxc.sub(r"\b(fleet|robots|robot\s+count|headcount|count)\s+(?:down\s+|up\s+|back\s+)?to\s+(\d+(?:\.\d+)?)\s*(?:%|percent|per\s+cent)"
               r"(?:\s+of\s+(?:now|today|what\s+(?:it\s+is|we\s+have)(?:\s+now)?|(?:the\s+|its\s+)?current(?:\s+(?:fleet|size|count|one))?|its\s+size))?",
               r"\1 to \2% of the current fleet", t)
    # set U: "same number of robots as now plus four" is the current fleet plus four, not a hold
    t = rxc.sub(r"\bsame\s+(?:number\s+of\s+(?:" + ROBOT + r")|fleet(?:\s+size)?|robot\s+count|count)\s+as\s+(?:now|today|currently|we\s+have)\s+(plus|minus)\b", r"current fleet \1", t)
    return t


def extract(t: str, f: _Found) -> None:
    """Adds the factors and signed changes above to ``f.robots_ops`` / ``f.rate_ops``."""
    for m in _BY_SHARE.finditer(t):
        up = m.group(3) == "up " or (not m.group(3) and rxc.match(_UPW, m.group(1)) and not rxc.match(_DOWNW, m.group(1)))
        is_rate = bool(rxc.match(RATEW, m.group(2)))
        x = _frac(m.group(4))
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", 1 + x if up else 1 - x))
        f.take(m)
    for m in _AGAIN.finditer(t):
        f.robots_ops.append((m.start(), "mul", 1.5))
        f.take(m)
    for m in _SHARE_AGAIN.finditer(t):  # set K: "a third again as many robots" (x4/3)
        if not f.is_used(m.start()):
            f.robots_ops.append((m.start(), "mul", 1 + _frac(m.group(1))))
            f.take(m)
    for m in _FEWER_SHARE.finditer(t):
        if f.is_used(m.start()):
            continue
        x = _frac(m.group(1))
        f.robots_ops.append((m.start(), "mul", 1 - x if m.group(2) in ("fewer", "less") else 1 + x))
        f.take(m)
    for m in _SIGNED.finditer(t):
        f.robots_ops.append((m.start(), "add", (-1 if m.group(1) == "minus" else 1) * float(m.group(2))))
        f.take(m)
    for m in _SHARE_OFFLINE.finditer(t):
        if not f.is_used(m.start()):
            x = _frac(m.group(1)) if m.group(1) else float(m.group(2)) / 100 if m.group(2) else _frac(m.group(3))
            f.robots_ops.append((m.start(), "mul", 1 - x))
            f.take(m)
    for m in _SIGNED_NOTATION.finditer(t):
        if f.is_used(m.start("v")):
            continue
        sign = 1 if m.group("s") == "+" else -1
        v = float(m.group("v"))
        is_rate = bool(rxc.match(RATEW, m.group("fld")))
        (f.rate_ops if is_rate else f.robots_ops).append((m.start(), "mul", 1 + sign * v / 100))
        f.take(m)
    for m in _TIMES_NOTATION.finditer(t):
        fld, g = (1, 2) if m.group(1) else (3, 4)
        if not f.is_used(m.start(g)):
            (f.rate_ops if rxc.match(RATEW, m.group(fld)) else f.robots_ops).append((m.start(), "mul", float(m.group(g))))
            f.take(m)
    for m in _SHARE_OFF.finditer(t):
        if not f.is_used(m.start()):
            f.robots_ops.append((m.start(), "mul", 1 - _frac(m.group(1))))
            f.take(m)
    for m in _RATE_SUBJECT_SHARE.finditer(t):
        if not f.is_used(m.start()):
            x = _frac(m.group(2)) if m.group(2) else float(m.group(3)) / 100
            f.rate_ops.append((m.start(), "mul", 1 + x if m.group(1) == "up" else 1 - x))
            f.take(m)
    for m in _RATE_SIGNED.finditer(t):
        if not f.is_used(m.start(2)):
            f.rate_ops.append((m.start(), "add", (-1 if m.group(1) == "minus" else 1) * _to_mbps(float(m.group(2)), m.group(3))))
            f.take(m)
    for m in _SUBJECT_SHARE.finditer(t):
        if f.is_used(m.start()):
            continue
        up = bool(rxc.match(r"grow|grew|increas|rise|rose|goes\s+up|went\s+up|(?:being\s+)?(?:raised|increased|boosted|bumped|upped)", m.group(2)))
        x = _frac(m.group(3)) if m.group(3) else float(m.group(4)) / 100
        (f.rate_ops if rxc.match(RATEW, m.group(1)) else f.robots_ops).append((m.start(), "mul", 1 + x if up else 1 - x))
        f.take(m)
    for m in _PCT_OF_TODAY.finditer(t):
        if f.is_used(m.start(1)):
            continue
        clause = rxc.split(r"[.;!?]|\band\b", t[max(0, m.start() - 40):m.start()])[-1]
        # the field: the noun after "today's", else the field noun nearest before the percent (seventh
        # stop, set Z27: "what rate could we hold if the fleet were 150% of today's" is the fleet)
        nouns = [(x.start(), "rate" if x.group(1) else "robots")
                 for x in rxc.finditer(r"\b(?:(" + RATEW + r")|fleet|robots?|bots?|amrs?|robot\s+count|headcount)\b", clause)]
        field = "rate" if m.group(2) else "robots" if m.group(3) else (max(nouns)[1] if nouns else None)
        if field is not None:
            (f.rate_ops if field == "rate" else f.robots_ops).append((m.start(), "mul", float(m.group(1)) / 100))
            f.take(m)
    for m in _GIVE_UP.finditer(t):
        if not f.is_used(m.start()):
            f.rate_ops.append((m.start(), "mul", 1 - _frac(m.group(1))))
            f.take(m)


# set K (development): an amount followed by its direction ("go 3 robots up and 2 Mbps down", "4
# robots up, rate 1 Mbps down"). "8 Mbps up" alone is an uplink rate (unit_spacing folds it to
# "uplink"), so a rate amount counts as a step only beside a robot step or right after the rate word.
_END = r"(?=(?:\s+from\s+(?:now|today|here|where\s+we\s+are(?:\s+now)?|the\s+current\s+(?:count|fleet)))?\s*(?:$|[,.;!?]|\band\b|\bthen\b|\bbut\b))"  # set Q: "go 4 robots up from now and ..."
_ROBOTS_UPDOWN = re.compile(r"(?<![\w.])" + NUM + r"\s+(?:" + ROBOT + r")\s+(up|down)\b" + _END)
_RATE_UPDOWN = re.compile(r"(?<![\w.])(?P<w>(?:" + RATEW + r")\s+)?" + NUM + r"\s*(" + UNIT + r")\s+(up|down|uplink)\b" + _END)


def extract_updown(t: str, f: _Found) -> None:
    """Adds the amount-then-direction steps above to ``f.robots_ops`` / ``f.rate_ops``."""
    robot_steps = [m for m in _ROBOTS_UPDOWN.finditer(t) if not f.is_used(m.start(1))]
    for m in robot_steps:
        f.robots_ops.append((m.start(), "add", (1 if m.group(2) == "up" else -1) * float(m.group(1))))
        f.take(m)
    for m in _RATE_UPDOWN.finditer(t):
        if f.is_used(m.start(2)) or not (robot_steps or m.group("w")):
            continue
        sign = -1 if m.group(4) == "down" else 1
        f.rate_ops.append((m.start(), "add", sign * _to_mbps(float(m.group(2)), m.group(3))))
        f.take(m)


# Step rules added from set N on, one table (the extension point: a new wording class is one row).
# Each row is (pattern, the group whose start must still be unread, ``rule(m, t)`` -> (field
# "robots" | "rate", "add" | "mul", value) or None to leave the match for the other rules); the rows
# run in order and each match read is marked used.
def _fraction_share(up_word: str):
    return lambda m, t: ("robots", "mul", 1 + _frac(m.group(2)) if m.group(1) == up_word else 1 - _frac(m.group(2)))


def _bare_fleet_step(m: re.Match, t: str):
    sentence = rxc.split(r"[.;!?]", t[:m.start()])[-1]
    if not rxc.search(r"\b(?:fleet|" + ROBOT + r"|robot\s+count)\b", sentence):
        return None  # "to 3 fewer" counts robots only in a sentence about the fleet
    return "robots", "add", (-1 if m.group(2) in ("fewer", "less") else 1) * float(m.group(1))


def _go_by_on(m: re.Match, t: str):
    x = _frac(m.group(2)) if m.group(2) else float(m.group(3)) / 100
    return ("rate" if rxc.match(RATEW, m.group(4)) else "robots"), "mul", 1 + x if m.group(1) == "up" else 1 - x


def _times_word(w: str) -> float:
    w = rxc.sub(r"\s+", " ", w)
    return {"twice": 2.0, "double": 2.0, "triple": 3.0, "half": 0.5}.get(w) or float(rxc.match(r"\d+(?:\.\d+)?", w).group(0))


STEP_RULES = [
    # seventh stop (set Z30): "lose 10% of the rate", "cut 20 percent of the bandwidth": a cut of the rate
    # by that share (a share kept is "run at 90 % of the rate"; "take 25 % off the rate" is set M's rule)
    (re.compile(r"\b(?:lose|losing|cut|cutting|drop|dropping|shave|shaving|trim|trimming|take|taking|knock|knocking|slash|slashing|give\s+up|sacrifice)\s+"
                + NUM + r"\s*(?:%|percent|per\s+cent)\s+of\s+(?:the\s+|their\s+|our\s+|its\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"), 1,
     lambda m, t: ("rate", "mul", 1 - float(m.group(1)) / 100)),
    # (set Z30) "we got 4 new robots delivered", "3 new AMRs arrived": the fleet grows by them
    (re.compile(r"\b(?:got|received|have|took\s+delivery\s+of)\s+" + NUM + r"\s+new\s+(?:" + ROBOT + r")\b(?:\s+(?:delivered|in))?"
                r"|(?<![\w.])" + NUM + r"\s+new\s+(?:" + ROBOT + r")\s+(?:were\s+|got\s+|have\s+been\s+|just\s+|have\s+)?(?:delivered|arrived|came\s+in|joined|added)\b"), 1,
     lambda m, t: ("robots", "add", float(m.group(1) or m.group(2)))),
    # (set Z31) "go 2.5x on the rate", "go 1.5x on robots": a factor of that field
    (re.compile(r"\bgo\s+(\d+(?:\.\d+)?)\s*[x×]\s+on\s+(?:the\s+)?(?:per[- ]robot\s+)?(" + RATEW + r"|fleet|robot\s+count|count|robots?|bots?|amrs?)\b"), 1,
     lambda m, t: (("rate" if rxc.match(r"(?:" + RATEW + r")\b", m.group(2)) else "robots"), "mul", float(m.group(1)))),
    # (R40) "run at 90% of the rate": the share of today's rate
    (re.compile(r"\bat\s+" + NUM + r"\s*(?:%|percent|per\s+cent)\s+of\s+(?:the\s+|their\s+|our\s+|its\s+)(?:per[- ]robot\s+)?(?:" + RATEW + r")\b(?!\s+(?:of|for)\b)"), 1,
     lambda m, t: ("rate", "mul", float(m.group(1)) / 100)),
    # set N: "bring it down by a third of the fleet" (x2/3, not a third kept)
    (re.compile(r"\b(down|up)\s+by\s+" + _FR + r"\s+of\s+(?:the\s+|our\s+)?(?:fleet|" + ROBOT + r")\b"), 2, _fraction_share("up")),
    # set N: "let each robot go 1.5 Mbit/s faster" (a step of the rate)
    (re.compile(r"(?<![\w.])" + NUM + r"\s*(" + UNIT + r")\s+(faster|slower|quicker)\b"), 1,
     lambda m, t: ("rate", "add", (-1 if m.group(3) == "slower" else 1) * _to_mbps(float(m.group(1)), m.group(2)))),
    # set O: "go from the current fleet to 3 fewer" (a bare count step in a sentence about the fleet)
    (re.compile(r"\bto\s+" + NUM + r"\s+(fewer|more|less)\b(?!\s+(?:than|" + UNIT + r"|" + ROBOT + r")\b)"), 1, _bare_fleet_step),
    # set O: "take a third off the rate" (x2/3)
    (re.compile(r"\b(?:trim|take|cut|knock|shave|chop)\s+" + _FR + r"\s+off\s+(?:of\s+)?(?:the\s+|our\s+|their\s+|(?:each|every)\s+(?:robot|bot|amr)'?s\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"), 0,
     lambda m, t: ("rate", "mul", 1 - _frac(m.group(1)))),
    # set P: "go down by a third on robots", "go up by 20 % on the rate"
    (re.compile(r"\bgo\s+(up|down)\s+by\s+(?:" + _FR + r"|" + NUM + r"\s*(?:%|percent))\s+on\s+(?:the\s+)?(?:per[- ]robot\s+)?(" + RATEW + r"|fleet|robot\s+count|count|" + ROBOT + r")\b"), 0, _go_by_on),
    # set R: "take out a third of the robots", "pull out a fifth of the fleet" (x2/3, x4/5)
    (re.compile(r"\b(?:take|taking|pull|pulling|bring|bringing|send|sending)\s+out\s+" + _FR + r"\s+of\s+(?:the\s+|our\s+)?(?:fleet|" + ROBOT + r"|them)\b"), 0,
     lambda m, t: ("robots", "mul", 1 - _frac(m.group(1)))),
    # set S: "scale the fleet to 1.5x", "take the fleet to 0.5x"
    (re.compile(r"\b(?:scale|take|bring|set|grow|shrink|move|go)\s+(?:the\s+)?(?:fleet|robot\s+count|robots|count|" + RATEW + r")\s+(?:up\s+|down\s+)?to\s+(\d+(?:\.\d+)?)\s*[x×](?!\w)(?!\.\d)"), 1,
     lambda m, t: (("rate" if rxc.search(r"\b(?:" + RATEW + r")\b", m.group(0)) else "robots"), "mul", float(m.group(1)))),
    # set S: "see how many robots we can get, at most twice what we run now": the bound as a multiple
    # of the fleet (the search's upper bound is the count field)
    (re.compile(r"\b(?:at\s+most|up\s+to|no\s+more\s+than|max(?:imum)?\s+of|capped\s+at)\s+(twice|double|triple|half|\d+(?:\.\d+)?\s*(?:times|x))\s+"
                r"(?:what\s+we\s+(?:run|have|'ve\s+got)(?:\s+now|\s+today)?|the\s+current\s+(?:fleet|count|number)|(?:the\s+|our\s+)?(?:current\s+)?fleet|now|today)\b"), 1,
     lambda m, t: ("robots", "mul", _times_word(m.group(1)))),
    # set X: "let the rate go up 1.5 times"
    (re.compile(r"\b(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:go|goes|going|grow|grows|rise|rises)\s+up\s+(\d+(?:\.\d+)?)\s*(?:times|x|-?fold)\b"), 1,
     lambda m, t: ("rate", "mul", float(m.group(1)))),
    # set U: "go two robots below the current count"
    (re.compile(r"\b(?:go|be|run|sit)\s+" + NUM + r"\s+(?:" + ROBOT + r")\s+(below|under|above|over)\s+(?:the\s+)?(?:current|present|existing)\s+(?:count|fleet|number|level)\b"), 1,
     lambda m, t: ("robots", "add", (-1 if m.group(2) in ("below", "under") else 1) * float(m.group(1)))),
    # set U: "lose a quarter of the fleet"
    (re.compile(r"\b(?:lose|losing|shed|shedding|drop|dropping|retire|retiring)\s+" + _FR + r"\s+of\s+(?:the\s+|our\s+)?(?:fleet|" + ROBOT + r")\b"), 0,
     lambda m, t: ("robots", "mul", 1 - _frac(m.group(1)))),
    # round 29 (sets Z, Z3): "make it 60 % of the current fleet", "reduce to 75 % of the fleet" (a
    # share kept, x0.6), "drop the rate to 80 % of what it is" (the rate's share); "drop 25 % of the
    # robots" (no "to") is a cut by that share, the older rules' (set M)
    (re.compile(r"\b(?:make\s+it|(?:cut|reduce|drop|shrink|trim|bring|scale|take|go|set|run)\s+(?:it\s+|(?:the\s+)?(?:fleet|robots|robot\s+count|count)\s+|(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+)?(?:down\s+|back\s+)?to)\s+"
                + NUM + r"\s*(?:%|percent|per\s+cent)\s+of\s+(?:the\s+|our\s+|its\s+|their\s+)?(?:current\s+|present\s+|existing\s+|today'?s\s+)?(fleet|robots|robot\s+count|count|headcount|" + RATEW + r"|what\s+(?:it\s+is|we\s+have))\b"), 1,
     lambda m, t: (("rate" if rxc.match(r"(?:" + RATEW + r")\b", m.group(2)) or (m.group(2).startswith("what") and rxc.search(r"\b(?:" + RATEW + r")\b", m.group(0))) else "robots"),
                   "mul", float(m.group(1)) / 100)),
    # round 29 (sets Z2, Z3): "scale the rate by 0.75" (a factor), "... and the rate to 0.8x" (a factor
    # named after "and the <field>")
    (re.compile(r"\b(?:scale|multiply)\s+(?:the\s+)?(?:per[- ]robot\s+)?(fleet|robot\s+count|robots|count|" + RATEW + r")\s+by\s+(\d+(?:\.\d+)?)\s*[x×]?(?![\w%])(?!\.\d)(?!\s*(?:%|percent|" + UNIT + r"|" + ROBOT + r"))"), 2,
     lambda m, t: (("rate" if rxc.match(r"(?:" + RATEW + r")\b", m.group(1)) else "robots"), "mul", float(m.group(2)))),
    (re.compile(r"\band\s+(?:the\s+)?(?:per[- ]robot\s+)?(fleet|robot\s+count|robots|count|" + RATEW + r")\s+(?:to\s+)?(\d+(?:\.\d+)?)\s*[x×](?!\w)(?!\.\d)"), 2,
     lambda m, t: (("rate" if rxc.match(r"(?:" + RATEW + r")\b", m.group(1)) else "robots"), "mul", float(m.group(2)))),
    # round 30 (set Z4): "scale the fleet by 1.5x and the rate by 0.75" (the factor of a scaling verb
    # earlier in the sentence)
    (re.compile(r"\band\s+(?:the\s+)?(?:per[- ]robot\s+)?(fleet|robot\s+count|robots|count|" + RATEW + r")\s+by\s+(\d+(?:\.\d+)?)\s*[x×]?(?![\w%])(?!\.\d)(?!\s*(?:%|percent|" + UNIT + r"|" + ROBOT + r"))"), 2,
     lambda m, t: (("rate" if rxc.match(r"(?:" + RATEW + r")\b", m.group(1)) else "robots"), "mul", float(m.group(2)))
     if rxc.search(r"\b(?:scale|multiply)\w*\b(?:[^.;]|\.(?=\d))*$", t[:m.start()]) else None),
    # round 32 (set Z6): "rate times 2.5", "robots times 2" (a factor written as a product)
    (re.compile(r"\b(?:the\s+)?(?:per[- ]robot\s+)?(fleet|robot\s+count|robots|count|" + RATEW + r")\s+(?:times|multiplied\s+by)\s+(\d+(?:\.\d+)?)\b(?!\.\d)(?!\s*(?:%|" + UNIT + r"|" + ROBOT + r"))"), 2,
     lambda m, t: (("rate" if rxc.match(r"(?:" + RATEW + r")\b", m.group(1)) else "robots"), "mul", float(m.group(2)))),
    # round 34 (set Z8): "a quarter more rate", "20 % more bandwidth" (the share added)
    (re.compile(r"\b(?:" + _FR + r"|" + NUM + r"\s*(?:%|percent))\s+more\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"), 0,
     lambda m, t: ("rate", "mul", 1 + (_frac(m.group(1)) if m.group(1) else float(m.group(2)) / 100))),
    # round 31 (set Z5): "add 3 robots and 2 Mbps to each" (the rate step joined to a robot step)
    (re.compile(r"\band\s+" + NUM + r"\s*(" + UNIT + r")\s+(?:more\s+)?(?:to\s+each(?:\s+one|\s+robot)?|each|per\s+robot|to\s+every\s+robot|to\s+the\s+rate|on\s+the\s+rate)\b"), 1,
     lambda m, t: ("rate", "add", _to_mbps(float(m.group(1)), m.group(2)))
     if rxc.search(r"\b(?:add|adding)\s+\d+\s+(?:more\s+)?(?:" + ROBOT + r")\s*$", t[:m.start()]) else None),
]


def extract_steps(t: str, f: _Found) -> None:
    """Runs ``STEP_RULES`` on the normalised text ``t``: each match adds its step or factor to
    ``f.robots_ops`` / ``f.rate_ops`` (resolved against the operating state later)."""
    for rx, group, rule in STEP_RULES:
        for m in rx.finditer(t):
            if f.is_used(m.start(group)):
                continue
            step = rule(m, t)
            if step is None:
                continue
            field_, op, value = step
            (f.rate_ops if field_ == "rate" else f.robots_ops).append((m.start(), op, value))
            f.take(m)
