"""Tessellation of USD's implicit gprims (``Cube``, ``Sphere``, ``Cylinder``, ``Cylinder_1``,
``Capsule``, ``Capsule_1``, ``Cone``, ``Plane``) into triangle meshes, in the prim's local frame.

Shapes follow the UsdGeom schema definitions exactly: centred on the origin, ``axis`` (X, Y or Z)
the shape's long axis (a Plane's normal), fallback sizes of the schema (Cube size 2, Sphere radius
1, Cylinder/Cone radius 1 height 2, Capsule radius 0.5 height 1 *between* the cap centres, Plane
width 2 length 2). A Cone's apex is at +height/2 along the axis, its base at -height/2.

Resolution (``segments``): a curved surface is cut into ``n`` segments around its axis, where the
chord between two segment vertices is at most ``max_edge_m`` in world metres:
``n = clamp(ceil(2 * pi * r_world / max_edge_m), MIN_SEGMENTS, MAX_SEGMENTS)``, rounded up to a
multiple of 4 (so the polygon touches the true bounding box on both sides of both transverse axes).
Why the radio cell: the radio map samples the channel on a grid of ``radio.cell_size_m``, and the
decimation already merges detail below that size (``scene.max_voxel_m``), so facets finer than a
cell add faces the twin cannot resolve; 8 segments is the floor below which a column stops
scattering like a round one (an octagon's facet normals are 45 deg apart). Spheres and capsule
caps use ``n / 2`` latitude bands.

Face counts (the conformance tests recompute them from these rules): Cube 12; Plane 2;
Sphere 2 n (n/2 - 1); Cylinder 4 n (side 2 n, two centre-fanned caps n each); Cone 2 n;
Capsule 2 n (n/2 - 1) + 2 n (two hemispheres + the side band).
"""

from __future__ import annotations

import math
import numpy as np

from lucid_core.errors import LucidInputError

MIN_SEGMENTS = 8
MAX_SEGMENTS = 256
GPRIM_TYPES = ("Cube", "Sphere", "Cylinder", "Cylinder_1", "Capsule", "Capsule_1", "Cone", "Plane")


class GprimError(ValueError):
    """An implicit gprim that cannot be tessellated (reason in the message)."""


def segments_for(radius_world_m: float, max_edge_m: float) -> int:
    """Segments around the axis for a circle of ``radius_world_m`` (m) whose chord must stay at
    most ``max_edge_m`` (m). A multiple of 4 in [MIN_SEGMENTS, MAX_SEGMENTS]."""
    if not (max_edge_m > 0) or not math.isfinite(radius_world_m) or radius_world_m <= 0:
        return MIN_SEGMENTS
    n = math.ceil(2.0 * math.pi * radius_world_m / max_edge_m)
    n = max(MIN_SEGMENTS, min(MAX_SEGMENTS, n))
    return int(4 * math.ceil(n / 4))


def _axis_perm(axis: str) -> np.ndarray:
    """Column permutation taking a shape built along +Z to one along ``axis``: the shape's Z goes to
    the axis and the two other coordinates follow cyclically (the USD reference implementation's
    choice; a round shape does not care)."""
    if axis == "X":  # new = P old: x' = z, y' = x, z' = y
        return np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]], float)
    if axis == "Y":  # x' = y, y' = z, z' = x
        return np.array([[0, 1, 0], [0, 0, 1], [1, 0, 0]], float)
    return np.eye(3)


def _ring(n: int, r: float, z: float) -> np.ndarray:
    t = 2.0 * np.pi * np.arange(n) / n
    return np.stack([r * np.cos(t), r * np.sin(t), np.full(n, z)], 1)


def _band(a0: int, b0: int, n: int) -> np.ndarray:
    """Two triangles per quad between ring a (vertices a0..a0+n-1) and ring b, counter-clockwise
    seen from outside when ring b is above ring a."""
    i = np.arange(n)
    j = (i + 1) % n
    t1 = np.stack([a0 + i, a0 + j, b0 + j], 1)
    t2 = np.stack([a0 + i, b0 + j, b0 + i], 1)
    return np.concatenate([t1, t2])


def _fan(center: int, r0: int, n: int, up: bool) -> np.ndarray:
    i = np.arange(n)
    j = (i + 1) % n
    tri = np.stack([np.full(n, center), r0 + i, r0 + j], 1)
    return tri if up else tri[:, [0, 2, 1]]


def _revolve(profile: list[tuple[float, float]], n: int, cap_bottom: bool, cap_top: bool) -> tuple[np.ndarray, np.ndarray]:
    """Surface of revolution about Z from a profile [(radius, z), ...] bottom to top. A radius of 0
    at an end is a pole (one vertex, a fan); ``cap_*`` closes a non-zero end with a centre fan."""
    verts: list[np.ndarray] = []
    faces: list[np.ndarray] = []
    ring_start: list[int] = []
    nv = 0
    for r, z in profile:
        if r == 0.0:
            verts.append(np.array([[0.0, 0.0, z]]))
            ring_start.append(-(nv + 1))  # pole marker
            nv += 1
        else:
            verts.append(_ring(n, r, z))
            ring_start.append(nv)
            nv += n
    for k in range(len(profile) - 1):
        a, b = ring_start[k], ring_start[k + 1]
        if a >= 0 and b >= 0:
            faces.append(_band(a, b, n))
        elif a < 0 and b >= 0:  # bottom pole
            faces.append(_fan(-a - 1, b, n, up=False))
        elif a >= 0 and b < 0:  # top pole
            faces.append(_fan(-b - 1, a, n, up=True))
    for end, cap, up in ((0, cap_bottom, False), (len(profile) - 1, cap_top, True)):
        s = ring_start[end]
        if cap and s >= 0:
            c = nv
            verts.append(np.array([[0.0, 0.0, profile[end][1]]]))
            nv += 1
            faces.append(_fan(c, s, n, up=up))
    return np.concatenate(verts), np.concatenate(faces).astype(np.int64)


def _hemi(r: float, zc: float, n: int, top: bool) -> list[tuple[float, float]]:
    """Profile of a hemisphere of radius r centred at zc (bottom to top), n/2 latitude bands for a
    full sphere, so n/4 for a hemisphere."""
    m = n // 4
    out = []
    for k in range(m + 1):
        phi = (np.pi / 2) * k / m  # 0 at the equator
        if top:
            out.append((r * math.cos(phi), zc + r * math.sin(phi)))
        else:
            out.insert(0, (r * math.cos(phi), zc - r * math.sin(phi)))
    # exact poles
    if top:
        out[-1] = (0.0, zc + r)
    else:
        out[0] = (0.0, zc - r)
    return out


def _positive(name: str, value: float, what: str) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise GprimError(f"{what} {name} is not finite ({v})")
    if v < 0:
        raise GprimError(f"{what} has a negative {name} ({v})")
    return v


def _end_radii(params: dict, kind: str, default: float) -> tuple[float, float]:
    """(bottom, top) radius, metres in the prim frame: ``radius`` for Cylinder / Capsule, the
    ``radiusBottom`` / ``radiusTop`` pair for their ``_1`` variants (each checked positive)."""
    if not kind.endswith("_1"):
        r = _positive("radius", params.get("radius", default), kind)
        return r, r
    return (_positive("radiusBottom", params.get("radiusBottom", default), kind),
            _positive("radiusTop", params.get("radiusTop", default), kind))


def tessellate(kind: str, params: dict, segments: int) -> tuple[np.ndarray, np.ndarray]:
    """(points float64 [V,3], faces int64 [F,3]) of the implicit gprim ``kind`` with schema
    attributes ``params`` (size/radius/height/width/length/axis, stage units) and ``segments``
    around the axis. Raises ``GprimError`` for a negative or non-finite size; a zero size gives
    a degenerate shape that the caller's degenerate-face check removes."""
    n = int(segments)
    axis = str(params.get("axis", "Z") or "Z")
    if axis not in ("X", "Y", "Z"):
        raise GprimError(f"{kind} axis must be X, Y or Z, got {axis!r}")
    if kind == "Cube":
        s = _positive("size", params.get("size", 2.0), kind) / 2.0
        c = np.array([[x, y, z] for z in (-s, s) for y in (-s, s) for x in (-s, s)], float)
        quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
        f = np.array([[q[0], q[1], q[2]] for q in quads] + [[q[0], q[2], q[3]] for q in quads], np.int64)
        return c, f
    if kind == "Plane":
        w = _positive("width", params.get("width", 2.0), kind) / 2.0
        ln = _positive("length", params.get("length", 2.0), kind) / 2.0
        # schema: width along X (axis Z or Y) or Z (axis X); length along Y (axis Z or X) or Z (axis Y)
        if axis == "Z":
            p = [(-w, -ln, 0), (w, -ln, 0), (w, ln, 0), (-w, ln, 0)]
        elif axis == "Y":
            p = [(-w, 0, -ln), (-w, 0, ln), (w, 0, ln), (w, 0, -ln)]
        else:
            p = [(0, -ln, -w), (0, ln, -w), (0, ln, w), (0, -ln, w)]
        return np.array(p, float), np.array([[0, 1, 2], [0, 2, 3]], np.int64)
    if kind == "Sphere":
        r = _positive("radius", params.get("radius", 1.0), kind)
        prof = _hemi(r, 0.0, n, top=False) + _hemi(r, 0.0, n, top=True)[1:]
        v, f = _revolve(prof, n, False, False)
        return v @ _axis_perm(axis).T, f
    if kind in ("Cylinder", "Cylinder_1"):
        h = _positive("height", params.get("height", 2.0), kind) / 2.0
        rb, rt = _end_radii(params, kind, 1.0)
        v, f = _revolve([(rb, -h), (rt, h)], n, True, True)
        return v @ _axis_perm(axis).T, f
    if kind == "Cone":
        h = _positive("height", params.get("height", 2.0), kind) / 2.0
        r = _positive("radius", params.get("radius", 1.0), kind)
        v, f = _revolve([(r, -h), (0.0, h)], n, True, False)
        return v @ _axis_perm(axis).T, f
    if kind in ("Capsule", "Capsule_1"):
        h = _positive("height", params.get("height", 1.0), kind) / 2.0
        rb, rt = _end_radii(params, kind, 0.5)
        prof = _hemi(rb, -h, n, top=False) + _hemi(rt, h, n, top=True)
        v, f = _revolve(prof, n, False, False)
        return v @ _axis_perm(axis).T, f
    raise GprimError(f"{kind} is not an implicit gprim this reader knows ({', '.join(GPRIM_TYPES)})")


def gprim_params(prim, time) -> tuple[str, dict, float]:
    """(kind, schema attribute values, largest radius in stage units) of an implicit gprim prim at
    ``time``. The radius is what ``segments_for`` needs (0 for Cube and Plane)."""
    kind = str(prim.GetTypeName())
    names = {
        "Cube": ("size",), "Sphere": ("radius",), "Plane": ("width", "length", "axis"),
        "Cylinder": ("radius", "height", "axis"), "Cone": ("radius", "height", "axis"),
        "Capsule": ("radius", "height", "axis"),
        "Cylinder_1": ("radiusBottom", "radiusTop", "height", "axis"),
        "Capsule_1": ("radiusBottom", "radiusTop", "height", "axis"),
    }.get(kind)
    if names is None:
        raise GprimError(f"{kind} is not an implicit gprim")
    params: dict = {}
    for nm in names:
        a = prim.GetAttribute(nm)
        val = a.Get(time) if a else None
        if val is not None:
            params[nm] = str(val) if nm == "axis" else float(val)
    radius = 0.0
    for nm in ("radius", "radiusBottom", "radiusTop"):
        if nm in params or (nm == "radius" and kind in ("Sphere", "Cylinder", "Cone", "Capsule")):
            default = 0.5 if kind.startswith("Capsule") else 1.0
            radius = max(radius, abs(params.get(nm, default)))
    return kind, params, radius


def check_size(kind: str, params: dict, prim_path: str) -> None:
    """Raise ``LucidInputError`` naming the prim when a size attribute is negative (bad input, exit 2)."""
    for nm, v in params.items():
        if nm != "axis" and isinstance(v, float) and v < 0:
            raise LucidInputError("SRC", f"{prim_path}: {kind} has a negative {nm} ({v:g})")


def max_scale(M: np.ndarray, mpu: float) -> float:
    """Largest axis scale (stage units -> m) of the 4x4 row-vector transform ``M``."""
    s = np.linalg.norm(np.asarray(M, float)[:3, :3], axis=1)
    return float(s.max()) * float(mpu) if s.size else float(mpu)


__all__ = ["GPRIM_TYPES", "GprimError", "MAX_SEGMENTS", "MIN_SEGMENTS", "check_size", "gprim_params",
           "max_scale", "segments_for", "tessellate"]
