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
        # rule.learn (branching="penalty"): space-time keys (t * N + v) -> weight, per robot, learned from the
        # Type-II failures seen so far anywhere in the CT (a heuristic: it only reorders FOCAL)
        self.wpen: list[dict[int, int]] = [{} for _ in self.starts]
        # rule.node_penalty (branching="shadow"): a static per-node penalty on the weakest
        # best-server nodes, counted like a conflict by the focal low level, so paths within the
        # bound w avoid shadows and cell edges from the root on (a radio-aware low level; the CT
        # and the bound are unchanged)
        np_fn = self.rule.node_penalty
        self.node_pen = np_fn(self.validator) if np_fn is not None and self.validator is not None else None

    def learn_failure(self, node: CTNode, fail) -> None:
        if self.rule.learn is not None:
            self.rule.learn(self, node, fail)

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
