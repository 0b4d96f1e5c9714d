"""A small offline word map for German or mixed German/English requests (set G: "Wie viele
Roboter schaffen wir bei 6 Mbit/s? max 16 please").

Only the words these requests need: the question, the robot noun, the verbs that ask for a fit or
a check, the rate prepositions and the bound words. Applied only when a German marker word is
present, so an English request never goes through it ("bei", "mit" alone are no marker).
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import Rewrites

_MARKER = re.compile(r"\b(?:roboter|wie\s+viele?|höchstens|hoechstens|schaffen|prüfen?|pruefen?|für|fuer|maximalen?|mindestens|bitte)\b")
_MAP = Rewrites([
    (r"\bwie\s+viele\s+roboter\b", "how many robots"),
    (r"\bwie\s+viele\b", "how many"),
    (r"\bwie\s+viel\s+(?:rate|bandbreite|datenrate)\s+schaffen\b", "max rate for"),
    (r"\bwie\s+viel\b", "how much"),
    (r"\broboter[ns]?\b", "robots"),
    (r"\bschaffen\s+wir\b|\bgehen\b|\bpassen\b|\bschaffen\b", "fit"),
    (r"\bprüfe[n]?\b|\bpruefe[n]?\b|\bteste[n]?\b", "check"),
    (r"\bmaximale[n]?\s+(?:rate|datenrate|bandbreite)\b", "max rate"),
    (r"\bhöchstens\b|\bhoechstens\b|\bmaximal\b", "at most"),
    (r"\bmindestens\b", "at least"),
    (r"\bbei\b|\bmit\b", "at"),
    (r"\bfür\b|\bfuer\b", "for"),
    (r"\bbitte\b", "please"),
    (r"\bund\b", "and"),
    (r"\bwir\b", "we"),
])


def translate(t: str) -> str:
    """``t`` (lower case) with its German request words in English; unchanged without a marker."""
    if not _MARKER.search(t):
        return t
    return _MAP.apply(t)
