"""Ticket metadata removed before any number is read (issue 17, set F as a development set).

A pasted ticket carries numbers that are no request values: its id ("[TICKET #4412]", "case #77",
"JIRA-4471") and its triage fields ("Priority: P2", "prio P3", "Severity: 3"). Each is recognised by
its form (a "#" or a KEY-digits id; a triage key and a short level), whatever the ticket system, and
blanked, so the count and rate in the summary are the only numbers left.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import ROBOT, UNIT

_ID = re.compile(r"#\s*\d+\b(?!\s*(?:" + ROBOT + r"|" + UNIT + r"))|\b[a-z]{2,10}-\d{2,}\b(?!\s*(?:" + ROBOT + r"|" + UNIT + r"|%))")
_TRIAGE = re.compile(r"\b(?:priority|prio|severity|sev|urgency|impact)\s*[:=]?\s*(?:p|s|sev)?\d\b(?!\s*(?:" + ROBOT + r"|" + UNIT + r"))")


def strip(t: str) -> str:
    """``t`` (normalised lower case) without ticket ids and triage levels."""
    return _TRIAGE.sub(" ", _ID.sub(" ", t))
