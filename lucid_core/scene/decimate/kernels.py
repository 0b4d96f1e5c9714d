"""numba kernels of the decimator: hash-based grouping in one O(n) pass, vertex keys, face remapping,
vertex normals, border edges and plane quadrics.

Why numba: ``np.unique`` sorts, which is what makes a straightforward numpy clustering by voxel +
normal + material 3-6x slower than by voxel alone; these loops are one pass each. Every kernel is
compiled once per machine (``cache=True``) and takes contiguous float64 / int64 arrays.
"""

from __future__ import annotations

import numba
import numpy as np

_HASH_MUL = np.uint64(0x9E3779B97F4A7C15)


@numba.njit(cache=True, nogil=True)
def table_size(n):
    size = 16
    while size < 2 * n:
        size *= 2
    return size


@numba.njit(cache=True, nogil=True)
def group_keys(keys):
    """First-occurrence grouping of non-negative int64 keys (negative keys are skipped, id -1).
    Returns (inverse ids [n], unique keys [C] in first-occurrence order)."""
    n = keys.shape[0]
    size = table_size(n)
    mask = np.uint64(size - 1)
    slot_key = np.full(size, -1, dtype=np.int64)
    slot_id = np.empty(size, dtype=np.int64)
    inv = np.empty(n, dtype=np.int64)
    uniq = np.empty(n, dtype=np.int64)
    c = 0
    for i in range(n):
        k = keys[i]
        if k < 0:
            inv[i] = -1
            continue
        h = (np.uint64(k) * _HASH_MUL) >> np.uint64(20)
        j = h & mask
        while True:
            sk = slot_key[j]
            if sk == k:
                inv[i] = slot_id[j]
                break
            if sk == -1:
                slot_key[j] = k
                slot_id[j] = c
                uniq[c] = k
                inv[i] = c
                c += 1
                break
            j = (j + np.uint64(1)) & mask
    return inv, uniq[:c]


@numba.njit(cache=True, nogil=True)
def vertex_keys(vertices, normals, used, lo, inv_voxel, by, bz, nb_bits, bins):
    """Packed (ix, iy, iz, cube-map normal bin) key per vertex; -1 for vertices no face uses."""
    n = vertices.shape[0]
    out = np.empty(n, dtype=np.int64)
    zero_bin = 6 * bins * bins
    for i in range(n):
        if not used[i]:
            out[i] = -1
            continue
        ix = np.int64(np.floor((vertices[i, 0] - lo[0]) * inv_voxel))
        iy = np.int64(np.floor((vertices[i, 1] - lo[1]) * inv_voxel))
        iz = np.int64(np.floor((vertices[i, 2] - lo[2]) * inv_voxel))
        ix = max(ix, 0)
        iy = max(iy, 0)
        iz = max(iz, 0)
        nx, ny, nz = normals[i, 0], normals[i, 1], normals[i, 2]
        ax, ay, az = abs(nx), abs(ny), abs(nz)
        if ax >= ay and ax >= az:
            axis, m, u, v = 0, nx, ny, nz
        elif ay >= az:
            axis, m, u, v = 1, ny, nz, nx
        else:
            axis, m, u, v = 2, nz, nx, ny
        am = abs(m)
        if am <= 1e-12:
            nbin = zero_bin
        else:
            face = axis * 2 + (1 if m < 0 else 0)
            iu = int((u / am + 1.0) * 0.5 * bins)
            iv = int((v / am + 1.0) * 0.5 * bins)
            iu = min(max(iu, 0), bins - 1)
            iv = min(max(iv, 0), bins - 1)
            nbin = (face * bins + iu) * bins + iv
        out[i] = ((((ix << by) | iy) << bz | iz) << nb_bits) | nbin
    return out


@numba.njit(cache=True, nogil=True)
def sums_counts(inv, vertices, n_c, count):
    """Per-cluster position sums and member counts over the vertices with ``count[i]``."""
    sums = np.zeros((n_c, 3))
    counts = np.zeros(n_c, dtype=np.int64)
    for i in range(inv.shape[0]):
        c = inv[i]
        if c >= 0 and count[i]:
            sums[c, 0] += vertices[i, 0]
            sums[c, 1] += vertices[i, 1]
            sums[c, 2] += vertices[i, 2]
            counts[c] += 1
    return sums, counts


@numba.njit(cache=True, nogil=True)
def remap_faces(faces, inv):
    """Faces in cluster ids, without degenerate faces (two corners in one cluster) and without
    duplicates (same cluster set, either orientation; the first is kept)."""
    n = faces.shape[0]
    out = np.empty((n, 3), dtype=np.int64)
    size = table_size(n)
    mask = np.uint64(size - 1)
    ka = np.full(size, -1, dtype=np.int64)
    kb = np.empty(size, dtype=np.int64)
    kc = np.empty(size, dtype=np.int64)
    m = 0
    for i in range(n):
        a = inv[faces[i, 0]]
        b = inv[faces[i, 1]]
        c = inv[faces[i, 2]]
        if a == b or b == c or a == c:
            continue
        # sorted triple as the duplicate key
        x, y, z = a, b, c
        if x > y:
            x, y = y, x
        if y > z:
            y, z = z, y
        if x > y:
            x, y = y, x
        h = ((np.uint64(x) * _HASH_MUL) ^ (np.uint64(y) * np.uint64(0xC2B2AE3D27D4EB4F))
             ^ (np.uint64(z) * np.uint64(0x165667B19E3779F9))) >> np.uint64(17)
        j = h & mask
        dup = False
        while True:
            if ka[j] == -1:
                ka[j] = x
                kb[j] = y
                kc[j] = z
                break
            if ka[j] == x and kb[j] == y and kc[j] == z:
                dup = True
                break
            j = (j + np.uint64(1)) & mask
        if not dup:
            out[m, 0] = a
            out[m, 1] = b
            out[m, 2] = c
            m += 1
    return out[:m]


@numba.njit(cache=True, nogil=True, inline="always")
def face_cross(vertices, a, b, c):
    """(b - a) x (c - a) of triangle (a, b, c): its normal times twice its area."""
    e1x = vertices[b, 0] - vertices[a, 0]
    e1y = vertices[b, 1] - vertices[a, 1]
    e1z = vertices[b, 2] - vertices[a, 2]
    e2x = vertices[c, 0] - vertices[a, 0]
    e2y = vertices[c, 1] - vertices[a, 1]
    e2z = vertices[c, 2] - vertices[a, 2]
    return e1y * e2z - e1z * e2y, e1z * e2x - e1x * e2z, e1x * e2y - e1y * e2x


@numba.njit(cache=True, nogil=True)
def vertex_normals(vertices, faces):
    """Unit vertex normals from area-weighted face normals (float32 [V,3]); a vertex whose sum
    vanishes gets its largest incident face's normal, so every returned normal has unit length."""
    n_v = vertices.shape[0]
    acc = np.zeros((n_v, 3))
    best_area = np.zeros(n_v)
    best = np.zeros((n_v, 3))
    for i in range(faces.shape[0]):
        a, b, c = faces[i, 0], faces[i, 1], faces[i, 2]
        nx, ny, nz = face_cross(vertices, a, b, c)
        ar = nx * nx + ny * ny + nz * nz
        for v in (a, b, c):
            acc[v, 0] += nx
            acc[v, 1] += ny
            acc[v, 2] += nz
            if ar > best_area[v]:
                best_area[v] = ar
                best[v, 0] = nx
                best[v, 1] = ny
                best[v, 2] = nz
    out = np.empty((n_v, 3), dtype=np.float32)
    for v in range(n_v):
        x, y, z = acc[v, 0], acc[v, 1], acc[v, 2]
        nrm = np.sqrt(x * x + y * y + z * z)
        if nrm <= 1e-30:
            x, y, z = best[v, 0], best[v, 1], best[v, 2]
            nrm = np.sqrt(x * x + y * y + z * z)
        if nrm <= 1e-30:
            x, y, z, nrm = 0.0, 0.0, 1.0, 1.0
        out[v, 0] = x / nrm
        out[v, 1] = y / nrm
        out[v, 2] = z / nrm
    return out


@numba.njit(cache=True, nogil=True)
def boundary_edges(faces):
    """bool [F, 3]: edge j of face i (corners j, j+1) is used by no other face of the mesh — a
    border, or a crease of a split-normal mesh (each side has its own vertices).

    Per-vertex lists of directed edges (a counting sort by start vertex) instead of an edge hash
    table: a vertex has a handful of edges and faces of real meshes are index-coherent, so the
    lookups stay in cache (10 M faces: 0.28 s against 1.27 s for a hash table of the 3F edges, which
    also needed 20 bytes per slot)."""
    n = faces.shape[0]
    n_v = 0
    for i in range(n):
        for j in range(3):
            if faces[i, j] + 1 > n_v:
                n_v = faces[i, j] + 1
    start = np.zeros(n_v + 1, dtype=np.int64)
    for i in range(n):
        for j in range(3):
            start[faces[i, j] + 1] += 1
    for v in range(n_v):
        start[v + 1] += start[v]
    fill = start[:-1].copy()
    nxt = np.empty(3 * n, dtype=np.int64)
    for i in range(n):
        for j in range(3):
            a = faces[i, j]
            nxt[fill[a]] = faces[i, (j + 1) % 3]
            fill[a] += 1
    out = np.empty((n, 3), dtype=np.bool_)
    for i in range(n):
        for j in range(3):
            a = faces[i, j]
            b = faces[i, (j + 1) % 3]
            shared = False
            for k in range(start[b], start[b + 1]):  # b -> a: the other side of an oriented edge
                if nxt[k] == a:
                    shared = True
                    break
            if not shared:  # a -> b more than once (flipped neighbour or duplicate face)?
                c = 0
                for k in range(start[a], start[a + 1]):
                    if nxt[k] == b:
                        c += 1
                shared = c > 1
            out[i, j] = not shared
    return out


@numba.njit(cache=True, nogil=True, inline="always")
def plane_through(nx, ny, nz, vertices, p):
    """(unit normal, offset d, |n|) of the plane n.x + d = 0 with normal direction (nx, ny, nz)
    through vertex p; |n| = 0 (and zeros) when the direction is degenerate."""
    ln = np.sqrt(nx * nx + ny * ny + nz * nz)
    if ln <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0
    nx /= ln
    ny /= ln
    nz /= ln
    return nx, ny, nz, -(nx * vertices[p, 0] + ny * vertices[p, 1] + nz * vertices[p, 2]), ln


@numba.njit(cache=True, nogil=True)
def add_plane(q, c, nx, ny, nz, d, w):
    q[c, 0] += w * nx * nx
    q[c, 1] += w * ny * ny
    q[c, 2] += w * nz * nz
    q[c, 3] += w * nx * ny
    q[c, 4] += w * nx * nz
    q[c, 5] += w * ny * nz
    q[c, 6] += w * nx * d
    q[c, 7] += w * ny * d
    q[c, 8] += w * nz * d


@numba.njit(cache=True, nogil=True)
def cluster_quadrics(vertices, faces, boundary, inv, n_c):
    """Per-cluster plane quadrics (Lindstrom-style vertex clustering) and member bounding boxes.

    Returns ``q`` float64 [C, 9] = sum of w (n n^T (6 unique terms), n d) over the planes
    n.x + d = 0 that touch the cluster: every face's plane (w = its area, m^2) once at each distinct
    cluster among its corners, and for every boundary edge the plane through the edge perpendicular to its face
    (w = edge length^2) at the edge's two clusters. ``lo``/``hi`` [C, 3] m: the AABB of the members.
    """
    q = np.zeros((n_c, 9))
    lo = np.full((n_c, 3), np.inf)
    hi = np.full((n_c, 3), -np.inf)
    for i in range(vertices.shape[0]):
        c = inv[i]
        if c < 0:
            continue
        for k in range(3):
            x = vertices[i, k]
            if x < lo[c, k]:
                lo[c, k] = x
            if x > hi[c, k]:
                hi[c, k] = x
    for i in range(faces.shape[0]):
        a, b, c = faces[i, 0], faces[i, 1], faces[i, 2]
        fx, fy, fz = face_cross(vertices, a, b, c)
        nx, ny, nz, d, ln = plane_through(fx, fy, fz, vertices, a)
        if ln <= 0.0:
            continue
        w = 0.5 * ln
        ca, cb, cc = inv[a], inv[b], inv[c]
        if ca == cb and cb == cc:  # collapsed into one cluster (most faces at 10 %): add once
            add_plane(q, ca, nx, ny, nz, d, w)
        else:
            add_plane(q, ca, nx, ny, nz, d, w)
            if cb != ca:
                add_plane(q, cb, nx, ny, nz, d, w)
            if cc != ca and cc != cb:
                add_plane(q, cc, nx, ny, nz, d, w)
        for j in range(3):
            if not boundary[i, j]:
                continue
            p0 = faces[i, j]
            p1 = faces[i, (j + 1) % 3]
            ex = vertices[p1, 0] - vertices[p0, 0]
            ey = vertices[p1, 1] - vertices[p0, 1]
            ez = vertices[p1, 2] - vertices[p0, 2]
            # edge x face normal: in the face plane, across the edge
            px, py, pz, dp, lp = plane_through(ey * nz - ez * ny, ez * nx - ex * nz, ex * ny - ey * nx, vertices, p0)
            if lp <= 0.0:
                continue
            we = ex * ex + ey * ey + ez * ez
            for v in (p0, p1):
                if inv[v] >= 0:
                    add_plane(q, inv[v], px, py, pz, dp, we)
    return q, lo, hi


@numba.njit(cache=True, nogil=True)
def quadric_positions(mean, q, lo, hi, reg):
    """Cluster representatives: the point minimising the cluster's plane quadric, regularised
    towards the member mean (Tikhonov, ``reg`` x trace), clamped to the members' bounding box.
    Directions no plane constrains keep the mean; a box corner's three planes pin the corner."""
    n = mean.shape[0]
    out = np.empty((n, 3))
    for c in range(n):
        a00, a11, a22, a01, a02, a12 = q[c, 0], q[c, 1], q[c, 2], q[c, 3], q[c, 4], q[c, 5]
        tr = a00 + a11 + a22
        mx, my, mz = mean[c, 0], mean[c, 1], mean[c, 2]
        if not tr > 0.0:
            out[c, 0], out[c, 1], out[c, 2] = mx, my, mz
            continue
        # residual r = -(A m + b); solve (A + eps I) dx = r
        rx = -(a00 * mx + a01 * my + a02 * mz + q[c, 6])
        ry = -(a01 * mx + a11 * my + a12 * mz + q[c, 7])
        rz = -(a02 * mx + a12 * my + a22 * mz + q[c, 8])
        eps = reg * tr
        b00, b11, b22 = a00 + eps, a11 + eps, a22 + eps
        c00 = b11 * b22 - a12 * a12
        c01 = a02 * a12 - a01 * b22
        c02 = a01 * a12 - a02 * b11
        c11 = b00 * b22 - a02 * a02
        c12 = a01 * a02 - b00 * a12
        c22 = b00 * b11 - a01 * a01
        det = b00 * c00 + a01 * c01 + a02 * c02
        if not abs(det) > 0.0:
            out[c, 0], out[c, 1], out[c, 2] = mx, my, mz
            continue
        x = mx + (c00 * rx + c01 * ry + c02 * rz) / det
        y = my + (c01 * rx + c11 * ry + c12 * rz) / det
        z = mz + (c02 * rx + c12 * ry + c22 * rz) / det
        out[c, 0] = min(max(x, lo[c, 0]), hi[c, 0])
        out[c, 1] = min(max(y, lo[c, 1]), hi[c, 1])
        out[c, 2] = min(max(z, lo[c, 2]), hi[c, 2])
    return out


@numba.njit(cache=True, nogil=True)
def merge_boxes(inv, lo_all, hi_all, n_c):
    lo = np.full((n_c, 3), np.inf)
    hi = np.full((n_c, 3), -np.inf)
    for i in range(inv.shape[0]):
        c = inv[i]
        for k in range(3):
            if lo_all[i, k] < lo[c, k]:
                lo[c, k] = lo_all[i, k]
            if hi_all[i, k] > hi[c, k]:
                hi[c, k] = hi_all[i, k]
    return lo, hi


@numba.njit(cache=True, nogil=True)
def bounds(v):
    """(lo [3], hi [3]) of a vertex set in one pass (numpy's axis-0 min/max on [V, 3] is strided and
    cost more than the clustering itself on a 10 M-face scene)."""
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for i in range(v.shape[0]):
        for k in range(3):
            x = v[i, k]
            if x < lo[k]:
                lo[k] = x
            if x > hi[k]:
                hi[k] = x
    return lo, hi
