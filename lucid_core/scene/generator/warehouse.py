"""Write a procedural warehouse as real USD: asset files + ``warehouse.usda`` + ``ground_truth.json``.

Everything is authored at the Sdf level inside ``Sdf.ChangeBlock()`` (the paper-size stage has
~17 k placements; going through ``Usd.Stage`` per prim would take minutes). Every placement is an
``Xform`` that references one asset file, is ``instanceable``, and carries
``xformOp:translate`` + ``xformOp:rotateZ``. Asset files are Z-up, metres, with a ``Root`` Xform
(kind component, assetInfo) over one or more ``Mesh`` prims. The true material of each file is
written only to ``ground_truth.json``, never into the USD: a tagger sees path text and pixels.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.scene.generator import catalogue as C
from lucid_core.scene.generator.assets import AssetSpec
from lucid_core.scene.generator.detail import detail_name, parse_detail
from lucid_core.scene.generator.geometry import render_detail
from lucid_core.scene.generator.layout import MIN_AISLE_M, Layout, make_layout
from lucid_core.scene.generator.profiles import register_profile

STAGE_NAME = "warehouse.usda"
GT_NAME = "ground_truth.json"


@dataclass
class Placement:
    path: str  # prim path in the stage
    spec: AssetSpec
    t: tuple[float, float, float]
    rz: float = 0.0
    role: str = ""
    extra: dict = field(default_factory=dict)


def wall_local(t, rz):
    """Wall-panel frame -> world: the panel at ``t`` (m) turned by ``rz`` degrees about z."""
    c, s = np.cos(np.deg2rad(rz)), np.sin(np.deg2rad(rz))
    return lambda x, y, z: (t[0] + c * x - s * y, t[1] + s * x + c * y, t[2] + z)


def place_floor_slabs(lib: C.Library, W: float, D: float, P: list[Placement]) -> None:
    """Tile the W x D m floor with the catalogue's slab (1 cm joints)."""
    slab = lib.one("floor")
    tw, td = slab.size[0] + 0.01, slab.size[1] + 0.01
    for i in range(int(round(W / tw))):
        for j in range(int(round(D / td))):
            P.append(Placement(f"/World/Structure/Floor/Slab_{i:02d}_{j:02d}", slab, (i * tw, j * td, 0.0), role="floor"))


def place_outer_walls(lib: C.Library, W: float, D: float, P: list[Placement], *, panel_w: float, wall_t: float,
                      dock_side: str, window_sides: tuple[str, ...], glass) -> None:
    """The four outer walls of panels ``panel_w`` m wide, ``wall_t`` m outside the W x D floor:
    every other panel of ``dock_side`` a dock panel with its sectional door, every other panel of
    ``window_sides`` a clerestory window panel with its glass, the rest solid."""
    dock, window = lib.one("wall_dock"), lib.one("wall_window")
    nW, nD = int(round(W / panel_w)), int(round(D / panel_w))
    for side, n, place in (
        ("South", nW, lambda i: ((i * panel_w, -wall_t, 0.0), 0.0)),
        ("North", nW, lambda i: (((i + 1) * panel_w, D + wall_t, 0.0), 180.0)),
        ("West", nD, lambda i: ((-wall_t, (i + 1) * panel_w, 0.0), -90.0)),
        ("East", nD, lambda i: ((W + wall_t, i * panel_w, 0.0), 90.0)),
    ):
        for i in range(n):
            t, rz = place(i)
            if side == dock_side and i % 2 == 1:
                spec = dock
            elif side in window_sides and i % 2 == 0:
                spec = window
            else:
                spec = lib.one("wall_solid")
            P.append(Placement(f"/World/Structure/Walls/{side}_{i:02d}", spec, t, rz, role="wall"))
            loc = wall_local(t, rz)
            if spec is dock and "opening" in spec.meta:
                o = spec.meta["opening"]
                P.append(Placement(f"/World/Structure/Doors/Dock_{side}_{i:02d}", lib.one("dock_door"),
                                   loc(o[0], 0.05, 0.0), rz, "door"))
            if spec is window and "opening" in spec.meta:
                o = spec.meta["opening"]
                P.append(Placement(f"/World/Structure/Windows/Clerestory_{side}_{i:02d}", glass, loc(o[0], 0.12, o[1]),
                                   rz, "glass"))


def place_pilasters(lib: C.Library, W: float, D: float, panel_w: float, P: list[Placement]) -> None:
    """Pilasters at the panel joints of the two long walls (inside face)."""
    pil = lib.one("pilaster")
    for i in range(1, int(round(W / panel_w))):
        P.append(Placement(f"/World/Structure/Columns/South_{i:02d}", pil, (i * panel_w - 0.2, 0.0, 0.0), role="pillar"))
        P.append(Placement(f"/World/Structure/Columns/North_{i:02d}", pil, (i * panel_w - 0.2, D - 0.4, 0.0),
                           role="pillar"))


def place_roof(lib: C.Library, W: float, D: float, H: float, P: list[Placement], *, rafter_spacing: float,
               rafter_depth: float) -> None:
    """Roof deck sheets tiling W x D at height H (m), then rafters every ``rafter_spacing`` m whose
    underside is ``rafter_depth`` m below the deck."""
    roof = lib.one("roof")
    L, Wd = roof.size[0], roof.size[1]
    for i in range(int(round(W / L))):
        for j in range(int(round(D / Wd))):
            P.append(Placement(f"/World/Structure/Roof/Deck_{i:02d}_{j:02d}", roof, (i * L, j * Wd, H), role="roof"))
    raf = lib.one("rafter")
    for i, x in enumerate(np.arange(rafter_spacing, W, rafter_spacing)):
        P.append(Placement(f"/World/Structure/Roof/Rafter_{i:02d}", raf, (float(x), 0.0, H - rafter_depth), role="rafter"))


def _place_structure(lay: Layout, lib: C.Library, P: list[Placement]) -> None:
    W, D, H = lay.width, lay.depth, lay.height
    place_floor_slabs(lib, W, D, P)
    pw = lib.one("wall_solid").size[0]
    glass = lib.one("clerestory_glass")
    # south (dock) wall: every other panel has a dock opening with a sectional door
    place_outer_walls(lib, W, D, P, panel_w=pw, wall_t=0.25, dock_side="South", window_sides=("North", "East"),
                      glass=glass)
    # pilasters at panel joints along the long walls (inside face)
    place_pilasters(lib, W, D, pw, P)
    # roof deck sheets and rafters
    place_roof(lib, W, D, H, P, rafter_spacing=pw, rafter_depth=0.5)
    # lights over the aisles
    light = lib.one("light")
    for r in range(lay.rows + 1):
        y = lay.row_y0(r) - lay.aisle / 2 if r > 0 else lay.dock_aisle / 2
        for i, x in enumerate(np.arange(lay.rack_x0 + 3.0, lay.rack_x0 + lay.bays * lay.bay_width, 6.0)):
            P.append(Placement(f"/World/Structure/Lights/Aisle_{r:02d}_{i:02d}", light, (float(x), float(y), H - 1.5), role="light"))
    ext = lib.one("extinguisher")
    for i in range(0, int(round(W / pw)), 2):
        P.append(Placement(f"/World/Structure/Safety/Extinguisher_{i:02d}", ext, (i * pw + 1.0, 0.15, 1.0), role="safety"))


def _stack_boxes(base: str, spec: AssetSpec, x0, y0, z0, fx, fy, zmax, nmax, P, rng) -> int:
    """Boxes of one variant on a pallet footprint [x0, x0+fx] x [y0, y0+fy], up to ``zmax``."""
    sx, sy, sz = spec.size
    nx, ny = max(1, int(fx // sx)), max(1, int(fy // sy))
    nz = max(1, int((zmax - z0) // sz))
    n = 0
    for k in range(nz):
        for i in range(nx):
            for j in range(ny):
                if n >= nmax:
                    return n
                P.append(Placement(f"{base}/Box_{n:02d}", spec, (x0 + i * sx, y0 + j * sy, z0 + k * sz), role="box"))
                n += 1
    return n


def _load(base, lib, x, y, z, zmax, lay, rng, P):
    """One pallet slot (footprint 0.8 x 1.2 m, pallet rotated 90 deg) with its load."""
    kind = rng.random()
    if kind < 0.08 and lib.by_role.get("drum") and z == 0.0:
        d = lib.by_role["drum"][rng.integers(len(lib.by_role["drum"]))]
        for k, (dx, dy) in enumerate(((0.4, 0.3), (0.4, 0.9))):
            P.append(Placement(f"{base}/Drum_{k}", d, (x + dx, y + dy, 0.0), role="drum"))
        return
    if kind < 0.14 and lib.by_role.get("plycrate"):
        c = lib.by_role["plycrate"][rng.integers(len(lib.by_role["plycrate"]))]
        P.append(Placement(f"{base}/Crate", c, (x + 0.8, y, z), 90.0, role="plycrate"))
        return
    pal = lib.by_role["pallet"][rng.integers(len(lib.by_role["pallet"]))]
    P.append(Placement(f"{base}/Pallet", pal, (x + 0.8, y, z), 90.0, role="pallet"))
    top = z + 0.15
    if kind < 0.3 and lib.by_role.get("tote"):
        t = lib.by_role["tote"][rng.integers(len(lib.by_role["tote"]))]
        lo, hi = lay.boxes_per_pallet
        _stack_boxes(base, t, x + 0.0, y, top, 0.8, 1.2, zmax, int(rng.integers(lo, hi + 1)), P, rng)
        for p in P[-int(hi):]:
            if p.spec is t:
                p.role = "tote"
        return
    b = lib.by_role["box"][rng.integers(len(lib.by_role["box"]))]
    lo, hi = lay.boxes_per_pallet
    _stack_boxes(base, b, x, y, top, 0.8, 1.2, zmax, int(rng.integers(lo, hi + 1)), P, rng)


def _place_racks(lay: Layout, lib: C.Library, P: list[Placement], rng, rows_meta: list) -> None:
    frame, beam = lib.one("rack_frame"), lib.one("rack_beam")
    decks = lib.by_role["rack_deck"]
    bw, rd = lay.bay_width, lay.rack_depth
    x0 = lay.rack_x0
    for r in range(lay.rows):
        row = f"/World/Racks/Row_{r + 1:02d}"
        y_row = lay.row_y0(r)
        deck = decks[r % len(decks)] if r % 2 == 0 else None  # odd rows: pallets sit on beams
        for s in range(2):
            ys = y_row + s * (rd + lay.flue)
            for b in range(lay.bays + 1):
                P.append(Placement(f"{row}/Side_{s}/Frame_{b:02d}", frame, (x0 + b * bw, ys, 0.0), role="rack_frame",
                                   extra={"row": r + 1}))
            for b in range(lay.bays):
                xb = x0 + b * bw + 0.04
                bay = f"{row}/Side_{s}/Bay_{b:02d}"
                for lv in range(lay.levels + 1):
                    z = lv * lay.level_pitch
                    if lv > 0:
                        for k, yb in enumerate((ys, ys + rd - 0.05)):
                            P.append(Placement(f"{bay}/Beam_L{lv}_{k}", beam, (xb, yb, z - 0.12), role="rack_beam"))
                        if deck is not None:
                            P.append(Placement(f"{bay}/Deck_L{lv}", deck, (xb, ys, z), role="rack_deck"))
                    zl = z + (0.025 if (lv > 0 and deck is not None) else 0.0)
                    for slot in range(3):
                        if rng.random() < lay.fill:
                            _load(f"{bay}/L{lv}_S{slot}", lib, xb + 0.05 + slot * 0.87, ys - 0.05, zl,
                                  zl + lay.level_pitch - 0.3, lay, rng, P)
        rows_meta.append({"row": r + 1, "prim": row, "xy_min": [x0 - 0.075, y_row - 0.05],
                          "xy_max": [x0 + lay.bays * bw + 0.075, y_row + lay.row_depth + 0.05]})


def _place_office(lay: Layout, lib: C.Library, P: list[Placement], rng) -> dict:
    ow, od, oh = lay.office
    x0, y0 = 0.3, lay.depth - 0.3 - od
    pw = lib.one("plinth").size[0]
    P.append(Placement("/World/Office/Floor", lib.one("office_floor"), (x0, y0, 0.0), role="office_floor"))
    P.append(Placement("/World/Office/Ceiling", lib.one("office_ceiling"), (x0, y0, oh), role="office_ceiling"))
    # glazed fronts: south side (along x, at y0) and east side (along y, at x0 + ow)
    fronts = [("South", int(round(ow / pw)), lambda i: ((x0 + i * pw, y0 - 0.2, 0.0), 0.0)),
              ("East", int(round(od / pw)), lambda i: ((x0 + ow + 0.2, y0 + i * pw, 0.0), 90.0))]
    for side, n, place in fronts:
        for i in range(n):
            t, rz = place(i)
            c, s = np.cos(np.deg2rad(rz)), np.sin(np.deg2rad(rz))
            loc = lambda x, y, z: (t[0] + c * x - s * y, t[1] + s * x + c * y, t[2] + z)  # noqa: E731
            base = f"/World/Office/{side}_{i:02d}"
            if side == "South" and i == n - 1:
                P.append(Placement(f"{base}/Wall", lib.one("office_wall_door"), loc(0, 0.04, 0), rz, "office_wall"))
                P.append(Placement(f"{base}/Door", lib.one("steel_door"), loc(pw / 2 - 0.5, 0.06, 0), rz, "door"))
                continue
            P.append(Placement(f"{base}/Plinth", lib.one("plinth"), t, rz, "office_wall"))
            P.append(Placement(f"{base}/Glass", lib.one("office_glass"), loc(0.05, 0.09, 0.9), rz, "office_glass"))
            P.append(Placement(f"{base}/Frame", lib.one("office_frame"), loc(0.05, 0.09, 0.9), rz, "office_frame"))
            P.append(Placement(f"{base}/Header", lib.one("office_header"), loc(0, 0.04, 2.7), rz, "office_wall"))
    # a meeting-room partition across the office (plain drywall)
    for i in range(2):
        P.append(Placement(f"/World/Office/Partition_{i}", lib.one("office_wall"), (x0 + i * pw, y0 + od / 2, 0.0), 0.0,
                           "office_wall"))
    k = 0
    for i in range(max(1, int(ow // 3.2))):
        for j in range(max(1, int(od // 3.0))):
            dx, dy = x0 + 0.8 + i * 3.2, y0 + 0.8 + j * 3.0
            if dx + 1.6 > x0 + ow - 0.5 or dy + 1.6 > y0 + od - 0.3:
                continue
            P.append(Placement(f"/World/Office/Furniture/Desk_{k:02d}", lib.one("desk"), (dx, dy, 0.01), role="desk"))
            P.append(Placement(f"/World/Office/Furniture/Chair_{k:02d}", lib.one("chair"), (dx + 0.8, dy - 0.3, 0.01), role="chair"))
            k += 1
    for i in range(2):
        P.append(Placement(f"/World/Office/Furniture/Cabinet_{i}", lib.one("cabinet"), (x0 + 0.3 + i * 1.0, lay.depth - 0.8, 0.01),
                           role="cabinet"))
    if lib.by_role.get("vinyl_floor"):
        P.append(Placement("/World/Office/Kitchen/Floor", lib.one("vinyl_floor"), (x0 + ow - 3.2, lay.depth - 3.4, 0.012),
                           role="kitchen_floor"))
    return {"xy_min": [x0, y0 - 0.25], "xy_max": [x0 + ow + 0.25, lay.depth - 0.3]}


def _place_staging(lay: Layout, lib: C.Library, P: list[Placement], rng, office_box) -> list:
    """Floor-stacked pallet blocks in the open area west of the racks (Phase III removes some)."""
    x_lo, x_hi = 1.0, lay.rack_x0 - lay.aisle
    y_lo, y_hi = lay.dock_aisle + 0.5, office_box["xy_min"][1] - MIN_AISLE_M - 0.5
    blocks = []
    bw, bd = 2.0, 2.5  # 2 x 2 slots of 0.8 x 1.2 with gaps
    nb = 0
    y = y_lo
    while y + bd <= y_hi and nb < lay.staging_blocks:
        x = x_lo
        while x + bw <= x_hi and nb < lay.staging_blocks:
            base = f"/World/Staging/Block_{nb:02d}"
            for i in range(2):
                for j in range(2):
                    _load(f"{base}/S{i}{j}", lib, x + i * 1.0, y + j * 1.3, 0.0, 1.8, lay, rng, P)
            blocks.append({"block": nb, "prim": base, "xy_min": [x, y], "xy_max": [x + bw, y + bd]})
            nb += 1
            x += bw + MIN_AISLE_M + 0.5
        y += bd + MIN_AISLE_M + 0.5
    # vehicles parked by the dock aisle, in the open area
    for i, f in enumerate(lib.by_role.get("forklift", [])):
        P.append(Placement(f"/World/Vehicles/Forklift_{i:02d}", f, (1.5 + 3.0 * i, 0.6, 0.0), role="forklift"))
    for i, a in enumerate(lib.by_role.get("amr", [])):
        P.append(Placement(f"/World/Vehicles/AMR_{i:02d}", a, (lay.rack_x0 + 1.0 + 2.0 * i, 1.0, 0.0), role="amr"))
    return blocks


def _geo(lay: Layout) -> dict:
    pw = 5.0 if lay.width <= 60 else 6.0
    # slab tiles ~10 m dividing the floor exactly
    nx, ny = max(1, int(round(lay.width / 10))), max(1, int(round(lay.depth / 10)))
    return dict(slab_tile=(lay.width / nx, lay.depth / ny), wall_panel=pw, height=lay.height, depth=lay.depth,
                roof_sheet=(lay.width / max(1, round(lay.width / 12.0)), lay.depth / max(1, round(lay.depth / 3.0))), rack_height=(lay.levels + 1) * lay.level_pitch,
                rack_depth=lay.rack_depth, bay_width=lay.bay_width, office=lay.office, pane_w=1.25)


def _write_asset(root: Path, spec: AssetSpec) -> None:
    from pxr import Gf, Kind, Sdf, Vt

    fp = root / spec.path
    fp.parent.mkdir(parents=True, exist_ok=True)
    layer = Sdf.Layer.CreateNew(str(fp))
    meshes = spec.mesh if isinstance(spec.mesh, list) else [("Geom", spec.mesh)]
    with Sdf.ChangeBlock():
        layer.pseudoRoot.SetInfo("upAxis", "Z")
        layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
        layer.defaultPrim = "Root"
        layer.customLayerData = {"creator": "lucid scene generate", "asset": Path(spec.path).stem}
        root_spec = Sdf.PrimSpec(layer, "Root", Sdf.SpecifierDef, "Xform")
        root_spec.kind = Kind.Tokens.component
        root_spec.assetInfo = {"name": Path(spec.path).stem, "identifier": Sdf.AssetPath(Path(spec.path).name),
                               "version": "1.0"}
        for name, m in meshes:
            ms = Sdf.PrimSpec(root_spec, name, Sdf.SpecifierDef, "Mesh")

            def attr(n, t, v, uniform=False, interp=None):
                a = Sdf.AttributeSpec(ms, n, t, Sdf.VariabilityUniform if uniform else Sdf.VariabilityVarying)
                a.default = v
                if interp:
                    a.SetInfo("interpolation", interp)

            pts = np.ascontiguousarray(m.points, np.float32)
            attr("points", Sdf.ValueTypeNames.Point3fArray, Vt.Vec3fArray.FromNumpy(pts))
            attr("faceVertexCounts", Sdf.ValueTypeNames.IntArray, Vt.IntArray.FromNumpy(np.ascontiguousarray(m.counts, np.int32)))
            attr("faceVertexIndices", Sdf.ValueTypeNames.IntArray, Vt.IntArray.FromNumpy(np.ascontiguousarray(m.indices, np.int32)))
            attr("normals", Sdf.ValueTypeNames.Normal3fArray, Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(m.normals, np.float32)),
                 interp="vertex")
            lo, hi = pts.min(0), pts.max(0)
            attr("extent", Sdf.ValueTypeNames.Float3Array, Vt.Vec3fArray([Gf.Vec3f(*map(float, lo)), Gf.Vec3f(*map(float, hi))]))
            attr("primvars:displayColor", Sdf.ValueTypeNames.Color3fArray, Vt.Vec3fArray([Gf.Vec3f(*spec.color)]), interp="constant")
            if spec.opacity < 1.0:
                attr("primvars:displayOpacity", Sdf.ValueTypeNames.FloatArray, Vt.FloatArray([spec.opacity]), interp="constant")
            attr("subdivisionScheme", Sdf.ValueTypeNames.Token, "none", uniform=True)
            attr("doubleSided", Sdf.ValueTypeNames.Bool, spec.opacity < 1.0, uniform=True)
    layer.Save()


def write_used_assets(out_dir: Path, lib: C.Library, P: list[Placement], progress=None) -> tuple[list[AssetSpec], set]:
    """Write the asset files the placements reference; returns (specs written, their paths)."""
    # only asset files the stage references are written (a variant the dice never placed is not
    # part of the scene, as in a real asset pack copied with the stage)
    used_ids = {id(p.spec) for p in P}
    specs = [s for s in lib.all if id(s) in used_ids]
    seen = set()
    for s in specs:
        if s.path in seen:
            raise RuntimeError(f"duplicate asset path {s.path}")
        seen.add(s.path)
    for i, s in enumerate(specs):
        _write_asset(out_dir, s)
        if progress:
            progress(i + 1, len(specs))
    return specs, seen


def write_stage(stage_path: Path, placements: list[Placement], meta: dict) -> None:
    """Author the stage layer: groups as Xforms, placements as instanceable referencing Xforms."""
    from pxr import Sdf, Vt

    stage_path = Path(stage_path)
    if stage_path.exists():
        stage_path.unlink()
    layer = Sdf.Layer.CreateNew(str(stage_path))
    with Sdf.ChangeBlock():
        layer.pseudoRoot.SetInfo("upAxis", "Z")
        layer.pseudoRoot.SetInfo("metersPerUnit", 1.0)
        layer.defaultPrim = "World"
        layer.customLayerData = {"creator": "lucid scene generate", **{k: v for k, v in meta.items() if k != "layout"}}
        for p in placements:
            parent_path = Sdf.Path(p.path).GetParentPath()
            _ensure_xforms(layer, parent_path)
            ps = Sdf.PrimSpec(layer.GetPrimAtPath(parent_path), Sdf.Path(p.path).name, Sdf.SpecifierDef, "Xform")
            ps.referenceList.prependedItems.append(Sdf.Reference("./" + p.spec.path))
            ps.instanceable = True
            cd = {"lucid": {"role": p.role or p.spec.role}}
            for k, v in p.extra.items():
                cd["lucid"][k] = v
            ps.customData = cd
            _set_xform(ps, p.t, p.rz)
    layer.Save()


def _ensure_xforms(layer, path) -> None:
    from pxr import Sdf

    if path == Sdf.Path.absoluteRootPath or layer.GetPrimAtPath(path):
        return
    _ensure_xforms(layer, path.GetParentPath())
    parent = layer.GetPrimAtPath(path.GetParentPath()) if path.GetParentPath() != Sdf.Path.absoluteRootPath else layer.pseudoRoot
    Sdf.PrimSpec(parent, path.name, Sdf.SpecifierDef, "Xform")


def _set_xform(ps, t, rz: float) -> None:
    from pxr import Gf, Sdf, Vt

    a = ps.attributes.get("xformOp:translate") or Sdf.AttributeSpec(ps, "xformOp:translate", Sdf.ValueTypeNames.Double3)
    a.default = Gf.Vec3d(*map(float, t))
    ops = ["xformOp:translate"]
    if rz:
        b = ps.attributes.get("xformOp:rotateZ") or Sdf.AttributeSpec(ps, "xformOp:rotateZ", Sdf.ValueTypeNames.Float)
        b.default = float(rz)
        ops.append("xformOp:rotateZ")
    o = ps.attributes.get("xformOpOrder") or Sdf.AttributeSpec(
        ps, "xformOpOrder", Sdf.ValueTypeNames.TokenArray, Sdf.VariabilityUniform)
    o.default = Vt.TokenArray(ops)


def generate_warehouse(out_dir: Path, size: str = "small", seed: int = 0, layout: str | dict | None = None,
                       progress=None, detail: int | str | None = None, profile: str | None = None,
                       force: bool = False) -> dict:
    """Generate a warehouse of generator profile ``profile`` (None = ``standard``, see
    ``profiles.py``) under ``out_dir``; returns the ground-truth dict also written to
    ``out_dir/ground_truth.json``. Deterministic per (profile, size, seed, layout, detail).
    ``detail``: ``"base"`` or ``"render"`` (``detail.py``: render tessellation on the same solids),
    or an asset level of detail 0-2 (None / -1 = the size's own: small 0, medium 1, paper 2); an
    unknown value raises ``LucidInputError("scene.detail")``.
    ``progress``: optional callable(done, total) for asset writing. A size the profile does not
    define raises ``LucidInputError`` naming ``size``.

    Atomic (``lucid_core.io_atomic.atomic_dir``): an interrupted run leaves the old folder or
    none; an existing non-empty ``out_dir`` is refused unless ``force`` (replaced as a whole)."""
    from lucid_core.io_atomic import atomic_dir
    from lucid_core.scene.generator.profiles import get_profile

    prof = get_profile(profile)
    parse_detail(detail)  # an unknown level is refused before the folder is touched
    if size not in prof.sizes:
        raise LucidInputError("size", f"profile {prof.name!r} has sizes {', '.join(prof.sizes)}, got {size!r}")
    if prof.name == "standard":
        make_layout(size, layout)  # bad size/layout: refused before the folder is touched
    with atomic_dir(out_dir, force=force, field="--out") as tmp:
        return prof.generate(Path(tmp), size=size, seed=seed, layout=layout, progress=progress, detail=detail)


@register_profile("standard", sizes=("small", "medium", "paper"),
                  description="the original procedural warehouse: 8-12 m hall, 3-4 m racks, office, staging, "
                              "4 automatic ceiling APs")
def _generate_standard(out_dir: Path, size: str = "small", seed: int = 0, layout: str | dict | None = None,
                       progress=None, detail: int | str | None = None) -> dict:
    lay = make_layout(size, layout)
    rng = np.random.default_rng(seed)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    lod, render = parse_detail(detail)
    with render_detail(render):  # render tessellation consumes no random numbers: same placements
        lib = C.build_library(size, rng, _geo(lay), detail=lod)
    P: list[Placement] = []
    rows_meta: list = []
    _place_structure(lay, lib, P)
    _place_racks(lay, lib, P, rng, rows_meta)
    office = _place_office(lay, lib, P, rng)
    staging = _place_staging(lay, lib, P, rng, office)
    specs, seen = write_used_assets(out_dir, lib, P, progress)
    used = {p.spec.path for p in P}
    uses: dict[int, int] = {}
    for p in P:  # one pass (the paper size has ~17 k placements)
        uses[id(p.spec)] = uses.get(id(p.spec), 0) + 1
    faces = sum(s.mesh.n_triangles * uses.get(id(s), 0) for s in specs)
    meta = {"size": size, "seed": int(seed)}
    gt = {
        "stage": STAGE_NAME,
        "profile": "standard",
        "size": size,
        "seed": int(seed),
        "detail": int(C.LOD[size] if lod is None else lod),
        "detail_level": detail_name(render),
        "assets": {s.path: s.material for s in specs},
        "layout": {
            "building": {"width": lay.width, "depth": lay.depth, "height": lay.height},
            "aisle_m": lay.aisle, "min_aisle_m": MIN_AISLE_M, "rows": rows_meta, "office": office,
            "staging_blocks": staging,
        },
        "placements": len(P),
        "unused_assets": sorted(set(seen) - used),
    }
    gt["faces"] = int(faces)  # triangles of the scene, every placement counted
    gt["asset_triangles"] = int(sum(s.mesh.n_triangles for s in specs))  # of the distinct asset files
    write_stage(out_dir / STAGE_NAME, P, meta)
    (out_dir / GT_NAME).write_text(json.dumps(gt, indent=1))
    return gt


def load_ground_truth(scene_dir: Path) -> dict:
    p = Path(scene_dir) / GT_NAME
    if not p.exists():
        raise LucidInputError("SRC", f"no {GT_NAME} next to the stage in {scene_dir}")
    return json.loads(p.read_text())
