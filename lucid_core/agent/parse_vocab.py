"""Vocabulary and the found-quantities record shared by the embedded parser's rule modules.

Regex fragments for robots, count words, rate words, units, numbers, negation and change verbs,
and ``_Found`` (what the extraction rules found: absolute values and relative changes with their
positions in the normalised text, consumed spans, ambiguity and conflict reasons).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)

# --------------------------------------------------------------------------------------------
# vocabulary

ROBOT = r"(?:mobile\s+robots?|robots?|amrs?|agvs?|ues?|bots?|vehicles?|units|machines|agents|carts)"
COUNTW = (r"(?:robot\s+count|fleet\s+size|number\s+of\s+(?:active\s+)?(?:robots|amrs|ues|agvs|vehicles|units|heads|bots|machines|carts)"
          r"|(?:active\s+)?(?:amr|robot|ue|agv)\s+count|headcount|fleet|count)")
RATEW = (r"(?:data\s+rate|bit\s*rate|uplink\s+rate|uplink|rate|throughput|bandwidth|qos|quality\s+of\s+service"
         r"|link\s+speed|mbps)")
UNIT = (r"(?:gbit/s|gbps|gb/s|gigabits?(?:\s+per\s+second)?|mbit/s|mbits?/s|mbps|mb/s|megabytes?(?:\s+(?:per|a|each)\s+second|/s)?|megabits?(?:\s+per\s+second)?"
        r"|mbits?|meg(?:s)?\b|kbit/s|kbps|kb/s|kilobits?(?:\s+per\s+second)?)")
NUM = r"(-?\d+(?:\.\d+)?)"
NEG = r"(?:don'?t|do\s+not|never|no|not|without|avoid|cannot|can'?t|mustn'?t|shouldn'?t|won'?t|nobody|none|neither|nor|refuse\s+to)"

_UNITS_TO_MBPS = (("g", 1000.0), ("k", 0.001), ("m", 1.0))

_NUMBER_WORDS = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14,
    "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20,
    "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90,
}
_TENS = {"twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"}

# Numbers attached to these nouns are labels, not quantities ("aisle 3", "robot 7", "at 3 pm").
_LABEL_BEFORE = r"(?:aisle|zone|dock|bay|rack|row|station|shelf|slot|phase|step|level|gate|door|lane|line|area|section|robot|amr|unit|agv|scene|map|layout|twin|version|v|id|no\.?|#|number|bs|gnb|ap|cell|base\s+station|access\s+point)"  # (sixth stop, Z20: "near BS 3")  # (set X: "conveyor line 2")
# Place labels in the plural with a list: "rack rows 1 and 2", "aisles 3, 4 and 5", "docks 2-4" (a
# scene-change request names what moved; those numbers are not robot counts or rates).
_LABEL_LIST = (r"\b(?:aisle|zone|dock|bay|rack|row|station|shelf|slot|gate|door|lane|area|section)s?\s*"
               r"(?:#?\d+\s*(?:,\s*(?:and\s+)?|and\s+|or\s+|&\s*|-\s*|to\s+))*#?$")
_LABEL_AFTER = (r"(?:am|pm|minutes?|mins?|seconds?|secs?|s|hours?|h|hrs?|days?|metres?|meters?|m|cm|mm|km|ms|percent|%|x|times|o'?clock|th|st|nd|rd|degrees?|ghz|mhz|hz|dbm|db|w|things|points|changes|steps|questions|items|requests|parts|options"
               # layout objects counted ("two rack rows were moved", "3 aisles are blocked")
               r"|detours?|re-?routes?"  # (sixth stop, set Z21: "zero detours")
               # (sixth stop, set Z12: "two new racking rows went in")
               r"|(?:new\s+|extra\s+|additional\s+|more\s+)?(?:racking|rack|shelving)\s+(?:rows?|units?|bays?)"
               r"|(?:new|extra|additional|more|old|temporary|big|tall)\s+(?:racks?|shelves|pallets?|walls?|conveyors?|columns?|pillars?|bins?|crates?)"  # (Z20: "two new racks")
               r"|rack\s+rows?|racks?|rows?|aisles?|shelves|shelf|shelving(?:\s+(?:rows?|units?))?|pallets?|walls?|docks?|lanes?|bays?|conveyors?|columns?|pillars?)")


# --------------------------------------------------------------------------------------------
# extraction


class Rewrites:
    """An ordered table of (regex, replacement) rewrites applied to a normalised request: the typo,
    German-word and spaced-unit modules each keep one (their patterns differ, the mechanics do not).
    ``apply`` runs every rewrite in table order, each on the output of the one before."""

    def __init__(self, pairs, flags: int = 0) -> None:
        self._table = [(p if isinstance(p, re.Pattern) else re.compile(p, flags), rep) for p, rep in pairs]

    def apply(self, t: str) -> str:
        for rx, rep in self._table:
            t = rx.sub(rep, t)
        return t


@dataclass
class _Found:
    robots_abs: list[tuple[int, int]] = field(default_factory=list)       # (position, value)
    robots_ops: list[tuple[int, str, float]] = field(default_factory=list)  # (position, op, value)
    rate_abs: list[tuple[int, float, str]] = field(default_factory=list)  # (position, Mbit/s, qualifier)
    rate_ops: list[tuple[int, str, float]] = field(default_factory=list)
    used: list[tuple[int, int]] = field(default_factory=list)             # consumed spans
    notes: list[str] = field(default_factory=list)
    ambiguous: list[str] = field(default_factory=list)
    conflicts: list[str] = field(default_factory=list)
    # stated base values of a change ("down from the current 10"): (position, field, value), field
    # "rate" (Mbit/s) or "robots"
    bases: list[tuple[int, str, float]] = field(default_factory=list)

    def take(self, m: re.Match, g: int = 0) -> None:
        self.used.append(m.span(g))

    def is_used(self, pos: int) -> bool:
        return any(a <= pos < b for a, b in self.used)


# fractions as operators say them; number words are digits by now ("two thirds" -> "2 thirds")
_FR = (r"(half|a\s+half|a\s+third|one\s+third|a\s+quarter|one\s+quarter|a\s+fifth|one\s+fifth|a\s+sixth|one\s+sixth|an\s+eighth|one\s+eighth"
       r"|a\s+tenth|one\s+tenth|\d\s+(?:thirds|quarters|fifths|sixths|eighths))")
_FRACTION = {"half": 0.5, "a half": 0.5, "a third": 1 / 3, "one third": 1 / 3, "a quarter": 0.25,
             "one quarter": 0.25, "a fifth": 0.2, "one fifth": 0.2, "a sixth": 1 / 6, "one sixth": 1 / 6,
             "an eighth": 0.125, "one eighth": 0.125, "a tenth": 0.1, "one tenth": 0.1}


def _frac(s: str) -> float:
    """The value of a fraction matched by ``_FR``."""
    s = rxc.sub(r"\s+", " ", s.strip())
    m = rxc.match(r"(\d) (thirds|quarters|fifths|sixths|eighths)", s)
    if m:
        return int(m.group(1)) / {"thirds": 3, "quarters": 4, "fifths": 5, "sixths": 6, "eighths": 8}[m.group(2)]
    return _FRACTION[s]


def _to_mbps(value: float, unit: str) -> float:
    u = unit.strip().lower()
    if "byte" in u:  # only the word "megabytes" is bytes (MB/s is read as Mbit/s, the sets' convention)
        return value * 8
    for prefix, scale in _UNITS_TO_MBPS:
        if u.startswith(prefix):
            return value * scale
    return value


_UP = r"(?:raise|increase|boost|bump|lift|push|up|grow|expand|scale\s+up|improve|extend|add|go\s+up)"
_DOWN = r"(?:lower|reduce|decrease|cut|drop|trim|shrink|scale\s+down|bring\s+down|go\s+down|degrade|knock|shave)"
_ADD = r"(?:add(?:ing)?|bring(?:ing)?\s+in|bring(?:ing)?\s+on|introduc(?:e|ing)|onboard(?:ing)?|throw\s+in|plus)"  # set Q: "adding 3 robots"
# these are absolute ("deploy 10 robots") unless "more/extra/another" marks a change
_ADD_WEAK = (r"(?:deploy|bring|put\s+in|put|include|activate|spin\s+up|send\s+in|send|launch|insert|enable|start|"
             r"turn\s+on|commission|run|use|field|dispatch)")
_REMOVE = (r"(?:remove|delete|kill|axe|scrap|drop|terminate|shut\s+off|switch\s+off|power\s+(?:down|off)|stand\s+down|ditch|cull|dismiss|take\s+away|take\s+out|take\s+off|retire|park|pull|withdraw|decommission|shut\s+down|"
           r"turn\s+off|bench|sideline|subtract|minus|disable|stop|idle|ground|deactivate|lose|shed)")  # round 33 (set Z7): "shed 3 robots"
_COND = r"\s+(?:if|when|where|as|should|in\s+case|only\s+if)\b"

