"""A field held and changed in words, and staged keeps (issue 17, set E as a development set).

- "Keep exactly 10 robots and add 3 more", "leave the rate where it is" next to "at 10 Mbps",
  "keep the rate unchanged ... and also raise it by 2": the field is held and changed at once, a
  conflict.
- "keep every robot and lower the rate, and if even that doesn't work then drop some": the keep is
  a first stage, the drop comes after an escalation cue; no conflict, and the kept field is still
  relaxed last, in the order stated.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import RATEW, ROBOT, UNIT, _Found

_STAY = r"(?:unchanged|as\s+(?:it\s+)?is(?:\s+now)?|where\s+it\s+is(?:\s+now)?|the\s+same|constant|untouched|alone|fixed)"
_HOLD_COUNT = re.compile(r"\b(?:keep|hold|leave)\w*\s+(?:exactly\s+(\d+)\s+" + ROBOT + r"\b|(?:the\s+)?(?:robot\s+count|fleet(?:\s+size)?|number\s+of\s+robots|count)\s+(?:" + _STAY
                         + r"|at\s+exactly\s+(\d+)\b))")  # set J: "hold the fleet at exactly ten"
_HOLD_RATE = re.compile(r"\b(?:keep|hold|leave)\w*\s+(?:the\s+)?(?:per[- ]robot\s+)?(?:" + RATEW + r")\s+" + _STAY
                        + r"(?:\s+at\s+(?:the\s+current\s+)?(\d+(?:\.\d+)?)\s*" + UNIT + ")?")
_CHANGE_IT = re.compile(r"\b(?:raise|increase|lower|reduce|cut|bump|boost|drop)\s+it\s+(?:by|to)\b")
_SEQUENCE = re.compile(r"\b(?:then|after\s+that|afterwards|later)\b")
_ESCALATE = re.compile(r"\bif\s+(?:even\s+)?that\s+(?:doesn'?t|does\s+not|won'?t|fails|isn'?t)|\bas\s+a\s+last\s+resort\b|\bonly\s+then\b|\bthen\b|\bafter\s+that\b"
                       r"|\bif\s+(?:it|push)\s+comes\s+to\s+(?:it|shove)\b|\bif\s+all\s+else\s+fails\b")  # (sixth stop, set Z14)


# issue 17, set G: "keep 12 robots but add 3": a count held and, after "but", changed by a bare
# number (no unit: not a rate) - the contrast says both apply, which cannot be
_HELD_BUT_CHANGED = re.compile(r"\b(?:keep|hold)\w*\s+(?:the\s+fleet\s+at\s+|(?:the\s+)?(?:robot\s+)?count\s+at\s+)?\d+(?:\s+" + ROBOT + r")?\s*,?\s+but\s+(?:also\s+)?"
                               r"(?:add|remove|drop|take\s+away|take\s+off|cut|subtract|bench|park)\s+(?:another\s+)?\d+\b(?!\.\d|\s*(?:" + UNIT + r"|%|percent))")


def held_and_changed(t: str, f: _Found, state) -> None:
    """Appends a conflict when a field is held in words and changed in the same request."""
    m = _HELD_BUT_CHANGED.search(t)
    if m:
        f.conflicts.append(f"holds the robot count and changes it ('{m.group(0).strip()}')")
        return
    for m in _HOLD_COUNT.finditer(t):
        held = int(m.group(1) or m.group(2)) if (m.group(1) or m.group(2)) else state.robots
        ops = [p for p, _, _ in f.robots_ops if not (m.start() <= p < m.end()) and not _SEQUENCE.search(t, min(p, m.start()), max(p, m.start()))]
        other = [v for p, v in f.robots_abs if v != held and not (m.start() <= p < m.end())]
        if ops or other:
            f.conflicts.append(f"holds the robot count ('{m.group(0).strip()}') but also changes it")
            return
    for m in _HOLD_RATE.finditer(t):
        held = float(m.group(1)) if m.group(1) else state.rate_mbps
        other = [v for p, v, q in f.rate_abs if q in ("", "exact") and abs(v - held) > 1e-9 and not (m.start() <= p < m.end())]
        if f.rate_ops or other or _CHANGE_IT.search(t, m.end()):
            f.conflicts.append(f"holds the rate ('{m.group(0).strip()}') but also changes it")
            return


def release_staged_keeps(t: str, c) -> None:
    """Clears a keep cue whose field's relax cue comes after it behind an escalation cue: the keep
    is the first stage of an order, not a ban."""
    for keep, relax in (("keep_r", "relax_r"), ("keep_q", "relax_q")):
        ks, rs = getattr(c, keep), getattr(c, relax)
        if ks and rs and min(p for p, _ in rs) > max(p for p, _ in ks) \
                and _ESCALATE.search(t, max(p for p, _ in ks), min(p for p, _ in rs) + 6):  # the relax cue may start with "then"
            setattr(c, keep, [])
