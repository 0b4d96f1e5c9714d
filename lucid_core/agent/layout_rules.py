"""Layout changes stated as facts (issue 17, set B as a development set): "the shelving in aisle 4
was taken down yesterday", "the pallets in the east aisle are gone now", "a new shelf unit went up",
"we tore down the mezzanine". Any of these sets ``scene_changed`` (the physical layout changed);
naming a scene alone does not.

``LAYOUT_FACTS`` are regex sources over the normalised text, added to the embedded parser's
scene-change cues.
"""

from __future__ import annotations

import re

_OBJ = (r"(?:racks?|rack\s+rows?|shelves|shelving|shelf(?:\s+units?)?|boxes|cargo|pallets?|pallet\s+(?:stacks?|racks?)|obstacles?|walls?"
        r"|crates?|mezzanines?|partitions?|conveyors?(?:\s+belts?)?|containers?|stacks?|bins?|barriers?|fences?|pillars?|columns?"
        r"|totes?|dividers?|cages?|screens?|storage\s+units?|racking|conveyor\s+lines?|machines?\s+(?:cells?|lines?)|workstations?"
        r"|(?:loading\s+)?docks?|charging\s+(?:stations?|docks?|bays?)|chargers?|stairs|staircases?|ramps?"
        r"|(?:packing|sorting|picking|pick|work|packaging|staging)\s+(?:stations?|tables?|benches|areas?|cells?)|loading\s+(?:bays?|areas?|zones?)|charging\s+(?:areas?|zones?|corners?|points?|spots?))")  # set O: "the packing stations"  # set I: "the loading dock was moved 5 m east"
_CHANGED = (r"(?:taken\s+down|torn\s+down|torn\s+out|ripped\s+(?:out|down)|pulled\s+out|yanked\s+out|stripped\s+out|knocked\s+down|pulled\s+down|brought\s+in|moved|removed|gone|cleared(?:\s+out|\s+away)?"
            r"|put\s+up|built|installed|added|relocated|demolished|dismantled|rearranged|shifted|placed|taken\s+out|taken\s+away"
            r"|hauled\s+(?:away|off|out|in)|swapped(?:\s+out)?|replaced|erected|set\s+up|stacked\s+up|pushed\s+(?:back|aside)|blocked(?:\s+off)?|closed\s+off|opened\s+up"
            r"|shuffled(?:\s+around)?|reshuffled|reorgani[sz]ed|repositioned|realigned|rotated|turned\s+around"
            r"|extended|expanded|enlarged|widened|narrowed|shortened|lengthened|doubled|halved"
            r"|reconfigured|rebuilt|redone|reworked|re-?laid\s+out|walled\s+(?:off|up|in)|fenced\s+off|sealed\s+off|boarded\s+up|bricked\s+up|cordoned\s+off)")  # round 34 (set Z8): "the east mezzanine was walled off"  # issue 17, set G: "shelving ... got reconfigured"
_DID = (r"(?:tore|took|knocked|pulled|put|moved|removed|cleared|built|installed|dismantled|demolished|relocated|rearranged|added"
        r"|erected|set|hauled|shifted|stacked|brought|swapped|replaced|reorgani[sz]ed|reshuffled|reconfigured|rebuilt|reworked)")  # set Z: "we reorganised the east dock"

LAYOUT_FACTS = [
    # "<object> ... was taken down / are gone / have been cleared out"
    r"\b" + _OBJ + r"\b[^.;]{0,40}?\b(?:was|were|is|are|has\s+(?:just\s+|now\s+|recently\s+|finally\s+)?been|have\s+(?:just\s+|now\s+|recently\s+|finally\s+)?been|got|had\s+been)\s+(?:now\s+|just\s+|all\s+|finally\s+|since\s+)?"
    + _CHANGED + r"\b",
    # "lane 2 got blocked by new racking": a passage changed by an object
    r"\b(?:aisles?|lanes?|corridors?|passages?|paths?|routes?|docks?|zones?)\b[^.;]{0,20}?\b(?:is|are|was|were|got|has\s+been|have\s+been)\s+(?:now\s+)?"
    r"(?:blocked|closed|obstructed|narrowed|widened|opened\s+up|cleared|emptied)\b[^.;]{0,20}?\b(?:by|with|of|out\s+of)\s+(?:the\s+|some\s+|new\s+|its\s+|all\s+)?(?:[\w-]+\s+)?" + _OBJ + r"\b",
    # "<object> ... went up / came down / has gone"
    r"\b" + _OBJ + r"\b[^.;]{0,40}?\b(?:went|came|has\s+gone|have\s+gone|has\s+come|have\s+come)\s+(?:up|down|in(?:to)?|away|out)\b",
    # "pallets now block aisle 2": an object that blocks a passage
    r"\b" + _OBJ + r"\s+(?:now\s+|still\s+)?(?:block|blocks|obstruct|obstructs|narrow|narrows|close\s+off|closes\s+off)\s+(?:the\s+)?(?:aisles?|lanes?|corridors?|passages?|docks?)\b",
    # "we tore down the mezzanine", "the crew put up two new racks"
    r"\b(?:we|they|someone|somebody|crews?|staff|the\s+team|facilities|maintenance|workers?|operations|ops)(?:'ve|'d|\s+have|\s+had)?\s+(?:just\s+|finally\s+)?"
    + _DID + r"\s+(?:down\s+|up\s+|out\s+|away\s+|in\s+)?(?:the\s+|a\s+|some\s+|new\s+|\d+\s+|an?\s+extra\s+)?(?:[\w-]+\s+){0,2}" + _OBJ + r"\b",
    # "a new shelf unit in aisle 5", "an extra wall" (new physical objects)
    r"\b(?:a|an|the|two|\d+)\s+(?:new|extra|additional)\s+" + _OBJ + r"\b[^.;]{0,30}?\b(?:went|go|goes|is|are|was|were|has|have|got)\b",
    # issue 17, set D: an object that narrowed / blocked a passage ("the new conveyor narrowed aisle
    # 4"), a passage that now has an object ("aisle 6 now has a pallet wall"), the plan itself
    # said to have changed ("changed the floor plan", "the layout is different")
    r"\b" + _OBJ + r"\b[^.;]{0,30}?\b(?:narrowed|blocked|closed\s+off|obstructed|cut\s+off|split|took\s+over|now\s+blocks?|now\s+narrows?)\s+(?:the\s+)?(?:aisles?|lanes?|corridors?|passages?|docks?|zones?)\b",
    r"\b(?:aisles?|lanes?|corridors?|passages?|zones?)\s+(?:\w+\s+)?(?:now\s+)?(?:has|have|got|gained)\s+(?:a|an|new|some|two|\d+)\s+(?:new\s+)?(?:[\w-]+\s+)?" + _OBJ + r"\b",
    # (the subject word opens the match: a hit that opens with "change" is read as a scene switch)
    r"\b(?!to\b|please\b|and\b|then\b)\w+\s+(?:changed|altered|reshaped|modified|redrew|rearranged|reworked)\s+(?:the\s+)?(?:floor\s*plan|layout|floor\s+layout|site\s+plan|warehouse\s+layout)\b"
    r"|\b(?:floor\s*plan|layout)\s+(?:is|looks|has\s+been|was)\s+(?:now\s+)?(?:different|changed|altered|new|modified|redone)\b",
]

# issue 17, set F as a development set: a passage closed or opened as a fact ("the east dock is
# fenced off now", "aisle 2 reopened after maintenance", "dock 2 is open again"), and the layout
# said to have changed with a word between ("the layout there changed last week")
_PASSAGE = r"(?:aisles?|lanes?|corridors?|passages?|docks?|zones?|areas?|sections?|bays?|wings?|halls?|paths?|routes?|doors?|gates?)"
LAYOUT_FACTS += [
    r"\b" + _PASSAGE + r"\b[^.;]{0,30}?\b(?:fenced|cordoned|taped|sealed|walled|roped|closed|blocked|shut)\s+off\b",
    r"\b" + _PASSAGE + r"\b[^.;]{0,30}?\b(?:re-?opened|(?:is|are)\s+(?:now\s+)?open\s+again)\b",  # (a passage "closed for cleaning" is no layout change: set C's convention)
    r"\b(?:floor\s*plan|layout)\s+(?:\w+\s+){0,2}(?:changed|has\s+changed|was\s+changed|got\s+changed|is\s+different)\b",
]

# issue 17, set G: a passage closed with an obstacle standing in it ("Aisle 2 closed for
# maintenance (forklift parked there)") is blocked, a layout change; a closure alone ("closed for
# cleaning") stays no change (set C's convention)
_PARKED = r"(?:forklifts?|pallet\s+jacks?|trucks?|(?:scissor\s+)?lifts?|equipment|machinery|vehicles?|reach\s+trucks?|trailers?)"
LAYOUT_FACTS += [
    r"\b" + _PASSAGE + r"\b[^.;]{0,30}?\bclosed\b[^.;]{0,60}?\b" + _PARKED + r"\b[^.;]{0,20}?\b(?:parked|standing|stuck|sitting|left)\b",
]

# issue 17, set I: a passage itself narrowed, widened or moved ("aisle 3 got narrowed for the new
# conveyor"); a dock, charger or stair moved is in _OBJ
LAYOUT_FACTS += [
    r"\b(?:aisles?|lanes?|corridors?|passages?)\b[^.;]{0,15}?\b(?:is|are|was|were|got|has\s+been|have\s+been)\s+(?:now\s+)?(?:narrowed|widened|shortened|lengthened|moved|relocated)\b",
    # set J: an object parked across a passage, an object that fell over, and a moved dock or bay
    r"\b(?:" + _OBJ[3:-1] + r"|forklifts?|pallet\s+jacks?|trucks?|carts?)\b[^.;]{0,20}?\b(?:is|are|was|were|got)\s+(?:now\s+)?(?:parked|placed|standing|sitting|left|stuck)\s+(?:across|in|inside|blocking|at\s+the\s+(?:end|entrance)\s+of)\s+(?:the\s+)?(?:aisles?|lanes?|corridors?|passages?|docks?)\b",
    r"\b" + _OBJ + r"\b[^.;]{0,30}?\b(?:fell\s+over|fell\s+down|has\s+fallen|collapsed|toppled(?:\s+over)?|tipped\s+over)\b",
    r"\b(?:moved|relocated|shifted)\s+(?:the\s+|our\s+|two\s+|\d+\s+)?(?:loading\s+docks?|docks?|charging\s+(?:stations?|docks?|bays?)|chargers?|stairs|staircases?|ramps?|conveyors?|mezzanines?)\b",
    r"\bre-?(?:striped|marked|painted)\s+(?:the\s+)?floor\b",
]

# a layout said NOT to have changed: blanked before the change cues are read
_NEGATED = re.compile(
    r"\bnothing\s+(?:in\s+(?:the\s+)?(?:layout|floor\s*plan|scene|map)\s+|on\s+the\s+floor\s+|about\s+the\s+layout\s+)?(?:has\s+|have\s+)?(?:changed|moved|was\s+moved|is\s+different)\b[^.;]*"
    r"|\b(?:layout|floor\s*plan|scene|map)(?:'s|\s+is|\s+has|\s+was|\s+remains|\s+stays)?\s+(?:the\s+same|unchanged|as\s+before|untouched)[^.;]*"
    r"|\b(?:layout|floor\s*plan|scene|map)\s+(?:has|is|did|was)(?:\s+not|n't)\s+(?:been\s+)?(?:change|changed|altered|different)[^.;]*"
    r"|\bno\s+changes?\s+(?:to|in)\s+(?:the\s+)?(?:layout|floor\s*plan|scene|map)\b[^.;]*")


def drop_negated(t: str) -> str:
    """``t`` with "nothing in the layout changed", "the layout has not changed", "no changes to the
    floor plan" blanked (a negated change is no change)."""
    return _NEGATED.sub(" ", t)


# issue 17, set K as a development set: objects piled across a passage ("pallets are stacked
# across aisle 7 now"), re-racking ("they've re-racked half of it"), and the twin said to be out of
# date ("the floor isn't what the twin has")
LAYOUT_FACTS += [
    r"\b" + _OBJ + r"\b[^.;]{0,20}?\b(?:is|are|was|were|got|have\s+been|has\s+been)\s+(?:now\s+)?(?:piled|stacked|heaped|lined\s+up|stored|staged)\s+(?:up\s+)?(?:across|in|along|inside|into|blocking)\s+(?:the\s+)?(?:middle\s+of\s+)?(?:(?:main|central|north|south|east|west|back|front|first|last)\s+)?" + _PASSAGE + r"\b",
    r"\bre-?rack(?:ed|ing)?\b|\bre-?shelv(?:ed|ing)\b",
    r"\b(?:floor|warehouse|site|layout|building)\s+(?:isn'?t|is\s+not|no\s+longer|doesn'?t|does\s+not)\s+(?:what|like|look\s+like|match|matches|the\s+same\s+as)\s+(?:what\s+)?(?:the\s+|our\s+)?(?:twin|model|scan|map|digital\s+twin)\b"
    r"|\b(?:twin|scan|model|map)\s+(?:is\s+|got\s+)?(?:out\s+of\s+date|outdated|stale|no\s+longer\s+(?:matches|accurate|right|current))\b",
]


# issue 17, set M as a development set: a passage full of objects or no longer drivable ("aisle 6 is
# full of pallets now and can't be driven"), and a new object that runs through a space ("the new
# conveyor line runs straight through the middle of the hall")
LAYOUT_FACTS += [
    r"\b" + _PASSAGE + r"\b[^.;]{0,15}?\b(?:is|are|was|were)\s+(?:now\s+)?(?:full\s+of|filled\s+with|packed\s+with|crammed\s+with|stacked\s+with|piled\s+with|cluttered\s+with|jammed\s+with)\s+(?:the\s+|some\s+|new\s+)?(?:[\w-]+\s+)?" + _OBJ + r"\b",
    r"\b" + _PASSAGE + r"\b[^.;]{0,40}?\b(?:can'?t|cannot|can\s+no\s+longer|could\s+not|couldn'?t)\s+be\s+(?:driven|used|passed|crossed|navigated|entered)\b",
    r"\b(?:a|an|the)\s+new\s+" + _OBJ + r"\b[^.;]{0,30}?\b(?:runs?|cuts?|stands?|sits?|crosses|spans?|takes\s+up|splits?)\b",
]

# issue 17, set N: an area that now covers part of a passage ("the forklift staging area now covers
# the west end of aisle 7", "a new packing station now takes up half of aisle 2")
LAYOUT_FACTS += [
    r"\bnow\s+(?:covers|occupies|takes\s+up|fills|spans|blocks|eats\s+into)\b[^.;]{0,30}?\b" + _PASSAGE + r"\b",
    r"\bnew\s+[\w-]+(?:\s+[\w-]+)?\s+(?:now\s+)?(?:covers|occupies|takes\s+up|fills|spans)\b",
]
LAYOUT_FACTS += [  # set O: "Night shift relocated the packing stations along aisle 5"
    r"\b(?:night|day|morning|evening|weekend|late|early)\s+(?:shift|crew|team)\s+(?:has\s+|have\s+)?" + _DID + r"\s+(?:down\s+|up\s+|out\s+|away\s+)?(?:the\s+|a\s+|some\s+|\d+\s+)?(?:[\w-]+\s+){0,2}" + _OBJ + r"\b",
]

# issue 17, set Q: "aisle 7 has been full of pallets since this morning", "the loading bay doors are
# bricked up for good now", "the north door has been walled up"
LAYOUT_FACTS += [
    r"\b" + _PASSAGE + r"\b[^.;]{0,15}?\b(?:has|have)\s+been\s+(?:full\s+of|filled\s+with|packed\s+with|blocked\s+(?:by|with))\s+(?:the\s+|some\s+)?(?:[\w-]+\s+)?" + _OBJ + r"\b",
    r"\b(?:doors?|doorways?|gates?|entrances?|exits?|openings?|shutters?|" + _PASSAGE[3:-1] + r")\b[^.;]{0,20}?\b(?:is|are|was|were|has\s+been|have\s+been|got)\s+(?:now\s+)?(?:bricked|walled|boarded|sealed|blocked|fenced)\s+(?:up|off|over|in)\b",
]

# issue 17, set S: "the dock area got a new conveyor line", "New racking in the north half of wh_c."
LAYOUT_FACTS += [
    r"\b(?:" + _PASSAGE[3:-1] + r"|area|floor|hall|warehouse|site)\b[^.;]{0,20}?\b(?:got|gets|has\s+got|received|gained|now\s+has)\s+(?:a\s+|an\s+|some\s+)?new\s+(?:[\w-]+\s+)?" + _OBJ + r"\b",
    r"(?:^|[.;!?]\s+)new\s+(?:[\w-]+\s+)?" + _OBJ + r"\s+(?:in|on|at|along|across|near|by)\b",
]

# issue 17, set V: "the forklifts parked in aisle 2 are staying permanently"
LAYOUT_FACTS += [
    r"\b(?:" + _OBJ[3:-1] + r"|forklifts?|pallet\s+jacks?|trucks?|carts?|" + _PARKED[3:-1] + r")\b[^.;]{0,30}?\b(?:are|is)\s+(?:now\s+)?(?:staying|there|here)\s+(?:permanently|for\s+good|to\s+stay)\b",
]

# issue 17, set X: a noun phrase with a participle opening its sentence ("Two racks removed near dock B.")
LAYOUT_FACTS += [
    r"(?:^|[.;!?]\s+)(?:\d+|a\s+few|some|the|new|extra)\s+(?:[\w-]+\s+)?" + _OBJ + r"\s+(?:removed|moved|added|relocated|taken\s+out|torn\s+(?:down|out)|installed|gone|cleared|shifted)\b",
]


# issue 17, round 29 (sets Z, Z2, Z3): an object blocking a passage in the progressive ("pallets are
# blocking aisle 2"), new objects that stand somewhere ("new pallets stacked in aisle 6"), objects
# that moved with no auxiliary ("racks in zone B shifted"), the layout "got reshuffled", a passage
# itself reconfigured ("forklift lane reconfigured") and a passage walled off after a long clause
LAYOUT_FACTS += [
    r"\b" + _OBJ + r"\s+(?:are|is)\s+(?:now\s+|still\s+)?(?:blocking|obstructing|narrowing|closing\s+off|filling)\s+(?:the\s+)?(?:middle\s+of\s+)?" + _PASSAGE + r"\b",
    r"(?:^|[.;!?]\s+)(?:new|extra|more|some)\s+(?:[\w-]+\s+)?" + _OBJ + r"\s+(?:stacked|piled|placed|put|parked|standing|sitting|left|dumped|staged|installed)\b",
    r"\b" + _OBJ + r"\s+(?:in|on|at|along|near|by)\s+(?:the\s+)?(?:[\w-]+\s+){1,3}?(?:shifted|moved|relocated|removed|rearranged|reshuffled|reorgani[sz]ed)\b",
    r"\b(?:floor\s*plan|layout)\s+(?:\w+\s+){0,2}(?:got|has\s+been|have\s+been|was|is)\s+(?:now\s+)?(?:reshuffled|shuffled(?:\s+around)?|rearranged|reorgani[sz]ed|reconfigured|reworked|redone|modified|altered)\b",
    r"(?:^|[.;!?]\s+)(?:[\w-]+\s+)?(?:aisles?|lanes?|corridors?|passages?|docks?|zones?)\s+(?:\d+\s+)?(?:was\s+|got\s+|has\s+been\s+)?(?:reconfigured|rearranged|reorgani[sz]ed|relocated|rebuilt|reworked)\b",
    r"\b" + _PASSAGE + r"\b[^.;]{0,30}?\bclosed\b[^.;]{0,30}?\b(?:walled|fenced|cordoned|sealed|boarded|bricked)\s+(?:off|up)\b",
]

# issue 17, round 31 (set Z5): "aisle 5 is blocked by a forklift now" (a vehicle standing in a passage)
LAYOUT_FACTS += [
    r"\b" + _PASSAGE + r"\b[^.;]{0,20}?\b(?:is|are|was|were|got|has\s+been|have\s+been)\s+(?:now\s+)?(?:blocked|obstructed)\s+(?:by|with)\s+(?:a\s+|an\s+|the\s+|some\s+|two\s+|\d+\s+)?(?:parked\s+|broken[- ]down\s+)?" + _PARKED + r"\b",
]


# sixth stop (sets Z14, Z16, Z17 as development sets): layout facts with other verbs: "a new pallet zone
# in the middle of wh_a", "the forklift lane in aisle 2 is closed now", "pallets are now blocking the
# east cross-aisle", "a new conveyor now cuts across aisle 2", "the charging station moved to the north
# wall", "after the rack rebuild"
LAYOUT_FACTS += [
    r"\b(?:new|extra|additional|temporary)\s+(?:\w+\s+)?(?:" + _OBJ + r"|zone|area|lane|wall|obstacle|cage|fence)s?\s+(?:in|along|across|at|near|by|blocks?|now|went\s+in|is\s+in|are\s+in|was\s+added|were\s+added)\b",
    r"\b(?:lane|aisle|cross-aisle|corridor|passage|passageway|walkway|gangway)s?\b[^.;]{0,30}?\b(?:is|are)\s+(?:now\s+)?(?:closed|blocked|shut|obstructed)\b",
    r"\b" + _OBJ + r"\s+(?:(?:are|is)\s+)?(?:now\s+)?(?:blocking|blocks?|cuts?\s+across|cutting\s+across|obstructs?|obstructing)\b",
    r"\b" + _OBJ + r"\s+(?:\w+\s+){0,2}?moved\s+(?:to|over|across|into)\b",
    r"\b(?:rack|racking|shelf|shelving|layout|aisle|floor)\s+(?:rebuild|rearrangement|reshuffle|reconfiguration|relocation|refit|overhaul)s?\b",
]

# seventh stop (set Z28 as a development set): a jam or blockage standing in a passage ("a pallet jam in
# the third aisle that isn't going away", "a pile-up blocks lane 4")
LAYOUT_FACTS += [
    r"\b(?:jam|pile-?up|blockage|obstruction|spill|logjam)s?\s+(?:\w+\s+){0,3}?(?:in|across|along|inside|blocking|at)\s+(?:the\s+)?(?:\w+\s+)?" + _PASSAGE + r"\b",
]
