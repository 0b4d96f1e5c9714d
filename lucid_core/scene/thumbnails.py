"""Deterministic 256x256 thumbnails of assets (the image half of the paper's text-image pair).

A small software renderer: orthographic three-quarter view from (+1, -1.2, +0.9), Lambert
shading of face normals from a fixed light, painter's algorithm with PIL polygons at 2x
resolution then a Lanczos downsample; colours from ``primvars:displayColor`` (else the bound
``UsdPreviewSurface`` ``diffuseColor``, else grey), opacity from ``displayOpacity`` blended on the
white background. Same asset, same bytes (no timestamps in the PNG).
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Optional

import numpy as np

BACKGROUND = (255, 255, 255)
VIEW_FROM = np.array([1.0, -1.2, 0.9])
LIGHT = np.array([0.4, -0.7, 1.0])
MAX_FACES = 40000


@dataclass
class ColoredMesh:
    """World-space triangles (metres, Z up) with an RGB colour in [0, 1] and an opacity."""

    vertices: np.ndarray
    faces: np.ndarray
    color: tuple[float, float, float] = (0.7, 0.7, 0.7)
    opacity: float = 1.0


def render(meshes: Iterable[ColoredMesh], size: int = 256) -> np.ndarray:
    """Render meshes to an RGB uint8 image [size, size, 3]."""
    ms = [m for m in meshes if len(m.faces)]
    img_size = 2 * size
    from PIL import Image, ImageDraw

    im = Image.new("RGB", (img_size, img_size), BACKGROUND)
    if not ms:
        return np.asarray(im.resize((size, size), Image.LANCZOS))
    f = -VIEW_FROM / np.linalg.norm(VIEW_FROM)
    r = np.cross(f, [0, 0, 1.0])
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    L = LIGHT / np.linalg.norm(LIGHT)
    tris, depth, cols, areas = [], [], [], []
    for m in ms:
        v = np.asarray(m.vertices, float)
        t = v[np.asarray(m.faces)]  # [F, 3, 3]
        n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
        nn = np.linalg.norm(n, axis=1, keepdims=True)
        n = n / np.where(nn > 0, nn, 1)
        shade = 0.35 + 0.65 * np.abs(n @ L)
        c = np.clip(np.asarray(m.color, float), 0, 1)
        rgb = shade[:, None] * c[None, :]
        a = float(np.clip(m.opacity, 0, 1))
        rgb = a * rgb + (1 - a) * (np.array(BACKGROUND) / 255.0)
        xy = np.stack([t @ r, t @ u], -1)  # [F, 3, 2]
        tris.append(xy)
        depth.append((t @ f).mean(1))
        cols.append(rgb)
        e1, e2 = xy[:, 1] - xy[:, 0], xy[:, 2] - xy[:, 0]
        areas.append(np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]))
    xy = np.concatenate(tris)
    d = np.concatenate(depth)
    rgb = np.concatenate(cols)
    area = np.concatenate(areas)
    if len(d) > MAX_FACES:  # the largest projected faces carry the picture
        keep = np.sort(np.argsort(-area, kind="stable")[:MAX_FACES])
        xy, d, rgb = xy[keep], d[keep], rgb[keep]
    lo = xy.reshape(-1, 2).min(0)
    hi = xy.reshape(-1, 2).max(0)
    scale = 0.9 * img_size / max(float((hi - lo).max()), 1e-9)
    ctr = (lo + hi) / 2
    px = (xy - ctr) * scale
    px[..., 0] += img_size / 2
    px[..., 1] = img_size / 2 - px[..., 1]
    order = np.argsort(-d, kind="stable")  # far to near
    draw = ImageDraw.Draw(im)
    col8 = np.clip(np.round(rgb * 255), 0, 255).astype(int)
    for i in order:
        p = px[i]
        draw.polygon([(p[0, 0], p[0, 1]), (p[1, 0], p[1, 1]), (p[2, 0], p[2, 1])], fill=tuple(col8[i]))
    return np.asarray(im.resize((size, size), Image.LANCZOS))


def to_png(img: np.ndarray) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG", optimize=False, compress_level=6)
    return buf.getvalue()


def prim_color(prim) -> tuple[tuple[float, float, float], float]:
    """(rgb in [0, 1], opacity) of a gprim: displayColor/displayOpacity, else the bound
    UsdPreviewSurface diffuseColor/opacity, else grey."""
    from pxr import UsdGeom, UsdShade

    g = UsdGeom.Gprim(prim)
    col, op = None, 1.0
    pv = g.GetDisplayColorPrimvar()
    if pv and pv.HasAuthoredValue():
        vals = pv.ComputeFlattened()
        if vals is not None and len(vals):
            col = tuple(float(x) for x in np.asarray(vals, float).reshape(-1, 3).mean(0))
    po = g.GetDisplayOpacityPrimvar()
    if po and po.HasAuthoredValue():
        vals = po.ComputeFlattened()
        if vals is not None and len(vals):
            op = float(np.mean(np.asarray(vals, float)))
    if col is None:
        try:
            mat, _ = UsdShade.MaterialBindingAPI(prim).ComputeBoundMaterial()
            if mat:
                sh = mat.ComputeSurfaceSource()[0]
                if sh:
                    dc = sh.GetInput("diffuseColor")
                    if dc and dc.Get() is not None:
                        col = tuple(float(x) for x in dc.Get())
                    oi = sh.GetInput("opacity")
                    if oi and oi.Get() is not None:
                        op = float(oi.Get())
        except Exception:  # exotic shading networks: fall back to grey, never fail a thumbnail
            col = None
    if col is None or not np.all(np.isfinite(col)):
        col = (0.7, 0.7, 0.7)
    return col, op


def asset_meshes(stage, mesh_paths: list[str], C: np.ndarray) -> list[ColoredMesh]:
    """World meshes (with colours) of the given mesh prim paths of ``stage``."""
    from pxr import Usd, UsdGeom

    from lucid_core.scene.gprims import GPRIM_TYPES, GprimError, gprim_params
    from lucid_core.scene.usd_io import MeshError, read_geometry, world_mesh

    t = Usd.TimeCode.Default()
    xf = UsdGeom.XformCache(t)
    out = []
    for mp in mesh_paths:
        prim = stage.GetPrimAtPath(mp)
        if not prim:
            continue
        try:
            if prim.IsA(UsdGeom.Mesh):
                key: tuple = ("mesh",)
            elif str(prim.GetTypeName()) in GPRIM_TYPES:
                kind, params, _ = gprim_params(prim, t)
                key = ("gprim", kind, tuple(sorted(params.items())), 32)  # 32 segments: plenty at 256 px
            else:
                continue
            g = read_geometry(prim, t, key)
        except (MeshError, GprimError):
            continue
        M = np.array(xf.GetLocalToWorldTransform(prim), float)
        wm = world_mesh("", mp, g, M, C)
        col, op = prim_color(prim)
        out.append(ColoredMesh(wm.vertices, wm.faces, col, op))
    return out


def thumbnail_for_asset(scene, key: str, size: int = 256) -> np.ndarray:
    """Thumbnail of one asset of an ``IngestedScene``: a file asset is rendered from its own file
    (its own frame, all of its meshes, nested references included); geometry authored in the stage
    is rendered from the meshes of its first placement."""
    from pxr import Usd, UsdGeom

    from lucid_core.scene.usd_io import conversion_matrix

    a = scene.assets[key]
    if a.file is not None and Path(str(a.file)).exists():
        st = Usd.Stage.Open(str(a.file))
        C = conversion_matrix(UsdGeom.GetStageUpAxis(st), float(UsdGeom.GetStageMetersPerUnit(st)))
        paths = [str(p.GetPath()) for p in Usd.PrimRange.Stage(st, Usd.TraverseInstanceProxies(Usd.PrimDefaultPredicate))
                 if p.IsA(UsdGeom.Gprim)]
        return render(asset_meshes(st, paths, C), size)
    stage = scene._stage
    C = conversion_matrix(scene.up_axis, scene.meters_per_unit)
    first = a.prim_paths[0] if a.prim_paths else None
    paths = [m for m in a.mesh_paths if first is None or m == first or m.startswith(first + "/")][:200]
    return render(asset_meshes(stage, paths or a.mesh_paths[:1], C), size)


def image_stats(img: np.ndarray) -> dict[str, float]:
    """Colour/texture statistics of a thumbnail's foreground (pixels not background-white):
    coverage, mean r/g/b, hue (deg), saturation, value, value std (texture), edge density."""
    x = img.astype(float) / 255.0
    fg = np.any(img < 250, axis=-1)
    cov = float(fg.mean())
    if fg.sum() < 10:
        return dict(coverage=cov, r=1.0, g=1.0, b=1.0, hue=0.0, sat=0.0, val=1.0, val_std=0.0, edges=0.0)
    p = x[fg]
    mx, mn = p.max(1), p.min(1)
    sat = np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0)
    r, g, b = p.mean(0)
    import colorsys

    h, _, _ = colorsys.rgb_to_hsv(r, g, b)
    v = x.max(-1)
    gy, gx = np.gradient(v)
    edges = float((np.hypot(gx, gy)[fg] > 0.08).mean())
    return dict(coverage=cov, r=float(r), g=float(g), b=float(b), hue=float(h * 360), sat=float(sat.mean()),
                val=float(mx.mean()), val_std=float(mx.std()), edges=edges)
