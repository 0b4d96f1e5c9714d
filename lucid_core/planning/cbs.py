"""Conflict-Based Search (Sharon et al., AIJ 2015) with wireless conflicts (paper Sec. III-B).

The high level searches a constraint tree (CT): each node holds constraints per robot, one path
per robot consistent with them, and the first Type-I conflict of every conflicting robot pair.
A node without Type-I conflicts is a collision-free candidate X; wireless CBS hands it to the
``WirelessValidator``. If some slot is radio-infeasible, the culprit robot i* at the earliest
failed slot t* gets the robot-specific vertex constraint (x_{i*}^{(t*)}, t*), the same interface
as a Type-I constraint, so the core search is unchanged (``branching="paper"``, the default).
Variants (docs/planning.md, "Wireless branching"): ``culprit_pair`` adds a sibling that constrains
the second most involved robot instead; ``window`` forbids the culprit's t* node over the slots
[t* - k, t* + k] in one child (k = ``window``), so the robot cannot just wait one slot and re-enter
the same interference; ``window_pair`` = window on the culprit and on the second robot as
siblings; ``run`` forbids the node over [t* - k, t_end + k] with t_end the end of the run of
consecutive failed slots; ``penalty`` (ECBS only; in CBS it equals ``paper``) keeps the paper's
child and adds the failed (node, slot) window to a per-robot penalty in the low-level focal
heuristic. Every candidate still goes through the validator, so each returned plan is
radio-feasible at every slot whatever the branching.

``ECBS`` (ecbs.py) reuses this class with focal search at both levels.
"""

from __future__ import annotations

import time
from heapq import heappop, heappush
from itertools import count

import numpy as np

from lucid_core.planning.branching import BRANCHING_RULES
from lucid_core.planning.conflicts import Conflict, ConflictModel, pad_paths
from lucid_core.planning.constraints import AgentConstraints, Constraint
from lucid_core.planning.lowlevel import space_time_astar
from lucid_core.planning.types import PlanResult, WirelessValidator
from lucid_core.planning.validator_protocol import check_validator, has_ability


class CTNode:
    __slots__ = ("cons", "paths", "P", "lbs", "cost", "lb", "conflicts", "id")

    def __init__(self, cons, paths, P, lbs, conflicts, nid):
        self.cons: list[AgentConstraints] = cons
        self.paths: list[list[int]] = paths
        self.P: np.ndarray = P
        self.lbs: list[int] = lbs
        self.cost = sum(len(p) - 1 for p in paths)
        self.lb = sum(lbs)
        self.conflicts: dict[tuple[int, int], Conflict] = conflicts
        self.id = nid


def trim(path: list[int]) -> list[int]:
    """Drop trailing waits at the goal: the cost is the slot of the last arrival."""
    k = len(path)
    while k > 1 and path[k - 1] == path[k - 2]:
        k -= 1
    return path[:k]


class CBS:
    """Optimal (w = 1) CBS; ``w > 1`` with ``ECBS`` gives bounded-suboptimal focal search.

    graph: ``NavGraph``; starts/goals: node ids (checked by ``plan``); heuristic: per-goal BFS
    distance lists; d_min conflicts via ``conflict_model``.
    """

    w: float = 1.0
    name = "cbs"

    def __init__(self, graph, starts, goals, heuristics, conflict_model: ConflictModel, *,
                 validator: WirelessValidator | None = None, time_limit_s: float = 60.0,
                 node_limit: int = 200_000, branching: str = "paper", window: int = 2):
        self.graph = graph
        self.adj = graph.adjacency()
        self.n = graph.n_nodes
        self.starts, self.goals = list(starts), list(goals)
        self.h = heuristics
        self.ecc = [max(h) for h in heuristics]  # farthest reachable node from each goal
        self.cm = conflict_model
        self.validator = validator
        self.time_limit_s = time_limit_s
        self.node_limit = node_limit
        if branching not in BRANCHING_RULES:
            from lucid_core.errors import LucidInputError

            raise LucidInputError("branching", f"unknown branching {branching!r}; choose one of "
                                  f"{', '.join(BRANCHING_RULES)}")
        self.branching = branching
        self.rule = BRANCHING_RULES[branching]
        # checked once here, so a validator without what the rule needs fails before any search
        check_validator(self.rule, validator)
        self._abilities = {a for a in self.rule.needs + self.rule.uses
                           if validator is not None and has_ability(validator, a)}
        self.repairs_tried: set[str] = set()  # repairs run at most once per search
        self.window = int(window)
        self.ids = count()
        self.expanded = self.generated = self.validator_calls = self.rejections = 0

    def can(self, ability: str) -> bool:
        """Whether the validator offers ``ability``, one the rule declared in needs or uses."""
        return ability in self._abilities

    # ---------------------------------------------------------------- low level
    def horizon(self, a: int, cons: AgentConstraints) -> int:
        # After its last constraint a robot reaches its goal within ecc(goal) slots, so this
        # horizon loses no solution while bounding a search that has none.
        return cons.t_last + 1 + self.ecc[a]

    def low_level(self, a: int, cons: AgentConstraints, node: CTNode | None):
        return space_time_astar(self.adj, self.h[a], self.starts[a], self.goals[a], cons,
                                self.horizon(a, cons))

    # ---------------------------------------------------------------- high level
    def root(self) -> CTNode | None:
        A = len(self.starts)
        cons = [AgentConstraints(self.n) for _ in range(A)]
        paths, lbs = [], []
        for a in range(A):
            r = self.root_path(a, cons[a], paths)
            if r is None:
                return None
            paths.append(r[0])
            lbs.append(r[1])
        P = pad_paths(paths)
        return CTNode(cons, paths, P, lbs, self.cm.all_conflicts(P), next(self.ids))

    def root_path(self, a, cons, planned):
        r = self.low_level(a, cons, None)
        return None if r is None else (trim(r[0]), r[1])

    def child(self, node: CTNode, c: Constraint | tuple[Constraint, ...]) -> CTNode | None:
        """The CT child that adds ``c`` (one constraint, or several on the same robot)."""
        cs = c if isinstance(c, tuple) else (c,)
        a = cs[0].agent
        cons = list(node.cons)
        cons[a] = node.cons[a].with_constraints(cs)
        r = self.low_level(a, cons[a], node)
        if r is None:
            return None
        path, lb = trim(r[0]), r[1]
        paths = list(node.paths)
        paths[a] = path
        lbs = list(node.lbs)
        lbs[a] = max(lb, node.lbs[a])  # more constraints never lower the optimum
        T = node.P.shape[1]
        if len(path) > T:
            P = np.pad(node.P, ((0, 0), (0, len(path) - T)), mode="edge")
        else:
            P = node.P.copy()
        P[a, : len(path)] = path
        P[a, len(path):] = path[-1]
        conflicts = {k: v for k, v in node.conflicts.items() if a not in k}
        for j, cf in self.cm.row_conflicts(P, a).items():
            conflicts[(a, j) if a < j else (j, a)] = cf
        self.generated += 1
        return CTNode(cons, paths, P, lbs, conflicts, next(self.ids))

    def choose_conflict(self, node: CTNode) -> Conflict:
        """The earliest conflict (ties: vertex before distance before swap, lower robot ids)."""
        return min(node.conflicts.values())

    def split(self, cf: Conflict) -> list[Constraint]:
        """The two constraints that resolve a Type-I conflict, one per robot."""
        if cf.kind == "swap":
            return [Constraint(cf.i, cf.t, cf.vi, cf.ui, "swap"),
                    Constraint(cf.j, cf.t, cf.vj, cf.uj, "swap")]
        return [Constraint(cf.i, cf.t, cf.vi, -1, cf.kind), Constraint(cf.j, cf.t, cf.vj, -1, cf.kind)]

    def wireless_split(self, node: CTNode, fail) -> list:
        """Type-II conflict -> CT children: one ``Constraint`` or a tuple of constraints on one
        robot each, from the registered rule (``planning.branching``)."""
        if fail.slot <= 0:
            return []  # the start configuration itself is infeasible: no constraint can help
        return self.rule.children(self, node, fail)

    def try_repair(self, node: CTNode, fail) -> PlanResult | None:
        """The rule's repair (if any): a complete plan, returned only once the validator has
        accepted every slot and the conflict model finds no Type-I conflict."""
        repair = self.rule.repair
        if repair is None:
            return None
        paths = repair(self, node, fail)
        if paths is None:
            return None
        P = pad_paths(paths)
        self.validator_calls += 1
        if self.cm.all_conflicts(P) or self.validator.validate(P.tolist()) is not None:
            return None
        cost = sum(len(trim(list(p))) - 1 for p in P.tolist())
        return PlanResult(True, None, paths=P.tolist(), sum_of_costs=cost, makespan=P.shape[1] - 1,
                          lower_bound=min(node.lb, cost))

    def learn_failure(self, node: CTNode, fail) -> None:
        """Hook for a rule's ``learn`` (ECBS focal penalties): remember a Type-II failure. CBS: nothing."""

    # ---------------------------------------------------------------- search
    def solve(self) -> PlanResult:
        t0 = self.t0 = time.perf_counter()
        res = self._search(t0)
        res.runtime_s = time.perf_counter() - t0
        res.expanded, res.generated = self.expanded, self.generated
        res.validator_calls, res.wireless_rejections = self.validator_calls, self.rejections
        res.method = self.name
        return res

    def _search(self, t0: float) -> PlanResult:
        root = self.root()
        if root is None:
            return PlanResult(False, "no_solution")
        self.generated = 1
        w = self.w
        # OPEN by lower bound (lazy deletion), FOCAL = {n : cost <= w * LB_min} by (#conflicts,
        # cost); with w = 1 and exact low-level costs this is CBS with conflict-count tie-breaking.
        lb_heap = [(root.lb, root.id)]
        pending: list = []  # (cost, id) of open nodes above the focal bound
        focal = [(len(root.conflicts), root.cost, root.id)]
        nodes = {root.id: root}
        bound = w * root.lb
        best_lb = root.lb
        while nodes:
            if time.perf_counter() - t0 > self.time_limit_s:
                return PlanResult(False, "time_limit", lower_bound=best_lb)
            if self.expanded >= self.node_limit:
                return PlanResult(False, "node_limit", lower_bound=best_lb)
            while lb_heap[0][1] not in nodes:
                heappop(lb_heap)
            lb_min = lb_heap[0][0]
            best_lb = max(best_lb, lb_min)
            if w * lb_min > bound:
                bound = w * lb_min
                while pending and pending[0][0] <= bound + 1e-9:
                    _, nid = heappop(pending)
                    if nid in nodes:
                        nd = nodes[nid]
                        heappush(focal, (len(nd.conflicts), nd.cost, nid))
            while focal and focal[0][2] not in nodes:
                heappop(focal)
            if not focal:  # numerical corner: admit the cheapest pending node
                _, nid = heappop(pending)
                nd = nodes[nid]
                heappush(focal, (len(nd.conflicts), nd.cost, nid))
                continue
            _, _, nid = heappop(focal)
            node = nodes.pop(nid)
            self.expanded += 1
            if node.conflicts:
                constraints = self.split(self.choose_conflict(node))
            else:
                if self.validator is None:
                    return self._result(node, lb_min)
                self.validator_calls += 1
                fail = self.validator.validate(pad_paths(node.paths).tolist())
                if fail is None:
                    return self._result(node, lb_min)
                self.rejections += 1
                # Slot 0 (the starts) and a slot where every robot already rests at its goal
                # recur in every plan: no constraint can remove them, so stop with the reason.
                if fail.slot <= 0:
                    return PlanResult(False, "wireless_infeasible_start", lower_bound=best_lb)
                if fail.slot >= max(len(p) for p in node.paths) - 1:
                    return PlanResult(False, "wireless_infeasible_goals", lower_bound=best_lb)
                self.learn_failure(node, fail)
                repaired = self.try_repair(node, fail)
                if repaired is not None:
                    return repaired
                constraints = self.wireless_split(node, fail)
            for c in constraints:
                ch = self.child(node, c)
                if ch is None:
                    continue
                nodes[ch.id] = ch
                heappush(lb_heap, (ch.lb, ch.id))
                if ch.cost <= bound + 1e-9:
                    heappush(focal, (len(ch.conflicts), ch.cost, ch.id))
                else:
                    heappush(pending, (ch.cost, ch.id))
        return PlanResult(False, "no_solution", lower_bound=best_lb)

    def _result(self, node: CTNode, lb_min: int) -> PlanResult:
        P = pad_paths(node.paths)
        return PlanResult(True, None, paths=P.tolist(), sum_of_costs=node.cost,
                          makespan=P.shape[1] - 1, lower_bound=min(lb_min, node.cost))
