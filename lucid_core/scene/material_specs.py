"""One record per ITU radio material: everything LUCID knows about it besides sionna-rt's own
ITU-R P.2040 parameters (``lucid_core.scene.materials`` reads those from sionna-rt).

A ``MaterialSpec`` carries the words a person or a model uses for the material (the
canonicaliser's synonyms), the keyword evidence and object priors of the embedded tagger, the
sentences its embedder compares asset paths with, the thumbnail colour prototypes, the slab
thickness of the Mitsuba export, the fallback class where sionna-rt leaves the material undefined
below 100 GHz, and whether a tagger may answer it at all. Every per-material table of the scene
stage is derived from ``MATERIALS`` on demand (``synonyms()``, ``thickness_m()``, ...), so adding
or changing a material is one ``register(MaterialSpec(...))`` call and nothing else: the rules,
the embedding and colour backends and the exporter read the registry when they run.

The id must be one sionna-rt defines (``all_itu_materials()``): the export names the BSDF
``itu-radio-material`` of that type, and sionna-rt has no other. ``register`` checks nothing
against sionna-rt so that importing this module stays free of it; the catalogue does
(``itu_catalogue`` lists sionna-rt's ids, and a spec only adds knowledge to one of them).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Set
from dataclasses import dataclass, field
from typing import Callable, Iterator, Optional

RGB = tuple[float, float, float]


@dataclass(frozen=True)
class MaterialSpec:
    """What LUCID knows about one ITU material ``id`` (sionna-rt's name, e.g. ``"concrete"``).

    ``synonyms``: free-form words and phrases that mean this material ("steel", "drywall"); the
    canonicaliser maps them to ``id``, and those of at most two words are also keyword evidence of
    the embedded tagger. ``keywords``: extra single words that are evidence for the material in an
    asset path but too loose to be an answer ("sheet", "corrugated"). ``keyword_weights``: the
    weight of a keyword or synonym that is weaker than a true material name (default
    ``rules.MATERIAL_WORD``). ``object_words``: (space-separated object nouns, weight) groups, the
    prior that an object is made of this material ("pallet" -> wood, 1.5); ``_`` in a noun is a
    space (a two-word noun). ``descriptions``: sentences the embedder compares the path phrase with
    (empty: the id with spaces). ``colour_prototypes``: thumbnail mean colours (r, g, b in [0, 1]),
    a tie-breaker. ``thickness_m``: slab thickness of the export, metres (None: the exporter's
    default). ``fallback``: the id answered instead where this one is not valid at the frequency.
    ``taggable``: False for a material no asset is made of (``vacuum``).
    """

    id: str
    synonyms: tuple[str, ...] = ()
    keywords: tuple[str, ...] = ()
    keyword_weights: Mapping[str, float] = field(default_factory=dict)
    object_words: tuple[tuple[str, float], ...] = ()
    descriptions: tuple[str, ...] = ()
    colour_prototypes: tuple[RGB, ...] = ()
    thickness_m: Optional[float] = None
    fallback: Optional[str] = None
    taggable: bool = True


MATERIALS: dict[str, MaterialSpec] = {}
_derived: dict[str, object] = {}  # table name -> table, emptied on every change of MATERIALS
_version = 0


def register(spec: MaterialSpec, *, replace: bool = False) -> MaterialSpec:
    """Add ``spec`` to ``MATERIALS`` (or, with ``replace``, put it in place of the record of the
    same id). Raises ``ValueError`` for an id already registered, or for a synonym, keyword or
    object word that another material already claims: one word means one material, whatever the
    order of registration."""
    global _version
    if spec.id in MATERIALS and not replace:
        raise ValueError(f"material {spec.id!r} is already registered (replace=True to change it)")
    if spec.thickness_m is not None and not spec.thickness_m > 0:
        raise ValueError(f"material {spec.id!r}: thickness_m must be > 0 m, got {spec.thickness_m}")
    others = [s for s in MATERIALS.values() if s.id != spec.id]
    for kind, words in (("synonym", _synonym_words), ("keyword", _keyword_words), ("object word", _object_nouns)):
        mine = set(words(spec))
        for other in others:
            clash = mine & set(words(other))
            if clash:
                raise ValueError(f"material {spec.id!r}: {kind} {sorted(clash)[0]!r} already means {other.id!r}")
    MATERIALS[spec.id] = spec
    _version += 1
    _derived.clear()
    return spec


def unregister(material_id: str) -> MaterialSpec:
    """Remove and return the record of ``material_id`` (``KeyError`` when there is none)."""
    global _version
    spec = MATERIALS.pop(material_id)
    _version += 1
    _derived.clear()
    return spec


def registry_version() -> int:
    """A counter that changes with every ``register``/``unregister``: part of the cache keys of
    what is computed from the registry (e.g. the description embeddings)."""
    return _version


def digest() -> str:
    """16 hex digits of SHA-256 over every record's content: part of the tag cache key, so a
    changed synonym or description re-tags instead of serving answers of the old rules."""
    def build():
        rows = [[s.id, list(s.synonyms), list(s.keywords), sorted(s.keyword_weights.items()),
                 [list(g) for g in s.object_words], list(s.descriptions), [list(c) for c in s.colour_prototypes],
                 s.thickness_m, s.fallback, s.taggable] for s in sorted(MATERIALS.values(), key=lambda s: s.id)]
        return hashlib.sha256(json.dumps(rows).encode()).hexdigest()[:16]
    return _table("digest", build)


def _synonym_words(s: MaterialSpec) -> tuple[str, ...]:
    return s.synonyms


def _keyword_words(s: MaterialSpec) -> tuple[str, ...]:
    # synonyms of one or two words are matched as path words / bigrams as well
    return tuple(w for w in s.synonyms if w.count(" ") <= 1) + s.keywords


def _object_nouns(s: MaterialSpec) -> tuple[str, ...]:
    return tuple(w.replace("_", " ") for words, _ in s.object_words for w in words.split())


def _table(name: str, build: Callable[[], object]):
    t = _derived.get(name)
    if t is None:
        t = _derived[name] = build()
    return t


# --- the tables the consumers read (built from MATERIALS, cached until it changes) -------------


def synonyms() -> dict[str, str]:
    """Free-form word or phrase -> ITU id (the canonicaliser's vocabulary besides the ids)."""
    return _table("synonyms", lambda: {w: s.id for s in MATERIALS.values() for w in s.synonyms})


def keyword_words() -> dict[str, str]:
    """Path word or bigram -> ITU id: strong evidence of the embedded tagger's keyword rules."""
    return _table("keyword_words", lambda: {w: s.id for s in MATERIALS.values() for w in _keyword_words(s)})


def keyword_weights() -> dict[str, float]:
    """Keyword -> weight, for the keywords weaker than a true material name."""
    return _table("keyword_weights", lambda: {w: float(x) for s in MATERIALS.values()
                                              for w, x in s.keyword_weights.items()})


def object_words() -> dict[str, tuple[str, float]]:
    """Object noun -> (ITU id, weight): the object priors of the keyword rules."""
    def build():
        out: dict[str, tuple[str, float]] = {}
        for s in MATERIALS.values():
            for words, w in s.object_words:
                for word in words.split():
                    out.setdefault(word.replace("_", " "), (s.id, float(w)))
        return out
    return _table("object_words", build)


def descriptions() -> dict[str, list[str]]:
    """ITU id -> sentences for the embedder (only the materials that have some)."""
    return _table("descriptions", lambda: {s.id: list(s.descriptions) for s in MATERIALS.values() if s.descriptions})


def colour_prototypes() -> dict[str, list[RGB]]:
    """ITU id -> thumbnail colour prototypes (only the materials that have some)."""
    return _table("colours", lambda: {s.id: list(s.colour_prototypes) for s in MATERIALS.values()
                                      if s.colour_prototypes})


def thickness_m() -> dict[str, float]:
    """ITU id -> slab thickness of the export, metres (only the materials that set one)."""
    return _table("thickness", lambda: {s.id: float(s.thickness_m) for s in MATERIALS.values()
                                        if s.thickness_m is not None})


def fallbacks() -> dict[str, str]:
    """ITU id -> the id answered where it is undefined at the frequency."""
    return _table("fallbacks", lambda: {s.id: s.fallback for s in MATERIALS.values() if s.fallback})


def non_taggable() -> frozenset[str]:
    """Ids no tagger may answer."""
    return _table("non_taggable", lambda: frozenset(s.id for s in MATERIALS.values() if not s.taggable))


class LiveTable(Mapping):
    """A read-only mapping that always shows the current derived table ``build()``: the old
    module-level names (``SYNONYMS``, ``MATERIAL_THICKNESS_M``, ...) stay importable and never go
    stale after a ``register``."""

    def __init__(self, build: Callable[[], Mapping]):
        self._build = build

    def __getitem__(self, key):
        return self._build()[key]

    def __iter__(self) -> Iterator:
        return iter(self._build())

    def __len__(self) -> int:
        return len(self._build())

    def __repr__(self) -> str:
        return f"LiveTable({self._build()!r})"


class LiveSet(Set):
    """A read-only set that always shows the current ``build()`` (``NON_TAGGABLE``)."""

    def __init__(self, build: Callable[[], Set]):
        self._build = build

    def __contains__(self, x) -> bool:
        return x in self._build()

    def __iter__(self) -> Iterator:
        return iter(self._build())

    def __len__(self) -> int:
        return len(self._build())


# --- the catalogue: one record per ITU material of sionna-rt -----------------------------------
# Thicknesses: typical warehouse builds (concrete floor/walls, steel racks and cladding, wooden
# pallets, glazing, plasterboard partitions, chipboard/plywood boxes). Keyword and object weights
# were set from general warehouse knowledge, not fitted to the evaluation list. Cardboard is
# cellulose fibre board; ITU has no paper class, chipboard (pressed wood fibre, eta_r 2.58) is the
# nearest. PVC is the one polymer with an ITU class valid at 5.8 GHz (vinyl tile), so plastics map
# there. floorboard (50-100 GHz+) and clear_acrylic (110-330 GHz) fall back to the physically
# nearest class valid below 100 GHz.

for _spec in (
    MaterialSpec(
        "metal",
        synonyms=(
            "metal", "metallic", "steel", "iron", "aluminum", "aluminium", "alu", "galvanized", "galvanised",
            "stainless", "copper", "tin", "chrome", "sheet metal", "corrugated steel", "brass", "zinc",
        ),
        keywords=("sheet", "wire"),
        keyword_weights={"sheet": 1.0, "wire": 1.5},
        object_words=(
            ("rack racks racking upright uprights beam beams girder rafter rafters truss purlin joist", 1.5),
            (
                "forklift forklifts reach stacker amr agv robot robots tugger transporter cart trolley dolly "
                "vehicle carter lidar jack pallet_jack handtruck hand truck conveyor roller rollers motor",
                1.5),
            (
                "drum barrel keg canister cylinder tank extinguisher hydrant sprinkler pipe pipes duct ducts hvac "
                "vent bollard railing rail rails guardrail fence fencing cage ladder stair stairs mezzanine "
                "grating grate cabinet locker lockers shutter rollup roll sectional hinge bracket bolt bolts nut "
                "screw mullion light lights lamp lighting highbay luminaire fixture fixtures sign_post post posts "
                "wire mesh chain hook container shipping_container machine machinery compressor generator charger "
                "charging dock_leveler leveler scale toolbox tool tools workbench shelving",
                1.2),
            ("door doors gate", 0.9),
            ("frame frames deck_frame", 0.7),
            ("roof roofing", 1.0),
            ("shelf shelves", 0.6),
        ),
        descriptions=(
            "steel metal object", "steel pallet rack upright frame and beams", "forklift truck vehicle",
            "mobile robot AMR", "metal door, roller shutter", "steel drum barrel", "aluminium window frame",
            "metal light fixture", "sheet metal roof deck", "steel cabinet locker", "wire mesh shelf",
        ),
        colour_prototypes=(
            (0.55, 0.57, 0.6), (0.88, 0.4, 0.08), (0.1, 0.25, 0.6), (0.95, 0.75, 0.1), (0.3, 0.32, 0.35),
        ),
        thickness_m=0.002,
    ),
    MaterialSpec(
        "concrete",
        synonyms=("concrete", "cement", "reinforced concrete", "screed"),
        object_words=(
            ("floor floors flooring slab slabs pavement ground_slab foundation footing plinth curb kerb ramp", 1.2),
            ("wall walls tiltup tilt panel_wall retaining barrier jersey", 1.0),
            ("pillar pillars column columns pilaster pier", 1.4),
        ),
        descriptions=("concrete floor slab", "concrete wall", "concrete pillar column", "cement structure"),
        colour_prototypes=((0.62, 0.61, 0.58),),
        thickness_m=0.2,
    ),
    MaterialSpec(
        "brick",
        synonyms=("brick", "bricks", "masonry", "clay brick"),
        descriptions=("brick wall masonry",),
        colour_prototypes=((0.6, 0.28, 0.2),),
        thickness_m=0.1,
    ),
    MaterialSpec(
        "marble",
        synonyms=("marble", "stone", "granite"),
        keyword_weights={"stone": 2.0},
        descriptions=("marble stone floor", "granite countertop"),
        colour_prototypes=((0.85, 0.85, 0.82),),
        thickness_m=0.03,
    ),
    MaterialSpec(
        "asphalt_concrete",
        synonyms=("asphalt", "asphalt concrete", "tarmac", "bitumen"),
        object_words=(("road parking driveway apron yard lot", 1.2),),
        descriptions=("asphalt road parking lot",),
        colour_prototypes=((0.2, 0.2, 0.2),),
        thickness_m=0.05,
    ),
    MaterialSpec(
        "plasterboard",
        synonyms=("plasterboard", "plaster board", "drywall", "gypsum", "gypsum board", "plaster", "sheetrock"),
        object_words=(("partition partitions stud", 1.2),),
        descriptions=("drywall plasterboard partition wall", "gypsum board interior wall"),
        colour_prototypes=((0.92, 0.92, 0.89),),
        thickness_m=0.0125,
    ),
    MaterialSpec(
        "ceiling_board",
        synonyms=(
            "ceiling board", "ceiling tile", "ceiling panel", "acoustic tile", "mineral fibre", "mineral fiber",
        ),
        keywords=("mineral", "acoustic"),
        keyword_weights={"mineral": 2.0, "acoustic": 1.5},
        object_words=(("ceiling ceilings", 1.3),),
        descriptions=("suspended ceiling tiles", "mineral fibre ceiling panel"),
        colour_prototypes=((0.95, 0.95, 0.93),),
        thickness_m=0.015,
    ),
    MaterialSpec(
        "chipboard",
        synonyms=(
            "chipboard", "particle board", "particleboard", "mdf", "fibreboard", "fiberboard", "osb", "cardboard",
            "carton", "paperboard", "paper", "corrugated cardboard", "kraft",
        ),
        keywords=("corrugated", "particle"),
        keyword_weights={"corrugated": 1.0, "particle": 2.5, "paper": 2.0},
        object_words=(
            ("box boxes carton cartons parcel parcels package packages shipper mailer", 1.5),
            ("desk desks table tables worktop countertop counter laminate furniture bookshelf bookcase", 1.0),
        ),
        descriptions=(
            "cardboard box carton", "corrugated cardboard shipping box", "particle board panel",
            "laminate office desk",
        ),
        colour_prototypes=((0.65, 0.5, 0.32), (0.8, 0.7, 0.52)),
        thickness_m=0.018,
    ),
    MaterialSpec(
        "plywood",
        synonyms=("plywood", "ply wood"),
        keywords=("ply",),
        keyword_weights={"ply": 2.0},
        descriptions=("plywood crate", "plywood sheet"),
        colour_prototypes=((0.82, 0.68, 0.47),),
        thickness_m=0.018,
    ),
    MaterialSpec(
        "wood",
        synonyms=("wood", "wooden", "timber", "lumber", "pine", "oak", "hardwood", "softwood", "spruce", "birch"),
        object_words=(
            ("pallet pallets palette palettes skid skids", 1.5),
            ("plank planks board boards batten battens beam_wood deck decking stringer", 0.8),
        ),
        descriptions=("wooden pallet", "timber planks and boards", "wood shelf deck", "wooden object"),
        colour_prototypes=((0.72, 0.58, 0.38), (0.6, 0.45, 0.3)),
        thickness_m=0.05,
    ),
    MaterialSpec(
        "floorboard",
        synonyms=("floorboard", "floor board", "parquet"),
        thickness_m=0.02,
        fallback="wood",
    ),
    MaterialSpec(
        "glass",
        synonyms=("glass", "glazing", "window glass", "safety glass", "tempered glass", "float glass"),
        object_words=(
            (
                "window windows pane panes glazing glazed skylight clerestory windshield screen monitor display "
                "mirror",
                1.5),
        ),
        descriptions=("glass window pane", "glazing panel", "glass partition"),
        colour_prototypes=((0.8, 0.9, 0.93),),
        thickness_m=0.006,
    ),
    MaterialSpec(
        "clear_acrylic",
        synonyms=("acrylic", "clear acrylic", "plexiglass", "perspex", "polycarbonate"),
        fallback="glass",
    ),
    MaterialSpec(
        "vinyl_tile",
        synonyms=(
            "vinyl", "vinyl tile", "pvc", "linoleum", "plastic", "polymer", "polyethylene", "hdpe", "polypropylene",
            "abs", "rubber", "nylon",
        ),
        keywords=("plastics", "foam", "styrofoam"),
        object_words=(
            (
                "tote totes bin bins crate_plastic bucket buckets jerrycan cone cones tray trays basket baskets "
                "chair chairs stool seat bag bags wrap film stretch tarp",
                1.0),
            ("crate crates", 0.7),
            ("tile tiles", 0.5),
        ),
        descriptions=("plastic crate tote bin", "plastic object", "plastic chair", "vinyl floor covering sheet"),
        colour_prototypes=((0.15, 0.3, 0.65), (0.8, 0.15, 0.1), (0.2, 0.55, 0.25), (0.12, 0.12, 0.14)),
        thickness_m=0.003,
    ),
    MaterialSpec(
        "carpet_tile",
        synonyms=("carpet", "carpet tile", "rug", "textile", "fabric"),
        object_words=(("rug mat mats", 1.0),),
        descriptions=("carpet floor tiles", "office carpet"),
        colour_prototypes=((0.3, 0.32, 0.38),),
        thickness_m=0.008,
    ),
    MaterialSpec(
        "very_dry_ground",
        synonyms=("dry ground", "very dry ground", "sand"),
        descriptions=("dry sand ground",),
        thickness_m=1.0,
    ),
    MaterialSpec(
        "medium_dry_ground",
        synonyms=("ground", "soil", "earth", "dirt", "medium dry ground", "gravel"),
        object_words=(("grass lawn field terrain landscape garden", 1.2),),
        descriptions=("soil ground terrain grass",),
        thickness_m=1.0,
    ),
    MaterialSpec(
        "wet_ground",
        synonyms=("wet ground", "mud", "wet soil"),
        descriptions=("wet mud ground",),
        thickness_m=1.0,
    ),
    MaterialSpec(
        "vacuum",
        synonyms=("vacuum", "air"),
        taggable=False,
    ),
):
    register(_spec)
del _spec
