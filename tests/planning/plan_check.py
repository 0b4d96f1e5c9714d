"""Independent plan checker and brute-force MAPF optimum for the planning tests.

Neither uses lucid_core.planning: the checker reads only the graph's CSR arrays and positions,
the brute force searches the joint configuration space directly.
"""

from __future__ import annotations

import heapq
import itertools
from pathlib import Path

import numpy as np

ASSETS = Path(__file__).parent / "assets"


def check_plan(graph, starts, goals, paths, d_min_m=None) -> int:
    """Assert a plan is valid; return its sum of costs (slot of each robot's last goal arrival).

    Checks: one path per robot, equal lengths, starts, goals at the end, moves along CSR edges or
    waits, no vertex, swap or d_min conflicts (at every slot, including after arrival).
    """
    assert len(paths) == len(starts) == len(goals)
    T = len(paths[0])
    assert all(len(p) == T for p in paths), "paths must be padded to one length"
    nbrs = [set(graph.indices[graph.indptr[v]: graph.indptr[v + 1]].tolist()) for v in range(graph.n_nodes)]
    for a, p in enumerate(paths):
        assert p[0] == starts[a], f"robot {a} does not start at its start"
        assert p[-1] == goals[a], f"robot {a} does not end at its goal"
        for t in range(1, T):
            assert p[t] == p[t - 1] or p[t] in nbrs[p[t - 1]], f"robot {a} jumps at slot {t}"
    pos = graph.positions
    for t in range(T):
        for a, b in itertools.combinations(range(len(paths)), 2):
            assert paths[a][t] != paths[b][t], f"vertex conflict {a},{b} at slot {t}"
            if t:
                assert not (paths[a][t] == paths[b][t - 1] and paths[a][t - 1] == paths[b][t]), \
                    f"swap conflict {a},{b} at slot {t}"
            if d_min_m:
                d = np.linalg.norm(pos[paths[a][t]] - pos[paths[b][t]])
                assert d >= d_min_m, f"robots {a},{b} {d:.3f} m apart at slot {t}"
    soc = 0
    for a, p in enumerate(paths):
        k = len(p) - 1
        while k > 0 and p[k - 1] == goals[a]:
            k -= 1
        soc += k
    return soc


def brute_force_soc(graph, starts, goals, d_min_m=None) -> int | None:
    """Optimal sum of costs by Dijkstra over joint states (positions, finished flags).

    A finished robot rests at its goal forever; each slot costs one per unfinished robot, so a
    robot's total is the slot of its last arrival. Exponential: 2-3 robots on tiny graphs only.
    """
    nbrs = [graph.indices[graph.indptr[v]: graph.indptr[v + 1]].tolist() + [v] for v in range(graph.n_nodes)]
    pos = graph.positions
    A = len(starts)

    def ok(prev, nxt):
        for a, b in itertools.combinations(range(A), 2):
            if nxt[a] == nxt[b] or (nxt[a] == prev[b] and nxt[b] == prev[a] and nxt[a] != prev[a]):
                return False
            if d_min_m and np.linalg.norm(pos[nxt[a]] - pos[nxt[b]]) < d_min_m:
                return False
        return True

    def finish_options(p, fin):
        # robots at their goals may (or may not) declare themselves finished, at no cost
        idx = [a for a in range(A) if not fin[a] and p[a] == goals[a]]
        for k in range(len(idx) + 1):
            for sub in itertools.combinations(idx, k):
                f = list(fin)
                for a in sub:
                    f[a] = True
                yield tuple(f)

    start = tuple(starts)
    dist = {}
    pq = []
    for f in finish_options(start, (False,) * A):
        dist[(start, f)] = 0
        heapq.heappush(pq, (0, start, f))
    while pq:
        d, p, fin = heapq.heappop(pq)
        if dist.get((p, fin), 1 << 60) < d:
            continue
        if all(fin):
            return d
        step = sum(1 for x in fin if not x)
        choices = [[p[a]] if fin[a] else nbrs[p[a]] for a in range(A)]
        for nxt in itertools.product(*choices):
            if not ok(p, nxt):
                continue
            for f in finish_options(nxt, fin):
                key = (nxt, f)
                nd = d + step
                if nd < dist.get(key, 1 << 60):
                    dist[key] = nd
                    heapq.heappush(pq, (nd, nxt, f))
    return None
