"""Numbers with no unit or noun whose clause names their field (issue 17, set C as a development set).

- "hold the rate at 7", "the uplink stays at 9": the field is the rate and the verb holds it, so the
  number is Mbit/s (the unit the state and every request use). A rate *set* to a bare number ("set
  the uplink to 12000") stays ambiguous: it may be kbit/s.
- "robots stay at 11", "same robots as now (8)": a robot count.
Numbers counting layout objects ("two rack rows were moved", "3 aisles") are labels: the parser's
``_LABEL_AFTER`` list skips them.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import NUM, RATEW, ROBOT, UNIT, _Found

_RATE_HELD = re.compile(r"\b(?:(?:hold|holding|keep|keeping|fix|lock|pin|leave|freeze)\s+(?:the\s+)?(?:per[- ]robot\s+|uplink\s+)?(?:" + RATEW + r")\s+at"
                        r"|(?:the\s+)?(?:per[- ]robot\s+|uplink\s+)?(?:" + RATEW + r")\s+(?:stays|remains|is\s+fixed|is\s+held|fixed|held|locked|pinned)\s+at)\s+"
                        + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + "|" + ROBOT + r"))")
_COUNT_HELD = re.compile(r"\b(?:the\s+)?(?:" + ROBOT + r"|fleet|robot\s+count|headcount)\s+(?:stay|stays|remain|remains|held|fixed|locked)\s+at\s+"
                         + NUM + r"(?!\d|\.\d|\s*(?:%|percent|" + UNIT + r"))"
                         r"|\b(?:" + ROBOT + r"|fleet|robot\s+count|headcount)\b[^.;:\d()]{0,40}\(\s*" + NUM + r"\s*\)")


def extract(t: str, f: _Found) -> None:
    """Adds the held rate to ``f.rate_abs`` and the restated count to ``f.robots_abs``."""
    for m in _RATE_HELD.finditer(t):
        v = float(m.group(1))
        if not f.is_used(m.start(1)) and 0 < v <= 100:
            f.rate_abs.append((m.start(1), v, ""))
            f.used.append(m.span(1))
    for m in _COUNT_HELD.finditer(t):
        g = 1 if m.group(1) is not None else 2
        v = float(m.group(g))
        if not f.is_used(m.start(g)) and v == int(v) and v > 0:
            f.robots_abs.append((m.start(g), int(v)))
            f.used.append(m.span(g))
