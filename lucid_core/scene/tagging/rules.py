"""Keyword evidence and material descriptions of the embedded tagger.

Material words ("steel", "timber", "cardboard") are strong evidence; object words ("rack",
"pallet", "carton") weaker, because a pallet may be plastic and a shelf may be wood. Weights were
set from general warehouse knowledge, not fitted to the evaluation list.
"""

from __future__ import annotations

from lucid_core.scene.materials import SYNONYMS

MATERIAL_WORD = 4.0  # an explicit material name outweighs any object prior
OBJECT_WORD = 1.5

# object nouns -> (ITU id, weight)
OBJECT_WORDS: dict[str, tuple[str, float]] = {}
for words, mat, w in [
    ("rack racks racking upright uprights beam beams girder rafter rafters truss purlin joist", "metal", 1.5),
    ("forklift forklifts reach stacker amr agv robot robots tugger transporter cart trolley dolly vehicle carter "
     "lidar jack pallet_jack handtruck hand truck conveyor roller rollers motor", "metal", 1.5),
    ("drum barrel keg canister cylinder tank extinguisher hydrant sprinkler pipe pipes duct ducts hvac vent "
     "bollard railing rail rails guardrail fence fencing cage ladder stair stairs mezzanine grating grate "
     "cabinet locker lockers shutter rollup roll sectional hinge bracket bolt bolts nut screw mullion "
     "light lights lamp lighting highbay luminaire fixture fixtures sign_post post posts wire mesh chain hook "
     "container shipping_container machine machinery compressor generator charger charging dock_leveler leveler "
     "scale toolbox tool tools workbench shelving", "metal", 1.2),
    ("door doors gate", "metal", 0.9),
    ("frame frames deck_frame", "metal", 0.7),
    ("roof roofing", "metal", 1.0),
    ("shelf shelves", "metal", 0.6),
    ("pallet pallets palette palettes skid skids", "wood", 1.5),
    ("plank planks board boards batten battens beam_wood deck decking stringer", "wood", 0.8),
    ("box boxes carton cartons parcel parcels package packages shipper mailer", "chipboard", 1.5),
    ("tote totes bin bins crate_plastic bucket buckets jerrycan cone cones tray trays basket baskets chair chairs "
     "stool seat bag bags wrap film stretch tarp", "vinyl_tile", 1.0),
    ("crate crates", "vinyl_tile", 0.7),
    ("desk desks table tables worktop countertop counter laminate furniture bookshelf bookcase", "chipboard", 1.0),
    ("floor floors flooring slab slabs pavement ground_slab foundation footing plinth curb kerb ramp", "concrete", 1.2),
    ("wall walls tiltup tilt panel_wall retaining barrier jersey", "concrete", 1.0),
    ("pillar pillars column columns pilaster pier", "concrete", 1.4),
    ("partition partitions stud", "plasterboard", 1.2),
    ("ceiling ceilings", "ceiling_board", 1.3),
    ("window windows pane panes glazing glazed skylight clerestory windshield screen monitor display mirror",
     "glass", 1.5),
    ("road parking driveway apron yard lot", "asphalt_concrete", 1.2),
    ("tile tiles", "vinyl_tile", 0.5),
    ("rug mat mats", "carpet_tile", 1.0),
    ("grass lawn field terrain landscape garden", "medium_dry_ground", 1.2),
]:
    for word in words.split():
        OBJECT_WORDS.setdefault(word.replace("_", " "), (mat, w))

# material synonyms of the canonicaliser (one word, or two-word phrases such as "particle board"
# matched as bigrams) are strong evidence
MATERIAL_WORDS: dict[str, str] = {k: v for k, v in SYNONYMS.items() if k.count(" ") <= 1}
MATERIAL_WORDS.update({
    "steel": "metal", "metal": "metal", "iron": "metal", "aluminium": "metal", "aluminum": "metal",
    "galvanized": "metal", "chrome": "metal", "wooden": "wood", "wood": "wood", "timber": "wood",
    "cardboard": "chipboard", "corrugated": "chipboard", "paper": "chipboard", "kraft": "chipboard",
    "plastic": "vinyl_tile", "plastics": "vinyl_tile", "hdpe": "vinyl_tile", "pvc": "vinyl_tile",
    "polypropylene": "vinyl_tile", "rubber": "vinyl_tile", "foam": "vinyl_tile", "styrofoam": "vinyl_tile",
    "concrete": "concrete", "cement": "concrete", "glass": "glass", "brick": "brick", "bricks": "brick",
    "drywall": "plasterboard", "gypsum": "plasterboard", "plaster": "plasterboard", "plasterboard": "plasterboard",
    "plywood": "plywood", "ply": "plywood", "osb": "chipboard", "mdf": "chipboard", "particle": "chipboard",
    "chipboard": "chipboard", "particleboard": "chipboard", "carpet": "carpet_tile", "vinyl": "vinyl_tile",
    "linoleum": "vinyl_tile", "marble": "marble", "granite": "marble", "stone": "marble",
    "asphalt": "asphalt_concrete", "tarmac": "asphalt_concrete", "mineral": "ceiling_board",
    "acoustic": "ceiling_board", "acrylic": "glass", "plexiglass": "glass", "perspex": "glass",
    "polycarbonate": "glass", "soil": "medium_dry_ground", "dirt": "medium_dry_ground", "sand": "very_dry_ground",
    "mud": "wet_ground", "stainless": "metal", "sheet": "metal", "wire": "metal",
})
# "ply"/"sheet"/"wire"/"mesh" are ambiguous as whole words; keep them weaker than true material names
WEAK_MATERIAL_WORDS = {"sheet": 1.0, "wire": 1.5, "ply": 2.0, "corrugated": 1.0, "particle": 2.5, "mineral": 2.0,
                       "acoustic": 1.5, "stone": 2.0, "paper": 2.0}

# Descriptions the sentence embedder compares path text with (the embedded analogue of the
# VLM's knowledge of what objects are made of).
DESCRIPTIONS: dict[str, list[str]] = {
    "metal": ["steel metal object", "steel pallet rack upright frame and beams", "forklift truck vehicle",
              "mobile robot AMR", "metal door, roller shutter", "steel drum barrel", "aluminium window frame",
              "metal light fixture", "sheet metal roof deck", "steel cabinet locker", "wire mesh shelf"],
    "wood": ["wooden pallet", "timber planks and boards", "wood shelf deck", "wooden object"],
    "chipboard": ["cardboard box carton", "corrugated cardboard shipping box", "particle board panel",
                  "laminate office desk"],
    "vinyl_tile": ["plastic crate tote bin", "plastic object", "plastic chair", "vinyl floor covering sheet"],
    "concrete": ["concrete floor slab", "concrete wall", "concrete pillar column", "cement structure"],
    "brick": ["brick wall masonry"],
    "plasterboard": ["drywall plasterboard partition wall", "gypsum board interior wall"],
    "ceiling_board": ["suspended ceiling tiles", "mineral fibre ceiling panel"],
    "glass": ["glass window pane", "glazing panel", "glass partition"],
    "plywood": ["plywood crate", "plywood sheet"],
    "carpet_tile": ["carpet floor tiles", "office carpet"],
    "marble": ["marble stone floor", "granite countertop"],
    "asphalt_concrete": ["asphalt road parking lot"],
    "very_dry_ground": ["dry sand ground"],
    "medium_dry_ground": ["soil ground terrain grass"],
    "wet_ground": ["wet mud ground"],
}

# Thumbnail colour prototypes (r, g, b) per material, a tie-breaker only.
COLOR_PROTOTYPES: dict[str, list[tuple[float, float, float]]] = {
    "metal": [(0.55, 0.57, 0.6), (0.88, 0.4, 0.08), (0.1, 0.25, 0.6), (0.95, 0.75, 0.1), (0.3, 0.32, 0.35)],
    "wood": [(0.72, 0.58, 0.38), (0.6, 0.45, 0.3)],
    "chipboard": [(0.65, 0.5, 0.32), (0.8, 0.7, 0.52)],
    "vinyl_tile": [(0.15, 0.3, 0.65), (0.8, 0.15, 0.1), (0.2, 0.55, 0.25), (0.12, 0.12, 0.14)],
    "concrete": [(0.62, 0.61, 0.58)],
    "brick": [(0.6, 0.28, 0.2)],
    "plasterboard": [(0.92, 0.92, 0.89)],
    "ceiling_board": [(0.95, 0.95, 0.93)],
    "glass": [(0.8, 0.9, 0.93)],
    "plywood": [(0.82, 0.68, 0.47)],
    "carpet_tile": [(0.3, 0.32, 0.38)],
    "marble": [(0.85, 0.85, 0.82)],
    "asphalt_concrete": [(0.2, 0.2, 0.2)],
}


def keyword_scores(tokens: list[list[str]], candidates: list[str]) -> dict[str, float]:
    """Evidence per candidate from path tokens.

    Position weight: file-name words 1.0, the parent folder 0.8, further folders 0.5. Each distinct
    word counts once, at its best position (folder names repeated in the file name are one piece of
    evidence, not two). A two-word phrase that is known ("pallet jack") consumes its words. The last
    object word of the file name (the head noun of an English compound: a "ceiling lamp" is a
    lamp) weighs 1.3x.
    """
    cand = set(candidates)
    best: dict[tuple[str, str], float] = {}  # (kind, word) -> weight
    n = len(tokens)
    for ci, comp in enumerate(tokens):
        depth = n - 1 - ci
        wpos = 1.0 if depth == 0 else (0.8 if depth == 1 else 0.5)
        i = 0
        obj_hits = []
        while i < len(comp):
            bigram = comp[i] + " " + comp[i + 1] if i + 1 < len(comp) else None
            if bigram and (bigram in OBJECT_WORDS or bigram in MATERIAL_WORDS):
                words, i = [bigram], i + 2
            else:
                words, i = [comp[i]], i + 1
            for w in words:
                if w in MATERIAL_WORDS:
                    k = ("m", w)
                    best[k] = max(best.get(k, 0.0), wpos)
                elif w in OBJECT_WORDS:
                    obj_hits.append(w)
                    k = ("o", w)
                    best[k] = max(best.get(k, 0.0), wpos)
        if depth == 0 and obj_hits:
            best[("o", obj_hits[-1])] = best[("o", obj_hits[-1])] * 1.3
    score = {m: 0.0 for m in candidates}
    for (kind, w), wpos in best.items():
        if kind == "m":
            m = MATERIAL_WORDS[w]
            m = {"floorboard": "wood", "clear_acrylic": "glass"}.get(m, m)
            if m in cand:
                score[m] += wpos * WEAK_MATERIAL_WORDS.get(w, MATERIAL_WORD)
        else:
            m, wt = OBJECT_WORDS[w]
            if m in cand:
                score[m] += wpos * wt
    return score
