"""Keyword evidence and material descriptions of the embedded tagger.

Material words ("steel", "timber", "cardboard") are strong evidence; object words ("rack",
"pallet", "carton") weaker, because a pallet may be plastic and a shelf may be wood. Weights were
set from general warehouse knowledge, not fitted to the evaluation list.
"""

from __future__ import annotations

from lucid_core.scene import material_specs
from lucid_core.scene.material_specs import LiveTable

MATERIAL_WORD = 4.0  # an explicit material name outweighs any object prior
OBJECT_WORD = 1.5

# The per-material tables live in the material registry (``MaterialSpec.object_words``,
# ``synonyms``/``keywords``, ``keyword_weights``, ``descriptions``, ``colour_prototypes``); these
# names stay importable and always show its current state.
OBJECT_WORDS = LiveTable(material_specs.object_words)  # object noun -> (ITU id, weight)
# material synonyms of the canonicaliser (one word, or two-word phrases such as "particle board"
# matched as bigrams) and the material's extra keywords are strong evidence
MATERIAL_WORDS = LiveTable(material_specs.keyword_words)
# "ply"/"sheet"/"wire" are ambiguous as whole words: weaker than true material names
WEAK_MATERIAL_WORDS = LiveTable(material_specs.keyword_weights)
# Descriptions the sentence embedder compares path text with (the embedded analogue of the
# VLM's knowledge of what objects are made of).
DESCRIPTIONS = LiveTable(material_specs.descriptions)
# Thumbnail colour prototypes (r, g, b) per material, a tie-breaker only.
COLOR_PROTOTYPES = LiveTable(material_specs.colour_prototypes)


def keyword_scores(tokens: list[list[str]], candidates: list[str]) -> dict[str, float]:
    """Evidence per candidate from path tokens.

    Position weight: file-name words 1.0, the parent folder 0.8, further folders 0.5. Each distinct
    word counts once, at its best position (folder names repeated in the file name are one piece of
    evidence, not two). A two-word phrase that is known ("pallet jack") consumes its words. The last
    object word of the file name (the head noun of an English compound: a "ceiling lamp" is a
    lamp) weighs 1.3x.
    """
    cand = set(candidates)
    object_words, material_words = material_specs.object_words(), material_specs.keyword_words()
    weak, fallback = material_specs.keyword_weights(), material_specs.fallbacks()
    best: dict[tuple[str, str], float] = {}  # (kind, word) -> weight
    n = len(tokens)
    for ci, comp in enumerate(tokens):
        depth = n - 1 - ci
        wpos = 1.0 if depth == 0 else (0.8 if depth == 1 else 0.5)
        i = 0
        obj_hits = []
        while i < len(comp):
            bigram = comp[i] + " " + comp[i + 1] if i + 1 < len(comp) else None
            if bigram and (bigram in object_words or bigram in material_words):
                words, i = [bigram], i + 2
            else:
                words, i = [comp[i]], i + 1
            for w in words:
                if w in material_words:
                    k = ("m", w)
                    best[k] = max(best.get(k, 0.0), wpos)
                elif w in object_words:
                    obj_hits.append(w)
                    k = ("o", w)
                    best[k] = max(best.get(k, 0.0), wpos)
        if depth == 0 and obj_hits:
            best[("o", obj_hits[-1])] = best[("o", obj_hits[-1])] * 1.3
    score = {m: 0.0 for m in candidates}
    for (kind, w), wpos in best.items():
        if kind == "m":
            m = material_words[w]
            m = fallback.get(m, m)
            if m in cand:
                score[m] += wpos * weak.get(w, MATERIAL_WORD)
        else:
            m, wt = object_words[w]
            if m in cand:
                score[m] += wpos * wt
    return score
