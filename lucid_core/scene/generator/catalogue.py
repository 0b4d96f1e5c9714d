"""Which asset files a scene of a given size has: families x variants, with Isaac-style paths.

Paths follow the layout of NVIDIA's SimReady/DigitalTwin warehouse packs
(``Assets/Warehouse/<Area>/<Family>/<Type>/<Name>_<Variant>_..._PR_NVD_01.usd``). A variant
differs in dimensions, tessellation details and colour, so it is a separate file to tag, as in
the paper's 756-file warehouse.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lucid_core.scene.generator import assets as A
from lucid_core.scene.generator import geometry as g

# Variants per family and size. paper totals ~750 files.
VARIANTS = {
    "small": dict(box=3, tote=1, plycrate=1, pallet_wood=1, pallet_plastic=1, drum=1, deck=1),
    "medium": dict(box=40, tote=8, plycrate=6, pallet_wood=8, pallet_plastic=4, drum=4, deck=2),
    "paper": dict(box=480, tote=70, plycrate=45, pallet_wood=64, pallet_plastic=32, drum=24, deck=6),
}
LOD = {"small": 0, "medium": 1, "paper": 2}

_BOX_FAMILIES = [  # (folder, prefix, size ranges in m)
    ("Cube_A", "CubeBox_A", ((0.3, 0.5), (0.3, 0.5), (0.3, 0.5))),
    ("Flat_A", "FlatBox_A", ((0.4, 0.6), (0.3, 0.4), (0.15, 0.25))),
    ("Long_A", "LongBox_A", ((0.6, 0.8), (0.25, 0.35), (0.2, 0.3))),
    ("Printer_A", "PrinterBox_A", ((0.45, 0.6), (0.4, 0.5), (0.35, 0.45))),
    ("Shipping_B", "ShippingCarton_B", ((0.35, 0.55), (0.3, 0.45), (0.25, 0.4))),
]
_CARDBOARD = [(0.62, 0.47, 0.3), (0.7, 0.55, 0.37), (0.55, 0.42, 0.28), (0.76, 0.62, 0.45)]
_PLASTIC = [(0.15, 0.3, 0.65), (0.8, 0.15, 0.1), (0.2, 0.55, 0.25), (0.9, 0.7, 0.1), (0.3, 0.3, 0.32)]
_WOOD = [(0.72, 0.58, 0.38), (0.66, 0.52, 0.33), (0.78, 0.65, 0.45)]
_STEEL = (0.55, 0.57, 0.6)
_RACK_ORANGE = (0.88, 0.4, 0.08)
_RACK_BLUE = (0.1, 0.25, 0.6)
_CONCRETE = (0.62, 0.61, 0.58)


@dataclass
class Library:
    """The asset files of one scene, by role; every spec also in ``all``."""

    by_role: dict[str, list[A.AssetSpec]]

    @property
    def all(self) -> list[A.AssetSpec]:
        return [s for v in self.by_role.values() for s in v]

    def one(self, role: str) -> A.AssetSpec:
        return self.by_role[role][0]


def _cm(x: float) -> int:
    return int(round(x * 100))


def build_library(size: str, rng: np.random.Generator, geo: dict, detail: int | None = None) -> Library:
    """Build every asset of a ``size`` scene. ``geo``: the dimensions the layout needs (building
    width/depth/height, rack height, bay width, rack depth, slab tile, office size). ``detail``: the
    assets' level of detail 0-2 (tessellation, chamfers, nail heads, bolts); None = the size's own
    (``LOD``)."""
    lod = LOD[size] if detail is None else int(detail)
    if lod not in (0, 1, 2):
        from lucid_core.errors import LucidInputError

        raise LucidInputError("scene.detail", f"asset detail must be 0, 1 or 2, got {detail}")
    nv = VARIANTS[size]
    R: dict[str, list[A.AssetSpec]] = {}

    def add(role, spec):
        R.setdefault(role, []).append(spec)

    W = "Assets/Warehouse"
    # structure
    tw, td = geo["slab_tile"]
    add("floor", A._spec(f"{W}/Structure/Floors/Concrete/FloorSlab_A01_{_cm(tw)}x{_cm(td)}cm_PR_NVD_01.usd", "concrete",
                         "floor", A.floor_slab(tw, td, lod, rng), _CONCRETE))
    pw, H = geo["wall_panel"], geo["height"]
    add("wall_solid", A._spec(f"{W}/Structure/Walls/TiltUp_Concrete/TiltUpWall_A01_Solid_{_cm(pw)}cm_PR_NVD_01.usd",
                              "concrete", "wall", A.concrete_wall(pw, H, [], lod), _CONCRETE))
    dock = (pw / 2 - 1.5, 0.0, pw / 2 + 1.5, 3.6)
    add("wall_dock", A._spec(f"{W}/Structure/Walls/TiltUp_Concrete/TiltUpWall_A02_DockOpening_{_cm(pw)}cm_PR_NVD_01.usd",
                             "concrete", "wall", A.concrete_wall(pw, H, [dock], lod), _CONCRETE, opening=dock))
    win = (0.8, H - 2.2, pw - 0.8, H - 1.0)
    add("wall_window", A._spec(f"{W}/Structure/Walls/TiltUp_Concrete/TiltUpWall_A03_Clerestory_{_cm(pw)}cm_PR_NVD_01.usd",
                               "concrete", "wall", A.concrete_wall(pw, H, [win], lod), _CONCRETE, opening=win))
    add("clerestory_glass", A._spec(f"{W}/Structure/Windows/Clerestory/ClerestoryGlazing_A01_{_cm(win[2]-win[0])}x{_cm(win[3]-win[1])}cm.usd",
                                    "glass", "glass", A.glass_pane(win[2] - win[0], win[3] - win[1], lod), (0.7, 0.85, 0.9), 0.3))
    add("pilaster", A._spec(f"{W}/Structure/Columns/Concrete/Pilaster_A01_40x40cm_PR_NVD_01.usd", "concrete", "pillar",
                            A.pilaster(0.4, H, lod), (0.66, 0.65, 0.62)))
    add("roof", A._spec(f"{W}/Structure/Roof/Steel_Deck/RoofDeck_Corrugated_A01_{_cm(geo['roof_sheet'][0])}cm.usd", "metal", "roof",
                        A.roof_deck(*geo["roof_sheet"], lod), (0.72, 0.74, 0.76)))
    add("rafter", A._spec(f"{W}/Structure/Roof/Steel_Frame/Rafter_IPE500_A01_{_cm(geo['depth'])}cm.usd", "metal", "rafter",
                          A.roof_truss(geo["depth"], lod), (0.35, 0.38, 0.42)))
    add("dock_door", A._spec(f"{W}/Doors/Dock/SectionalDockDoor_A01_300x360cm_PR_NVD_01.usd", "metal", "door",
                             A.rollup_door(3.0, 3.6, lod), (0.6, 0.62, 0.65)))
    add("steel_door", A._spec(f"{W}/Doors/Personnel/SteelDoor_A01_100x210cm_PR_NVD_01.usd", "metal", "door",
                              A.steel_door(lod), (0.45, 0.47, 0.5)))
    add("light", A._spec(f"{W}/Lighting/HighBay/HighBayLED_A01_PR_NVD_01.usd", "metal", "light", A.highbay_light(lod),
                         (0.8, 0.8, 0.82)))
    add("extinguisher", A._spec(f"{W}/Safety/Fire/FireExtinguisher_A01_6kg_PR_NVD_01.usd", "metal", "safety",
                                A.fire_extinguisher(lod), (0.8, 0.08, 0.06)))

    # racks: frame (steel) and decks (wood / chipboard / wire) are separate files
    rh, rd, bw = geo["rack_height"], geo["rack_depth"], geo["bay_width"]
    frame = A.rack_upright_frame(rd, rh, lod)
    add("rack_frame", A._spec(f"{W}/Storage/Racks/Selective_Pallet_Rack/Upright_Frames/RackFrame_A01_{_cm(rh)}x{_cm(rd)}cm_PR_NVD_01.usd",
                              "metal", "rack_frame", frame, _RACK_BLUE))
    add("rack_beam", A._spec(f"{W}/Storage/Racks/Selective_Pallet_Rack/Beams/RackBeam_A01_{_cm(bw - 0.08)}cm_PR_NVD_01.usd",
                             "metal", "rack_beam", A.rack_beam(bw - 0.08, lod), _RACK_ORANGE))
    deck_kinds = [
        ("Decking/Timber", "TimberDeck", "wood", lambda L: A.rack_deck_wood(L, rd, lod), _WOOD[0]),
        ("Decking/Wire_Mesh", "WireMeshDeck", "metal", lambda L: A.rack_deck_wire(L, rd, lod), (0.7, 0.72, 0.74)),
        ("Decking/Particle_Board", "ParticleBoardDeck", "chipboard", lambda L: A.rack_deck_chipboard(L, rd, lod), (0.8, 0.7, 0.52)),
    ]
    for i in range(nv["deck"] * 3 if size == "paper" else max(1, nv["deck"])):
        folder, name, mat, fn, col = deck_kinds[i % 3]
        L = bw - 0.08
        add("rack_deck", A._spec(f"{W}/Storage/Racks/{folder}/{name}_A{i // 3 + 1:02d}_{_cm(L)}x{_cm(rd)}cm_PR_NVD_01.usd",
                                 mat, "rack_deck", fn(L), A._jitter(rng, col, 0.02)))

    # loads
    for i in range(nv["pallet_wood"]):
        kind = ("EUR_A", "EURPallet_A") if i % 2 == 0 else ("Block_B", "BlockPallet_B")
        add("pallet", A._spec(f"{W}/Shipping/Pallets/Wood/{kind[0]}/{kind[1]}{i // 2 + 1:02d}_PR_NVD_01.usd", "wood", "pallet",
                              A.pallet_eur(lod), A._jitter(rng, _WOOD[i % 3])))
    for i in range(nv["pallet_plastic"]):
        add("pallet", A._spec(f"{W}/Shipping/Pallets/Plastic/Nestable_A/PlasticPallet_A{i + 1:02d}_PR_NVD_01.usd", "vinyl_tile",
                              "pallet", A.pallet_plastic(lod), A._jitter(rng, _PLASTIC[i % 5])))
    for i in range(nv["box"]):
        folder, prefix, rngs = _BOX_FAMILIES[i % len(_BOX_FAMILIES)]
        s = [round(float(rng.uniform(*r)), 2) for r in rngs]
        add("box", A._spec(f"{W}/Shipping/Cardboard_Boxes/{folder}/{prefix}{i // len(_BOX_FAMILIES) + 1:02d}_"
                           f"{_cm(s[0])}x{_cm(s[1])}x{_cm(s[2])}cm_PR_NVD_01.usd", "chipboard", "box",
                           A.card_box(*s, lod), A._jitter(rng, _CARDBOARD[i % 4])))
    for i in range(nv["tote"]):
        s = (0.6, 0.4, round(float(rng.choice([0.22, 0.27, 0.32, 0.42])), 2))
        add("tote", A._spec(f"{W}/Shipping/Crates/Plastic/Tote_A/PlasticTote_A{i + 1:02d}_{_cm(s[0])}x{_cm(s[1])}x{_cm(s[2])}cm.usd",
                            "vinyl_tile", "tote", A.plastic_crate(*s, lod), A._jitter(rng, _PLASTIC[i % 5])))
    for i in range(nv["plycrate"]):
        s = [round(float(rng.uniform(a, b)), 2) for a, b in ((0.8, 1.1), (0.6, 0.75), (0.5, 0.9))]
        add("plycrate", A._spec(f"{W}/Shipping/Crates/Plywood/PlywoodCrate_A{i + 1:02d}_{_cm(s[0])}x{_cm(s[1])}x{_cm(s[2])}cm.usd",
                                "plywood", "plycrate", A.plywood_crate(*s, lod), A._jitter(rng, (0.82, 0.68, 0.47))))
    for i in range(nv["drum"]):
        if i % 2 == 0:
            add("drum", A._spec(f"{W}/Equipment/Drums/Steel/SteelDrum_200L_A{i // 2 + 1:02d}.usd", "metal", "drum",
                                A.drum(0.29, 0.88, lod), A._jitter(rng, (0.2, 0.3, 0.55))))
        else:
            add("drum", A._spec(f"{W}/Equipment/Drums/HDPE/PlasticDrum_220L_A{i // 2 + 1:02d}.usd", "vinyl_tile", "drum",
                                A.drum(0.3, 0.93, lod), A._jitter(rng, (0.1, 0.35, 0.75))))

    # office
    ow, od, oh = geo["office"]
    pane_w = geo["pane_w"]
    add("plinth", A._spec(f"{W}/Office/Walls/Brick/BrickPlinth_A01_{_cm(pane_w)}cm_PR_NVD_01.usd", "brick", "office_wall",
                          g.box((0, 0, 0), (pane_w, 0.2, 0.9)), (0.6, 0.28, 0.2)))
    add("office_glass", A._spec(f"{W}/Office/Glazing/GlassPane_A01_{_cm(pane_w - 0.1)}x180cm_PR_NVD_01.usd", "glass",
                                "office_glass", A.glass_pane(pane_w - 0.1, 1.8, lod), (0.75, 0.88, 0.92), 0.25))
    add("office_frame", A._spec(f"{W}/Office/Glazing/Mullion_Aluminium_A01_{_cm(pane_w - 0.1)}x180cm.usd", "metal",
                                "office_frame", A.window_frame(pane_w - 0.1, 1.8, lod), (0.78, 0.8, 0.82)))
    add("office_header", A._spec(f"{W}/Office/Walls/Drywall/DrywallHeader_A01_{_cm(pane_w)}x30cm_PR_NVD_01.usd", "plasterboard",
                                 "office_wall", g.box((0, 0, 0), (pane_w, 0.12, oh - 2.7)), (0.93, 0.93, 0.9)))
    add("office_wall", A._spec(f"{W}/Office/Walls/Drywall/DrywallPartition_A01_{_cm(pane_w)}cm_PR_NVD_01.usd", "plasterboard",
                               "office_wall", A.plasterboard_wall(pane_w, oh, lod), (0.92, 0.92, 0.89)))
    add("office_wall_door", A._spec(f"{W}/Office/Walls/Drywall/DrywallPartition_A02_DoorOpening_{_cm(pane_w)}cm_PR_NVD_01.usd",
                                    "plasterboard", "office_wall", A.plasterboard_wall(pane_w, oh, lod, door=True), (0.92, 0.92, 0.89)))
    add("office_ceiling", A._spec(f"{W}/Office/Ceiling/Mineral_Fibre/CeilingTileGrid_A01_{_cm(ow)}x{_cm(od)}cm.usd",
                                  "ceiling_board", "office_ceiling", A.ceiling_tiles(ow, od, lod), (0.95, 0.95, 0.93)))
    add("office_floor", A._spec(f"{W}/Office/Flooring/Carpet/CarpetTiles_A01_{_cm(ow)}x{_cm(od)}cm.usd", "carpet_tile",
                                "office_floor", A.carpet_floor(ow, od, lod), (0.3, 0.32, 0.38)))
    add("desk", A._spec(f"{W}/Office/Furniture/Desks/Desk_Chipboard_Laminate_A01_160x80cm.usd", "chipboard", "desk",
                        A.desk(lod), (0.85, 0.78, 0.65)))
    add("chair", A._spec(f"{W}/Office/Furniture/Chairs/TaskChair_Plastic_A01.usd", "vinyl_tile", "chair",
                         A.office_chair(lod), (0.12, 0.12, 0.14)))
    add("cabinet", A._spec(f"{W}/Office/Furniture/Storage/FilingCabinet_Steel_A01.usd", "metal", "cabinet",
                           A.cabinet(lod), (0.6, 0.62, 0.63)))
    if size != "small":
        add("vinyl_floor", A._spec(f"{W}/Office/Flooring/Vinyl/VinylSheetFloor_A01_300x300cm.usd", "vinyl_tile",
                                   "kitchen_floor", A.vinyl_floor(3.0, 3.0, lod), (0.7, 0.7, 0.66)))

    # vehicles
    n_veh = {"small": 1, "medium": 3, "paper": 6}[size]
    for i in range(n_veh):
        add("forklift", A._spec(f"{W}/Equipment/Forklifts/Forklift_{'ABC'[i % 3]}/Forklift_{'ABC'[i % 3]}{i // 3 + 1:02d}_PR_V_NVD_01.usd",
                                "metal", "forklift", A.forklift(lod), A._jitter(rng, (0.95, 0.75, 0.1))))
        add("amr", A._spec(f"{W}/Robots/AMR/Transporter_{'AB'[i % 2]}/AMR_Transporter_{'AB'[i % 2]}{i // 2 + 1:02d}_PR_NVD_01.usd",
                           "metal", "amr", A.amr(lod), A._jitter(rng, (0.3, 0.32, 0.35))))
    return Library(R)
