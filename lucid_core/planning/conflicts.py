"""Type-I conflicts between robot paths: vertex, swap (edge) and safe distance d_min.

A safe-distance conflict (paper eq. ``constraint_safe_distance``) is two robots closer than
d_min metres at one slot; on a grid whose cell size is at least d_min it reduces to the vertex
conflict. Paths are compared as a padded matrix ``P[agent, slot]`` of node ids (a robot waits at
its goal after its last step), vectorised over all robots at once.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Conflict(NamedTuple):
    """First conflict of robots i < j. ``kind``: vertex | swap | distance.

    vertex / distance: at slot ``t`` robot i is at ``vi`` and j at ``vj`` (vi == vj for vertex).
    swap: i moves ui -> vi and j moves uj -> vj, both arriving at slot ``t`` (vi == uj, vj == ui).
    """

    t: int
    kind: str
    i: int
    j: int
    vi: int
    vj: int
    ui: int = -1
    uj: int = -1


def pad_paths(paths: list[list[int]], length: int | None = None) -> np.ndarray:
    """Matrix [A, T] of node ids, each path extended by waiting at its last node."""
    T = length or max(len(p) for p in paths)
    P = np.empty((len(paths), T), dtype=np.int64)
    for a, p in enumerate(paths):
        P[a, : len(p)] = p
        P[a, len(p):] = p[-1]
    return P


class ConflictModel:
    """Finds conflicts between one robot's path and all others on a given graph.

    ``d_min_m`` None or not larger than the closest pair of distinct nodes means vertex and swap
    conflicts only.
    """

    def __init__(self, positions: np.ndarray, near: list[list[int]] | None, d_min_m: float | None):
        self.positions = positions
        self.d_min = d_min_m
        self.near = near if near is not None and any(near) else None

    def row_conflicts(self, P: np.ndarray, i: int) -> dict[int, Conflict]:
        """First conflict of robot i with every robot j it conflicts with, keyed by j."""
        pi = P[i]
        hit = P == pi[None, :]
        if self.near is not None:
            d = self.positions[P] - self.positions[pi][None, :, :]
            hit |= (d[..., 0] ** 2 + d[..., 1] ** 2) < self.d_min**2
        hit[i] = False
        moving = pi[1:] != pi[:-1]
        swap = (P[:, :-1] == pi[None, 1:]) & (P[:, 1:] == pi[None, :-1]) & moving[None, :]
        swap[i] = False
        rows = np.flatnonzero(hit.any(1) | swap.any(1))
        out: dict[int, Conflict] = {}
        T = P.shape[1]
        for j in rows.tolist():
            hv = hit[j]
            sv = swap[j]
            tv = int(np.argmax(hv)) if hv.any() else T + 1
            ts = int(np.argmax(sv)) + 1 if sv.any() else T + 1
            a, b = (i, j) if i < j else (j, i)
            if tv <= ts:
                kind = "vertex" if P[i, tv] == P[j, tv] else "distance"
                out[j] = Conflict(tv, kind, a, b, int(P[a, tv]), int(P[b, tv]))
            else:
                out[j] = Conflict(ts, "swap", a, b, int(P[a, ts]), int(P[b, ts]),
                                  int(P[a, ts - 1]), int(P[b, ts - 1]))
        return out

    def all_conflicts(self, P: np.ndarray) -> dict[tuple[int, int], Conflict]:
        """First conflict of every conflicting pair (i < j)."""
        out: dict[tuple[int, int], Conflict] = {}
        for i in range(P.shape[0]):
            for j, c in self.row_conflicts(P, i).items():
                if j > i:
                    out[(i, j)] = c
        return out


class Occupancy:
    """How many other robots each (node, slot) and each move collides with (ECBS focal heuristic).

    Holds a set of paths; a robot is parked at its last node from its last slot on.
    """

    def __init__(self, n_nodes: int, n_agents: int, near: list[list[int]] | None = None):
        self.n = n_nodes
        self.near = near if near is not None and any(near) else None
        self.vcount: dict[int, int] = {}
        self.ecount: dict[int, int] = {}
        self.parked: dict[int, list[int]] = {}
        self.paths: list[list[int] | None] = [None] * n_agents

    def _apply(self, path: list[int], s: int) -> None:
        n, vc, ec = self.n, self.vcount, self.ecount
        last = len(path) - 1
        for t in range(last):
            k = t * n + path[t]
            vc[k] = vc.get(k, 0) + s
            if t and path[t] != path[t - 1]:
                e = (t * n + path[t]) * n + path[t - 1]
                ec[e] = ec.get(e, 0) + s
        if last and path[last] != path[last - 1]:
            e = (last * n + path[last]) * n + path[last - 1]
            ec[e] = ec.get(e, 0) + s
        g = path[last]
        if s > 0:
            self.parked.setdefault(g, []).append(last)
        else:
            self.parked[g].remove(last)

    def set_path(self, agent: int, path: list[int] | None) -> None:
        old = self.paths[agent]
        if old is path:
            return
        if old is not None:
            self._apply(old, -1)
        if path is not None:
            self._apply(path, +1)
        self.paths[agent] = path

    def sync(self, paths: list[list[int]]) -> None:
        """Make the held paths equal ``paths`` (cheap when few differ: children share lists)."""
        for a, p in enumerate(paths):
            if self.paths[a] is not p:
                self.set_path(a, p)

    def _at(self, u: int, t: int) -> int:
        c = self.vcount.get(t * self.n + u, 0)
        pk = self.parked.get(u)
        if pk:
            for s in pk:
                if s <= t:
                    c += 1
        return c

    def conflicts(self, v: int, u: int, t: int) -> int:
        """Robots the move v -> u arriving at slot t collides with (vertex, swap, d_min)."""
        c = self._at(u, t)
        if self.near is not None:
            for x in self.near[u]:
                c += self._at(x, t)
        if u != v:
            c += self.ecount.get((t * self.n + v) * self.n + u, 0)
        return c
