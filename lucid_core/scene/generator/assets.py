"""The procedural asset library: one builder per asset family, one material per asset file.

Each ``AssetSpec`` is one USD file: an Isaac/SimReady-style relative path, the true ITU material
(written only to ``ground_truth.json``, never into the USD), a display colour/opacity (what a
thumbnail shows), and the mesh. ``lod`` 0/1/2 scales tessellation (small/medium/paper scenes):
bevels, cylinder segments, perforations and corrugations grow with it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lucid_core.scene.generator import geometry as g


@dataclass
class AssetSpec:
    """One asset file. ``size``: local bbox extent (m); ``role``: what the layout uses it for."""

    path: str
    material: str
    role: str
    mesh: g.Mesh
    color: tuple[float, float, float]
    opacity: float = 1.0
    size: tuple[float, float, float] = (0.0, 0.0, 0.0)
    meta: dict = field(default_factory=dict)


def _spec(path, material, role, mesh, color, opacity=1.0, **meta) -> AssetSpec:
    bb = mesh.bbox()
    return AssetSpec(path, material, role, mesh, tuple(float(c) for c in color), opacity,
                     tuple(float(x) for x in bb[1] - bb[0]), meta)


def _seg(lod: int, base: int) -> int:
    return base * (1, 2, 4)[lod]


def _jitter(rng, c, s=0.04):
    return np.clip(np.asarray(c) + rng.uniform(-s, s, 3), 0, 1)


# ---------------------------------------------------------------- structure
def floor_slab(w: float, d: float, lod: int, rng) -> g.Mesh:
    """Concrete slab panel w x d, 0.25 m thick, top at z=0, chamfered joints."""
    c = (0.0, 0.01, 0.02)[lod]
    return g.chamfer_box((0, 0, -0.25), (w - 0.01, d - 0.01, 0.0), c)


def concrete_wall(w: float, h: float, openings, lod: int) -> g.Mesh:
    m = g.panel_with_openings(w, h, 0.25, openings)
    if lod >= 1:  # reveal strips around the openings (frames cast in the panel)
        parts = [m]
        for x0, z0, x1, z1 in openings:
            parts.append(g.boxes(np.array([[x0 - 0.05, -0.03, z1], [x0 - 0.05, -0.03, z0]]),
                                 np.array([[x1 + 0.05, 0.0, z1 + 0.08], [x1 + 0.05, 0.0, max(z0, 0) + 0.02]])))
        m = g.merge(parts)
    return m


def pilaster(w: float, h: float, lod: int) -> g.Mesh:
    c = (0.0, 0.02, 0.03)[lod]
    parts = [g.chamfer_box((0, 0, 0), (w, w, h), c)]
    if lod >= 1:
        parts.append(g.chamfer_box((-0.05, -0.05, 0), (w + 0.05, w + 0.05, 0.4), c))
    return g.merge(parts)


def roof_deck(length: float, width: float, lod: int) -> g.Mesh:
    waves = max(2, int(width / 0.2)) if lod else max(2, int(width / 1.0))
    return g.corrugated_sheet(length, width, waves, 0.04, seg_per_wave=(2, 6, 8)[lod])


def roof_truss(span: float, lod: int) -> g.Mesh:
    """Steel I-beam rafter along y with web stiffeners (flanges + web as boxes)."""
    h, b, tw, tf = 0.5, 0.2, 0.012, 0.018
    parts = [g.boxes(np.array([[-b / 2, 0, 0], [-b / 2, 0, h - tf], [-tw / 2, 0, tf]]),
                     np.array([[b / 2, span, tf], [b / 2, span, h], [tw / 2, span, h - tf]]))]
    if lod >= 1:
        ys = np.arange(0.5, span, (2.0, 1.0, 0.5)[lod])
        parts.append(g.boxes(np.stack([np.full_like(ys, -b / 2), ys, np.full_like(ys, tf)], 1),
                             np.stack([np.full_like(ys, b / 2), ys + 0.01, np.full_like(ys, h - tf)], 1)))
    return g.merge(parts)


# ---------------------------------------------------------------- racks
def rack_upright_frame(depth: float, height: float, lod: int) -> g.Mesh:
    """Pallet-rack end frame in the y-z plane at x=0: two perforated C-section uprights
    (80 x 60 mm), horizontal and diagonal tube bracing, base plates."""
    parts = []
    w = 0.08
    nz = max(2, int(height / (0.5, 0.1, 0.05)[lod]))
    for y0 in (0.0, depth - 0.06):
        if lod == 0:
            parts.append(g.box((-w / 2, y0, 0), (w / 2, y0 + 0.06, height)))
            continue
        keep = np.ones((4, nz), bool)
        keep[1:3, 1::2] = False  # teardrop slots in the web, every other pitch
        parts.append(g.grid_sheet((-w / 2, y0, 0), (w, 0, 0), (0, 0, height), 4, nz, keep, 0.002))
        for x in (-w / 2, w / 2 - 0.002):  # flanges
            parts.append(g.box((x, y0, 0), (x + 0.002, y0 + 0.06, height)))
        parts.append(g.chamfer_box((-0.075, y0 - 0.045, 0), (0.075, y0 + 0.105, 0.008), 0.002))
    n_seg = (4, 12, 20)[lod]
    levels = np.arange(0.15, height, 1.2)
    for i, z in enumerate(levels):
        parts.append(g.cylinder((0, 0.06, z), (0, depth - 0.06, z), 0.02, n_seg, caps=lod > 0))
        if i + 1 < len(levels):
            z2 = levels[i + 1]
            a, b = ((0.06, z), (depth - 0.06, z2)) if i % 2 == 0 else ((depth - 0.06, z), (0.06, z2))
            parts.append(g.cylinder((0, a[0], a[1]), (0, b[0], b[1]), 0.016, n_seg, caps=lod > 0))
    if lod == 2:  # bolts at every brace joint
        for z in levels:
            for y in (0.03, depth - 0.03):
                parts.append(g.cylinder((-0.05, y, z), (0.05, y, z), 0.008, 8))
    return g.merge(parts)


def rack_beam(length: float, lod: int) -> g.Mesh:
    """Box-section step beam along x (front+back pair spaced by the frame depth is placed twice)."""
    parts = [g.chamfer_box((0, 0, 0), (length, 0.05, 0.12), (0.0, 0.004, 0.006)[lod])]
    if lod >= 1:  # end connector plates with hooks
        for x0 in (0.0, length - 0.01):
            parts.append(g.box((x0, -0.04, -0.02), (x0 + 0.01, 0.05, 0.16)))
            if lod == 2:
                for k in range(3):
                    parts.append(g.cylinder((x0, -0.02, 0.02 + 0.05 * k), (x0 + 0.01, -0.02, 0.02 + 0.05 * k), 0.006, 8))
    return g.merge(parts)


def rack_deck_wood(length: float, depth: float, lod: int) -> g.Mesh:
    """Timber deck boards across the beams."""
    n = max(2, int(length / (0.6, 0.15, 0.1)[lod]))
    pitch = length / n
    parts = [g.chamfer_box((i * pitch + 0.005, 0, 0), ((i + 1) * pitch - 0.005, depth, 0.022), (0, 0.002, 0.003)[lod])
             for i in range(n)]
    return g.merge(parts)


def rack_deck_chipboard(length: float, depth: float, lod: int) -> g.Mesh:
    return g.chamfer_box((0, 0, 0), (length, depth, 0.025), (0, 0.003, 0.004)[lod])


def rack_deck_wire(length: float, depth: float, lod: int) -> g.Mesh:
    """Galvanised wire-mesh deck: a grid of thin rods plus U-channel supports."""
    pitch = (0.25, 0.1, 0.05)[lod]
    seg = (3, 4, 6)[lod]
    parts = []
    for x in np.arange(0.02, length, pitch):
        parts.append(g.cylinder((x, 0, 0.03), (x, depth, 0.03), 0.003, seg, caps=False))
    for y in np.arange(0.02, depth, pitch * 2):
        parts.append(g.cylinder((0, y, 0.036), (length, y, 0.036), 0.003, seg, caps=False))
    for x in (0.2, length / 2, length - 0.2):
        parts.append(g.box((x - 0.02, 0, 0), (x + 0.02, depth, 0.03)))
    return g.merge(parts)


# ---------------------------------------------------------------- loads
def pallet_eur(lod: int, w=1.2, d=0.8) -> g.Mesh:
    """EUR/EPAL-style block pallet: 5 top boards, 3 stringer boards, 9 blocks, 3 bottom boards."""
    c = (0.0, 0.004, 0.006)[lod]
    parts = []
    for i in range(5):
        y = i * (d - 0.1) / 4
        parts.append(g.chamfer_box((0, y, 0.122), (w, y + 0.1, 0.144), c))
    for y in (0, (d - 0.1) / 2, d - 0.1):
        parts.append(g.chamfer_box((0, y, 0.1), (w, y + 0.1, 0.122), c))
        for x in (0, (w - 0.145) / 2, w - 0.145):
            parts.append(g.chamfer_box((x, y, 0.022), (x + 0.145, y + 0.1, 0.1), c))
        parts.append(g.chamfer_box((0, y, 0), (w, y + 0.1, 0.022), c))
    if lod == 2:  # nail heads
        for y in (0.05, d / 2, d - 0.05):
            for x in (0.07, w / 2, w - 0.07):
                parts.append(g.cylinder((x, y, 0.144), (x, y, 0.147), 0.006, 8))
    return g.merge(parts)


def pallet_plastic(lod: int, w=1.2, d=0.8) -> g.Mesh:
    """Nestable plastic pallet: ribbed deck with cut-outs on nine feet."""
    n = (2, 6, 12)[lod]
    keep = np.ones((n * 3, n * 2), bool)
    keep[1::3, 1::2] = False
    parts = [g.grid_sheet((0, 0, 0.15), (w, 0, 0), (0, d, 0), n * 3, n * 2, keep, 0.01)]
    for x in (0.02, w / 2 - 0.09, w - 0.2):
        for y in (0.02, d / 2 - 0.09, d - 0.2):
            parts.append(g.chamfer_box((x, y, 0), (x + 0.18, y + 0.18, 0.14), (0, 0.01, 0.015)[lod]))
    return g.merge(parts)


def card_box(sx: float, sy: float, sz: float, lod: int) -> g.Mesh:
    """Corrugated-cardboard shipping box with rounded edges, top flap seam and tape strip."""
    c = (0.0, 0.006, 0.01)[lod]
    parts = [g.chamfer_box((0, 0, 0), (sx, sy, sz), c)]
    if lod >= 1:
        parts.append(g.box((sx / 2 - 0.025, -0.001, sz - 0.08), (sx / 2 + 0.025, sy + 0.001, sz + 0.001)))
        parts.append(g.box((sx / 2 - 0.025, -0.001, 0), (sx / 2 + 0.025, 0.0005, sz)))
    if lod == 2:
        parts.append(g.box((0.002, sy / 2 - 0.002, sz - 0.001), (sx - 0.002, sy / 2 + 0.002, sz + 0.0015)))
    return g.merge(parts)


def plastic_crate(sx: float, sy: float, sz: float, lod: int) -> g.Mesh:
    """Stackable tote: ribbed walls with vent cut-outs and hand-hole, solid base."""
    n = (2, 5, 9)[lod]
    parts = [g.box((0, 0, 0), (sx, sy, 0.01))]
    for (o, u, nu) in (((0, 0, 0), (sx, 0, 0), 3 * n), ((sx, sy, 0), (-sx, 0, 0), 3 * n),
                       ((0, sy, 0), (0, -sy, 0), 2 * n), ((sx, 0, 0), (0, sy, 0), 2 * n)):
        keep = np.ones((nu, 2 * n), bool)
        keep[1:-1:2, 1 : n] = False  # vents
        keep[nu // 2 - 1 : nu // 2 + 1, -2] = False  # hand-hole
        parts.append(g.grid_sheet(o, u, (0, 0, sz), nu, 2 * n, keep, 0.004))
    return g.merge(parts)


def plywood_crate(sx: float, sy: float, sz: float, lod: int) -> g.Mesh:
    parts = [g.chamfer_box((0, 0, 0), (sx, sy, sz), (0, 0.003, 0.005)[lod])]
    if lod >= 1:  # battens
        for x in (0.0, sx - 0.05):
            parts.append(g.box((x, -0.02, 0), (x + 0.05, 0, sz)))
            parts.append(g.box((x, sy, 0), (x + 0.05, sy + 0.02, sz)))
    return g.merge(parts)


def drum(r: float, h: float, lod: int) -> g.Mesh:
    n = _seg(lod, 12)
    parts = [g.cylinder((0, 0, 0), (0, 0, h), r, n)]
    for z in (h / 3, 2 * h / 3):  # rolling hoops
        parts.append(g.cylinder((0, 0, z - 0.01), (0, 0, z + 0.01), r + 0.008, n, caps=False))
    return g.merge(parts)


# ---------------------------------------------------------------- office
def plasterboard_wall(w: float, h: float, lod: int, door: bool = False) -> g.Mesh:
    openings = [(w / 2 - 0.45, 0.0, w / 2 + 0.45, 2.1)] if door else []
    return g.panel_with_openings(w, h, 0.12, openings)


def glass_pane(w: float, h: float, lod: int) -> g.Mesh:
    return g.box((0, 0, 0), (w, 0.012, h))


def window_frame(w: float, h: float, lod: int) -> g.Mesh:
    """Aluminium mullion frame around a w x h pane (profiles 50 x 80 mm)."""
    p = 0.05
    c = (0, 0.003, 0.005)[lod]
    return g.merge([
        g.chamfer_box((-p, -0.034, -p), (w + p, 0.046, 0), c),
        g.chamfer_box((-p, -0.034, h), (w + p, 0.046, h + p), c),
        g.chamfer_box((-p, -0.034, 0), (0, 0.046, h), c),
        g.chamfer_box((w, -0.034, 0), (w + p, 0.046, h), c),
    ])


def ceiling_tiles(w: float, d: float, lod: int) -> g.Mesh:
    """Suspended mineral-fibre ceiling tiles (0.6 m grid)."""
    nx, ny = max(1, int(w / 0.6)), max(1, int(d / 0.6))
    xs = np.arange(nx) * (w / nx)
    ys = np.arange(ny) * (d / ny)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    lo = np.stack([X.ravel() + 0.005, Y.ravel() + 0.005, np.zeros(X.size)], 1)
    hi = np.stack([X.ravel() + w / nx - 0.005, Y.ravel() + d / ny - 0.005, np.full(X.size, 0.015)], 1)
    return g.boxes(lo, hi)


def carpet_floor(w: float, d: float, lod: int) -> g.Mesh:
    n = (1, 4, 8)[lod]
    return g.grid_sheet((0, 0, 0.008), (w, 0, 0), (0, d, 0), n, n, None, 0.008)


def vinyl_floor(w: float, d: float, lod: int) -> g.Mesh:
    return g.box((0, 0, 0), (w, d, 0.004))


def desk(lod: int) -> g.Mesh:
    c = (0, 0.004, 0.006)[lod]
    return g.merge([g.chamfer_box((0, 0, 0.72), (1.6, 0.8, 0.745), c),
                    g.chamfer_box((0, 0, 0), (0.025, 0.8, 0.72), c),
                    g.chamfer_box((1.575, 0, 0), (1.6, 0.8, 0.72), c),
                    g.chamfer_box((0.025, 0.75, 0.3), (1.575, 0.775, 0.72), c)])


def office_chair(lod: int) -> g.Mesh:
    n = _seg(lod, 6)
    parts = [g.chamfer_box((-0.25, -0.25, 0.42), (0.25, 0.25, 0.5), 0.02),
             g.chamfer_box((-0.23, 0.2, 0.5), (0.23, 0.26, 0.95), 0.02),
             g.cylinder((0, 0, 0.06), (0, 0, 0.42), 0.025, n)]
    for k in range(5):
        a = 2 * np.pi * k / 5
        parts.append(g.cylinder((0, 0, 0.06), (0.3 * np.cos(a), 0.3 * np.sin(a), 0.05), 0.015, n))
    return g.merge(parts)


def cabinet(lod: int) -> g.Mesh:
    parts = [g.chamfer_box((0, 0, 0), (0.9, 0.45, 1.95), (0, 0.005, 0.008)[lod])]
    if lod >= 1:
        parts.append(g.cylinder((0.43, -0.02, 1.0), (0.43, -0.02, 1.15), 0.008, 8))
        parts.append(g.cylinder((0.47, -0.02, 1.0), (0.47, -0.02, 1.15), 0.008, 8))
    return g.merge(parts)


# ---------------------------------------------------------------- doors & vehicles
def rollup_door(w: float, h: float, lod: int) -> g.Mesh:
    """Sectional steel dock door: horizontal corrugated slats plus guide rails."""
    n = max(2, int(h / (0.6, 0.1, 0.05)[lod]))
    slats = g.transform(g.corrugated_sheet(w, h, n, 0.02, (2, 4, 6)[lod]), g.rot_x(90), (0, 0.02, 0))
    return g.merge([slats, g.box((-0.08, -0.05, 0), (0, 0.1, h)), g.box((w, -0.05, 0), (w + 0.08, 0.1, h)),
                    g.box((-0.08, -0.05, h), (w + 0.08, 0.3, h + 0.4))])


def steel_door(lod: int) -> g.Mesh:
    parts = [g.chamfer_box((0, 0, 0), (1.0, 0.05, 2.1), (0, 0.003, 0.005)[lod])]
    parts.append(g.cylinder((0.85, -0.06, 1.05), (0.85, 0.0, 1.05), 0.01, _seg(lod, 6)))
    parts.append(g.cylinder((0.85, -0.06, 1.05), (0.72, -0.06, 1.05), 0.01, _seg(lod, 6)))
    return g.merge(parts)


def forklift(lod: int) -> g.Mesh:
    n = _seg(lod, 10)
    c = (0, 0.02, 0.03)[lod]
    parts = [g.chamfer_box((0, 0, 0.2), (2.2, 1.1, 1.1), c),  # chassis + counterweight
             g.chamfer_box((0.3, 0.1, 1.1), (1.6, 1.0, 1.2), c),  # seat deck
             g.box((0.5, 0.05, 1.2), (0.56, 0.11, 2.2)), g.box((0.5, 0.99, 1.2), (0.56, 1.05, 2.2)),
             g.box((1.6, 0.05, 1.2), (1.66, 0.11, 2.2)), g.box((1.6, 0.99, 1.2), (1.66, 1.05, 2.2)),
             g.box((0.5, 0.05, 2.2), (1.66, 1.05, 2.25)),  # overhead guard
             g.box((-0.1, 0.15, 0.1), (0.0, 0.25, 3.0)), g.box((-0.1, 0.85, 0.1), (0.0, 0.95, 3.0)),  # mast
             g.box((-1.3, 0.2, 0.05), (-0.1, 0.32, 0.1)), g.box((-1.3, 0.78, 0.05), (-0.1, 0.9, 0.1))]  # forks
    for x in (0.35, 1.8):
        for y in (-0.02, 1.12):
            parts.append(g.cylinder((x, y, 0.28), (x, y + (0.2 if y < 0.5 else -0.2), 0.28), 0.28, n))
    return g.merge(parts)


def amr(lod: int) -> g.Mesh:
    n = _seg(lod, 10)
    parts = [g.chamfer_box((0, 0, 0.08), (1.0, 0.7, 0.35), (0, 0.02, 0.03)[lod]),
             g.cylinder((0.5, 0.35, 0.35), (0.5, 0.35, 0.45), 0.06, n)]  # lidar
    for x in (0.2, 0.8):
        for y in (0.02, 0.68):
            parts.append(g.cylinder((x, y, 0.08), (x, y + (0.05 if y < 0.3 else -0.05), 0.08), 0.08, n))
    return g.merge(parts)


def highbay_light(lod: int) -> g.Mesh:
    n = _seg(lod, 12)
    return g.merge([g.cylinder((0, 0, 0), (0, 0, 0.15), 0.22, n), g.cylinder((0, 0, 0.15), (0, 0, 1.0), 0.01, 6)])


def fire_extinguisher(lod: int) -> g.Mesh:
    n = _seg(lod, 10)
    return g.merge([g.cylinder((0, 0, 0), (0, 0, 0.5), 0.08, n), g.cylinder((0, 0, 0.5), (0, 0, 0.58), 0.02, n)])
