"""Low level of CBS/ECBS: space-time A* and focal A* for one robot on a ``NavGraph``.

States are (node v, slot t); every action (a move along an edge or a wait) costs one slot, so
g = t and a state is never reached twice with different cost. The heuristic is the true hop
distance to the goal (BFS table cached per goal), tightened by the earliest slot at which the
goal may become final: a robot stays at its goal once there, so it may only stop after the last
vertex constraint on its goal. Both bounds are consistent, so A* is optimal.

Keys are flat ints (``t * N + v``) so the inner loop touches only Python sets, dicts and lists.
"""

from __future__ import annotations

from heapq import heappop, heappush
from typing import Callable

from lucid_core.planning.constraints import AgentConstraints


def _reconstruct(parent: dict[int, int], key: int, n: int) -> list[int]:
    path = []
    while key >= 0:
        path.append(key % n)
        key = parent[key]
    path.reverse()
    return path


def space_time_astar(
    adj: list[list[int]],
    h: list[int],
    start: int,
    goal: int,
    cons: AgentConstraints,
    horizon: int,
) -> tuple[list[int], int] | None:
    """Optimal constrained path of one robot, or None when none ends before ``horizon`` slots.

    Returns (path of node ids from slot 0 to the arrival slot, lower bound = its cost).
    """
    n = cons.n
    vk, ek = cons.vkeys, cons.ekeys
    if start in vk:  # (start, t=0) forbidden
        return None
    t_final = cons.last_time_at(goal) + 1  # earliest slot the goal may be final
    parent = {start: -1}
    h0 = h[start]
    open_ = [(max(h0, t_final), 0, start)]  # (f, -t, v): ties go to the deeper state
    while open_:
        f, nt, v = heappop(open_)
        t = -nt
        if v == goal and t >= t_final:
            return _reconstruct(parent, t * n + v, n), t
        t1 = t + 1
        if t1 > horizon:
            continue
        base = t1 * n
        pkey = t * n + v
        rem = t_final - t1
        for u in adj[v]:
            k = base + u
            if k in parent or k in vk:
                continue
            if ek and (k * n + v) in ek:
                continue
            parent[k] = pkey
            hu = h[u]
            heappush(open_, (t1 + (hu if hu > rem else rem), -t1, u))
        # wait action
        k = base + v
        if k not in parent and k not in vk:
            parent[k] = pkey
            hv = h[v]
            heappush(open_, (t1 + (hv if hv > rem else rem), -t1, v))
    return None


ConflictFn = Callable[[int, int, int], int]  # (prev v, next u, arrival slot t) -> conflicts


def focal_astar(
    adjw: list[list[int]],
    h: list[int],
    start: int,
    goal: int,
    cons: AgentConstraints,
    horizon: int,
    w: float,
    conflicts: ConflictFn,
) -> tuple[list[int], int] | None:
    """Bounded-suboptimal path (ECBS low level, Barer et al.): cost <= w * f_min.

    FOCAL holds the open states with f <= w * f_min and is ordered by the number of conflicts with
    the other robots' current paths (``conflicts``), then f, then depth. Returns (path, f_min at
    termination) -- f_min is a lower bound on this robot's optimal constrained cost.
    ``adjw[v]`` lists v's neighbours followed by v itself (the wait action).
    """
    n = cons.n
    vk, ek = cons.vkeys, cons.ekeys
    if start in vk:
        return None
    t_final = cons.last_time_at(goal) + 1
    parent = {start: -1}
    f0 = max(h[start], t_final)
    # OPEN as integer f buckets: cnt[f] open states; states with f above the focal bound wait
    # in outside[f] until f_min grows.
    cnt: dict[int, int] = {f0: 1}
    outside: dict[int, list] = {}
    f_min = f0
    bound = int(w * f_min + 1e-9)
    focal = [(0, f0, 0, start)]  # (conflicts so far, f, -t, v)
    while focal:
        c, f, nt, v = heappop(focal)
        t = -nt
        if v == goal and t >= t_final:
            return _reconstruct(parent, t * n + v, n), f_min
        cnt[f] -= 1
        t1 = t + 1
        if t1 <= horizon:
            base = t1 * n
            pkey = t * n + v
            rem = t_final - t1
            for u in adjw[v]:
                k = base + u
                if k in parent or k in vk:
                    continue
                if u != v and ek and (k * n + v) in ek:
                    continue
                parent[k] = pkey
                hu = h[u]
                f1 = t1 + (hu if hu > rem else rem)
                c1 = c + conflicts(v, u, t1)
                cnt[f1] = cnt.get(f1, 0) + 1
                if f1 <= bound:
                    heappush(focal, (c1, f1, -t1, u))
                else:
                    outside.setdefault(f1, []).append((c1, f1, -t1, u))
        if cnt.get(f_min, 0) == 0:
            # advance f_min to the next non-empty bucket and admit newly bounded states
            live = [g for g, m in cnt.items() if m > 0]
            if not live:
                return None
            f_min = min(live)
            for g in [g for g in cnt if cnt[g] == 0]:
                del cnt[g]
            new_bound = int(w * f_min + 1e-9)
            if new_bound > bound:
                for g in sorted(k for k in outside if k <= new_bound):
                    for item in outside.pop(g):
                        heappush(focal, item)
                bound = new_bound
    return None
