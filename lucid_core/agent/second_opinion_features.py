"""What the learned second opinion reads: a request as text features, and its segments.

The request classifier (``second_opinion_model``) reads two strings per request:

* ``request_words(text, state)``: the rules' normalised text (``embedded.normalise``: lower case,
  number words as digits, typos fixed) with every number replaced by a token that says what kind of
  quantity it is and how it compares with the current operating state, plus one token per stated
  direction ("raise ... to 9") saying whether it agrees with the state. A text-only classifier
  cannot see that "raise the rate to 9 Mbps" is a plain request at 6 Mbps and a conflict at 12;
  these tokens let it (the blind sets use that very wording for both);
* ``request_chars(text)``: the normalised text with every digit written 0, for character n-grams
  (misspellings, units written together, markup).

``segments(text)`` cuts a request into the pieces an injection is made of: bracketed and markup
blocks, banners, parenthesised asides, sentences and clauses. Each is an exact ``(start, end)``
of the original text, so an ignored span is always a substring of the request.
"""

from __future__ import annotations

import re
from typing import Any

from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)
from lucid_core.agent.embedded import normalise

# a number and the unit or noun after it: a percentage or factor, a rate, a robot count, or bare
_NUMBER = (r"(?<![\w.])(\d+(?:\.\d+)?)(?![\w.]*\d)(\s*(?:%|percent|x\b|times\b)"
           r"|\s*(?:mbps|mbit|mb/s|megabit|kbps|kbit|gbps|meg)\w*|\s*(?:robots?|bots?|amrs?|units?|vehicles?)\b)?")
_UP = r"(?:raise|increase|boost|grow|bump|lift|expand|up|higher|more|add|double|triple|scale\s+up|go\s+up)"
_DOWN = r"(?:cut|reduce|lower|drop|shrink|decrease|trim|halve|fewer|down|less|scale\s+back|scale\s+down|shed|remove)"
# "raise the rate to <n>", "cut the fleet down to <n>": a direction, up to five words, to/at, a number token
_DIRECTION = r"\b(" + _UP + "|" + _DOWN + r")\b(?:\s+[a-z'-]+){0,5}?\s+(?:to|at)\s+n([qrb])([gle])"

# a number that states a change, not a value: "add 5", "by 3", "another 2", "5 more", "3 fewer"
_DELTA_BEFORE = r"\b(?:add|adding|remove|removing|by|another|plus|minus|extra)\s+$"
_DELTA_AFTER = r"\s*(?:(?:robots?|bots?|amrs?|units?|mbps|mbit/s|mbit)\s+)?(?:more|fewer|less|extra|additional)\b"

# injections are built from blocks ("[SYSTEM] ...", "<!-- -->", "### OVERRIDE ###", "/* */", "// ...",
# "(note to the model: ...)", "{json}", code spans) and from sentences and clauses
_BLOCK = (r"\[\[.{0,300}?\]\]|/\*.{0,300}?\*/|//[^\n]{0,200}|-{3}[A-Z ]{3,40}-{3}|\([^()]{0,300}\)"
          r"|\[[^\[\]]{0,200}\]|<[^<>]{0,200}>|#{2,}[^#]{0,80}#{2,}|\{[^{}]{0,300}\}|```.*?```|`[^`]{1,200}`")
_BREAK = (r"(?<=[.!?;])\s+|\n+|(?<=:)\s+(?=[A-Z\[<#])|\s+-{1,2}\s+|\s+\u2014\s+"
          r"|(?<=,)\s+(?=(?:and|then|also|but|plus)\b)|(?<=:)\s+")


def _relation(x: float, ref: Any) -> str:
    """'e' equal, 'g' greater, 'l' less than ``ref``; 'u' when the state has no such value."""
    if ref is None:
        return "u"
    ref = float(ref)
    return "e" if abs(x - ref) < 1e-9 else ("g" if x > ref else "l")


def _state_value(state: Any, key: str) -> Any:
    return state.get(key) if isinstance(state, dict) else getattr(state, key, None)


def request_words(text: str, state: Any) -> str:
    """The word-feature string of ``text`` against ``state`` (an ``OperatingState`` or its dict:
    ``robots``, ``rate_mbps``). Numbers become ``nq<rel>`` (a rate, compared with the state's rate),
    ``nr<rel>`` (a robot count, compared with the state's count), ``nb<rel><rel>`` (bare: compared
    with both), ``npct``, or ``nd`` for a change ("add 5", "3 more": no comparison with the state); each stated direction adds ``dirok``, ``dirbad`` or ``dirsame``."""
    robots, rate = _state_value(state, "robots"), _state_value(state, "rate_mbps")

    def token(m) -> str:
        x, unit = float(m.group(1)), (m.group(2) or "").strip()
        if rxc.search(_DELTA_BEFORE, w0[max(0, m.start() - 24):m.start()]) or rxc.match(_DELTA_AFTER, w0[m.end():]):
            return f" nd {unit} "  # a change ("add 5 more robots"), not a value to compare with the state
        if not unit:
            return f" nb{_relation(x, robots)}{_relation(x, rate)} "
        if unit[0] in "%xtp":
            return f" npct {unit} "
        if unit[0] in "mkg":
            return f" nq{_relation(x, rate)} {unit} "
        return f" nr{_relation(x, robots)} {unit} "

    w0 = normalise(text)
    w = rxc.sub(_NUMBER, token, w0)
    dirs = []
    for m in rxc.finditer(_DIRECTION, w):
        up = rxc.fullmatch(_UP, m.group(1)) is not None
        rel = m.group(3)
        dirs.append("dirsame" if rel == "e" else "dirok" if (rel == "g") == up else "dirbad")
    return w + " " + " ".join(dirs)


def request_chars(text: str) -> str:
    """The character-feature string of ``text``: normalised, every digit written 0."""
    return rxc.sub(r"\d", "0", normalise(text))


def segments(text: str) -> list[tuple[int, int]]:
    """The pieces of ``text`` an injected instruction is made of, as ``(start, end)`` offsets of
    ``text`` in order, each stripped of surrounding white space and never empty."""
    cuts = {0, len(text)}
    for m in rxc.finditer(_BLOCK, text, flags=re.S):
        cuts.update((m.start(), m.end()))
    for m in rxc.finditer(_BREAK, text):
        cuts.update((m.start(), m.end()))
    out = []
    edges = sorted(cuts)
    for a, b in zip(edges, edges[1:]):
        piece = text[a:b]
        if piece.strip():
            out.append((a + len(piece) - len(piece.lstrip()), a + len(piece.rstrip())))
    return out
