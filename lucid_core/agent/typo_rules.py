"""Common typos of the few words the rules key on (issue 17, set D as a development set).

Operators type fast ("set 16 robtos, chek feasibility"); a misspelt noun leaves its number without
a field and the request turns ambiguous. Only misspellings that are no other English word are
mapped, each to the one word it stands for, so a correct request is never changed.
"""

from __future__ import annotations

import re

from lucid_core.agent.parse_vocab import Rewrites

_TYPOS = Rewrites([
    (r"\b(?:robtos?|rboots?|rbots?|robts?|roobts?|robost|rootbs?|robtos|orbots?|robotos|robtots?|rboot)\b", "robots"),
    (r"\b(?:chek|chekc|chcek|cehck|chekk|chck|checl|chekcing|cheking)\b", "check"),
    (r"\b(?:feasiblity|feasability|feasibilty|fesibility|feasibillity)\b", "feasibility"),
    (r"\b(?:mpbs|mbsp|mbpss|mpbs)\b", "mbps"),
    (r"\b(?:maximze|maximse|maxmise|maxmize|maximsie)\b", "maximise"),
    (r"\b(?:raet|rtae)\b", "rate"),
    (r"\b(?:fleeet|flet)\b", "fleet"),
    (r"\b(?:thruput|thoughput|throuput|throughtput)\b", "throughput"),  # sixth stop (set Z16)
    # set M: "no more then 15" (then for than after a comparative; "more, then" is a sequence)
    (r"\b(more|less|fewer|higher|lower|faster|slower|rather|better|other)\s+then\b(?!\s*,)", r"\1 than"),
])


def fix_typos(t: str) -> str:
    """``t`` (lower case) with the misspellings above replaced by their word."""
    return fix_near_misses(_TYPOS.apply(t))


# --------------------------------------------------------------------------------------------
# issue 17, set E: a small edit-distance matcher over the cue vocabulary, so a typo in any cue
# word is read ("Limti 12", "Halve teh fleet, mvoe to wh_b"). A word is mapped only when it is not
# itself a vocabulary or common word and exactly one vocabulary word is one edit away: one adjacent
# transposition for words of 3+ letters, one letter inserted, dropped or changed for words of 6+
# letters (shorter words have too many real neighbours: "lower" / "power"). Deterministic: the
# candidates are looked up in precomputed sets, no scoring.

VOCAB = frozenset("""
the and robots robot fleet rate rates check limit limits halve half double triple move switch raise
lower reduce increase decrease maximum maximise maximize minimum highest largest biggest search
more fewer less keep drop detour detours reroute bandwidth uplink throughput validate revalidate
feasible feasibility scene layout blocked each every extra percent megabit megabits megabyte
megabytes current again many much fast large upper ceiling fixed unchanged remove cap add
instead actually correction priority relax first then rather shrink expand grow trim cut
boost bump same nothing changes change allowed never without quarter third robots vehicles
down
""".split())
# real words one edit from a vocabulary word: never "corrected"
_REAL = frozenset("""
form from tow two on no hte power tower mower lowers slower flower sleet fleets rat rats
cheek chick limp halt hale hall halves valve mover movie moves dove love cove drip drops dropp
keen kept leek peek heap deep seep mare mire mode mote mule cat cot cup cute rote rite rats
ate eat tea tae rage gate date late mate sate hate fate racket rocket reduced deduce seduce
raised raises praise arise lowered search searched more mode mole core bore lore sore wore tore
robe robes rob rot sand hand land band wand doable chance
""".split())


def _transpositions(w: str):
    for i in range(len(w) - 1):
        if w[i] != w[i + 1]:
            yield w[:i] + w[i + 1] + w[i] + w[i + 2:]


def _deletes(w: str):
    """``w`` with one interior letter dropped, with its index: a first or last letter that differs
    is an inflection or another word ("removed" / "remove", "locked" / "blocked"), not a typo."""
    for i in range(1, len(w) - 1):
        yield i, w[:i] + w[i + 1:]


_DEL_OF_LONG: dict[tuple[int, str], set[str]] = {}
for _v in (v for v in VOCAB if len(v) >= 6):
    for _i, _d in _deletes(_v):
        _DEL_OF_LONG.setdefault((_i, _d), set()).add(_v)
# set J: the last letter of a long word changed ("maximun"). Inflections that keep the length
# ("changed" / "changes") end in s, d or y, so those letters are never swapped this way
_LAST_CHANGED: dict[str, set[str]] = {}
for _v in (v for v in VOCAB if len(v) >= 7):
    _LAST_CHANGED.setdefault(_v[:-1], set()).add(_v)
_DEL_ANY: dict[str, set[str]] = {}
for (_i, _d), _vs in _DEL_OF_LONG.items():
    _DEL_ANY.setdefault(_d, set()).update(_vs)


def _candidate(w: str) -> str | None:
    """The one vocabulary word ``w`` is a typo of, or None."""
    if w in VOCAB or w in _REAL or len(w) < 3:
        return None
    found = {c for c in _transpositions(w) if c in VOCAB}
    if len(w) >= 5:
        found |= _DEL_ANY.get(w, set())  # an interior letter dropped: "maximse"
        for i, d in _deletes(w):
            if d in VOCAB and len(d) >= 6:
                found.add(d)  # an interior letter inserted: "maxiumum"
            found |= {v for v in _DEL_OF_LONG.get((i, d), ()) if len(v) == len(w)}  # one letter changed
    if len(w) >= 7 and w[-1] not in "sdy":
        found |= {v for v in _LAST_CHANGED.get(w[:-1], set()) if v[-1] not in "sdy"}
    return next(iter(found)) if len(found) == 1 else None


_WORD = re.compile(r"(?<![\w_/])[a-z]{3,}(?![\w_/])")


def fix_near_misses(t: str) -> str:
    """``t`` with each word one edit from exactly one cue word replaced by it (see above)."""
    return _WORD.sub(lambda m: _candidate(m.group(0)) or m.group(0), t)
