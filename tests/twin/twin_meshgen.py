"""Synthetic warehouse-like geometry for the twin tests and benchmarks: boxes whose faces are
fine grids (split normals at box edges, as rendering assets have), one material per box."""

from __future__ import annotations

import numpy as np


def grid_box(lo, hi, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closed axis-aligned box [lo, hi] (m) whose 6 sides are n x n quad grids (2 n^2 triangles
    each), outward-facing, each side with its own vertices and exact normals. Returns V, F, N."""
    lo = np.asarray(lo, float)
    hi = np.asarray(hi, float)
    t = np.linspace(0.0, 1.0, n + 1)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    uu, vv = uu.ravel(), vv.ravel()
    q = np.arange(n * n)
    i, j = q // n, q % n
    a = i * (n + 1) + j
    b = (i + 1) * (n + 1) + j
    c = (i + 1) * (n + 1) + j + 1
    d = i * (n + 1) + j + 1
    tri = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    verts, faces, normals = [], [], []
    off = 0
    for axis in range(3):
        for sign in (0, 1):
            u_ax, v_ax = (axis + 1) % 3, (axis + 2) % 3
            p = np.empty((uu.shape[0], 3))
            p[:, axis] = hi[axis] if sign else lo[axis]
            p[:, u_ax] = lo[u_ax] + uu * (hi[u_ax] - lo[u_ax])
            p[:, v_ax] = lo[v_ax] + vv * (hi[v_ax] - lo[v_ax])
            nrm = np.zeros(3, np.float32)
            nrm[axis] = 1.0 if sign else -1.0
            f = tri if sign else tri[:, ::-1]  # (u, v, n) right-handed: outward on the + side
            verts.append(p)
            faces.append(f + off)
            normals.append(np.tile(nrm, (p.shape[0], 1)))
            off += p.shape[0]
    return np.concatenate(verts), np.concatenate(faces).astype(np.int64), np.concatenate(normals)


def warehouse_chunks(n_x: int = 4, n_y: int = 3, n: int = 8, seed: int = 0, size=(20.0, 12.0)):
    """A floor (concrete), racks (metal) and pallets (wood) as decimate chunks
    [(material, V, F, N), ...]; n sets the tessellation (faces grow as n^2)."""
    rng = np.random.default_rng(seed)
    sx, sy = size
    out = [("concrete", *grid_box((0, 0, -0.2), (sx, sy, 0.0), 4 * n))]
    for ix in range(n_x):
        for iy in range(n_y):
            x0 = 2.0 + ix * (sx - 4.0) / max(n_x, 1)
            y0 = 2.0 + iy * (sy - 4.0) / max(n_y, 1)
            out.append(("metal", *grid_box((x0, y0, 0.0), (x0 + 0.7 * (sx - 4.0) / max(n_x, 1), y0 + 1.0, 3.0), n)))
            h = 0.4 + 0.6 * rng.random()
            out.append(("wood", *grid_box((x0 + 0.2, y0 + 1.6, 0.0), (x0 + 1.4, y0 + 2.4, h), max(2, n // 2))))
    return out
