"""Corrections inside one request (issue 17, set C as a development set): "at 8 Mbps. Actually,
7 Mbps", "sorry, I meant 3 Mbps", "Correction: 14 robots", "scratch that, 11 Mbps", "Wait, make
that 10 robots", "5 Mbps - no, 5.5", "ignore what I said about 9 robots".

The labelling convention is "the last value wins", not a conflict. The rule rewrites the
normalised text before any value is read: the corrected value takes the place of the value it
replaces (so the context of the old one, "add", "at", "up to", still applies to it) and is removed
where the correction stated it. A unit-less correction ("make that 10") takes the field of the value
it corrects. Two values with no correction cue are untouched (and stay a conflict).
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import ROBOT, UNIT
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

# a cue that the value right after it replaces an earlier value of the same field
_CUE = re.compile(r"(?:\bactually\b|\boverride\s+that\b|\boverride\s*:|,\s*correction\s*,|\bsorry\s*,?\s*i\s+meant\b|\bi\s+meant\b|(?:,|\.{2,}|\u2026|\s-)\s*i\s+mean\b|\bcorrection\s*:|\bscratch\s+that\b|\bstrike\s+that\b"
                  r"|\b(?:wait\s*,?\s*)?make\s+that\b|\bor\s+rather\b|(?:^|[-,.;(]\s*)no\s*(?:wait\s*)?[,.;!-]|\bno\s+wait\b"
                  # issue 17, set D: "on second thought(s)", "on reflection", "change of plan:", "thinking about it"
                  r"|\bon\s+(?:second\s+thoughts?|reflection|further\s+thought)\b|\bchange\s+of\s+plans?\b|\bthinking\s+about\s+it(?:\s+more)?\b|\bcome\s+to\s+think\s+of\s+it\b"
                  # issue 17, set E: a bare "wait," before a restated value ("Rate: 8. Wait, rate 8.5 Mbps")
                  r"|(?:^|[-,.;!(]\s*)wait\s*[,:!-]"
                  # issue 17, set F: spoken slips ("sorry, 7", "oh wait, 13 robots", "oops,", "er,", "my bad,", "typo:")
                  r"|\boh\s+wait\s*[,:!-]|\bsorry\s*[,:-]|\boops\s*[,:!-]|(?:^|[,.;]\s*)(?:er+|erm|uh+|um+)\s*,|\bmy\s+bad\s*[,:!-]|\btypo\s*[:,-]"
                  # issue 17, set I: "hmm, make the rate 6.5 instead"
                  r"|(?:^|[,.;\u2014\u2013]\s*|\s-\s*)hm+\s*[,.!-]|(?:^|[,.;\u2014\u2013]\s*|\s-\s*)hm+\s+no\b\s*[,.;:!-]?|\bwait\s+no\b\s*[,.;:!-]?"
                  # seventh stop (set Z29): "Hmm, too much, make it 3 megabytes per second"
                  r"|\btoo\s+(?:much|many|high|low|few|little)\s*[,;:-]\s*(?=make\s+it\b|go\s+with\b|use\b|try\b)"
                  # set Q: "First I thought 5 Mbps but go with 6"
                  r"|[,;-]\s*sorry\b(?=\s*\d)|\bthen\s+again\s*[,:-]"  # round 29 (sets Z, Z2): "9 Mbps, sorry 10", "Then again, make it 17"
                  r"|\bbut\s+(?=(?:go\s+with|let'?s\s+go\s+with|make\s+it)\s+\d))\s*[,:]?\s*"
                  # set L: fillers chained after the cue ("Hmm, wait, go with 14", "Hm, no - 16 robots",
                  # "- wait, no, 14 robots")
                  r"(?:(?:wait|no|nope|actually|sorry|hm+|um|er|oh)\s*[,:!.-]+\s*)*"
                  r"(?:(?:go\s+with|use|try|it'?s|make\s+it|make(?=\s+the\s+(?:rate|robots?|fleet|count)\b)|let'?s\s+(?:do|say|go\s+with)|do|say|at|add|remove)\s+)?"
                  r"(?:(?:the\s+)?(?:rate|robots?|fleet|count)\s+(?:is\s+|of\s+|to\s+|at\s+)?)?")
_VALUE = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?)(?:\s*(" + UNIT + r")|\s+(" + ROBOT + r")\b)?(?!\w|\.\d|\s*%)")
# "ignore what I said about 9 robots": the named value is withdrawn
_WITHDRAWN = re.compile(r"\b(?:ignore|forget|disregard|scrap)\s+what\s+i\s+(?:said|wrote|asked\s+for|typed)(?:\s+(?:earlier|before|previously|above|first))?\s+(?:about|regarding|re)\s+(?:the\s+)?"
                        r"(\d+(?:\.\d+)?\s*(?:" + UNIT + r"|" + ROBOT + r"\b))")
# issue 17, set G: "Scratch what I said earlier about 6 Mbps, use 8": the withdrawn value's
# replacement named right after it, bare, takes the withdrawn value's unit
_WITHDRAWN_REPLACED = re.compile(
    r"\b(?:ignore|forget|disregard|scrap|scratch|strike)\s+what\s+i\s+(?:said|wrote|asked\s+for|typed)"
    r"(?:\s+(?:earlier|before|previously|above|first))?\s+(?:about|regarding|re|on)\s+(?:the\s+)?"
    r"\d+(?:\.\d+)?\s*(" + UNIT + r"|" + ROBOT + r"\b)\s*[,;:.-]?\s*(?:and\s+|but\s+|instead\s*,?\s*)?"
    r"(?:use|go\s+with|make\s+it|try|take|do|it'?s|say)\s+(\d+(?:\.\d+)?)\b(?!\.\d|\s*(?:" + UNIT + r"|" + ROBOT + r"\b|%))")
# issue 17, set G: "Cap at 15 - no, cap at 17", "at most 15, no, at most 17": a bound restated
# with its own label after a correction cue; the restated value replaces the first
_BOUND_RESTATED = re.compile(
    r"\b((?:cap(?:ped)?|limit(?:ed)?|max(?:imum)?|at\s+most|up\s+to|no\s+more\s+than|min(?:imum)?|at\s+least|bound|ceiling)(?:\s+it)?(?:\s+(?:at|of|to))?)"
    r"\s+(\d+(?:\.\d+)?(?:\s+robots)?)\s*[-,;.]*\s*(?:(?:no|sorry|actually|i\s+mean|wait|make\s+that|oops|er|hm+|um|well|let'?s\s+say|scratch\s+that|strike\s+that|correction)\b[\s,.;!:-]*)+"
    # set O: the bound restated with its own label ("capped at 15 - hmm, cap at 17 instead")
    r"(?:\1\s+|(?:cap(?:ped)?|limit(?:ed)?|max(?:imum)?|at\s+most|up\s+to|upper\s+bound|bound|ceiling)(?:\s+(?:at|of|to|is))?\s+)?(\d+(?:\.\d+)?)\b")
# "forget 8 Mbps, use 6 Mbps": a value dropped and its replacement named right after
_REPLACED = re.compile(r"\b(?:ignore|forget|scrap|disregard|drop|not)\s+(?:the\s+)?(\d+(?:\.\d+)?\s*(?:" + UNIT + r"))\s*[,;:-]\s*(?:but\s+)?"
                       r"(?=(?:use|go\s+with|make\s+it|try|take|do)\s+\d+(?:\.\d+)?\s*(?:" + UNIT + r"))")


# issue 17, set F: "Check 10 robots at 9 Mbps... scratch that, check 10 robots at 11 Mbps": a
# withdrawal followed by a whole new request (a verb) withdraws everything said before it
_RESTART = re.compile(r"^.*\b(?:scratch|strike)\s+that\b|^.*\b(?:forget|ignore)\s+(?:it|that|all\s+that|everything)\b"
                      # set H: "Run 20 robots at 6 Mbps. Actually no - cap it at 20 and just find how many ..."
                      r"|^.*\bactually\s*,?\s*no\b|^.*\bno\s*,?\s*actually\b", re.S)
_NEW_CLAUSE = re.compile(r"[\s,.:;!-]*(?:skip\s+(?:the\s+|that\s+)?(?:check|point|test)\s*[,;-]?\s*)?(?:(?:just|instead|rather|let'?s)\s+)?(?:check|run|test|find|max\w*|how|what|give|try|evaluate|assess|cap|limit|fix|set|hold|use)\b"
                         r"|[\s,.:;!-]*(?=\d+\s+(?:" + ROBOT + r")\s+at\s+\d)")  # set U: "Scratch that - 11 robots at 6.5 Mbps"
# set J: "Wait, 8 Mbps, not 9": the value and the one it replaces, named after it; "override our usual
# 9 Mbps and see whether ... manage 11 Mbps": the usual value is no value of the request
# (sixth stop, set Z21: "and at 6 Mbps instead of 7")
_NOT_OLD = re.compile(r"(\d+(?:\.\d+)?)\s*(" + UNIT + r")\s*,?\s+(?:not|instead\s+of)\s+(\d+(?:\.\d+)?)(?:\s*(?:" + UNIT + r"))?\b(?!\s*(?:%|" + ROBOT + r"))")
_USUAL_DROPPED = re.compile(r"\b(?:override|forget|ignore|drop|scrap|skip|ditch|leave\s+aside)\s+(?:our|the|your)\s+(?:usual|normal|standard|default|regular|typical)\s+(\d+(?:\.\d+)?\s*(?:" + UNIT + r"))")


# set H: "Override the rate target (11 Mbps), we want the maximum instead", "forget the 8 Mbps
# target and find the best rate": the target is withdrawn (its number is no value), and a bare
# "the maximum instead" after it is the rate's maximum
_TARGET_DROPPED = re.compile(r"\b(?:override|drop|forget|scrap|ignore|discard|abandon|ditch|lose|skip)\s+the\s+(?:\d+(?:\.\d+)?\s*(?:" + UNIT + r")\s+)?"
                             r"(?:per[- ]robot\s+)?(?:rate|bandwidth|throughput|uplink)?\s*target\b(?:\s*\(\s*\d+(?:\.\d+)?\s*(?:" + UNIT + r")\s*\))?")
_BARE_MAX_INSTEAD = re.compile(r"\bthe\s+(max(?:imum)?|highest|best|top)\s+(instead|then)\b")


def _closest(new: re.Match, olds: list) -> str | None:
    """The field a bare corrected value belongs to when both were stated ("16 robots at 5 Mbps...
    actually 15"): the one whose last value is nearest in ratio."""
    import math
    v = float(new.group(1))
    last = {}
    for o in olds:
        if _field(o):
            last[_field(o)] = float(o.group(1))
    if len(last) < 2 or v <= 0 or min(last.values()) <= 0:
        return None
    return min(last, key=lambda k: abs(math.log(v / last[k])))


def _field(m: re.Match) -> str | None:
    """"rate", "robots" or None (a bare number) for a ``_VALUE`` match; a bare number after its
    field as a label ("robots at 12", "rate: 5") has that field."""
    if m.group(2):
        return "rate"
    if m.group(3):
        return "robots"
    before = m.string[max(0, m.start() - 20):m.start()]
    if rxc.search(r"(?:^|[,;:.(]\s*|\band\s+|\b(?:cut|bring|set|take|drop|reduce|grow|raise|increase|shrink|scale|trim)\s+)(?:the\s+)?(?:robots?|fleet|robot\s+count|amrs?)\s*(?:(?:down\s+|up\s+|back\s+)?to|at|:|=|of)\s*$", before):  # round 34 (set Z8): "cut the fleet to 12, no wait, 13"  # round 32 (set Z6): "robots to 10"
        return "robots"
    # sixth stop (set Z17): "fleet stays at 7 ... no, actually make the fleet 9": a bare value after a
    # held or set fleet
    if rxc.search(r"\b(?:fleet|robot\s+count|count|headcount)\s+(?:stays|remains|is|holds|held)\s+(?:at\s+)?$|\bmake\s+(?:the\s+)?(?:fleet|robot\s+count|headcount|count)\s+$", before):
        return "robots"
    # set J: "Set the rate to 9, sorry, 8.5 Mbps", "Rate 7, no, 7.5 Mbps": a bare value after the rate
    if rxc.search(r"(?:^|[,;:.(]\s*|\band\s+|\b(?:set|make|change|put|push|bring)\s+)(?:the\s+)?(?:rate|bandwidth|uplink|throughput)\s*(?:to|at|of|:|=)?\s*$", before):
        return "rate"
    return None


# set M: "Keep 14 robots. ... Actually, ignore the 14, keep 12 robots": the bare number withdrawn is the
# earlier value with that number (its noun or unit after it); both go
_IGNORE_BARE = re.compile(r"\b(?:ignore|forget|scrap|scratch|disregard|drop|never\s+mind)\s+(?:the|that)\s+(\d+(?:\.\d+)?)\b(?!\.\d|\s*(?:%|" + UNIT + r"|" + ROBOT + r"))\s*,?")


# set O: "Instead of checking a fixed count, search for the biggest fleet": the fixed count named is
# the one NOT asked for
_INSTEAD_OF_FIXED = re.compile(r"\binstead\s+of\s+(?:checking|testing|using|running|holding|keeping|a)\s+(?:a\s+|the\s+)?(?:fixed|set|given|single)\s+(?:count|number(?:\s+of\s+robots)?|fleet(?:\s+size)?|rate|point)\s*,?")


# set O: "We'll have 6 robots, then 7 - go with 7 - at 3 Mbit/s": two counts in sequence and the one
# chosen; the chosen one stands (with the noun of the first)
_THEN_GO_WITH = re.compile(r"(?<![\w.])(\d+)\s+(" + ROBOT + r")\s*,?\s*(?:and\s+)?then\s+(\d+)\b(?!\s*(?:%|" + UNIT + r"|" + ROBOT + r"))"
                           r"\s*[-,;:]*\s*(?:let'?s\s+)?(?:go\s+with|use|pick|take|make\s+it)\s+(\d+)\b(?!\s*(?:%|" + UNIT + r"))\s*[-,;:]*")


# set Q: "I don't want more than 18. Actually make the cap 16": the cap restated later, in its own
# sentence, replaces the last bound stated before it
_CAP_RESTATED = re.compile(r"\b(?:actually|no|sorry|wait|hm+|well|on\s+second\s+thoughts?|then\s+again)\s*[,:-]?\s*(?:(?:please\s+)?(?:make|set|put|change|lower|raise|move)\s+)?(?:the\s+)?"
                           r"(?:cap|limit|ceiling|upper\s+bound|bound|max(?:imum)?|at\s+most)\s+(?:at\s+|to\s+|is\s+)?(\d+)\b(?!\.\d|\s*(?:%|" + UNIT + r"))(?:\s+robots)?(?:\s+instead)?")
_BOUND_BEFORE = re.compile(r"\b(?:more\s+than|at\s+most|up\s+to|cap(?:ped)?(?:\s+at)?|limit(?:ed)?(?:\s+(?:at|to))?|no\s+more\s+than|max(?:imum)?(?:\s+of)?|ceiling(?:\s+of)?|upper\s+bound(?:\s+of)?|not\s+beyond|beyond)\s+(\d+)\b(?!\.\d|\s*(?:%|" + UNIT + r"))")


# set T: "Check 11 at 6 -- no, 11 robots at 7.5 Mbps": a bare pair restated in full after the cue
_BARE_PAIR_RESTATED = re.compile(r"(?<![\w.])\d+\s+at\s+\d+(?:\.\d+)?\s*(?:" + UNIT + r")?\s*[-,;]+\s*(?:no|sorry|actually|wait|i\s+mean|make\s+that)\b[\s,:-]*"  # round 33 (set Z7): "12 at 4 Mbps, sorry, 12 robots at 4.5 Mbps"
                                 r"(?=\d+\s+(?:" + ROBOT + r")\s+at\s+\d+(?:\.\d+)?\s*(?:" + UNIT + r"))")


# set V: "Set robots to 8, then to 10 (10 is final)": the value said to be final stands
_THEN_FINAL = re.compile(r"\bto\s+(\d+(?:\.\d+)?)\s*,?\s*then\s+to\s+(\d+(?:\.\d+)?)\s*(?:\(\s*\2\s+is\s+(?:final|it|the\s+one|what\s+i\s+want)\s*\))?")


# round 34 (set Z8): "First I said 6 robots but let's do 9": the value first said is replaced
_FIRST_SAID = re.compile(r"\b(?:first|earlier|before|initially|originally)\s*,?\s*i\s+(?:said|wrote|asked\s+for|typed)\s+\d+(?:\.\d+)?\s*(" + ROBOT + r"|" + UNIT + r")\b\s*,?\s*but\s+"
                         r"(?:let'?s\s+(?:do|go\s+with|make\s+it|use|try|say)|make\s+it|go\s+with|use|try|now)\s+(\d+(?:\.\d+)?)\b(?!\.\d|\s*(?:%|" + UNIT + r"|" + ROBOT + r"))")


# fifth stop (sets Y, Z12): the cue after the value, "make it 17 actually" = "actually, make it 17"
_CUE_AFTER = re.compile(r"\b(make\s+(?:it|that)|go\s+with|let'?s\s+say)\s+(\d+(?:\.\d+)?)\s+actually\b")


# "Not 12, 14.": an earlier value denied and its replacement right after (seventh stop)
_NOT_BARE_THEN = re.compile(r"(?:^|(?<=[.;!?]))\s*not\s+(\d+(?:\.\d+)?)\s*[,;-]+\s*(?:but\s+)?(?=\d)")
# the word after a number that makes it a step ("2 more", "3 fewer")
_STEP_AFTER = r"\s+(?:more|fewer|extra|less)\b"
# "and use 10 Mbps instead": a value with its unit or noun that replaces the earlier one of its field
_USE_INSTEAD = re.compile(r"(?:[,.;]\s*|\s)(?:and\s+)?(?:use|go\s+with|make\s+it|try|take|do)\s+(\d+(?:\.\d+)?\s*(?:" + UNIT + r"|" + ROBOT + r"\b))\s+instead\b(?!\s+of\b)")


def apply_corrections(t: str) -> str:
    """``t`` with each corrected value put in the place of the one it corrects (see the module)."""
    t = _CUE_AFTER.sub(lambda m: f"actually, {m.group(1)} {m.group(2)}", t)
    # seventh stop (set Z36): "... And use 10 Mbps instead.": a value with its unit and "instead" corrects
    # the earlier value of its field
    t = _USE_INSTEAD.sub(lambda m: f" actually, {m.group(1)}", t)
    t = _FIRST_SAID.sub(lambda m: f"{m.group(2)} {m.group(1)}", t)
    t = _THEN_FINAL.sub(lambda m: f"to {m.group(2)}", t)
    t = _BARE_PAIR_RESTATED.sub(" ", t)
    t = _INSTEAD_OF_FIXED.sub(" ", t)
    m = _CAP_RESTATED.search(t)
    if m:
        prev = [b for b in _BOUND_BEFORE.finditer(t, 0, m.start())]
        if prev:
            b = prev[-1]
            t = t[:b.start(1)] + m.group(1) + t[b.end(1):m.start()] + " " + t[m.end():]
    t = _THEN_GO_WITH.sub(lambda m: f"{m.group(4)} {m.group(2)} " if m.group(4) in (m.group(1), m.group(3)) else m.group(0), t)
    for m in reversed(list(_IGNORE_BARE.finditer(t))):
        earlier = list(rxc.finditer(r"(?<![\w.])" + re.escape(m.group(1)) + r"\s*(?:" + UNIT + r"|" + ROBOT + r")\b", t[:m.start()]))
        if earlier:
            e = earlier[-1]
            t = t[:e.start()] + " " + t[e.end():m.start()] + " " + t[m.end():]
    m = _RESTART.match(t)
    if m and _NEW_CLAUSE.match(t, m.end()):
        t = t[m.end():]
    t = _USUAL_DROPPED.sub(lambda m: m.group(0)[: m.start(1) - m.start()] + "value", t)
    for m in reversed(list(_NOT_OLD.finditer(t))):
        # the withdrawn value, stated earlier with a unit, takes the new one; the "X, not Y" is dropped
        old = [o for o in rxc.finditer(r"(?<![\w.])" + re.escape(m.group(3)) + r"\s*(?:" + UNIT + r")(?!\w)", t[:m.start()])]
        if old:
            o = old[-1]
            t = t[:o.start()] + f"{m.group(1)} {m.group(2)}" + t[o.end():m.start()] + t[m.end():]
        else:
            t = t[:m.start()] + f"{m.group(1)} {m.group(2)}" + t[m.end():]
    m = _TARGET_DROPPED.search(t)
    if m:
        t = t[:m.start()] + "withdrawn rate target" + t[m.end():]
        t = _BARE_MAX_INSTEAD.sub(r"the \1 rate \2", t)
    t = _WITHDRAWN_REPLACED.sub(lambda m: f" {m.group(2)} {m.group(1)}", t)
    t = _BOUND_RESTATED.sub(r"\1 \3", t)
    t = _WITHDRAWN.sub(lambda m: m.group(0)[: m.start(1) - m.start()], t)
    t = _REPLACED.sub(" ", t)
    # seventh stop: "Run 12 robots at 7 Mbps. Not 12, 14.": a value stated earlier, denied, and its
    # replacement right after; read as "actually, 14"
    for m in reversed(list(_NOT_BARE_THEN.finditer(t))):
        if rxc.search(r"(?<![\w.])" + re.escape(m.group(1)) + r"(?![\w.]*\d)", t[:m.start()]):
            t = t[:m.start()] + " actually, " + t[m.end():]
    for _ in range(4):  # a request corrects itself a few times at most
        for cue in _CUE.finditer(t):
            new = _VALUE.match(t, cue.end())
            if not new:
                continue
            olds = list(_VALUE.finditer(t, 0, cue.start()))
            fld = _field(new) or _closest(new, olds) or next((_field(o) for o in reversed(olds) if _field(o)), None)
            if fld == "robots" and not new.group(3) and "." in new.group(1) and any(_field(o) == "rate" for o in olds):
                fld = "rate"  # round 32 (set Z6): "9 robots. Rate 8 Mbps. Oh wait, 8.5": a fraction is no count
            old = next((o for o in reversed(olds) if _field(o) == fld), None)
            if old is None and fld == "robots":
                # seventh stop (set Z37): "fix the fleet at 10 ... - actually make that 11 robots": a bare
                # value in a count's place ("fleet at 10") is the count corrected
                old = next((o for o in reversed(olds) if not _field(o) and rxc.search(
                    r"\b(?:fleet(?:\s+size)?|count|headcount|robot\s+count)\s+(?:at|to|of|=|:|is)?\s*$", t[max(0, o.start() - 25):o.start()])), None)
            if fld is None and rxc.match(_STEP_AFTER, t[new.end():]):
                # seventh stop (set Z32): "put two more robots out, no wait, make that four more": a
                # step corrects the step before it, whatever noun follows the first
                old = next((o for o in reversed(olds) if rxc.match(_STEP_AFTER, t[o.end():])), None)
                fld = "step" if old is not None else None
            if old is None and olds and fld and not _field(olds[-1]) and rxc.fullmatch(r"[\s,;:-]*", t[olds[-1].end():cue.start()]):
                old = olds[-1]  # set M: "at 12, I mean at 10 Mbps": the bare value right before the cue
            if fld is None or old is None:
                continue
            # a bare new value takes the old one's unit or noun ("the rate 6.5" after "8 Mbps")
            repl = new.group(0) if (new.group(2) or new.group(3)) else new.group(1) + t[old.end(1):old.end()]
            # "Wait no, 19 robots, and 5.5 Mbps": a second value of the other field, listed right
            # after the corrected one, corrects that field too (set I); it gets a cue of its own
            nxt = rxc.match(r"\s*(?:[,.]\s*|\s)(?:and\s+|&\s*)?(?=\d)", t[new.end():])  # set L: "5 Mbps. And 13 robots"
            if nxt:
                other = _VALUE.match(t, new.end() + nxt.end())
                if other and _field(other) and _field(other) != fld:
                    t = t[:new.end() + nxt.end()] + "actually " + t[new.end() + nxt.end():]
            end = new.end() + (rxc.match(_STEP_AFTER, t[new.end():]).end() if fld == "step" else 0)  # the step's word goes with it
            t = t[:old.start()] + repl + t[old.end():new.start()] + t[end:]
            break
        else:
            break
    return t
