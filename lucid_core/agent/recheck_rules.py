"""A re-check with nothing changed (issue 17, set E as a development set): "re-validate the current
point", "same settings, validate once more", "is the current configuration still feasible?".

Such a request names no value, yet it is no vague request: it asks for the state's own point to be
checked (check_point at the state's count and rate). It counts only when it asks for a check and
names no change: "change something and check again" or "make it better" stay ambiguous.
"""

from __future__ import annotations

import re

_CHECK_AGAIN = re.compile(
    r"\bre-?\s?(?:validate|check|run|do|evaluate|test|verify|confirm|assess)\w*\b"
    r"|\b(?:check|validate|verify|evaluate|test|run|redo|confirm|assess)\w*\b[^.;!?]{0,40}?\b(?:again|once\s+more|as\s+(?:is|it\s+(?:is|stands))|unchanged|as\s+before)\b"
    r"|\b(?:current|present|existing|same)\s+(?:operating\s+)?(?:point|state|config\w*|setup|settings?|values?)\b[^.;!?]{0,40}?\b(?:still\s+)?(?:feasible|works?|valid|ok|fine|holds?)\b"
    r"|\b(?:is|does|do)\b[^.;!?]{0,30}?\b(?:current|present|existing)\b[^.;!?]{0,30}?\bstill\s+(?:feasible|work|valid|ok|fine|hold)"
    # sets Z2, Z3: "check the current point / config" (the state's own point, named as such)
    r"|\b(?:check|validate|verify|evaluate|test|assess)\w*\s+(?:the\s+|our\s+)?(?:current|present|existing)\s+(?:operating\s+)?(?:point|config\w*|setup|settings?|state)\b")
# the stated absence of change ("nothing changes", "no changes", "unchanged", "as is")
_NO_CHANGE = re.compile(r"\b(?:nothing\s+(?:changes|changed|new)|no\s+changes?|with(?:out)?\s+(?:nothing\s+)?chang\w*|unchanged|as\s+(?:is|it\s+(?:is|stands))"
                        r"|keep\s+everything\s+(?:as\s+is|the\s+same))\b")
_CHANGE = re.compile(r"\b(?:chang\w*|tweak\w*|adjust\w*|improv\w*|better|rearrang\w*|optimi[sz]\w*|fix\w*|something|somehow|different|alter\w*|move|switch)\b")


def is_recheck(t: str) -> bool:
    """``t`` (normalised) asks for the current point to be checked again, changing nothing."""
    if not _CHECK_AGAIN.search(t):
        return False
    return not _CHANGE.search(_NO_CHANGE.sub(" ", t))
