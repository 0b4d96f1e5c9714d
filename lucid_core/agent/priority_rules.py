"""Keep / no-detour wordings and stated orders of relaxation (issue 17, set C as a development set).

Regex sources over the normalised text, added to the embedded parser's cue lists: "keep every
robot", "don't take any robot offline", "stick to the shortest routes", "detours not allowed",
"routes must be shortest-path"; and ``order_cues``, which completes an order the operator states
with a second field ("lower the rate before dropping anyone", "cut the rate first and robots
second", "robots can go if needed, bandwidth too", "I'd rather they get less bandwidth than lose
any robot").
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import RATEW, ROBOT
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

_ONE = r"(?:robot|bot|amr|agv|unit|vehicle|one)"
KEEP_ROBOTS = [
    r"\bkeep\s+(?:every|each)\s+(?:single\s+)?" + _ONE + r"\b",
    r"\b(?:don'?t|do\s+not|never|no\s+need\s+to)\s+(?:take|put|send|knock|switch|turn)\s+(?:any|a\s+single|a|one)\s+" + _ONE + r"\s+(?:offline|off|out)\b",
    r"\bno\s+" + _ONE + r"\s+(?:goes|may\s+go|can\s+go|should\s+go|gets\s+taken)\s+(?:offline|off)\b",
    r"\bkeep\s+everyone\s+(?:running|on|going|active)\b",
    # issue 17, set D: "keep all of them moving", "losing robots is not ok", "the robots can't"
    r"\bkeep\s+all\s+(?:of\s+)?(?:them|the\s+robots|robots|bots|amrs|the\s+fleet)\b",
    r"\b(?:losing|dropping|removing|cutting|pulling|parking)\s+(?:any\s+)?(?:robots?|bots?|amrs?|units)\s+(?:is|isn'?t|would\s+be)\s+(?:not\b|n'?t\b|out\b|unacceptable|a\s+no)",
    r"\b(?:the\s+)?(?:robots|fleet|bots|amrs)\s+(?:can'?t|cannot|can\s+not|mustn'?t|must\s+not|won'?t)(?=\s*(?:[.;,!]|$|\s+(?:go|change|shrink|drop|be\s+(?:cut|reduced|dropped))\b))",
    r"\b(?:don'?t|do\s+not|never|can'?t|cannot|mustn'?t)\s+(?:lose|drop|cut|remove|park|pull)\s+(?:anyone|anybody|a\s+single\s+\w+|any\s+(?:of\s+them|robots?|bots?|amrs?))\b",
]
# "drop robots"/"cut robots" with no number: a may-relax cue (a number makes it an order, read elsewhere)
RELAX_ROBOTS = [
    r"\b(?:drop|dropping|remove|removing|lose|losing|park|parking)\s+(?:anyone|anybody|any\s+of\s+them)\b",
    r"\b(?:cut|reduce|trim|shed|lower)\s+(?:the\s+|some\s+)?(?:robots|bots|amrs)\b(?!\s+(?:by|to)\b)",
    r"\b(?:" + ROBOT + r")\s+(?:can|may|could)\s+go\b",
]
_LOWERV = r"(?:shave|trim|lower|reduce|cut|drop|sacrifice|give\s+up|lose|dial\s+down|bring\s+down|turn\s+down|nudge\s+down|knock\s+down|scale\s+back|throttle)"  # round 31 (set Z5): "throttle the rate"
RELAX_RATE = [
    r"\b(?:rather|better)\b[^.;]{0,25}?\b(?:" + RATEW + r")\s+(?:dropped|drops|drop|fell|falls|fall|went\s+down|go(?:es)?\s+down|come\s+down|comes\s+down|suffered|took\s+a\s+hit|dips?|dipped|sags?|slips?|slides?)\b",  # (sixth stop, set Z14: "dip")
    # issue 17, set D: the rate given up as a permission ("fine to shave the rate", "trimming the
    # rate is acceptable", "the rate can slide / give a little / come down")
    r"\b(?:fine|ok|okay|alright|all\s+right|acceptable|happy|allowed|free)\s+(?:to|if\s+(?:we|you))\s+" + _LOWERV + r"\s+(?:the\s+|some\s+|a\s+bit\s+of\s+(?:the\s+)?)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b",
    r"\b(?:shaving|trimming|lowering|reducing|cutting|dropping|sacrificing|throttling)\s+(?:the\s+|some\s+|their\s+|its\s+|our\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:is|would\s+be|'s)\s+(?:fine|ok|okay|acceptable|allowed|alright)\b",
    r"\b(?:" + RATEW + r")\s+(?:can|may|could|is\s+allowed\s+to|is\s+free\s+to)\s+(?:give|slide|slip|drop|dip|come\s+down|go\s+down|fall|suffer|take\s+a\s+hit|flex|bend|be\s+(?:lowered|reduced|cut|trimmed|shaved|sacrificed))\b",
]
# issue 17, set G: the wish to keep every robot worded as a reluctance ("rather not lose any of
# them", "keep everyone"), and the rate given up as what to do instead ("shave the bitrate if you
# must", "trim the rate instead", "let the rate drop")
KEEP_ROBOTS += [
    r"\b(?:(?:would|'d)\s+)?rather\s+not\s+(?:lose|drop|remove|park|cut)\s+(?:any|anyone|anybody|a\s+single)\b",
    r"\bkeep\s+(?:everyone|everybody)\b",
]
RELAX_RATE += [
    r"\b" + _LOWERV + r"\s+(?:the\s+|some\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:instead\b|if\s+(?:you\s+|we\s+)?(?:must|need|needed|have\s+to|has\s+to)\b"
    r"|if\s+(?:it|that)\s+(?:does\s+not|doesn'?t|won'?t|will\s+not)\s+(?:fit|work)\b)",
    r"\blet\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:drop|give|slide|slip|fall|dip|suffer|come\s+down|go\s+down|take\s+the\s+hit|flex)\b",
]
# issue 17, set I: "all six stay on the floor no matter what", "keep them all"
KEEP_ROBOTS += [
    r"\b(?:all|every\s+one)\s+(?:\d+\s+|of\s+them\s+|(?:of\s+)?the\s+(?:\d+\s+)?(?:" + ROBOT + r")\s+|(?:" + ROBOT + r")\s+)?(?:stay|stays|remain|remains|keep\s+running)\s+(?:on\s+(?:the\s+)?(?:floor|shift|line)|in\s+service|online|running|active|deployed|put)\b",
    r"\bkeep\s+them\s+all\b",
    # set J: "those 14 must all keep running", "those 12 must all stay on"
    r"\b(?:those|these|the|all)\s+(?:\d+\s+)?(?:(?:" + ROBOT + r")\s+)?(?:must|should|have\s+to|need\s+to|will)\s+all\s+(?:keep\s+(?:running|going|moving)|stay\s+(?:on|online|active|running)|remain)\b",
]
REROUTE_NO = [
    r"\bstick(?:ing|s)?\s+to\s+(?:the\s+)?shortest\s+(?:routes?|paths?)\b",
    # issue 17, set G: "Third: stay on shortest paths", "keep them on shortest paths"
    r"\b(?:stay(?:ing|s)?|keep\s+(?:them|the\s+robots|everyone|all\s+of\s+them)|remain)\s+on\s+(?:the\s+)?shortest\s+(?:routes?|paths?)\b",
    r"\bshortest\s+routes?\s+only\b|\bonly\s+(?:the\s+)?shortest\s+routes?\b",
    r"\b(?:detours?|rerouting|re-?routes?)\s+(?:are\s+|is\s+)?(?:not\s+(?:allowed|permitted|ok|okay)|forbidden|banned|prohibited|off\s+the\s+table)\b",
    r"\b(?:routes|paths)\s+(?:must|should|have\s+to|need\s+to)\s+(?:be|stay|remain)\s+(?:the\s+)?shortest(?:[- ]paths?|[- ]routes?)?\b",
    r"\b(?:must\s+not|mustn'?t|can'?t|cannot|shouldn'?t|should\s+not|may\s+not|won'?t|isn'?t\s+allowed\s+to|is\s+not\s+allowed\s+to)\s+(?:take|use|make|do|plan)\s+(?:any\s+)?(?:detours?|re-?routes?|longer\s+(?:routes?|paths?))\b",
]
# issue 17, set H: detours switched off as a state ("with detours disabled", "rerouting switched
# off", "we're not allowed detours", "not permitted any detours")
REROUTE_NO += [
    r"\b(?:detours?|rerouting|re-?routing|re-?routes?)\s+(?:are\s+|is\s+|were\s+|was\s+)?(?:switched\s+off|turned\s+off|disabled|deactivated|locked\s+out)\b",
    r"\bnot\s+(?:allowed|permitted)\s+(?:any\s+|to\s+(?:take|use|make)\s+(?:any\s+)?)?(?:detours?|rerouting|re-?routes?|re-?routing)\b",
]
# the rate given up as the robots going slower ("they may slow down", "they can go slower",
# "slow them down instead of removing anyone")
RELAX_RATE += [
    r"\b(?:they|them|robots|the\s+robots|bots|amrs|everyone|the\s+fleet)\s+(?:can|may|could|are\s+allowed\s+to|are\s+free\s+to)\s+(?:go\s+|run\s+|stream\s+|be\s+)?(?:slower|slow\s+down)\b",
    r"\bslow\s+(?:them|the\s+robots|everyone|the\s+fleet|it)\s+down\b",
]
# "..., bandwidth too", "and robots second": the field named joins the order after the cues before it
_NEXT_FIELD = re.compile(r"(?:[,;]|\band)\s*(?:the\s+)?(rate|bandwidth|throughput|robots|fleet|robot\s+count)\s+(?:too|as\s+well|second|next|last|after\s+that|afterwards)\b"
                         # set L: "first let robots go, then the rate."
                         r"|,?\s*\bthen\s+(?:the\s+)?(rate|bandwidth|throughput|robots|fleet|robot\s+count)(?=\s*(?:[.;!?]|$))"
                         # round 29 (set Z): "robots may go before rate."
                         r"|\bbefore\s+(?:the\s+)?(rate|bandwidth|throughput)(?=\s*(?:[.;!?]|$))"
                         # set M: "robots can be dropped before the rate is touched"
                         r"|\bbefore\s+(?:the\s+|any\s+)?(rate|bandwidth|throughput|robots|fleet|robot\s+count)\s+(?:is|are|gets?|get)\s+(?:touched|lowered|reduced|cut|dropped|changed)\b"
                         # set O: "reduce the rate before you cut any robots"
                         r"|\bbefore\s+(?:you\s+|we\s+|they\s+)?(?:cut|drop|remove|bench|lose|park|touch|lower|reduce)\w*\s+(?:any\s+|the\s+|some\s+|anyone'?s\s+|their\s+|each\s+robot'?s\s+)?(rate|bandwidth|throughput|robots|bots|fleet|anyone|anybody|any\s+of\s+them|them)\b"
                         # set P: "before you take anyone off the floor"
                         r"|\bbefore\s+(?:you\s+|we\s+|they\s+)?(?:take|pull|send|kick)\w*\s+(anyone|anybody|any\s+robots?|robots|them)\s+(?:off|out)\b")
_RATHER_THAN = re.compile(r"\b(?:rather|better|sooner)\s+(?!than\b)[^.;]{1,60}?\bthan\s+(\w+(?:\s+\w+){0,3})")
# set J: "than see robots dropped", "than robots got dropped": the robots named before their verb
_ROBOTS_DROPPED = re.compile(r"^(?:see\s+|have\s+|having\s+|get\s+)?(?:the\s+|any\s+|some\s+)?(?:" + ROBOT + r")\s+(?:get\s+|got\s+|be\s+|being\s+)?(?:dropped|removed|parked|lost|pulled|benched|cut)\b")


def order_cues(t: str, relax_q: list, relax_r: list, keep_r: list) -> None:
    """Adds, in place, the second field of a stated order to ``relax_q`` / ``relax_r``, and the
    field of "rather X than lose Y" to ``keep_r`` (removing its relax cue)."""
    for m in _NEXT_FIELD.finditer(t):
        if any(p < m.start() for p, _ in relax_q + relax_r):
            fld = next(g for g in m.groups() if g)
            (relax_q if fld in ("rate", "bandwidth", "throughput") else relax_r).append((m.start(), m.group(0)))
            if fld not in ("rate", "bandwidth", "throughput"):  # "before you cut any robots": an order, not a keep
                relax_r[-1] = (m.start(), m.group(0))
                keep_r[:] = [h for h in keep_r if not (m.start() <= h[0] < m.end())]
    for m in _RATHER_THAN.finditer(t):
        # set M: "I'd rather shed bandwidth than robots": the robots named bare after "than" go last
        if rxc.match(r"(?:the\s+|any\s+|a\s+|one\s+)?(?:" + ROBOT + r")\b(?!\s+(?:get|got|be|being|are|is|dropped|removed))", m.group(1)) and relax_q \
                and min(p for p, _ in relax_q) < m.start(1) and not any(m.start(1) <= h[0] < m.end(1) for h in relax_r):
            relax_r.append((m.start(1), m.group(1)))
            continue
        # "than lose any robot" keeps the count; "than drop robots" only orders it last (set A's label)
        if _ROBOTS_DROPPED.match(m.group(1)) and relax_q and min(p for p, _ in relax_q) < m.start(1):
            relax_r[:] = [h for h in relax_r if not (m.start(1) <= h[0] < m.end(1))]
            relax_r.append((m.start(1), m.group(1)))  # "rather the rate went down than robots got dropped": rate, then robots
            keep_r[:] = [h for h in keep_r if not (m.start(1) <= h[0] < m.end(1))]
            continue
        # round 29 (set Z3): "rather cut the rate than take robots off the floor": robots go last
        if rxc.match(r"(?:take|pull|send|bench|park)\w*\s+(?:the\s+|any\s+|some\s+)?(?:" + ROBOT + r")\b", m.group(1)) and relax_q and min(p for p, _ in relax_q) < m.start(1):
            relax_r[:] = [h for h in relax_r if not (m.start(1) <= h[0] < m.end(1))]
            relax_r.append((m.start(1), m.group(1)))
            keep_r[:] = [h for h in keep_r if not (m.start(1) <= h[0] < m.end(1))]
            continue
        if rxc.search(r"(?:drop|remov|park|los|cut)\w*\s+(?:any|a\s+single|a|one|anyone|anybody)\b", m.group(1)):
            a, b = m.start(1), m.end(1)
            relax_r[:] = [h for h in relax_r if not (a <= h[0] < b)]
            keep_r.append((a, m.group(1)))


# issue 17, set K as a development set: "every one of them has to stay on", "lower their
# bandwidth if needed", "don't send them on detours"
KEEP_ROBOTS += [
    r"\b(?:every|each)\s+one\s+of\s+(?:them|the\s+(?:\d+\s+)?(?:" + ROBOT + r"))\s+(?:must|should|has\s+to|have\s+to|needs\s+to|need\s+to|shall|will)\s+(?:keep\s+)?(?:run|stay|remain|keep|operate|work|be\s+(?:active|running|on))",
]
RELAX_RATE += [
    r"\b" + _LOWERV + r"\s+(?:their|its|our|each\s+robot'?s)\s+(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+(?:instead\b|if\s+(?:you\s+|we\s+)?(?:must|need|needed|have\s+to|has\s+to)\b"
    r"|if\s+(?:it|that)\s+(?:does\s+not|doesn'?t|won'?t|will\s+not)\s+(?:fit|work)\b)",
]
REROUTE_NO += [
    r"\b(?:don'?t|do\s+not|never|no\s+need\s+to)\s+send\s+(?:them|the\s+robots|anyone|any\s+(?:of\s+them|robots?))\s+on\s+(?:any\s+)?(?:detours?|longer\s+routes?)\b",
]
RELAX_ROBOTS += [  # set K: "than send robots back to the charger": robots taken off the floor
    r"\b(?:send|sending|sent)\s+(?:some\s+|a\s+few\s+|the\s+)?(?:" + ROBOT + r"|them)\s+(?:back\s+)?(?:to\s+(?:the\s+)?(?:charg\w*|dock)|home|off\s+the\s+floor)\b",
]
RELAX_RATE += [  # set K: "I'd sooner trim bandwidth than ...", "shaving the rate"
    r"\b(?:trim|trimming|shave|shaving|dial\s+down|dialing\s+down|dialling\s+down)\s+(?:the\s+|some\s+|a\s+bit\s+of\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b",
]
# set K: "Detours are OK, nothing else may give": every field other than the detours is held
_NOTHING_ELSE = r"\bnothing\s+else\s+(?:may|can|is\s+allowed\s+to|should|gets\s+to|will)\s+(?:give|change|move|budge|flex|go|be\s+(?:relaxed|touched|changed))\b"
KEEP_ROBOTS += [_NOTHING_ELSE]
KEEP_RATE = [
    _NOTHING_ELSE,
    # "the rate can't move no matter what", "the rate must not budge"
    r"\b(?:" + RATEW + r")\s+(?:can'?t|cannot|can\s+not|mustn'?t|must\s+not|may\s+not|shouldn'?t|should\s+not|won'?t|will\s+not|(?:must|can|should|will)\s+never)\s+(?:move|budge|shift|slip|give|flex|bend|change|drop|go\s+down)\b",
]


# issue 17, set L as a development set: "without taking any detours", "keep them on their shortest
# paths", "robots stay on their shortest paths"
REROUTE_NO += [
    r"\b(?:without|never|not|no\s+need\s+to|don'?t|do\s+not)\s+(?:taking|making|using|doing|planning|take|make|use|plan)\s+(?:any\s+)?(?:detours?|re-?routes?|longer\s+(?:routes?|paths?))\b",
    r"\b(?:stay(?:ing|s)?|keep\s+(?:them|the\s+robots|everyone|all\s+of\s+them|each\s+robot)|remain)\s+on\s+(?:their|its)\s+(?:own\s+)?shortest\s+(?:routes?|paths?)\b",
]
RELAX_ROBOTS += [  # set L: "first let robots go, then the rate"
    r"\blet\s+(?:some\s+|a\s+few\s+|the\s+)?(?:" + ROBOT + r"|them)\s+go\b(?!\s+slower)",  # (set Z27: "let the robots go slower" is the rate)
]

# issue 17, set M as a development set: "if they only take the direct paths", "don't let the planner
# take detours", "only the routes may change", "shed bandwidth"
REROUTE_NO += [
    r"\b(?:only|just)\s+(?:take|use|follow|drive|run\s+on)\s+(?:the\s+|their\s+)?(?:direct|shortest|straight)\s+(?:paths?|routes?|lines?)\b|\bdirect\s+(?:paths?|routes?)\s+only\b",
    r"\b(?:don'?t|do\s+not|never)\s+let\s+(?:the\s+planner|them|the\s+robots|it|anyone)\s+(?:take|use|make|plan)\s+(?:any\s+)?(?:detours?|re-?routes?|longer\s+routes?)\b",
]
_ONLY_ROUTES = r"\bonly\s+(?:the\s+)?(?:routes?|paths?|detours?|routing|trajectories)\s+(?:may|can|are\s+allowed\s+to|should|will)\s+(?:change|give|flex|move|vary|be\s+changed)\b"
KEEP_ROBOTS += [_ONLY_ROUTES]
KEEP_RATE += [_ONLY_ROUTES]
RELAX_RATE += [r"\b(?:shed|shedding)\s+(?:the\s+|some\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"]

# issue 17, set N as a development set: "staying strictly on shortest paths", "don't let the planner
# detour", "allow rerouting only", "every remaining robot must keep running"
REROUTE_NO += [
    r"\b(?:stay(?:ing|s)?|remain(?:ing|s)?|keep(?:ing)?\s+them)\s+(?:strictly|only|always|firmly)\s+on\s+(?:the\s+|their\s+)?shortest\s+(?:routes?|paths?)\b",
    r"\b(?:don'?t|do\s+not|never)\s+let\s+(?:the\s+planner|them|the\s+robots|it|anyone)\s+(?:detour|re-?route)\b",
]
_REROUTE_ONLY = r"\b(?:allow|permit)\w*\s+(?:re-?routing|detours?|rerouting)\s+only\b|\bonly\s+(?:re-?routing|detours?)\s+(?:is|are)\s+(?:allowed|permitted|ok|okay|fine)\b"
KEEP_ROBOTS += [
    _REROUTE_ONLY,
    r"\b(?:every|each|all(?:\s+the)?)\s+(?:remaining|other|last)\s+(?:one|" + ROBOT + r")\s+(?:must|should|has\s+to|have\s+to|needs?\s+to|will)\s+(?:keep\s+)?(?:run|stay|remain|keep|operate|work)",
]
KEEP_RATE += [_REROUTE_ONLY]

# issue 17, set O as a development set: "they can take a rate hit", "a thinner pipe", "don't kick
# any robot out", "everyone stays on", "ignore the detour option"
RELAX_RATE += [
    r"\b(?:take|takes|taking|accept|absorb|eat)\s+a\s+(?:rate|bandwidth|throughput|qos)\s+(?:hit|cut|drop|reduction)\b",
    r"\b(?:thinner|smaller|narrower|slimmer|lower)\s+(?:pipe|link|uplink|share|slice)\b",
]
KEEP_ROBOTS += [
    r"\b(?:don'?t|do\s+not|never)\s+(?:kick|throw|boot|push|bump)\s+(?:any|a\s+single|a|one)\s+" + _ONE + r"\s+(?:out|off|away)\b",
    r"\b(?:everyone|everybody)\s+(?:stays|remains|keeps\s+running)(?:\s+(?:on|online|active|running))?\b",
]
REROUTE_NO += [
    r"\b(?:ignore|forget|disregard|scrap|ditch)\s+(?:the\s+)?(?:detour|rerouting|reroute|re-routing)\s+(?:option|step|planner|fallback|stage|idea)s?\b",
]

# issue 17, set P as a development set: "with only shortest-path routing", "rate is the first thing to
# give, then robots"
REROUTE_NO += [
    r"\bonly\s+shortest[- ]path\s+(?:routing|routes?|planning|paths?)\b|\bshortest[- ]path\s+(?:routing|planning)\s+only\b",
]
RELAX_RATE += [
    r"\b(?:" + RATEW + r")\s+is\s+the\s+first\s+(?:thing\s+)?to\s+(?:give|go|drop|relax|bend|be\s+(?:lowered|cut|relaxed))\b",
]

# issue 17, set R as a development set: "shave off robots before you touch the rate", "fewer robots is
# fine but detours are not"
RELAX_ROBOTS += [r"\b(?:shave|shaving)\s+(?:off\s+)?(?:some\s+|a\s+few\s+)?(?:" + ROBOT + r")\b"]
REROUTE_NO += [r"\b(?:detours?|rerouting|re-?routes?|re-?routing)\s+(?:are|is)\s+not(?=\s*(?:[.;,!?]|$))"]

# issue 17, set S as a development set: "without a single detour", "keep shortest routes", "rate may
# drop, robots may drop", "trim the rate before cutting anyone", "bandwidth is what can give"
REROUTE_NO += [
    r"\b(?:without|no|not|never)\s+(?:a\s+single|one|any)\s+(?:detour|re-?route|reroute)s?\b",
    r"\bkeep\s+(?:to\s+)?(?:the\s+)?shortest\s+(?:routes?|paths?)\b",
]
RELAX_ROBOTS += [r"\b(?:" + ROBOT + r"|fleet)\s+(?:can|may|could)\s+(?:drop|go\s+down|shrink|be\s+cut)\b"]
RELAX_RATE += [r"\b(?:" + RATEW + r")\s+is\s+what\s+(?:can|may|should|will)\s+(?:give|flex|drop|go|bend)\b"]

# issue 17, set T as a development set: "nobody leaves the direct route", "u can skimp on the
# bandwidth but keep all of em", "losing robots is fine", "lose a bit of rate", "trim the rate, not
# the fleet"
REROUTE_NO += [
    r"\b(?:nobody|no\s+one|no\s+robot|none\s+of\s+them|they|robots|the\s+robots)\s+(?:leaves?|may\s+not\s+leave|can(?:not|'t)\s+leave|must\s+not\s+leave|mustn'?t\s+leave|should\s+not\s+leave|won'?t\s+leave)\s+(?:the|their|its)\s+(?:direct|shortest|straight)\s+(?:routes?|paths?)\b",
]
RELAX_RATE += [
    r"\bskimp\w*\s+on\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b",
    r"\b(?:lose|losing)\s+(?:a\s+bit\s+of|some|a\s+little|a\s+little\s+bit\s+of)\s+(?:the\s+)?(?:" + RATEW + r")\b",
]
# fifth stop (sets Z13, Z14): "if capacity is short, bump robots off before touching the rate"
RELAX_ROBOTS += [r"\b(?:bump|kick|knock|boot|take|send)(?:s|ing|ed)?\s+(?:some\s+|a\s+few\s+|the\s+)?(?:robots|bots|amrs|units)\s+off\b"]
RELAX_ROBOTS += [r"\b(?:losing|dropping|shedding|parking)\s+(?:some\s+|a\s+few\s+)?(?:" + ROBOT + r")\s+(?:is|would\s+be|'s)\s+(?:fine|ok|okay|acceptable|alright)\b"]
KEEP_ROBOTS += [
    r"\bkeep\s+all\s+(?:of\s+)?'?em\b",
    r"\b(?:trim|cut|lower|reduce|drop|shave)\s+(?:the\s+)?(?:" + RATEW + r")\s*,?\s*not\s+(?:the\s+)?(?:fleet|" + ROBOT + r"|robot\s+count|count)\b",
]

# issue 17, set U as a development set: "don't let them wander off the direct paths", "without anyone
# getting dropped", "slower is fine", "let robots drop out before lowering anyone's rate"
REROUTE_NO += [
    r"\b(?:don'?t|do\s+not|never)\s+let\s+(?:them|the\s+robots|anyone|it)\s+(?:wander|stray|go|drift|deviate)\s+(?:off|from)\s+(?:the|their)\s+(?:direct|shortest|straight)\s+(?:routes?|paths?)\b",
]
KEEP_ROBOTS += [r"\bwithout\s+(?:anyone|anybody|any\s+robots?|a\s+single\s+robot)\s+(?:getting|being)\s+(?:dropped|removed|parked|benched|cut|sent\s+home)\b"]
RELAX_RATE += [r"\bslower\s+(?:is|would\s+be|'s)\s+(?:fine|ok|okay|acceptable|alright)\b"]
RELAX_ROBOTS += [r"\blet\s+(?:some\s+|a\s+few\s+|the\s+)?(?:" + ROBOT + r"|them)\s+drop\s+out\b"]

# issue 17, set V as a development set: "if we don't allow any detours"
REROUTE_NO += [r"\b(?:don'?t|do\s+not|never|won'?t|will\s+not)\s+(?:allow|permit|want|accept|use)\s+(?:any\s+)?(?:detours?|re-?routing|rerouting|re-?routes?)\b"]

# issue 17, set W as a development set: "without anybody taking a detour"
REROUTE_NO += [r"\bwithout\s+(?:anybody|anyone|any\s+robot|a\s+single\s+robot|them)\s+(?:taking|making|doing|needing)\s+(?:a\s+|any\s+)?(?:detours?|re-?routes?|longer\s+routes?)\b"]

# issue 17, round 29 (set Z3): "ok to give them less bw", "fine to give the robots less bandwidth"
RELAX_RATE += [
    r"\b(?:ok|okay|fine|alright|acceptable|allowed)\s+to\s+(?:give|hand|allot)\s+(?:them|the\s+robots|each\s+robot|everyone|the\s+fleet|each\s+one)\s+(?:a\s+bit\s+|a\s+little\s+|some\s+)?less\s+(?:" + RATEW + r")\b",
]

# issue 17, round 29 (set Z3): "I need every robot to keep moving", "every robot has to keep running"
KEEP_ROBOTS += [
    r"\b(?:every|each)\s+(?:single\s+)?(?:robot|amr|bot|unit)\s+(?:to\s+|has\s+to\s+|must\s+|needs\s+to\s+|should\s+)?keeps?\s+(?:moving|running|working|going|driving)\b",
    # round 31 (set Z5): "all 10 robots to keep going no matter what"
    r"\ball\s+(?:\d+\s+)?(?:of\s+(?:the\s+|our\s+)?)?(?:" + ROBOT + r"|of\s+them)\s+(?:to\s+|must\s+|have\s+to\s+|should\s+)?keep\s+(?:going|running|moving|working)\b",
]

# issue 17, round 32 (set Z6): "remove a fifth of the robots; drop more if needed, then the rate"
RELAX_ROBOTS += [
    r"\b(?:drop|remove|cut|pull|bench|park)\s+(?:some\s+|a\s+few\s+)?more\s+(?:robots\s+|bots\s+|of\s+them\s+)?if\s+(?:needed|necessary|required|you\s+(?:have\s+to|must|need\s+to))\b",
]

# issue 17, round 33 (set Z7): "bandwidth per robot can shrink if it has to"
RELAX_RATE += [
    r"\b(?:" + RATEW + r")(?:\s+per\s+(?:robot|bot|amr|unit))?\s+(?:can|may|could|is\s+allowed\s+to|is\s+free\s+to)\s+(?:shrink|drop|slip|fall|give|go\s+down|come\s+down|dip|be\s+cut|be\s+lowered|be\s+reduced|be\s+trimmed)\b",
]
REROUTE_NO += [  # round 33 (set Z7): "the top rate for 13 AMRs on the shortest routes"
    r"\b(?:on|via|using|along|over|by)\s+(?:the\s+)?shortest\s+(?:routes?|paths?)\b(?!\s+(?:if|where|when)\s+(?:possible|you\s+can))",
]
KEEP_ROBOTS += [  # round 33 (set Z7): "I don't want to lose a single robot"
    r"\b(?:don'?t|do\s+not|won'?t|never)\s+want\s+to\s+(?:lose|drop|park|bench|sacrifice|give\s+up)\s+(?:a\s+single|any|even\s+one)\b",
]
RELAX_RATE += [  # round 34 (set Z8): "they can take a haircut on bandwidth"
    r"\b(?:take|accept|get|eat|absorb)\s+a\s+(?:haircut|hit|cut|trim)\s+(?:on|in|to)\s+(?:the\s+|their\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b",
]


# sixth stop (sets Z14, Z15, Z17 as development sets): "every single robot stays on", "nobody gets
# dropped", "dropping bots isn't" (fine), "rates can give a bit", "the rate only as a last resort"
KEEP_ROBOTS += [
    r"\b(?:every|each)\s+(?:single\s+)?(?:robot|bot|amr|agv|unit|vehicle)\s+(?:stays|remains|keeps\s+running)\s+(?:on|in|running|active|online|in\s+service)\b",
    r"\b(?:nobody|no\s+one|no\s+robot|no\s+bot|none\s+of\s+(?:them|the\s+(?:robots|bots|amrs)))\s+(?:gets|is|will\s+be|may\s+be|should\s+be)\s+(?:dropped|removed|cut|benched|parked|taken\s+off)\b",
    r"\b(?:dropping|removing|losing|cutting|benching|parking)\s+(?:any\s+)?(?:robots|bots|amrs|units)\s+(?:isn'?t|is\s+not)\b(?!\s+(?:a\s+problem|an\s+issue))",
]
RELAX_RATE += [
    r"\b(?:the\s+)?(?:per[- ]robot\s+)?(?:rates?|bandwidth|throughput|uplink)\s+(?:can|may|could)\s+(?:give|slip|dip|sag|suffer|take\s+a\s+hit|bend|flex)\b",
    r"\b(?:the\s+)?(?:per[- ]robot\s+)?(?:rate|bandwidth|throughput|uplink)\s+(?:only\s+)?as\s+a\s+last\s+resort\b",
]

# sixth stop (set Z21): "nobody left behind", "no robot left behind"
KEEP_ROBOTS += [r"\b(?:nobody|no\s+one|no\s+robot|no\s+bot|none)\s+(?:gets\s+|is\s+|being\s+)?left\s+behind\b"]

# sixth stop (sets Z22, Z23): "just thin out the bandwidth", "they can lose bandwidth"
RELAX_RATE += [
    r"\b(?:thin|thins|thinning)\s+(?:out\s+|down\s+)?(?:the\s+|their\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b",
    r"\b(?:they|robots|bots|the\s+robots|each|everyone|each\s+one)\s+(?:can|may|could)\s+(?:lose|give\s+up|sacrifice|shed|get\s+less|have\s+less|take\s+less)\s+(?:some\s+)?(?:" + RATEW + r")\b",
]

# after the sixth stop's runs (sets Z19, Z20): "nobody gets sent home / switched off", "throttle them if you must",
# "let robots drop before rate"
KEEP_ROBOTS += [r"\b(?:nobody|no\s+one|no\s+robot|no\s+bot)\s+(?:gets|is|will\s+be|may\s+be)\s+(?:sent\s+home|switched\s+off|turned\s+off|pulled|shut\s+down|grounded)\b"]
RELAX_RATE += [r"\bthrottle\s+(?:them|the\s+robots|the\s+(?:per[- ]robot\s+)?(?:rate|bandwidth|uplink)|their\s+(?:rate|bandwidth|uplink))\b(?!\s+(?:up|more)\b)"]

# seventh stop (sets Z27, Z28 as development sets): "I don't want anyone parked", "do not take any robots
# out", "let the robots go slower", "the shortest-route rule applies"
KEEP_ROBOTS += [
    r"\b(?:don'?t|do\s+not|never)\s+want\s+(?:anyone|anybody|any\s+(?:of\s+them|robots?|bots?|amrs?)|a\s+single\s+(?:one|robot|bot))\s+"
    r"(?:parked|dropped|removed|benched|cut|sidelined|left\s+out|sent\s+home|switched\s+off|taken\s+(?:out|off))\b",
    r"\b(?:don'?t|do\s+not|never)\s+take\s+(?:any(?:one|body)?|a\s+single)\s*(?:(?:of\s+the\s+)?(?:robots?|bots?|amrs?|units?)\s+)?(?:out|off)\b",
]
RELAX_RATE += [r"\blet\s+(?:the\s+)?(?:robots?|bots?|amrs?|them|the\s+fleet|everyone)\s+(?:go|run|stream|send|upload)\s+slower\b"]
REROUTE_NO += [r"\bshortest[- ](?:route|path)\s+(?:rule|policy|constraint|requirement)\b(?!\s+(?:is\s+)?(?:off|lifted|relaxed|waived|dropped|suspended))"]
# seventh stop (my own wordings after Z27/Z28, R39): "the planner may not deviate from the shortest path",
# "with fixed routes", "paths are locked", "I'm ok with downgrading the uplink"
REROUTE_NO += [
    r"\b(?:may|must|can|should|will|shall)\s*(?:not|n'?t|never)\s+(?:deviate|stray|depart|diverge|wander)\s+from\s+(?:the\s+|their\s+|its\s+)?(?:shortest|direct|planned|straight|original)\b",
    r"\b(?:with|on|using|keep(?:ing)?)\s+(?:the\s+)?(?:fixed|locked|frozen|static|pinned)\s+(?:routes?|paths?|routing|trajectories)\b",
    r"\b(?:routes?|paths?|routing|trajectories)\s+(?:are|is|stay|stays|remain|remains)\s+(?:locked|fixed|frozen|static|pinned)\b",
]
RELAX_RATE += [
    r"\b(?:ok|okay|fine|happy|alright|good|comfortable)\s+with\s+(?:downgrading|lowering|reducing|cutting|trimming|throttling|dropping|shaving)\s+(?:the\s+|their\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b",
]
REROUTE_NO += [r"\bwithout\s+(?:the\s+usual\s+|any\s+|the\s+)?(?:detours?|re-?routing|re-?routes?)\b"]  # (R40: "without the usual detours")
REROUTE_NO += [r"(?:^|[.;:!]\s*)(?:shortest|direct|straight)\s+(?:routes?|paths?)(?:\s+only)?\s*(?:[.;!]|$)"]  # (set Z31: "... Over in wh_c. Shortest routes. Thanks.")

# seventh stop (set Z34): "keep them all and just go lighter on bandwidth", "go easy on the rate"; "detours off"
RELAX_RATE += [r"\bgo\s+(?:lighter|easier|easy|light)\s+on\s+(?:the\s+|their\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\b"]
REROUTE_NO += [r"\b(?:detours?|re-?routing|re-?routes?)\s+(?:off|out|banned|forbidden|not\s+allowed|disallowed|prohibited)\b(?!\s+(?:the|to|a)\b)"]
# (set Z36: "I just want every robot kept", "fine to detour them ..., but the robots stay")
KEEP_ROBOTS += [r"\b(?:every|each|all)\s+(?:single\s+)?(?:robot|bot|amr|unit)s?\s+(?:kept|retained)\b",
                r"\b(?:the\s+)?(?:robots|bots|amrs)\s+(?:all\s+)?(?:stay|remain)\s*(?=[.,;!]|$)"]
