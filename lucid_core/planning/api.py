"""``plan``: the one entry point of the planners, with input checks before any search."""

from __future__ import annotations

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.planning.branching import BRANCHING_RULES
from lucid_core.planning.cbs import CBS
from lucid_core.planning.conflicts import ConflictModel
from lucid_core.planning.ecbs import ECBS
from lucid_core.planning.types import PlanResult, WirelessValidator

METHODS = ("cbs", "ecbs", "wcbs", "wecbs")


def check_instance(graph, starts, goals, d_min_m: float | None = None) -> list[list[int]]:
    """Validate a MAPF instance; returns the per-goal BFS distance lists (heuristics).

    Raises ``LucidInputError`` (naming field and robot) for: unequal lengths, node ids out of
    range, two robots sharing a start or a goal, starts/goals closer than d_min, and goals
    unreachable from their start.
    """
    n = graph.n_nodes
    if len(starts) != len(goals):
        raise LucidInputError("goals", f"{len(goals)} goals for {len(starts)} starts")
    if not starts:
        raise LucidInputError("starts", "no robots")
    for name, vs in (("starts", starts), ("goals", goals)):
        seen: dict[int, int] = {}
        for a, v in enumerate(vs):
            if not (isinstance(v, (int, np.integer)) and 0 <= v < n):
                raise LucidInputError(name, f"node id {v!r} not in [0, {n})", index=a)
            if int(v) in seen:
                raise LucidInputError(name, f"robots {seen[int(v)]} and {a} share node {v}", index=a)
            seen[int(v)] = a
        if d_min_m:
            pos = graph.positions[np.asarray(vs, dtype=np.int64)]
            d = np.linalg.norm(pos[:, None, :] - pos[None, :, :], axis=2)
            np.fill_diagonal(d, np.inf)
            if d.min() < d_min_m:
                a, b = np.unravel_index(np.argmin(d), d.shape)
                raise LucidInputError(name, f"robots {min(a, b)} and {max(a, b)} are {d.min():.3f} m apart, "
                                      f"closer than d_min = {d_min_m} m", index=int(max(a, b)))
    hs = []
    for a, (s, g) in enumerate(zip(starts, goals)):
        h = graph.distances_to(int(g))
        if h[int(s)] < 0:
            raise LucidInputError("goals", f"goal node {g} is unreachable from start node {s}", index=a)
        # unreachable nodes keep a huge distance so the heuristic prunes them
        if min(h) < 0:
            big = 10 * n
            h = [x if x >= 0 else big for x in h]
            graph._dist[int(g)] = h
        hs.append(h)
    return hs


def plan(graph, starts: list[int], goals: list[int], method: str = "cbs", *, w: float = 1.5,
         validator: WirelessValidator | None = None, d_min_m: float | None = None,
         time_limit_s: float = 60.0, node_limit: int = 200_000, branching: str = "paper",
         wireless_window: int = 2) -> PlanResult:
    """Plan collision-free (and, for wcbs/wecbs, radio-feasible) paths.

    graph: ``NavGraph``; starts/goals: node ids; method: cbs | ecbs | wcbs | wecbs; w: ECBS
    suboptimality (>= 1); validator: required by wcbs/wecbs; d_min_m: safe distance in metres
    (None: vertex and swap conflicts only); time_limit_s: wall clock; node_limit: expanded CT
    nodes; branching: wireless conflict branching, a name in ``planning.branching.BRANCHING_RULES``
    ("paper", the culprit point constraint, by default; docs/planning.md); a validator that lacks
    an ability the rule needs (``planning.validator_protocol``) is refused before any search;
    wireless_window: k slots either side of t* for window / run / penalty. See ``PlanResult``.
    """
    if method not in METHODS:
        raise LucidInputError("method", f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    if method in ("ecbs", "wecbs") and not w >= 1.0:
        raise LucidInputError("w", f"suboptimality bound must be >= 1, got {w}")
    if method in ("wcbs", "wecbs") and validator is None:
        raise LucidInputError("validator", f"method {method} needs a WirelessValidator")
    if branching not in BRANCHING_RULES:
        raise LucidInputError("branching", f"unknown branching {branching!r}; choose one of {', '.join(BRANCHING_RULES)}")
    if not (isinstance(wireless_window, (int, np.integer)) and wireless_window >= 0):
        raise LucidInputError("wireless_window", f"must be an integer >= 0 slots, got {wireless_window!r}")
    if not time_limit_s > 0:
        raise LucidInputError("time_limit_s", "must be > 0 s")
    starts = [int(s) for s in starts] if all(isinstance(s, (int, np.integer)) for s in starts) else starts
    goals = [int(g) for g in goals] if all(isinstance(g, (int, np.integer)) for g in goals) else goals
    hs = check_instance(graph, starts, goals, d_min_m)
    near = graph.nodes_within(d_min_m) if d_min_m else None
    cm = ConflictModel(graph.positions, near, d_min_m)
    kw = dict(validator=validator if method in ("wcbs", "wecbs") else None,
              time_limit_s=time_limit_s, node_limit=node_limit, branching=branching,
              window=wireless_window)
    if method in ("cbs", "wcbs"):
        solver = CBS(graph, starts, goals, hs, cm, **kw)
    else:
        solver = ECBS(graph, starts, goals, hs, cm, w=w, **kw)
    solver.name = method
    return solver.solve()
