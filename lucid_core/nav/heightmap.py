"""Top-down height map of a twin from a grid of downward rays traced by Mitsuba (paper Sec. III-B).

Each ray starts above the scene and is continued through every surface it meets (up to
``nav.max_hits``), so roofs and ceilings do not hide the floor. The *floor* is the most common
height of the lowest upward-facing surface per cell; a cell's *height* is that of the topmost
surface at most ``nav.scan_height_m`` above the floor (roof, beams and lights above it do not block
a ground robot). A cell whose topmost surface below the scan height faces down lies inside or
under a solid and is blocked; a cell with no floor below it (a ray that meets nothing upward
facing) is blocked too. A second set of upward rays, from the height threshold to the scan height,
blocks every cell with a surface in that band (overhangs, and solids whose bottom is coplanar
with the floor). With ``nav.wall_probe_m`` set (not None), horizontal rays at that height above the floor
block every cell a surface crosses (thin walls whose top and bottom faces the decimation removed).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError


@dataclass
class HeightMap:
    """``height``: float32 [ny, nx], metres above ``floor_z`` (``+inf`` = blocked: inside/under a
    solid or no floor). Cell (r, c) is centred at (x0 + (c+0.5) cs, y0 + (r+0.5) cs)."""

    height: np.ndarray
    floor_z: float
    x0: float
    y0: float
    cell_size: float

    @property
    def shape(self) -> tuple[int, int]:
        return self.height.shape  # type: ignore[return-value]

    def extent(self) -> tuple[float, float, float, float]:
        ny, nx = self.shape
        return (self.x0, self.x0 + nx * self.cell_size, self.y0, self.y0 + ny * self.cell_size)

    def cell_xy(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Centres (m) [K, 2] of cells (rows, cols)."""
        return np.stack([self.x0 + (np.asarray(cols) + 0.5) * self.cell_size,
                         self.y0 + (np.asarray(rows) + 0.5) * self.cell_size], axis=1)

    def save(self, path: Path) -> Path:
        """Write ``path`` (.npz) atomically: a crash never leaves a half-written cache entry."""
        from lucid_core.io_atomic import atomic_file

        with atomic_file(path) as fh:
            np.savez_compressed(fh, height=self.height, info=np.array([self.floor_z, self.x0, self.y0, self.cell_size]))
        return Path(path)

    @classmethod
    def load(cls, path: Path) -> "HeightMap":
        with np.load(path) as z:
            f, x0, y0, cs = (float(v) for v in z["info"])
            return cls(z["height"], f, x0, y0, cs)


def height_map_from_hits(hit_z: np.ndarray, hit_nz: np.ndarray, scan_height_m: float, *,
                         floor_z: float | None = None) -> tuple[np.ndarray, float]:
    """Heights [K] (m above the floor; inf = blocked) from per-ray hit lists ordered top-down:
    ``hit_z`` [K, H] (nan after the last hit) and the hit normals' z component ``hit_nz`` [K, H]."""
    up = hit_nz > 0.5
    valid = np.isfinite(hit_z)
    # lowest upward-facing hit per ray: the floor candidate
    zu = np.where(up & valid, hit_z, np.inf)
    lowest_up = zu.min(axis=1)
    has_floor = np.isfinite(lowest_up)
    if floor_z is None:
        if has_floor.mean() < 0.2:
            raise LucidInputError(
                "scene", "the scene has no floor: fewer than 20% of the downward rays reach an upward-facing "
                "surface; add a floor (ground plane) to the USD stage")
        # mode at 1 cm: the floor is by far the largest horizontal surface at one height
        cm = np.round(lowest_up[has_floor] * 100.0).astype(np.int64)
        vals, counts = np.unique(cm, return_counts=True)
        floor_z = float(vals[np.argmax(counts)]) / 100.0
        sel = np.abs(lowest_up[has_floor] - floor_z) <= 0.01
        floor_z = float(np.median(lowest_up[has_floor][sel]))
    top = floor_z + scan_height_m
    below = valid & (hit_z <= top + 1e-6)
    first = np.argmax(below, axis=1)  # hits are ordered top-down
    rows = np.arange(hit_z.shape[0])
    any_below = below.any(axis=1)
    z_first = np.where(any_below, hit_z[rows, first], np.nan)
    nz_first = np.where(any_below, hit_nz[rows, first], 0.0)
    h = z_first - floor_z
    blocked = ~any_below | (nz_first < -0.1) | ~has_floor | (lowest_up > floor_z + 0.05)
    h = np.where(blocked, np.inf, np.maximum(h, 0.0))
    return h.astype(np.float32), floor_z


def trace_height_map(scene_xml: Path, radio_cfg, nav_cfg, *, bbox: np.ndarray, subsamples: int = 2) -> HeightMap:
    """Height map of the twin ``scene_xml`` over ``bbox`` [2, 3] (m) at ``nav.heightmap_cell_m``.

    ``subsamples`` x ``subsamples`` rays per cell; a cell takes the highest (most blocking) of them,
    so obstacles thinner than a cell are not missed.
    """
    from lucid_core.radio.solver import import_sionna

    import_sionna(radio_cfg)  # registers the itu-radio-material BSDFs the XML uses
    import drjit as dr
    import mitsuba as mi

    bbox = np.asarray(bbox, dtype=np.float64)
    cs = float(nav_cfg.heightmap_cell_m)
    nx = max(1, int(np.ceil((bbox[1, 0] - bbox[0, 0]) / cs - 1e-9)))
    ny = max(1, int(np.ceil((bbox[1, 1] - bbox[0, 1]) / cs - 1e-9)))
    s = int(subsamples)
    off = (np.arange(s) + 0.5) / s
    cx = bbox[0, 0] + (np.arange(nx)[:, None] + off[None, :]).ravel() * cs
    cy = bbox[0, 1] + (np.arange(ny)[:, None] + off[None, :]).ravel() * cs
    X, Y = np.meshgrid(cx, cy)  # [ny*s, nx*s]
    k = X.size
    z_start = bbox[1, 2] + 1.0
    scene = mi.load_file(str(scene_xml))
    ox = mi.Float(X.ravel().astype(np.float32))
    oy = mi.Float(Y.ravel().astype(np.float32))
    oz = np.full(k, z_start, dtype=np.float64)
    H = int(nav_cfg.max_hits)
    hit_z = np.full((k, H), np.nan)
    hit_nz = np.zeros((k, H))
    alive = np.ones(k, dtype=bool)
    eps = 1e-4
    for j in range(H):
        ray = mi.Ray3f(mi.Point3f(ox, oy, mi.Float(oz.astype(np.float32))), mi.Vector3f(0.0, 0.0, -1.0))
        si = scene.ray_intersect(ray)
        valid = np.array(si.is_valid(), dtype=bool) & alive
        t = np.array(si.t, dtype=np.float64)
        nz = np.array(si.n.z, dtype=np.float64)
        zh = oz - t
        hit_z[valid, j] = zh[valid]
        hit_nz[valid, j] = nz[valid]
        alive = valid
        if not alive.any():
            break
        oz = np.where(alive, zh - eps, oz)
    h, floor_z = height_map_from_hits(hit_z, hit_nz, nav_cfg.scan_height_m)
    top = floor_z + float(nav_cfg.scan_height_m)
    # Upward rays from just above the height threshold: a surface met below the scan height blocks
    # the cell (an overhang, or the top of a solid the ray started in). A solid taller than the scan
    # height whose bottom is coplanar with the floor (walls, tall boxes) is caught when both tests
    # agree the cell is inside it: the first surface above faces up (we leave through its top) and
    # the downward surfaces above the scan height entered more solids than they left.
    z_up = floor_z + float(nav_cfg.height_threshold_m) + 1e-3
    ray = mi.Ray3f(mi.Point3f(ox, oy, mi.Float(np.full(k, z_up, np.float32))), mi.Vector3f(0.0, 0.0, 1.0))
    si = scene.ray_intersect(ray)
    hit = np.array(si.is_valid(), dtype=bool)
    z_hit = z_up + np.array(si.t, dtype=np.float64)
    nz_up = np.array(si.n.z, dtype=np.float64)
    band = hit & (z_hit <= top)
    inside = hit & (nz_up > 0.1) & (z_hit <= floor_z + float(nav_cfg.solid_probe_m))
    h = np.where(band | inside, np.inf, h).astype(np.float32)
    dr.sync_thread()
    h = h.reshape(ny, s, nx, s).max(axis=(1, 3))  # the most blocking sub-ray decides
    probe = getattr(nav_cfg, "wall_probe_m", None)  # None = no wall probe
    if probe is not None:
        walls = wall_probe_mask(scene, bbox, cs, nx, ny, floor_z + float(probe), subsamples=s)
        h = np.where(walls, np.inf, h).astype(np.float32)
    return HeightMap(height=h, floor_z=floor_z, x0=float(bbox[0, 0]), y0=float(bbox[0, 1]), cell_size=cs)


def wall_probe_mask(scene, bbox: np.ndarray, cs: float, nx: int, ny: int, z: float, *, subsamples: int = 2,
                    max_hits: int = 4096) -> np.ndarray:
    """Cells [ny, nx] crossed by a surface at height ``z`` (m), found by horizontal rays along +x
    (``subsamples`` per cell row) and +y (per cell column), each continued through every surface.

    Why: a vertical wall thinner than the decimation voxel keeps its two large faces but loses its
    top and bottom (they collapse inside one voxel), so the downward and upward rays pass through
    it unseen; a fire wall then looks like open floor. A horizontal ray at robot height meets the
    wall's faces whatever its thickness.
    """
    import mitsuba as mi

    s = int(subsamples)
    off = (np.arange(s) + 0.5) / s
    out = np.zeros((ny, nx), dtype=bool)
    x0, y0 = float(bbox[0, 0]), float(bbox[0, 1])
    eps = 1e-4
    for axis in (0, 1):
        n_lines, n_cells = (ny, nx) if axis == 0 else (nx, ny)
        lines = (np.arange(n_lines)[:, None] + off[None, :]).ravel() * cs + (y0 if axis == 0 else x0)
        start = (x0 if axis == 0 else y0) - 0.5
        end = start + 1.0 + n_cells * cs
        t0 = np.full(lines.size, start)
        alive = np.ones(lines.size, dtype=bool)
        line_idx = np.repeat(np.arange(n_lines), s)
        d = (1.0, 0.0, 0.0) if axis == 0 else (0.0, 1.0, 0.0)
        for _ in range(max_hits):
            if axis == 0:
                o = mi.Point3f(mi.Float(t0.astype(np.float32)), mi.Float(lines.astype(np.float32)), mi.Float(float(z)))
            else:
                o = mi.Point3f(mi.Float(lines.astype(np.float32)), mi.Float(t0.astype(np.float32)), mi.Float(float(z)))
            si = scene.ray_intersect(mi.Ray3f(o, mi.Vector3f(*d)))
            valid = np.array(si.is_valid(), dtype=bool) & alive
            th = t0 + np.array(si.t, dtype=np.float64)
            valid &= th < end
            if not valid.any():
                break
            c = np.floor((th[valid] - (x0 if axis == 0 else y0)) / cs).astype(np.int64)
            keep = (c >= 0) & (c < n_cells)
            r = line_idx[valid][keep]
            if axis == 0:
                out[r, c[keep]] = True
            else:
                out[c[keep], r] = True
            alive = valid
            t0 = np.where(valid, th + eps, t0)
    return out
