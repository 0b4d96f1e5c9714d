"""Prioritised planning with reservations that carry the RRM check (wireless repair).

Why (docs/planning.md, "Wireless branching"): on congested scenes a CBS candidate fails on runs of
consecutive slots in which most robots are in the minimal infeasible subset. One point (or window)
constraint on one culprit rarely leaves such a run, because the failure belongs to the set of robots,
not to one (node, slot). Prioritised planning (Erdmann and Lozano-Perez 1987; Silver 2005) builds
the plan robot by robot, and here each reservation carries the radio check: robot k may occupy node
v at slot t only if the slot made of the robots planned before it (at their reserved nodes) plus k
at v passes the same per-slot RRM (Alg. 1) that validates the plan. A robot may stop at its goal
only if every later slot stays collision-free and radio-feasible with it parked there. So the last
robot's search checks every slot of the final plan with every robot in it, and the collective
structure of the failure is seen by the low level directly: a robot waits, or takes another aisle,
until the slot is servable.

Soundness: the returned plan is re-validated with ``validator.validate`` (every slot) and the Type-I
conflict model before it is returned; nothing unverified leaves this module.
Completeness given up: prioritised planning is incomplete (a fixed order can leave no path for a
later robot, even when a joint plan exists); restarts with the failed robot moved to the front
(the usual priority bump) widen the search but do not make it complete, and the first plan found
is not cost-optimal.
"""

from __future__ import annotations

import time
from heapq import heappop, heappush

import numpy as np

from lucid_core.planning.conflicts import pad_paths


class RadioReservations:
    """Reservation table of the robots planned so far, with the per-slot radio check.

    P: padded node ids [k, T] of the planned robots (parked at their last node from then on);
    rates: R_i bit/s of the planned robots followed by the one being planned ([k + 1]).
    """

    def __init__(self, P: np.ndarray, near, validator, rates: np.ndarray, n_nodes: int):
        self.P, self.near, self.v, self.rates = P, near, validator, rates
        self.k, self.T = P.shape
        self.n = n_nodes
        self.cache: dict[int, bool] = {}
        self.checks = 0
        self.infeasible = 0
        self.best_gain = np.asarray(validator.node_gains, float).max(axis=1)
        # vertex reservations t * N + v (with the d_min neighbourhood), for t < T; from T on the
        # robots rest at P[:, T - 1]
        occ: set[int] = set()
        for t in range(self.T):
            base = t * n_nodes
            for v in P[:, t].tolist():
                occ.add(base + v)
                if near is not None:
                    for x in near[v]:
                        occ.add(base + x)
        self.occ = occ
        last = P[:, -1].tolist() if self.k else []
        self.parked: set[int] = set(last)
        if near is not None:
            for v in last:
                self.parked.update(near[v])
        # swap reservations: the move u -> v arriving at t, as (t * N + v) * N + u
        self.moves: set[int] = set()
        for t in range(1, self.T):
            a, b = P[:, t - 1], P[:, t]
            for u, v in zip(a.tolist(), b.tolist()):
                if u != v:
                    self.moves.add((t * n_nodes + v) * n_nodes + u)
        # the latest slot each node is reserved (goal may be final only after it)
        self.last_busy: dict[int, int] = {}
        for key in occ:
            t, v = divmod(key, n_nodes)
            if self.last_busy.get(v, -1) < t:
                self.last_busy[v] = t

    def free(self, u: int, v: int, t: int) -> bool:
        """Collision-free: robot moves u -> v arriving at slot t."""
        if t >= self.T:
            return v not in self.parked
        if (t * self.n + v) in self.occ:
            return False
        # a swap with a planned robot: it moves v -> u over the same step
        return u == v or ((t * self.n + u) * self.n + v) not in self.moves

    def radio_ok(self, v: int, t: int) -> bool:
        """The slot min(t, T - 1) with the planned robots and this one at v admits an allocation."""
        tc = min(t, self.T - 1) if self.T else 0
        key = tc * self.n + v
        hit = self.cache.get(key)
        if hit is None:
            nodes = np.append(self.P[:, tc], v) if self.k else np.array([v])
            self.checks += 1
            # one slot at a time, the seed-only Alg. 1 inside ``feasible`` is cheaper than the
            # vectorised numpy certificate (0.6 ms against 2.4 ms at 16 robots); batches go
            # through ``prefetch`` instead
            hit = bool(self.v.feasible(nodes, self.rates))
            self.infeasible += not hit
            self.cache[key] = hit
        return hit

    def prefetch(self, v: int, ts: range) -> None:
        """Settle the radio check of node v at slots ``ts`` in one vectorised certificate."""
        todo = [t for t in ts if (t * self.n + v) not in self.cache]
        if not todo or not self.k:
            return
        slots = np.concatenate([self.P[:, todo].T, np.full((len(todo), 1), v)], axis=1)
        ok = self.v.certify(slots, self.rates)
        for t, good in zip(todo, ok.tolist()):
            if good:
                self.cache[t * self.n + v] = True

    def prefetch_path(self, path: list[int]) -> None:
        """``prefetch`` for the states (path[t], t) of one path, in one certificate."""
        T = self.T
        todo = [(min(t, T - 1), v) for t, v in enumerate(path) if t]
        todo = [(t, v) for t, v in todo if (t * self.n + v) not in self.cache]
        if not todo or not self.k:
            return
        ts = [t for t, _ in todo]
        slots = np.concatenate([self.P[:, ts].T, np.array([[v] for _, v in todo])], axis=1)
        ok = self.v.certify(slots, self.rates)
        for (t, v), good in zip(todo, ok.tolist()):
            if good:
                self.cache[t * self.n + v] = True

    def park_from(self, g: int, radio: bool = True) -> int:
        """Earliest slot from which robot k may rest at g for ever: free of the others and (with
        ``radio``) radio-feasible at every later slot (2**60 when never)."""
        T = self.T
        if g in self.parked:
            return 1 << 60
        t0 = self.last_busy.get(g, -1) + 1
        if not radio:
            return t0
        self.prefetch(g, range(T))
        ok_tail = self.radio_ok(g, T)  # every slot >= T - 1 is the same configuration
        if not ok_tail:
            return 1 << 60
        t = T - 1
        while t >= t0 and t >= 0 and self.radio_ok(g, t):
            t -= 1
        return max(t + 1, t0)


def _astar(adj, h, start: int, goal: int, res: RadioReservations, t_park: int, horizon: int,
           banned: set[int], deadline: float, eager_below: float = -np.inf) -> list[int] | None:
    """Shortest collision-free space-time path avoiding the ``banned`` states (t * N + v); states at
    nodes whose best-server gain is at most ``eager_below`` are radio-checked when expanded."""
    bg = res.best_gain
    n = res.n
    parent = {start: -1}
    # (f, -t, h, v): ties go to the deeper state, then to the one nearer the goal (a robot that
    # must wait for its goal waits near it instead of wandering in node-id order)
    open_ = [(max(h[start], t_park), 0, h[start], start)]
    pops = 0
    while open_:
        f, nt, _, v = heappop(open_)
        t = -nt
        if t and bg[v] <= eager_below and not res.radio_ok(v, t):
            continue
        if v == goal and t >= t_park:
            out, key = [], t * n + v
            while key >= 0:
                out.append(key % n)
                key = parent[key]
            return out[::-1]
        pops += 1
        if (pops & 1023) == 0 and time.perf_counter() > deadline:
            return None
        t1 = t + 1
        if t1 > horizon:
            continue
        base, pkey = t1 * n, t * n + v
        for u in adj[v] + [v]:  # the moves, then the wait action
            k = base + u
            if k in parent or k in banned or not res.free(v, u, t1):
                continue
            parent[k] = pkey
            hu = h[u]
            heappush(open_, (t1 + max(hu, t_park - t1), -t1, hu, u))
    return None


def reserve_path(adj, h, start: int, goal: int, res: RadioReservations, horizon: int,
                 deadline: float, max_rounds: int = 200, ban_reach: int = 8,
                 soft: bool = False) -> list[int] | None:
    """Shortest space-time path of one robot through the reservations, radio-checked, or None.

    ``soft``: when no path passes every radio check within the rounds or the deadline, return the
    collision-free path with the fewest failed states seen (the LNS repair decides whether it helps).

    A state (v, t) is admitted when it is collision-free with the planned robots and the slot with
    this robot added passes the RRM check. The radio check is lazy: A* finds the shortest
    collision-free path, the radio check runs on its states (one vectorised certificate, Alg. 1 for
    the rest), the failed states are banned and A* runs again, until a path passes every check
    (most states pass, so this costs a few searches instead of a radio solve per expanded state).
    """
    if not res.free(start, start, 0) or (not soft and not res.radio_ok(start, 0)):
        return None
    t_park = res.park_from(goal)
    if t_park >= 1 << 59:
        if not soft:
            return None
        t_park = res.park_from(goal, radio=False)
        if t_park >= 1 << 59:
            return None
    banned: set[int] = set()
    eager = -np.inf
    n = res.n
    best, best_bad = None, 1 << 60
    for _ in range(max_rounds):
        path = _astar(adj, h, start, goal, res, t_park, horizon, banned, deadline, eager)
        if path is None:
            return best
        res.prefetch_path(path)
        bad = [(t, v) for t, v in enumerate(path) if t and not res.radio_ok(v, t)]
        if not bad:
            return path
        if soft and len(bad) < best_bad:
            best, best_bad = path, len(bad)
        # the robot broke these slots at weak nodes: from now on check nodes that weak (and up
        # to 3 dB stronger) as they are expanded, so one search finds a way round or a later time
        eager = max(eager, max(float(res.best_gain[v]) for _, v in bad) * 10 ** 0.3)
        for t, v in bad:
            # interference geometry changes slowly: ban the node's whole failed run around t
            for step in (-1, 1):
                s = t
                while 0 < s <= horizon and not res.radio_ok(v, s):
                    banned.add(s * n + v)
                    s += step
                    if abs(s - t) > ban_reach:
                        break
        if time.perf_counter() > deadline:
            return best
    return best


def plan_with_reservations(graph, starts, goals, heuristics, validator, *, near=None,
                           order: list[int] | None = None, time_limit_s: float = 10.0,
                           max_restarts: int = 50, rates_bps=None, robot_time_s: float = 0.5) -> tuple[list[list[int]] | None, dict]:
    """Prioritised, radio-checked plan of every robot, or None; and search statistics.

    heuristics: per-robot BFS distance lists; validator: ``RrmSlotValidator`` (or any validator with
    ``validator_protocol.RESERVATION_ABILITIES`` and ``validate``); near: d_min neighbour lists (None = vertex/swap only); order:
    the first priority order (default: longest shortest path first). On a robot without a path,
    it moves to the front and the plan restarts (at most ``max_restarts`` times, within the time
    limit; one robot's search gets at most ``robot_time_s``). The plan returned passed ``validator.validate`` at every slot.
    """
    t0 = time.perf_counter()
    deadline = t0 + time_limit_s
    A = len(starts)
    rates = np.asarray(rates_bps if rates_bps is not None else validator.rates_for(A), float)
    if rates.size == 1:
        rates = np.full(A, float(rates[0]))
    adj = graph.adjacency()
    order = list(order) if order is not None else sorted(range(A), key=lambda a: -heuristics[a][starts[a]])
    stats = {"restarts": 0, "radio_checks": 0, "failed_robot": None}
    ecc = [max(h) for h in heuristics]
    while True:
        paths: dict[int, list[int]] = {}
        planned: list[int] = []
        failed = None
        for a in order:
            P = pad_paths([paths[b] for b in planned]) if planned else np.zeros((0, 1), np.int64)
            res = RadioReservations(P, near, validator, rates[planned + [a]], graph.n_nodes)
            horizon = P.shape[1] + 2 * ecc[a] + 2
            # a robot whose search drags on is better planned earlier: bound it and bump it
            path = reserve_path(adj, heuristics[a], starts[a], goals[a], res, horizon,
                                min(deadline, time.perf_counter() + robot_time_s))
            stats["radio_checks"] += res.checks
            stats["radio_infeasible"] = stats.get("radio_infeasible", 0) + res.infeasible
            if path is None:
                failed = a
                break
            paths[a] = path
            planned.append(a)
        if failed is None:
            full = pad_paths([paths[a] for a in range(A)])
            if validator.validate(full.tolist()) is None:
                return full.tolist(), stats
            failed = order[-1]  # the validator disagrees with the reservations: treat as a failure
        stats["failed_robot"] = failed
        if time.perf_counter() > deadline or stats["restarts"] >= max_restarts:
            return None, stats
        stats["restarts"] += 1
        order = [failed] + [b for b in order if b != failed]


def infeasible_slots(P: np.ndarray, validator, rates: np.ndarray) -> list[int]:
    """Slots t of the padded plan P [I, T] that the RRM validator rejects (``feasible_slots``)."""
    return np.flatnonzero(~validator.feasible_slots(P.T, rates)).tolist()


def removal_group(nodes: np.ndarray, validator, rates: np.ndarray, max_group: int) -> list[int]:
    """Robots whose removal, one diagnosed culprit at a time, makes the slot ``nodes`` feasible
    (at most ``max_group``): the part of the slot's minimal infeasible structure the RRM names."""
    keep = list(range(len(nodes)))
    group: list[int] = []
    while len(group) < max_group and keep:
        ok, _, culprit = validator.check_slot(nodes[keep], rates[keep])
        if ok:
            break
        a = keep[int(culprit) if culprit is not None and 0 <= int(culprit) < len(keep) else 0]
        group.append(a)
        keep.remove(a)
    return group


def lns_repair(graph, paths, heuristics, validator, *, near=None, time_limit_s: float = 10.0,
               seed: int = 0, rates_bps=None, robot_time_s: float = 1.0, max_group: int = 4, rounds: int = 20) -> tuple[list[list[int]] | None, dict]:
    """Large-neighbourhood repair of a collision-free plan whose slots the RRM rejects.

    In the style of MAPF-LNS2 (Li et al., AAAI 2022), with radio-infeasible slots in the place of
    collisions. The neighbourhood targets the collective structure of the failure: at a random
    failed slot, the diagnosed culprit is removed and the slot re-solved until it is feasible
    (``removal_group``, at most ``max_group`` robots; every third time a random robot moving
    around that slot joins). Those robots are replanned one after another through the others'
    reservations with the radio check (``reserve_path(soft=True)``: a path that keeps every slot
    servable if one is found, else the one with the fewest failed states), and the new plan is
    accepted when the number of infeasible slots falls. Returns the plan once no slot fails
    (validated by ``validator.validate``), else None at the time limit. Incomplete and not
    cost-optimal: robots outside the neighbourhood keep their paths, and a neighbourhood is
    replanned in a fixed order.
    """
    t0 = time.perf_counter()
    deadline = t0 + time_limit_s
    rng = np.random.default_rng(seed)
    P = pad_paths(paths)
    A = P.shape[0]
    rates = np.asarray(rates_bps if rates_bps is not None else validator.rates_for(A), float)
    if rates.size == 1:
        rates = np.full(A, float(rates[0]))
    adj = graph.adjacency()
    ecc = [max(h) for h in heuristics]
    bad = infeasible_slots(P, validator, rates)
    stats = {"iterations": 0, "accepted": 0, "bad_slots_start": len(bad)}
    while bad and time.perf_counter() < deadline:
        stats["iterations"] += 1
        t = int(bad[rng.integers(len(bad))])
        group = removal_group(P[:, t], validator, rates, max_group)
        if stats["iterations"] % 3 == 0:  # now and then, a random robot moving around t joins
            lo, hi = max(t - 2, 0), min(t + 2, P.shape[1] - 1)
            moving = [int(b) for b in np.flatnonzero(P[:, lo] != P[:, hi]) if int(b) not in group]
            if moving:
                group.append(int(rng.choice(moving)))
        rest = [b for b in range(A) if b not in group]
        Q = P.copy()
        ok = True
        for a in group:
            res = RadioReservations(Q[rest], near, validator, rates[rest + [a]], graph.n_nodes)
            path = reserve_path(adj, heuristics[a], int(P[a, 0]), int(P[a, -1]), res, Q.shape[1] + 2 * ecc[a] + 2,
                                min(deadline, time.perf_counter() + robot_time_s), soft=True, max_rounds=rounds)
            if path is None:
                ok = False
                break
            T = max(Q.shape[1], len(path))
            Q = np.pad(Q, ((0, 0), (0, T - Q.shape[1])), mode="edge")
            Q[a, :len(path)] = path
            Q[a, len(path):] = path[-1]
            rest.append(a)
        if not ok:
            continue
        nb = infeasible_slots(Q, validator, rates)
        if len(nb) < len(bad):
            P, bad = Q, nb
            stats["accepted"] += 1
    stats["bad_slots_end"] = len(bad)
    if bad:
        return None, stats
    while P.shape[1] > 1 and (P[:, -1] == P[:, -2]).all():
        P = P[:, :-1]
    if validator.validate(P.tolist()) is not None:
        return None, stats
    return P.tolist(), stats


def staged_repair(graph, paths, heuristics, validator, *, near=None, time_limit_s: float = 10.0,
                  rates_bps=None, robot_time_s: float = 2.0) -> tuple[list[list[int]] | None, dict]:
    """Stage the robots that break the radio: keep the rest on their plan, add those robots last.

    The robots named by ``removal_group`` at the candidate's failed slots form a set S, grown
    until the others alone pass the RRM at every slot. The others keep their collision-free
    paths; each robot of S (longest trip first) is then planned through their reservations
    with the radio check (``reserve_path``). It may wait, step aside or take another aisle until
    the slots it joins stay servable, and it parks only where every later slot stays servable. This
    is how a dispatcher staggers releases: the robots the cell cannot carry at the same time go
    later. The plan returned passed ``validator.validate``. Incomplete: the robots outside S never
    move out of the way of S, and S is planned in one order.
    """
    t0 = time.perf_counter()
    deadline = t0 + time_limit_s
    P = pad_paths(paths)
    A = P.shape[0]
    rates = np.asarray(rates_bps if rates_bps is not None else validator.rates_for(A), float)
    if rates.size == 1:
        rates = np.full(A, float(rates[0]))
    S: list[int] = []
    while time.perf_counter() < deadline:
        rest = [b for b in range(A) if b not in S]
        bad = infeasible_slots(P[rest], validator, rates[rest]) if rest else []
        if not bad:
            break
        for t in bad:
            for k in removal_group(P[rest][:, t], validator, rates[rest], A):
                if rest[k] not in S:
                    S.append(rest[k])
            rest = [b for b in range(A) if b not in S]
            break  # re-solve the failed slots once the new robots are out
    stats = {"staged": list(S)}
    if not S or time.perf_counter() >= deadline:
        return None, stats
    adj = graph.adjacency()
    ecc = [max(h) for h in heuristics]
    rest = [b for b in range(A) if b not in S]
    Q = P.copy()
    for a in sorted(S, key=lambda a: -heuristics[a][int(P[a, 0])]):
        res = RadioReservations(Q[rest], near, validator, rates[rest + [a]], graph.n_nodes)
        path = reserve_path(adj, heuristics[a], int(P[a, 0]), int(P[a, -1]), res, Q.shape[1] + 2 * ecc[a] + 2,
                            min(deadline, time.perf_counter() + robot_time_s))
        if path is None:
            stats["failed_robot"] = a
            return None, stats
        T = max(Q.shape[1], len(path))
        Q = np.pad(Q, ((0, 0), (0, T - Q.shape[1])), mode="edge")
        Q[a, :len(path)] = path
        Q[a, len(path):] = path[-1]
        rest.append(a)
    while Q.shape[1] > 1 and (Q[:, -1] == Q[:, -2]).all():
        Q = Q[:, :-1]
    if validator.validate(Q.tolist()) is not None:
        return None, stats
    return Q.tolist(), stats
