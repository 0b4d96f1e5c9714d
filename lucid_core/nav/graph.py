"""``NavGraph``: the navigation graph every planner works on (paper Sec. III-B).

Nodes carry 2-D positions in metres; adjacency is stored as CSR arrays (``indptr``, ``indices``)
with one length per directed edge (metres). A wait action exists at every node implicitly: the
planners add it, so the CSR arrays hold only moves between distinct nodes. One move or one wait
takes one slot (``dt``); planners count cost in slots, lengths are kept for the travel-distance
term of the objective.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from lucid_core.errors import LucidInputError


@dataclass(eq=False)
class GridInfo:
    """Grid metadata of a graph built from an occupancy grid.

    ``free[row, col]`` is True where a robot may stand; ``cell_to_node[row, col]`` is the node id
    or -1; ``cells[v] = (row, col)``; cell ``(row, col)`` has its centre at
    ``((col + 0.5) * cell_size, (row + 0.5) * cell_size)`` metres.
    """

    free: np.ndarray
    cell_size: float
    cell_to_node: np.ndarray
    cells: np.ndarray

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.free.shape[0]), int(self.free.shape[1]))


@dataclass(eq=False)
class NavGraph:
    """Undirected navigation graph in CSR form.

    positions: float64 [N, 2], metres (x, y).
    indptr: int64 [N+1]; indices: int64 [E]; lengths: float64 [E] metres; the neighbours of v are
    ``indices[indptr[v]:indptr[v+1]]`` (each undirected edge appears in both directions).
    grid: ``GridInfo`` when built from a grid, else None.
    """

    positions: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    lengths: np.ndarray
    grid: GridInfo | None = None
    _adj: list[list[int]] | None = field(default=None, repr=False)
    _dist: dict[int, list[int]] = field(default_factory=dict, repr=False)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_edges(
        cls,
        positions: np.ndarray,
        edges: np.ndarray | list[tuple[int, int]],
        lengths: np.ndarray | None = None,
    ) -> "NavGraph":
        """Graph from node positions [N, 2] (m) and undirected edges [E, 2] (node ids).

        ``lengths`` (m, one per undirected edge) default to the Euclidean distance. Self-loops are
        rejected (waiting is implicit); duplicate edges are merged.
        """
        pos = np.asarray(positions, dtype=np.float64)
        if pos.ndim != 2 or pos.shape[1] != 2:
            raise LucidInputError("positions", f"expected shape [N, 2], got {pos.shape}")
        if not np.all(np.isfinite(pos)):
            raise LucidInputError("positions", "non-finite coordinate", index=int(np.argwhere(~np.isfinite(pos))[0, 0]))
        n = pos.shape[0]
        e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
        bad = np.flatnonzero((e < 0).any(1) | (e >= n).any(1))
        if bad.size:
            raise LucidInputError("edges", f"node id out of range [0, {n})", index=int(bad[0]))
        loops = np.flatnonzero(e[:, 0] == e[:, 1])
        if loops.size:
            raise LucidInputError("edges", "self-loop (waiting is implicit at every node)", index=int(loops[0]))
        if lengths is None:
            ln = np.linalg.norm(pos[e[:, 0]] - pos[e[:, 1]], axis=1)
        else:
            ln = np.asarray(lengths, dtype=np.float64).reshape(-1)
            if ln.shape[0] != e.shape[0]:
                raise LucidInputError("lengths", f"expected {e.shape[0]} lengths, got {ln.shape[0]}")
            neg = np.flatnonzero(~(ln > 0))
            if neg.size:
                raise LucidInputError("lengths", "edge length must be > 0 m", index=int(neg[0]))
        src = np.concatenate([e[:, 0], e[:, 1]])
        dst = np.concatenate([e[:, 1], e[:, 0]])
        ll = np.concatenate([ln, ln])
        order = np.lexsort((dst, src))
        src, dst, ll = src[order], dst[order], ll[order]
        if src.size:
            keep = np.ones(src.size, dtype=bool)
            keep[1:] = (src[1:] != src[:-1]) | (dst[1:] != dst[:-1])
            src, dst, ll = src[keep], dst[keep], ll[keep]
        indptr = np.zeros(n + 1, dtype=np.int64)
        np.add.at(indptr, src + 1, 1)
        indptr = np.cumsum(indptr)
        return cls(positions=pos, indptr=indptr, indices=dst.astype(np.int64), lengths=ll)

    @classmethod
    def from_grid(cls, free_mask: np.ndarray, cell_size: float = 1.0) -> "NavGraph":
        """4-connected graph over the free cells of ``free_mask[row, col]`` (True = free).

        Node ids follow row-major order of the free cells; ``cell_size`` is metres per cell.
        """
        free = np.asarray(free_mask, dtype=bool)
        if free.ndim != 2:
            raise LucidInputError("free_mask", f"expected a 2-D grid, got shape {free.shape}")
        if not cell_size > 0:
            raise LucidInputError("cell_size", f"must be > 0 m, got {cell_size}")
        h, w = free.shape
        cell_to_node = np.full((h, w), -1, dtype=np.int64)
        rows, cols = np.nonzero(free)
        cell_to_node[rows, cols] = np.arange(rows.size)
        edges = []
        right = free[:, :-1] & free[:, 1:]
        r, c = np.nonzero(right)
        edges.append(np.stack([cell_to_node[r, c], cell_to_node[r, c + 1]], 1))
        down = free[:-1, :] & free[1:, :]
        r, c = np.nonzero(down)
        edges.append(np.stack([cell_to_node[r, c], cell_to_node[r + 1, c]], 1))
        e = np.concatenate(edges) if edges else np.zeros((0, 2), np.int64)
        pos = np.stack([(cols + 0.5) * cell_size, (rows + 0.5) * cell_size], 1).astype(np.float64)
        g = cls.from_edges(pos, e, lengths=np.full(e.shape[0], float(cell_size)))
        g.grid = GridInfo(free=free, cell_size=float(cell_size), cell_to_node=cell_to_node,
                          cells=np.stack([rows, cols], 1).astype(np.int64))
        return g

    # ------------------------------------------------------------------ queries
    @property
    def n_nodes(self) -> int:
        return int(self.positions.shape[0])

    @property
    def n_edges(self) -> int:
        """Number of undirected edges."""
        return int(self.indices.shape[0] // 2)

    def neighbors(self, v: int) -> np.ndarray:
        """Node ids adjacent to ``v`` (waiting at ``v`` is not listed)."""
        return self.indices[self.indptr[v]: self.indptr[v + 1]]

    def adjacency(self) -> list[list[int]]:
        """Adjacency as Python lists (cached): the planners' inner loops index these."""
        if self._adj is None:
            ip, ix = self.indptr.tolist(), self.indices.tolist()
            self._adj = [ix[ip[v]: ip[v + 1]] for v in range(self.n_nodes)]
        return self._adj

    def has_edge(self, u: int, v: int) -> bool:
        nb = self.neighbors(u)
        return bool(np.any(nb == v))

    def distances_to(self, goal: int) -> list[int]:
        """Hop distance (slots) from every node to ``goal`` by BFS; unreachable = -1. Cached."""
        d = self._dist.get(goal)
        if d is None:
            adj = self.adjacency()
            d = [-1] * self.n_nodes
            d[goal] = 0
            q = deque([goal])
            while q:
                u = q.popleft()
                du = d[u] + 1
                for v in adj[u]:
                    if d[v] < 0:
                        d[v] = du
                        q.append(v)
            self._dist[goal] = d
        return d

    def node_at_cell(self, row: int, col: int) -> int:
        """Node id of grid cell (row, col); -1 if blocked or outside. Grid graphs only."""
        if self.grid is None:
            raise ValueError("node_at_cell needs a grid-built NavGraph")
        h, w = self.grid.shape
        if not (0 <= row < h and 0 <= col < w):
            return -1
        return int(self.grid.cell_to_node[row, col])

    def nearest_node(self, xy: np.ndarray) -> int:
        """Node closest to the point ``xy`` (metres)."""
        d = np.linalg.norm(self.positions - np.asarray(xy, float)[None, :], axis=1)
        return int(np.argmin(d))

    def nodes_within(self, radius_m: float) -> list[list[int]]:
        """For every node, the other nodes closer than ``radius_m`` metres (strictly)."""
        from scipy.spatial import cKDTree

        tree = cKDTree(self.positions)
        # query_ball_point is inclusive; shrink by a hair so "closer than" is strict.
        r = max(radius_m * (1.0 - 1e-12) - 1e-12, 0.0)
        near = tree.query_ball_point(self.positions, r)
        return [[int(u) for u in lst if u != v] for v, lst in enumerate(near)]
