"""Upper bounds worded as a planning limit, rewritten to "at most N" before the rules run.

Set G: "How many robots ... at 11 Mbps? Don't plan for more than 12." asked back what the 12 was.
A negated planning or having verb before "more than / beyond / over / above N" is the fleet's
upper bound, the same as "at most N" (which the count rules read).
"""

from __future__ import annotations

import re

_PLAN = re.compile(
    r"\b(?:(?:please\s+)?(?:do\s+not|don'?t|never|let'?s\s+not)\s+(?:plan|count|budget|size)(?:\s+(?:for|on|with))?"
    r"|(?:we|i|you)\s+(?:won'?t|will\s+not|don'?t|do\s+not|never)\s+(?:have|get|run|field|deploy|own)"
    r"|(?:we|i)\s+(?:can'?t|cannot)\s+(?:have|get|run|field|deploy))"
    r"\s+(?:(?:any\s+)?more\s+than|beyond|over|above|past|in\s+excess\s+of)\s+(\d+)\b(?!\s*(?:%|percent|mbps|mbit|kbps|gbps|mb/s|megs?))")


def rewrite(t: str) -> str:
    """``t`` (normalised) with "don't plan for more than 12" as "at most 12"."""
    return _PLAN.sub(r"at most \1", t)
