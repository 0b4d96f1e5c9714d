"""Polygon-mesh primitives for the procedural warehouse (numpy, metres, Z up).

Meshes carry split vertices at hard edges (one vertex per face corner on flat parts) and vertex
normals, as rendering assets do; curved parts (cylinders, corrugations) share vertices along the
smooth direction. Faces are quads, triangles and convex n-gons (cylinder caps), so ingestion's
triangulation is exercised on real polygon data.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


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
    """Axis-aligned box [lo, hi] (m) as 6 quads with split vertices."""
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
