"""Polygon-mesh primitives for the procedural warehouse (numpy, metres, Z up).

Meshes carry split vertices at hard edges (one vertex per face corner on flat parts) and vertex
normals, as rendering assets do; curved parts (cylinders, corrugations) share vertices along the
smooth direction. Faces are quads, triangles and convex n-gons (cylinder caps), so ingestion's
triangulation is exercised on real polygon data.
"""

from __future__ import annotations

import contextlib
import contextvars
from dataclasses import dataclass, field

import numpy as np

# ---------------------------------------------------------------- render detail (issue 18)
# The render-detail asset level: every primitive built while ``render_detail(True)`` is active adds
# the tessellation real render assets carry (rounded and chamfered edges, many-segment cylinders,
# subdivided flat panels) on the *same* solid, so the radio geometry (bounding box, surface area per
# material) stays that of the base level within 1 %. A context variable rather than one more
# argument threaded through ~40 asset builders: the builders stay the base level's, and a render
# asset is by construction the base asset re-tessellated.
_RENDER: contextvars.ContextVar[bool] = contextvars.ContextVar("lucid_render_detail", default=False)
RENDER_PANEL_M = 0.5  # largest flat-panel cell of a render asset (m)
RENDER_BEVEL_M = 0.003  # edge radius / chamfer leg a render asset gets where the base has a sharp edge (m)
RENDER_MAX_AREA_LOSS = 0.005  # a bevel added on a sharp edge may remove at most 0.5 % of the part's area
RENDER_ROUND_MIN_SEGMENTS = 24  # base cylinders with fewer segments are prisms: kept on their polygon


@contextlib.contextmanager
def render_detail(on: bool = True):
    """Context: primitives built inside carry render tessellation (``on``) or are the base level."""
    token = _RENDER.set(bool(on))
    try:
        yield
    finally:
        _RENDER.reset(token)


def rendering() -> bool:
    """True inside ``render_detail(True)``."""
    return _RENDER.get()


@dataclass
class Mesh:
    """points float32 [V, 3]; counts int32 [F]; indices int32 [sum(counts)]; normals float32 [V, 3]."""

    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))
    counts: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    indices: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    normals: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))

    @property
    def n_triangles(self) -> int:
        return int(np.sum(self.counts - 2))

    def bbox(self) -> np.ndarray:
        return np.stack([self.points.min(0), self.points.max(0)])


def merge(parts: list[Mesh]) -> Mesh:
    parts = [p for p in parts if p.points.shape[0]]
    if not parts:
        return Mesh()
    offs = np.cumsum([0] + [p.points.shape[0] for p in parts[:-1]])
    return Mesh(
        points=np.concatenate([p.points for p in parts]).astype(np.float32),
        counts=np.concatenate([p.counts for p in parts]).astype(np.int32),
        indices=np.concatenate([p.indices + o for p, o in zip(parts, offs)]).astype(np.int32),
        normals=np.concatenate([p.normals for p in parts]).astype(np.float32),
    )


def transform(m: Mesh, R: np.ndarray | None = None, t=(0.0, 0.0, 0.0)) -> Mesh:
    R = np.eye(3) if R is None else np.asarray(R, float)
    return Mesh(
        points=(m.points @ R.T + np.asarray(t, float)).astype(np.float32),
        counts=m.counts.copy(),
        indices=m.indices.copy(),
        normals=(m.normals @ R.T).astype(np.float32),
    )


def rot_z(deg: float) -> np.ndarray:
    a = np.deg2rad(deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def rot_x(deg: float) -> np.ndarray:
    a = np.deg2rad(deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(deg: float) -> np.ndarray:
    a = np.deg2rad(deg)
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _quads(corners: np.ndarray, normals: np.ndarray) -> Mesh:
    """corners [Q, 4, 3] counter-clockwise seen from outside; normals [Q, 3]."""
    q = corners.shape[0]
    return Mesh(
        points=corners.reshape(-1, 3).astype(np.float32),
        counts=np.full(q, 4, np.int32),
        indices=np.arange(4 * q, dtype=np.int32),
        normals=np.repeat(normals, 4, axis=0).astype(np.float32),
    )


def box(lo, hi) -> Mesh:
    """Axis-aligned box [lo, hi] (m) as 6 quads with split vertices. Render detail: the four edges
    along the longest axis rounded, faces subdivided (``render_box``)."""
    if _RENDER.get():
        return render_box(lo, hi, 0.0, "round")
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    c = np.array(
        [
            [[x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0]],  # -z
            [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]],  # +z
            [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]],  # -y
            [[x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0]],  # +y
            [[x0, y0, z0], [x0, y0, z1], [x0, y1, z1], [x0, y1, z0]],  # -x
            [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]],  # +x
        ],
        float,
    )
    n = np.array([[0, 0, -1], [0, 0, 1], [0, -1, 0], [0, 1, 0], [-1, 0, 0], [1, 0, 0]], float)
    return _quads(c, n)


def boxes(los: np.ndarray, his: np.ndarray) -> Mesh:
    """Many axis-aligned boxes at once (vectorised ``box``)."""
    los = np.asarray(los, float).reshape(-1, 3)
    his = np.asarray(his, float).reshape(-1, 3)
    if los.shape[0] == 0:
        return Mesh()
    if _RENDER.get():
        return merge([box(a, b) for a, b in zip(los, his)])
    tmpl = box((0, 0, 0), (1, 1, 1))
    p = tmpl.points[None, :, :] * (his - los)[:, None, :] + los[:, None, :]
    k = los.shape[0]
    nv = tmpl.points.shape[0]
    return Mesh(
        points=p.reshape(-1, 3).astype(np.float32),
        counts=np.tile(tmpl.counts, k),
        indices=(tmpl.indices[None, :] + nv * np.arange(k)[:, None]).reshape(-1).astype(np.int32),
        normals=np.tile(tmpl.normals, (k, 1)),
    )


_CHAMFER_CACHE: dict = {}


def chamfer_box(lo, hi, c: float) -> Mesh:
    """Box with all 12 edges chamfered by ``c`` metres: 6 faces, 12 edge bevels, 8 corner
    triangles (26 polygons), split vertices. Falls back to ``box`` when c is negligible."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    size = hi - lo
    c = float(min(c, 0.45 * size.min()))
    if _RENDER.get():  # the same chamfered solid (or a sharp one newly chamfered), subdivided
        return render_box(lo, hi, c if c >= 1e-4 else 0.0, "chamfer")
    if c < 1e-4:
        return box(lo, hi)
    key = (tuple(np.round(size, 5)), round(c, 5))
    if key not in _CHAMFER_CACHE:
        _CHAMFER_CACHE[key] = _chamfer_unit(size, c)
    m = _CHAMFER_CACHE[key]
    return Mesh(m.points + lo.astype(np.float32), m.counts.copy(), m.indices.copy(), m.normals.copy())


def _chamfer_unit(size: np.ndarray, c: float) -> Mesh:
    from scipy.spatial import ConvexHull

    h = size / 2
    pts = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                s = np.array([sx, sy, sz], float)
                for ax in range(3):
                    p = s * (h - c)
                    p[ax] = s[ax] * h[ax]
                    pts.append(p)
    pts = np.array(pts)
    hull = ConvexHull(pts)
    # group hull triangles into planar facets
    eq = np.round(hull.equations, 6)
    _, inv = np.unique(eq, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    P, C, I, N = [], [], [], []
    off = 0
    for f in range(inv.max() + 1):
        tri = hull.simplices[inv == f]
        vids = np.unique(tri)
        n = hull.equations[inv == f][0, :3]
        v = pts[vids]
        ctr = v.mean(0)
        a = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
        a /= np.linalg.norm(a)
        b = np.cross(n, a)
        ang = np.arctan2((v - ctr) @ b, (v - ctr) @ a)
        v = v[np.argsort(ang)]
        P.append(v)
        N.append(np.repeat(n[None], len(v), 0))
        C.append(len(v))
        I.extend(range(off, off + len(v)))
        off += len(v)
    return Mesh(
        (np.concatenate(P) + h).astype(np.float32),
        np.array(C, np.int32),
        np.array(I, np.int32),
        np.concatenate(N).astype(np.float32),
    )


def cylinder(p0, p1, r: float, n: int = 16, caps: bool = True) -> Mesh:
    """Cylinder of radius ``r`` from p0 to p1 (m): ``n`` side quads with smooth normals and two
    n-gon caps with their own flat normals."""
    p0 = np.asarray(p0, float)
    p1 = np.asarray(p1, float)
    ax = p1 - p0
    L = np.linalg.norm(ax)
    if L < 1e-9:
        return Mesh()
    if _RENDER.get():
        return render_cylinder(p0, p1, r, n, caps)
    ax /= L
    a = np.cross(ax, [1.0, 0, 0] if abs(ax[0]) < 0.9 else [0, 1.0, 0])
    a /= np.linalg.norm(a)
    b = np.cross(ax, a)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    ring = np.cos(t)[:, None] * a + np.sin(t)[:, None] * b  # [n, 3] unit radial
    bot = p0 + r * ring
    top = p1 + r * ring
    pts = [bot, top]
    nrm = [ring, ring]
    j = np.arange(n)
    jn = (j + 1) % n
    side = np.stack([j, jn, n + jn, n + j], 1)
    counts = [np.full(n, 4)]
    idx = [side.reshape(-1)]
    off = 2 * n
    if caps:
        pts += [bot[::-1], top]
        nrm += [np.repeat(-ax[None], n, 0), np.repeat(ax[None], n, 0)]
        counts += [np.array([n, n])]
        idx += [np.arange(off, off + n), np.arange(off + n, off + 2 * n)]
    return Mesh(
        np.concatenate(pts).astype(np.float32),
        np.concatenate(counts).astype(np.int32),
        np.concatenate(idx).astype(np.int32),
        np.concatenate(nrm).astype(np.float32),
    )


def grid_sheet(origin, u, v, nu: int, nv: int, keep: np.ndarray | None = None, thickness: float = 0.0) -> Mesh:
    """A flat sheet spanning ``origin + [0,1]u + [0,1]v`` split into nu x nv quads; cells where
    ``keep`` [nu, nv] is False are cut out (perforations, openings). Two-sided when
    ``thickness`` > 0 (second face offset along the normal)."""
    origin = np.asarray(origin, float)
    u = np.asarray(u, float)
    v = np.asarray(v, float)
    n = np.cross(u, v)
    n /= np.linalg.norm(n)
    if keep is None:
        keep = np.ones((nu, nv), bool)
    if _RENDER.get():  # each cell split 2 x 2: the same sheet, 4x the faces
        keep = np.kron(np.asarray(keep, bool), np.ones((2, 2), bool))
        nu, nv = 2 * nu, 2 * nv
    ii, jj = np.nonzero(keep)
    if ii.size == 0:
        return Mesh()
    du, dv = u / nu, v / nv
    c0 = origin + ii[:, None] * du + jj[:, None] * dv
    quad = np.stack([c0, c0 + du, c0 + du + dv, c0 + dv], 1)
    front = _quads(quad, np.repeat(n[None], len(ii), 0))
    if thickness <= 0:
        return front
    back = _quads(quad[:, ::-1] - thickness * n, np.repeat(-n[None], len(ii), 0))
    return merge([front, back])


def corrugated_sheet(length: float, width: float, waves: int, amp: float, seg_per_wave: int = 8) -> Mesh:
    """Corrugated (sinusoidal) sheet along x, waves across y, height ``amp`` (m); two-sided with
    smooth normals across the corrugation."""
    ns = waves * seg_per_wave + 1
    y = np.linspace(0, width, ns)
    z = amp * 0.5 * (1 - np.cos(2 * np.pi * waves * y / width))
    dz = amp * 0.5 * np.sin(2 * np.pi * waves * y / width) * 2 * np.pi * waves / width
    nrm = np.stack([np.zeros(ns), -dz, np.ones(ns)], 1)
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    p0 = np.stack([np.zeros(ns), y, z], 1)
    p1 = np.stack([np.full(ns, length), y, z], 1)
    pts = np.concatenate([p0, p1, p0 - 0.001 * nrm, p1 - 0.001 * nrm])
    nn = np.concatenate([nrm, nrm, -nrm, -nrm])
    j = np.arange(ns - 1)
    top = np.stack([j, ns + j, ns + j + 1, j + 1], 1)
    bot = np.stack([2 * ns + j, 2 * ns + j + 1, 3 * ns + j + 1, 3 * ns + j], 1)
    q = np.concatenate([top, bot])
    return Mesh(pts.astype(np.float32), np.full(len(q), 4, np.int32), q.reshape(-1).astype(np.int32), nn.astype(np.float32))


def panel_with_openings(w: float, h: float, t: float, openings: list[tuple[float, float, float, float]]) -> Mesh:
    """Wall panel x in [0, w], y in [0, t], z in [0, h] with rectangular through-openings
    (x0, z0, x1, z1), decomposed into boxes on the grid of the openings' edges."""
    xs = sorted({0.0, w, *[o[0] for o in openings], *[o[2] for o in openings]})
    zs = sorted({0.0, h, *[o[1] for o in openings], *[o[3] for o in openings]})
    lo, hi = [], []
    for a, b in zip(xs[:-1], xs[1:]):
        # merge vertical runs of solid cells in this column
        run = None
        for c, d in zip(zs[:-1], zs[1:]):
            xm, zm = (a + b) / 2, (c + d) / 2
            hole = any(o[0] <= xm <= o[2] and o[1] <= zm <= o[3] for o in openings)
            if not hole:
                run = (run[0], d) if run else (c, d)
            elif run:
                lo.append((a, 0, run[0]))
                hi.append((b, t, run[1]))
                run = None
        if run:
            lo.append((a, 0, run[0]))
            hi.append((b, t, run[1]))
    return boxes(np.array(lo), np.array(hi))


# ---------------------------------------------------------------- render-detail primitives
def mesh_area(m: Mesh) -> float:
    """Surface area (m^2) of a mesh of convex polygons (fan triangulation)."""
    if m.counts.size == 0:
        return 0.0
    P = m.points.astype(np.float64)
    starts = np.concatenate([[0], np.cumsum(m.counts)[:-1]])
    total = 0.0
    for k in np.unique(m.counts):  # vectorised per polygon size
        sel = starts[m.counts == k]
        idx = m.indices[sel[:, None] + np.arange(k)[None, :]]
        v0 = P[idx[:, 0]]
        for j in range(1, k - 1):
            total += 0.5 * np.linalg.norm(np.cross(P[idx[:, j]] - v0, P[idx[:, j + 1]] - v0), axis=1).sum()
    return float(total)


_RENDER_BOX_CACHE: dict = {}


def render_box(lo, hi, c: float, style: str) -> Mesh:
    """The box [lo, hi] (m) as a render asset models it, bounding box unchanged.

    ``style = "chamfer"``: all 12 edges chamfered by the leg ``c`` (m) (``c`` > 0: the same solid as
    ``chamfer_box(lo, hi, c)``; ``c`` = 0: a new chamfer of ``RENDER_BEVEL_M``). ``style = "round"``:
    the 4 edges along the longest axis rounded with radius ``RENDER_BEVEL_M`` (2 segments per quarter
    arc), ends flat. A new bevel is halved until it removes at most ``RENDER_MAX_AREA_LOSS`` of the
    box's area and is at most a fifth of the smallest bevelled extent. Every flat face is split into
    cells of at most ``RENDER_PANEL_M``. Vertex normals are the render's smooth ones."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    size = hi - lo
    key = (tuple(np.round(size, 5)), round(float(c), 5), style)
    if key not in _RENDER_BOX_CACHE:
        _RENDER_BOX_CACHE[key] = _render_box_unit(size, float(c), style)
    m = _RENDER_BOX_CACHE[key]
    return Mesh(m.points + lo.astype(np.float32), m.counts.copy(), m.indices.copy(), m.normals.copy())


def _render_box_unit(size: np.ndarray, c: float, style: str) -> Mesh:
    if style == "chamfer":
        axes = (0, 1, 2)
    else:
        axes = tuple(int(a) for a in np.argsort(size, kind="stable")[:2])  # the two shorter axes
    if c > 0:
        return _rounded_grid(size, min(c, 0.45 * size.min()), axes, 1)
    rho = min(RENDER_BEVEL_M, 0.2 * min(size[a] for a in axes))
    full = 2 * (size[0] * size[1] + size[1] * size[2] + size[2] * size[0])
    while rho >= 1e-4:
        m = _rounded_grid(size, rho, axes, 1 if style == "chamfer" else 2)
        if mesh_area(m) >= (1 - RENDER_MAX_AREA_LOSS) * full:
            return m
        rho /= 2
    return _rounded_grid(size, 0.0, axes, 2)


def _rounded_grid(size: np.ndarray, rho: float, axes: tuple[int, ...], p: int) -> Mesh:
    """Box [0, size] whose edges between the ``axes`` are bevelled by ``rho``: each face is a grid
    whose outer cells (width ``rho``) are mapped onto the bevel: q -> c + (q - c) |q - c|_inf / |q - c|_p
    with c = q clamped to the inner box. p = 2 gives round edges (the box Minkowski-summed with a
    ball), p = 1 chamfers (with an octahedron). Shared edges map to the same points: watertight."""
    margin = np.array([rho if a in axes else 0.0 for a in range(3)])
    coords = []
    for a in range(3):
        inner = size[a] - 2 * margin[a]
        n = max(1, int(np.ceil(inner / RENDER_PANEL_M - 1e-9)))
        xs = list(np.linspace(margin[a], size[a] - margin[a], n + 1))
        if margin[a] > 0:
            xs = [0.0] + xs + [float(size[a])]
        coords.append(np.array(xs))
    P, N, Q = [], [], []
    off = 0
    for n_ax in range(3):
        u, v = (n_ax + 1) % 3, (n_ax + 2) % 3
        for side in (0, 1):
            U, V = np.meshgrid(coords[u], coords[v], indexing="ij")
            q = np.zeros(U.shape + (3,))
            q[..., u], q[..., v] = U, V
            q[..., n_ax] = side * size[n_ax]
            cc = np.clip(q, margin, size - margin)
            d = q - cc
            linf = np.abs(d).max(-1)
            lp = np.linalg.norm(d, ord=p, axis=-1)
            f = np.where(lp > 0, linf / np.where(lp > 0, lp, 1.0), 1.0)
            pts = cc + d * f[..., None]
            outward = np.zeros(3)
            outward[n_ax] = 1.0 if side else -1.0
            if margin[n_ax] > 0:
                l2 = np.linalg.norm(d, axis=-1, keepdims=True)
                nrm = d / np.where(l2 > 0, l2, 1.0)
            else:  # a flat end of a round-edged bar
                nrm = np.broadcast_to(outward, pts.shape)
            nu, nv = U.shape
            i, j = np.meshgrid(np.arange(nu - 1), np.arange(nv - 1), indexing="ij")
            base = (i * nv + j).ravel()
            quad = np.stack([base, base + nv, base + nv + 1, base + 1], 1)  # CCW about +e_n (u x v = n)
            if not side:
                quad = quad[:, ::-1]
            P.append(pts.reshape(-1, 3))
            N.append(np.asarray(nrm).reshape(-1, 3))
            Q.append(quad + off)
            off += nu * nv
    Qa = np.concatenate(Q)
    return Mesh(np.concatenate(P).astype(np.float32), np.full(len(Qa), 4, np.int32),
                Qa.reshape(-1).astype(np.int32), np.concatenate(N).astype(np.float32))


def render_cylinder(p0, p1, r: float, n: int, caps: bool = True) -> Mesh:
    """The ``n``-segment cylinder of ``cylinder`` as a render asset: 4n segments (at most 128, at
    least n), rings every ``RENDER_PANEL_M`` along the axis, caps fanned from the centre.

    A base part of at least ``RENDER_ROUND_MIN_SEGMENTS`` segments is a round part: its render
    vertices lie on a circle of the radius that keeps the lateral area (r n sin(pi/n) / (n' sin(pi/n')),
    within 0.3 % of r; cap area +0.6 % at 24 segments). A coarser base part is a prism (4-12 sides at
    the small level): rounding it would move its surface by up to r (1 - cos(pi/n)), 3.4 % of r at
    12 sides and 29 % at 4, so its render vertices stay on its polygon (each side split in four)."""
    p0 = np.asarray(p0, float)
    p1 = np.asarray(p1, float)
    ax = p1 - p0
    L = np.linalg.norm(ax)
    ax /= L
    a = np.cross(ax, [1.0, 0, 0] if abs(ax[0]) < 0.9 else [0, 1.0, 0])
    a /= np.linalg.norm(a)
    b = np.cross(ax, a)
    n2 = max(n, min(4 * n, 128))
    if n >= RENDER_ROUND_MIN_SEGMENTS:
        r2 = r * n * np.sin(np.pi / n) / (n2 * np.sin(np.pi / n2))
        t = np.linspace(0, 2 * np.pi, n2, endpoint=False)
        xy = r2 * np.stack([np.cos(t), np.sin(t)], 1)
    else:
        t = np.linspace(0, 2 * np.pi, n, endpoint=False)
        corner = r * np.stack([np.cos(t), np.sin(t)], 1)
        m = n2 // n
        n2 = m * n
        f = (np.arange(m) / m)[None, :, None]
        xy = (corner[:, None, :] * (1 - f) + np.roll(corner, -1, 0)[:, None, :] * f).reshape(-1, 2)
    ring = xy[:, :1] * a + xy[:, 1:] * b  # [n2, 3]
    radial = ring / np.linalg.norm(ring, axis=1, keepdims=True)
    nl = max(1, int(np.ceil(L / RENDER_PANEL_M - 1e-9)))
    s = np.linspace(0, L, nl + 1)
    side_pts = (p0[None, None, :] + s[:, None, None] * ax[None, None, :] + ring[None, :, :]).reshape(-1, 3)
    side_nrm = np.tile(radial, (nl + 1, 1))
    k = np.arange(nl)[:, None]
    j = np.arange(n2)[None, :]
    jn = (j + 1) % n2
    quads = np.stack([k * n2 + j, k * n2 + jn, (k + 1) * n2 + jn, (k + 1) * n2 + j], -1).reshape(-1, 4)
    parts = [Mesh(side_pts.astype(np.float32), np.full(len(quads), 4, np.int32),
                  quads.reshape(-1).astype(np.int32), side_nrm.astype(np.float32))]
    if caps:
        for c0, sign in ((p0, -1.0), (p1, 1.0)):
            pts = np.concatenate([c0[None], c0 + ring])
            jj = np.arange(n2)
            tri = np.stack([np.zeros(n2, int), 1 + jj, 1 + (jj + 1) % n2], 1)
            if sign < 0:
                tri = tri[:, ::-1]
            parts.append(Mesh(pts.astype(np.float32), np.full(n2, 3, np.int32), tri.reshape(-1).astype(np.int32),
                              np.repeat(sign * ax[None], n2 + 1, 0).astype(np.float32)))
    return merge(parts)
