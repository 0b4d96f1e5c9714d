"""Enhanced CBS (Barer et al., SoCS 2014): focal search with suboptimality w at both levels.

Low level: focal A* whose FOCAL ({f <= w f_min}) prefers states colliding with fewer of the other
robots' current paths; its f_min is a lower bound LB_i. High level: FOCAL = {n : cost(n) <=
w * min LB} ordered by the number of conflicting robot pairs. Hence sum of costs <= w * LB <=
w * optimum. Wireless ECBS adds the same Type-II constraints as wireless CBS (``CBS.solve``).
"""

from __future__ import annotations

from lucid_core.planning.cbs import CBS, CTNode, trim
from lucid_core.planning.conflicts import Occupancy
from lucid_core.planning.constraints import AgentConstraints
from lucid_core.planning.lowlevel import focal_astar


class ECBS(CBS):
    name = "ecbs"

    def __init__(self, graph, starts, goals, heuristics, conflict_model, *, w: float = 1.5, **kw):
        super().__init__(graph, starts, goals, heuristics, conflict_model, **kw)
        self.w = float(w)
        self.adjw = [nb + [v] for v, nb in enumerate(self.adj)]
        self.occ = Occupancy(self.n, len(self.starts), conflict_model.near)
        # branching="penalty": space-time keys (t * N + v) -> weight, per robot, learned from the
        # Type-II failures seen so far anywhere in the CT (a heuristic: it only reorders FOCAL)
        self.wpen: list[dict[int, int]] = [{} for _ in self.starts]
        # branching="shadow": a static per-node penalty on the weakest best-server nodes, counted
        # like a conflict by the focal low level, so paths within the bound w avoid shadows and
        # cell edges from the root on (a radio-aware low level; the CT and the bound are unchanged)
        self.node_pen = shadow_penalty(self.validator) if self.branching == "shadow" else None

    def learn_failure(self, node: CTNode, fail) -> None:
        if self.branching != "penalty":
            return
        a, t = fail.culprit, fail.slot
        v = int(node.P[a, min(t, node.P.shape[1] - 1)])
        end = self.validator.failed_run(node.P.tolist(), fail) if hasattr(self.validator, "failed_run") else t
        pen, n = self.wpen[a], self.n
        for s in range(max(1, t - self.window), end + self.window + 1):
            pen[s * n + v] = pen.get(s * n + v, 0) + self.penalty_weight

    penalty_weight = 1

    def _focal(self, a: int, cons: AgentConstraints):
        fn = self.occ.conflicts
        pen = self.wpen[a]
        if self.node_pen is not None:
            occ0, npen = self.occ.conflicts, self.node_pen

            def fn(v: int, u: int, t: int) -> int:
                return occ0(v, u, t) + npen[u]
        elif pen:
            n, occ = self.n, self.occ.conflicts

            def fn(v: int, u: int, t: int) -> int:
                return occ(v, u, t) + pen.get(t * n + u, 0)
        return focal_astar(self.adjw, self.h[a], self.starts[a], self.goals[a], cons,
                           self.horizon(a, cons), self.w, fn)

    def root_path(self, a, cons, planned):
        # robots are planned in order; each avoids the ones already planned where it can
        r = self._focal(a, cons)
        if r is None:
            return None
        path = trim(r[0])
        self.occ.set_path(a, path)
        return path, r[1]

    def low_level(self, a: int, cons: AgentConstraints, node: CTNode | None):
        if node is None:
            return self._focal(a, cons)
        self.occ.sync(node.paths)
        self.occ.set_path(a, None)
        return self._focal(a, cons)


SHADOW_QUANTILE = 0.10
"""The nodes whose best-server gain is in the lowest 10 % of the graph count as shadow nodes."""


def shadow_penalty(validator) -> list[int] | None:
    """1 for every nav node in the weakest ``SHADOW_QUANTILE`` of best-server gains, else 0 (None
    without a validator that knows its node gains)."""
    import numpy as np

    G = getattr(validator, "node_gains", None)
    if G is None:
        return None
    best = np.asarray(G, float).max(axis=1)
    return (best <= np.quantile(best, SHADOW_QUANTILE)).astype(int).tolist()
