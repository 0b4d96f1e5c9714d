"""The ``highbay`` generator profile: a high-bay distribution centre where the route matters.

What it builds (every number and its source: ``docs/twin_highbay.md``):

* a storage zone of selective pallet racking (EN 15512 / FEM 10.2.02 racking, EN 15620 class 400
  clearances): single rows along the long walls, back-to-back double rows between, ``aisles``
  reach-truck aisles of ``aisle`` m running along x; ``levels`` beam levels every ``level_pitch`` m
  above a floor position, so the uprights stand ~9.5 m and the top load ends ~10.5 m above the
  floor, ``roof_clearance`` (1 m) under the roof structure;
* unit loads of several ITU classes (cartons = chipboard, steel stillages and drums = metal, glass
  bottles = glass, gypsum board packs = plasterboard, sawn timber and pallets = wood, plywood
  crates = plywood, plastic totes = vinyl_tile), slotted by product family per rack side;
* a dispatch zone along the dock wall (west), separated from storage by a concrete fire wall
  with ``openings`` shutter openings (4 x 4.5 m) onto the storage zone's front cross aisle;
* access points as a warehouse Wi-Fi design mounts them: hung from the roof structure over an
  aisle centre line, above the top load (clear of the reach truck's mast envelope), one per
  ``aisles_per_ap`` aisles staggered along the aisles, plus ``dispatch_aps`` over the dispatch
  zone. Their positions go into ``ground_truth.json`` (``access_points``) and into the stage's
  ``customLayerData["lucid:accessPoints"]`` (metres, Z up), where ``lucid scene convert`` picks
  them up for ``lucid twin build``.

Coordinates: metres, Z up, building interior x in [0, width], y in [0, depth], floor at z = 0.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.generator import assets as A
from lucid_core.scene.generator import catalogue as C
from lucid_core.scene.generator import geometry as g
from lucid_core.scene.generator.detail import detail_name, parse_detail
from lucid_core.scene.generator.geometry import render_detail
from lucid_core.scene.generator.layout import MIN_AISLE_M, layout_overrides
from lucid_core.scene.generator.profiles import register_profile
from lucid_core.scene.generator.warehouse import (GT_NAME, STAGE_NAME, Placement, place_floor_slabs,
                                                  place_outer_walls, place_pilasters, place_roof, wall_local,
                                                  write_stage,
                                                  write_used_assets)

WALL_T = 0.25          # precast/tilt-up wall panel thickness (m), as the standard profile's walls
RAFTER_DEPTH = 0.5     # IPE 500 rafters (catalogue ``roof_truss``): roof structure underside = H - 0.5
PALLET_H = 0.144       # EUR pallet (EN 13698-1) height, m
UPRIGHT_W = 0.08       # upright section width along the beam, m (catalogue ``rack_upright_frame``)
SLOT_W, SLOT_D = 0.8, 1.2  # EUR pallet footprint, entered on its 800 mm side (1200 mm into the rack)
PANEL_W = 5.0          # wall panel width, m

# Share of the loaded pallet positions per goods family (a general-merchandise + builders'
# merchant DC: cartons dominate; see docs/twin_highbay.md). ``plasterboard`` and ``timber`` are
# long goods: one pack fills a whole bay level instead of one pallet position.
GOODS_MIX = {"cartons": 0.40, "steel": 0.14, "totes": 0.10, "drums": 0.06, "glass": 0.08, "plywood": 0.06,
             "plasterboard": 0.08, "timber": 0.08}
LONG_GOODS = ("plasterboard", "timber")


@dataclass
class HighbayLayout:
    """Dimensions of a high-bay warehouse (m). Derived: ``height`` (roof deck), ``width``,
    ``depth`` (rounded up to whole 5 m wall panels; the slack goes to the rear aisle and the wall
    gaps)."""

    aisles: int = 8
    bays: int = 8               # bays per rack row (along x)
    levels: int = 5             # beam levels above the floor position (6 storage levels)
    level_pitch: float = 1.8    # beam pitch: 1.45 m unit load + 0.12 m beam + 0.15 m lift-off + 0.08 slack
    load_height: float = 1.45   # unit load incl. pallet
    upright_extra: float = 0.5  # upright above the top beam
    roof_clearance: float = 1.0  # top of the top load -> underside of the roof structure
    bay_clear: float = 2.7      # clear beam length: 3 EUR pallets + 4 x 75 mm (EN 15620 class 400)
    rack_depth: float = 1.1     # frame depth for 1200 mm deep pallets (50 mm overhang each side)
    flue: float = 0.3           # longitudinal flue between back-to-back frames
    aisle: float = 3.0          # reach-truck working aisle
    wall_gap: float = 0.5       # single rows stand clear of the wall pilasters
    front_aisle: float = 4.0    # cross aisle along the fire wall (two-way traffic)
    rear_aisle: float = 2.5     # cross aisle along the east wall (minimum)
    dispatch_depth: float = 10.0  # dispatch / marshalling zone between dock wall and fire wall
    openings: int = 2           # fire-wall openings with fire shutters
    opening_w: float = 4.0
    opening_h: float = 4.5
    fill: float = 0.9           # share of pallet positions loaded
    aisles_per_ap: int = 3      # one storage AP per this many aisles
    ap_below_structure: float = 0.3  # AP hangs this far below the roof structure (drop rod)
    dispatch_aps: int = 1
    lane_pallets: int = 4       # floor-staged unit loads per marshalling lane (one lane per dock door)
    family_bias: float = 3.0    # weight multiplier of a rack side's own product family
    goods: dict = field(default_factory=lambda: dict(GOODS_MIX))

    # ------------------------------------------------------------ derived dimensions
    @property
    def bay_pitch(self) -> float:
        return self.bay_clear + UPRIGHT_W

    @property
    def row_depth(self) -> float:
        return 2 * self.rack_depth + self.flue

    @property
    def top_beam(self) -> float:
        return self.levels * self.level_pitch

    @property
    def top_load(self) -> float:
        return self.top_beam + self.load_height

    @property
    def upright_height(self) -> float:
        return self.top_beam + self.upright_extra

    @property
    def structure_z(self) -> float:
        """Underside of the roof structure (rafters)."""
        return self.top_load + self.roof_clearance

    @property
    def height(self) -> float:
        return self.structure_z + RAFTER_DEPTH

    @property
    def storage_x0(self) -> float:
        return self.dispatch_depth + WALL_T

    @property
    def rack_x0(self) -> float:
        return self.storage_x0 + self.front_aisle

    @property
    def rack_x1(self) -> float:
        return self.rack_x0 + self.bays * self.bay_pitch

    @property
    def width(self) -> float:
        return PANEL_W * math.ceil((self.rack_x1 + UPRIGHT_W / 2 + self.rear_aisle) / PANEL_W - 1e-9)

    def _depth_min(self) -> float:
        return 2 * self.wall_gap + 2 * self.rack_depth + self.aisles * self.aisle + (self.aisles - 1) * self.row_depth

    @property
    def depth(self) -> float:
        return PANEL_W * math.ceil(self._depth_min() / PANEL_W - 1e-9)

    def rows(self) -> list[tuple[float, int]]:
        """Rack rows as (y of the row's south face, sides): a single row, double rows, a single row."""
        y = self.wall_gap + (self.depth - self._depth_min()) / 2
        out = [(y, 1)]
        y += self.rack_depth + self.aisle
        for _ in range(self.aisles - 1):
            out.append((y, 2))
            y += self.row_depth + self.aisle
        out.append((y, 1))
        return out

    def aisle_y(self) -> list[float]:
        """Centre line (y) of every aisle, south to north."""
        rows = self.rows()
        ys = []
        for (y0, s), _ in zip(rows[:-1], rows[1:]):
            end = y0 + (self.rack_depth if s == 1 else self.row_depth)
            ys.append(end + self.aisle / 2)
        return ys

    def validate(self) -> None:
        if self.aisle < MIN_AISLE_M:
            raise LucidInputError("layout.aisle", f"aisles must be >= {MIN_AISLE_M} m for robots, got {self.aisle}")
        for name in ("level_pitch", "load_height", "bay_clear", "rack_depth", "flue", "front_aisle", "rear_aisle",
                     "dispatch_depth", "opening_w", "opening_h", "roof_clearance"):
            if not getattr(self, name) > 0:
                raise LucidInputError(f"layout.{name}", f"must be > 0, got {getattr(self, name)}")
        if self.aisles < 1 or self.bays < 1 or self.levels < 0 or self.aisles_per_ap < 1 or self.dispatch_aps < 0:
            raise LucidInputError("layout.aisles", "aisles, bays and aisles_per_ap must be >= 1, levels and dispatch_aps >= 0")
        if self.level_pitch < self.load_height + 0.12 + 0.075:
            raise LucidInputError("layout.level_pitch", f"{self.level_pitch} m leaves no EN 15620 lift-off clearance "
                                  f"over a {self.load_height} m load and a 0.12 m beam")
        if self.bay_clear < 3 * SLOT_W + 4 * 0.075 - 1e-9:
            raise LucidInputError("layout.bay_clear", "a bay must hold 3 EUR pallets with 75 mm clearances (2.7 m)")
        if not 0 <= self.fill <= 1:
            raise LucidInputError("layout.fill", f"must be in [0, 1], got {self.fill}")
        if self.opening_w + 1.0 > PANEL_W or self.opening_h + 1.0 > self.height:
            raise LucidInputError("layout.opening_w", f"a fire-wall opening must leave 0.5 m of its {PANEL_W} m panel "
                                  "each side and 1 m below the roof")
        n_panels = int(round(self.depth / PANEL_W))
        if not 0 <= self.openings <= n_panels:
            raise LucidInputError("layout.openings", f"must be in [0, {n_panels}], got {self.openings}")
        if any(v < 0 for v in self.goods.values()) or sum(self.goods.values()) <= 0 \
                or not set(self.goods) <= set(GOODS_MIX):
            raise LucidInputError("layout.goods", f"weights >= 0 over {sorted(GOODS_MIX)}, not all zero")


PRESETS = {
    "small": HighbayLayout(),
    "medium": HighbayLayout(aisles=12, bays=16, openings=3, dispatch_depth=14.0, dispatch_aps=2),
}


def make_highbay_layout(size: str, overrides: str | dict | None = None) -> HighbayLayout:
    """The ``size`` preset with ``overrides`` (a dict, inline JSON or a JSON file of field values;
    ``rows`` / None = none). Unknown keys are errors."""
    if size not in PRESETS:
        raise LucidInputError("size", f"highbay sizes are {sorted(PRESETS)}, got {size!r}")
    base = asdict(PRESETS[size])
    base.update(layout_overrides(overrides, HighbayLayout, "highbay layout"))
    lay = HighbayLayout(**base)
    lay.validate()
    return lay


# ---------------------------------------------------------------- assets of this profile
def _goods_library(lib: C.Library, lay: HighbayLayout, rng, lod: int) -> None:
    """Add the high-bay goods, fire wall and shutter assets to ``lib`` (paths name the material,
    as SimReady packs do: a tagger reads them)."""
    W = "Assets/Warehouse"
    R = lib.by_role

    def add(role, spec):
        R.setdefault(role, []).append(spec)

    cm = C._cm
    gh = lay.load_height - PALLET_H  # goods height on a pallet
    for i, h in enumerate((gh, gh - 0.25)):
        # a stretch-wrapped carton stack; at detail >= 1 the cartons are separate boxes
        if lod == 0:
            m = g.box((0, 0, 0), (SLOT_W, SLOT_D, h))
        else:
            n = 3 if h > 1.1 else 2
            ii, jj, kk = np.meshgrid(np.arange(2), np.arange(3), np.arange(n), indexing="ij")
            lo = np.stack([ii.ravel() * 0.4, jj.ravel() * 0.4, kk.ravel() * h / n], 1) + 0.003
            m = g.boxes(lo, lo + np.array([0.4, 0.4, h / n]) - 0.006)
        add("g_cartons", A._spec(f"{W}/Storage/Goods/Cardboard_Cartons/CartonStack_Stretchwrapped_A{i + 1:02d}_"
                                 f"80x120x{cm(h)}cm.usd", "chipboard", "goods", m, A._jitter(rng, (0.68, 0.52, 0.33))))
    # steel parts in a wire-mesh stillage: at 5.8 GHz a full stillage of steel parts is opaque
    add("g_steel", A._spec(f"{W}/Storage/Goods/Steel_Parts/MeshStillage_SteelParts_A01_80x120x100cm.usd", "metal",
                           "goods", g.box((0, 0, 0), (SLOT_W, SLOT_D, 1.0)), (0.5, 0.52, 0.55)))
    add("g_glass", A._spec(f"{W}/Storage/Goods/Glass_Bottles/GlassBottles_TrayPallet_A01_80x120x{cm(gh - 0.15)}cm.usd",
                           "glass", "goods", g.box((0, 0, 0), (SLOT_W, SLOT_D, gh - 0.15)), (0.55, 0.7, 0.6), 0.6))
    L = lay.bay_clear - 0.2
    for kind, h, mat, folder, name, col in (
            ("plasterboard", 0.75, "plasterboard", "Plasterboard", "GypsumPlasterboard_Pack", (0.9, 0.9, 0.86)),
            ("timber", 0.9, "wood", "Timber", "SawnTimber_Pack", (0.78, 0.64, 0.42))):
        # long goods on timber bearers, one pack per bay level
        m = g.merge([g.box((0, 0, 0.1), (L, SLOT_D, 0.1 + h)),
                     g.boxes(np.array([[0.2, 0, 0], [L / 2 - 0.05, 0, 0], [L - 0.3, 0, 0]]),
                             np.array([[0.3, SLOT_D, 0.1], [L / 2 + 0.05, SLOT_D, 0.1], [L - 0.2, SLOT_D, 0.1]]))])
        add(f"g_{kind}", A._spec(f"{W}/Storage/Goods/{folder}/{name}_A01_{cm(L)}x120x{cm(h)}cm.usd", mat, "goods", m, col))
    # the fire wall: precast concrete panels, solid or with a shutter opening; the steel shutter
    # coil box over each opening (shutters are open in operation)
    H = lay.height
    op = (PANEL_W / 2 - lay.opening_w / 2, 0.0, PANEL_W / 2 + lay.opening_w / 2, lay.opening_h)
    add("fire_wall", A._spec(f"{W}/Structure/Walls/Fire_Wall/FireWall_PrecastConcrete_A01_Solid_{cm(PANEL_W)}cm.usd",
                             "concrete", "wall", A.concrete_wall(PANEL_W, H, [], lod), (0.6, 0.6, 0.57)))
    add("fire_wall_opening", A._spec(f"{W}/Structure/Walls/Fire_Wall/FireWall_PrecastConcrete_A02_ShutterOpening_"
                                     f"{cm(PANEL_W)}cm.usd", "concrete", "wall", A.concrete_wall(PANEL_W, H, [op], lod),
                                     (0.6, 0.6, 0.57), opening=op))
    add("fire_shutter", A._spec(f"{W}/Doors/Fire_Shutter/FireShutter_Steel_CoilBox_A01_{cm(lay.opening_w + 0.3)}cm.usd",
                                "metal", "door", g.box((0, 0, 0), (lay.opening_w + 0.3, 0.45, 0.55)), (0.55, 0.1, 0.08)))


def _geo(lay: HighbayLayout) -> dict:
    W, D, H = lay.width, lay.depth, lay.height
    nx, ny = max(1, int(round(W / 10))), max(1, int(round(D / 10)))
    return dict(slab_tile=(W / nx, D / ny), wall_panel=PANEL_W, height=H, depth=D,
                roof_sheet=(W / max(1, round(W / 12.0)), D / max(1, round(D / 3.0))),
                rack_height=lay.upright_height, rack_depth=lay.rack_depth, bay_width=lay.bay_pitch,
                office=(6.0, 4.0, 3.0), pane_w=1.25)


# ---------------------------------------------------------------- placements
def _place_structure(lay: HighbayLayout, lib: C.Library, P: list[Placement]) -> dict:
    """Slab, outer walls (docks in the west wall), fire wall with openings, roof, rafters, lights."""
    W, D, H = lay.width, lay.depth, lay.height
    place_floor_slabs(lib, W, D, P)
    nD = int(round(D / PANEL_W))
    glass = lib.one("clerestory_glass")
    place_outer_walls(lib, W, D, P, panel_w=PANEL_W, wall_t=WALL_T, dock_side="West",
                      window_sides=("North", "South", "East"), glass=glass)
    place_pilasters(lib, W, D, PANEL_W, P)
    # fire wall along y at x = dispatch_depth (panels rotated as the west wall, interior face east)
    fw = {"kind": "fire_wall", "material": "concrete", "x_m": [lay.dispatch_depth, lay.dispatch_depth + WALL_T],
          "y_m": [0.0, D], "height_m": H, "openings": []}
    open_idx = {int((k + 0.5) * nD / lay.openings) for k in range(lay.openings)} if lay.openings else set()
    for i in range(nD):
        t, rz = (lay.dispatch_depth, (i + 1) * PANEL_W, 0.0), -90.0
        spec = lib.one("fire_wall_opening") if i in open_idx else lib.one("fire_wall")
        P.append(Placement(f"/World/Structure/FireWall/Panel_{i:02d}", spec, t, rz, role="wall"))
        if i in open_idx:
            o = spec.meta["opening"]
            y1, y0 = (i + 1) * PANEL_W - o[0], (i + 1) * PANEL_W - o[2]
            fw["openings"].append({"y_m": [y0, y1], "height_m": o[3]})
            # coil box on the storage side, over the opening
            P.append(Placement(f"/World/Structure/FireWall/Shutter_{i:02d}", lib.one("fire_shutter"),
                               (lay.dispatch_depth + WALL_T + 0.45, y0 - 0.15, o[3] + 0.05), 90.0, "door",
                               extra={"fire_shutter": True}))
    fw["openings"].sort(key=lambda o: o["y_m"][0])
    place_roof(lib, W, D, H, P, rafter_spacing=PANEL_W, rafter_depth=RAFTER_DEPTH)
    light = lib.one("light")  # pendant high-bay luminaires over the aisles, hung from the rafters
    for a, y in enumerate(lay.aisle_y()):
        for i, x in enumerate(np.arange(lay.rack_x0 + 3.0, lay.rack_x1, 6.0)):
            P.append(Placement(f"/World/Structure/Lights/Aisle_{a:02d}_{i:02d}", light, (float(x), float(y),
                                                                                         lay.structure_z - 1.0), role="light"))
    return fw


def _family_weights(lay: HighbayLayout, rng) -> tuple[list[str], np.ndarray]:
    names = [k for k in GOODS_MIX if lay.goods.get(k, 0) > 0]
    w = np.array([lay.goods[k] for k in names], float)
    fam = int(rng.integers(len(names)))  # the product family slotted in this rack side
    w[fam] *= lay.family_bias
    return names, w / w.sum()


def _unit_load(base: str, kind: str, lib: C.Library, x: float, y: float, z: float, rng, P: list[Placement]) -> None:
    """One pallet position (footprint 0.8 x 1.2 m at (x, y), pallet on the beams at z)."""
    R = lib.by_role
    pal = R["pallet"][int(rng.integers(len(R["pallet"])))]
    P.append(Placement(f"{base}/Pallet", pal, (x + SLOT_W, y, z), 90.0, role="pallet"))
    top = z + PALLET_H
    if kind == "totes":
        t = R["tote"][int(rng.integers(len(R["tote"])))]
        nz = max(1, int((1.45 - PALLET_H) // t.size[2]))
        for k in range(nz):  # 2 x 2 totes of 0.6 x 0.4 m per layer, turned so 0.4 m runs along x
            for i in range(2):
                for j in range(2):
                    P.append(Placement(f"{base}/Tote_{k}_{i}{j}", t, (x + 0.4 * (i + 1), y + 0.6 * j, top + k * t.size[2]),
                                       90.0, role="tote"))
        return
    if kind == "drums":
        d = R["drum"][int(rng.integers(len(R["drum"])))]
        for k, dy in enumerate((0.3, 0.9)):
            P.append(Placement(f"{base}/Drum_{k}", d, (x + 0.4, y + dy, top), role="drum"))
        return
    if kind == "plywood":
        c = R["plycrate"][int(rng.integers(len(R["plycrate"])))]
        P.append(Placement(f"{base}/Crate", c, (x + SLOT_W, y, top), 90.0, role="plycrate"))
        return
    specs = R[f"g_{kind}"]
    s = specs[int(rng.integers(len(specs)))]
    P.append(Placement(f"{base}/Goods", s, (x, y, top), role="goods", extra={"goods": kind}))


def _place_racks(lay: HighbayLayout, lib: C.Library, P: list[Placement], rng) -> tuple[list, dict]:
    frame, beam = lib.one("rack_frame"), lib.one("rack_beam")
    rd, bp = lay.rack_depth, lay.bay_pitch
    clr = (lay.bay_clear - 3 * SLOT_W) / 4
    x0 = lay.rack_x0
    rows_meta, counts = [], {k: 0 for k in GOODS_MIX}
    for r, (y_row, sides) in enumerate(lay.rows()):
        row = f"/World/Racks/Row_{r + 1:02d}"
        for s in range(sides):
            ys = y_row + s * (rd + lay.flue)
            names, w = _family_weights(lay, rng)
            p_long = float(sum(w[i] for i, k in enumerate(names) if k in LONG_GOODS))
            short = [k for k in names if k not in LONG_GOODS]
            w_short = np.array([w[names.index(k)] for k in short])
            w_short = w_short / w_short.sum() if w_short.sum() > 0 else w_short
            longs = [k for k in names if k in LONG_GOODS]
            w_long = np.array([w[names.index(k)] for k in longs])
            for b in range(lay.bays + 1):
                P.append(Placement(f"{row}/Side_{s}/Frame_{b:02d}", frame, (x0 + b * bp, ys, 0.0), role="rack_frame",
                                   extra={"row": r + 1}))
            for b in range(lay.bays):
                xb = x0 + b * bp + UPRIGHT_W / 2
                bay = f"{row}/Side_{s}/Bay_{b:02d}"
                for lv in range(lay.levels + 1):
                    z = lv * lay.level_pitch
                    if lv > 0:
                        for k, yb in enumerate((ys, ys + rd - 0.05)):
                            P.append(Placement(f"{bay}/Beam_L{lv}_{k}", beam, (xb, yb, z - 0.12), role="rack_beam"))
                    # a level holds either one long-goods pack or up to three pallets
                    if longs and rng.random() < p_long * lay.fill:
                        kind = longs[int(rng.choice(len(longs), p=w_long / w_long.sum()))]
                        s_ = lib.by_role[f"g_{kind}"][0]
                        P.append(Placement(f"{bay}/L{lv}_Pack", s_, (xb + 0.1, ys - 0.05, z), role="goods",
                                           extra={"goods": kind}))
                        counts[kind] += 3  # occupies the level's three positions
                        continue
                    for slot in range(3):
                        if short and rng.random() < lay.fill:
                            kind = short[int(rng.choice(len(short), p=w_short))]
                            _unit_load(f"{bay}/L{lv}_S{slot}", kind, lib, xb + clr + slot * (SLOT_W + clr), ys - 0.05, z,
                                       rng, P)
                            counts[kind] += 1
        depth = rd if sides == 1 else lay.row_depth
        rows_meta.append({"row": r + 1, "prim": row, "sides": sides,
                          "xy_min": [x0 - UPRIGHT_W, y_row - 0.05], "xy_max": [lay.rack_x1 + UPRIGHT_W, y_row + depth + 0.05]})
    return rows_meta, counts


def _place_dispatch(lay: HighbayLayout, lib: C.Library, P: list[Placement], rng) -> list:
    """Marshalling lanes of floor-staged unit loads in front of the dock doors, vehicles parked."""
    D = lay.depth
    nD = int(round(D / PANEL_W))
    names = [k for k in GOODS_MIX if k not in LONG_GOODS and lay.goods.get(k, 0) > 0]
    w = np.array([lay.goods[k] for k in names], float)
    lanes = []
    for i in range(1, nD, 2):  # the dock panels of the west wall
        yc = i * PANEL_W + PANEL_W / 2
        y = yc - SLOT_D / 2
        x = 2.0  # dock leveller apron kept free
        for k in range(lay.lane_pallets):
            if x + SLOT_W > lay.dispatch_depth - 3.0:  # keep a 3 m travel lane along the fire wall
                break
            _unit_load(f"/World/Dispatch/Lane_{i:02d}/U{k}", names[int(rng.choice(len(names), p=w / w.sum()))], lib,
                       x, y, 0.0, rng, P)
            x += SLOT_W + 0.2
        lanes.append({"lane": i, "xy_min": [2.0, y], "xy_max": [x, y + SLOT_D]})
    for i, f in enumerate(lib.by_role.get("forklift", [])):
        P.append(Placement(f"/World/Vehicles/ReachTruck_{i:02d}", f, (lay.dispatch_depth - 2.5, D - 1.6, 0.0),
                           role="forklift"))
    for i, a in enumerate(lib.by_role.get("amr", [])):
        P.append(Placement(f"/World/Vehicles/AMR_{i:02d}", a, (lay.dispatch_depth - 1.5, 0.8 + 1.0 * i, 0.0), role="amr"))
    return lanes


def access_points(lay: HighbayLayout) -> list[dict]:
    """AP positions (m) of the deployment: storage APs over aisle centre lines, one per
    ``aisles_per_ap`` aisles (the middle aisle of each group), alternately at 1/3 and 2/3 of the
    rack run (a staggered grid, as site-survey designs lay APs out); dispatch APs over the
    dispatch zone's centre line. All hang ``ap_below_structure`` under the roof structure."""
    z = lay.structure_z - lay.ap_below_structure
    ys = lay.aisle_y()
    n = math.ceil(lay.aisles / lay.aisles_per_ap)
    out = []
    for j in range(n):
        a = min(lay.aisles - 1, int((j + 0.5) * lay.aisles / n))
        frac = 1 / 3 if j % 2 == 0 else 2 / 3
        x = lay.rack_x0 + frac * (lay.rack_x1 - lay.rack_x0)
        out.append({"name": f"AP-S{j + 1}", "zone": "storage", "aisle": a, "xyz": [round(x, 3), round(ys[a], 3), round(z, 3)],
                    "mount": "drop rod from the roof structure, over the aisle centre line"})
    for j in range(lay.dispatch_aps):
        y = lay.depth * (j + 0.5) / lay.dispatch_aps
        out.append({"name": f"AP-D{j + 1}", "zone": "dispatch", "aisle": None,
                    "xyz": [round(lay.dispatch_depth / 2, 3), round(y, 3), round(z, 3)],
                    "mount": "drop rod from the roof structure, over the dispatch zone"})
    return out


@register_profile("highbay", sizes=tuple(PRESETS),
                  description="high-bay DC: 10 m selective racks under a 12 m roof, goods of 7 ITU classes, "
                              "fire wall between storage and dispatch, 1 AP per 3 aisles over the aisles")
def generate_highbay(out_dir: Path, size: str = "small", seed: int = 0, layout: str | dict | None = None,
                     progress=None, detail: int | str | None = None) -> dict:
    """Write a high-bay warehouse (stage, assets, ``ground_truth.json``) under ``out_dir``;
    deterministic per (size, seed, layout, detail). Returns the ground truth."""
    from pxr import Gf, Vt

    lay = make_highbay_layout(size, layout)
    rng = np.random.default_rng(seed)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    lod, render = parse_detail(detail)
    lod_v = C.LOD[size] if lod is None else lod
    with render_detail(render):  # render tessellation consumes no random numbers: same placements
        lib = C.build_library(size, rng, _geo(lay), detail=lod)
        _goods_library(lib, lay, rng, lod_v)
    P: list[Placement] = []
    fire_wall = _place_structure(lay, lib, P)
    rows_meta, counts = _place_racks(lay, lib, P, rng)
    lanes = _place_dispatch(lay, lib, P, rng)
    specs, seen = write_used_assets(out_dir, lib, P, progress)
    aps = access_points(lay)
    meta = {"size": size, "seed": int(seed), "profile": "highbay",
            "lucid:accessPoints": Vt.Vec3dArray([Gf.Vec3d(*a["xyz"]) for a in aps])}
    W, D, H = lay.width, lay.depth, lay.height
    gt = {
        "stage": STAGE_NAME,
        "profile": "highbay",
        "size": size,
        "seed": int(seed),
        "detail": lod_v,
        "detail_level": detail_name(render),
        "assets": {s.path: s.material for s in specs},
        "layout": {
            "building": {"width": W, "depth": D, "height": H},
            "aisle_m": lay.aisle, "min_aisle_m": MIN_AISLE_M, "rows": rows_meta,
            "aisles": [{"index": a, "y_m": y, "x_m": [lay.rack_x0, lay.rack_x1]} for a, y in enumerate(lay.aisle_y())],
            "zones": {"dispatch": {"xy_min": [0.0, 0.0], "xy_max": [lay.dispatch_depth, D]},
                      "storage": {"xy_min": [lay.storage_x0, 0.0], "xy_max": [W, D]}},
            "walls": [fire_wall],
            "staging_lanes": lanes,
            "racks": {"upright_height_m": lay.upright_height,
                      "beam_levels_m": [round(lv * lay.level_pitch, 4) for lv in range(1, lay.levels + 1)],
                      "top_load_m": lay.top_load, "roof_structure_m": lay.structure_z,
                      "clear_above_top_load_m": lay.roof_clearance, "bay_clear_m": lay.bay_clear,
                      "rack_depth_m": lay.rack_depth, "flue_m": lay.flue},
            "params": asdict(lay),
        },
        "goods_positions": counts,
        "access_points": aps,
        "placements": len(P),
        "unused_assets": sorted(set(seen) - {p.spec.path for p in P}),
    }
    write_stage(out_dir / STAGE_NAME, P, meta)
    (out_dir / GT_NAME).write_text(json.dumps(gt, indent=1))
    return gt
