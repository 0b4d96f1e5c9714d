"""Registry of wireless branching rules: what wireless CBS/ECBS does with a Type-II conflict.

A rule gets the solver, the CT node whose collision-free candidate the validator rejected, and the
``WirelessFailure`` (t*, culprit i*), and returns the CT children as constraints: one
``Constraint``, or a tuple of constraints on one robot per child. A rule may also carry a
``repair``: called on the same failure before branching, it may return a complete plan; the search
returns it only after the validator has accepted every slot and it has no Type-I conflict.
Adding a rule is one function and one ``register`` call (docs/planning.md, "Wireless branching").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from lucid_core.planning.constraints import Constraint


@dataclass(frozen=True)
class BranchingRule:
    """children(solver, node, fail) -> list of children; repair(solver, node, fail) -> paths | None."""

    name: str
    children: Callable
    repair: Callable | None = None
    doc: str = ""


BRANCHING_RULES: dict[str, BranchingRule] = {}


def register(rule: BranchingRule) -> BranchingRule:
    BRANCHING_RULES[rule.name] = rule
    return rule


def _node_of(node, a: int, t: int) -> int:
    return int(node.P[a, min(t, node.P.shape[1] - 1)])


def _second(solver, node, fail) -> int | None:
    """The second most involved robot (``WirelessFailure.second`` or the validator's explanation)."""
    second = fail.second
    explain = getattr(solver.validator, "explain_second", None)
    if second is None and explain is not None:
        second = explain(node.P.tolist(), fail)
    return second if second is not None and second != fail.culprit else None


def _window(a: int, v: int, lo: int, hi: int) -> tuple[Constraint, ...]:
    return tuple(Constraint(a, s, v, -1, "wireless") for s in range(max(1, lo), hi + 1))


def paper(solver, node, fail):
    """The paper's rule: one child, culprit i* not at its t* node at t*."""
    a = fail.culprit
    return [Constraint(a, fail.slot, _node_of(node, a, fail.slot), -1, "wireless")]


def culprit_pair(solver, node, fail):
    """Two siblings: the paper's child, and the same for the second most involved robot."""
    out = paper(solver, node, fail)
    b = _second(solver, node, fail)
    if b is not None:
        out.append(Constraint(b, fail.slot, _node_of(node, b, fail.slot), -1, "wireless"))
    return out


def window(solver, node, fail):
    """One child: i* not at its t* node over [t* - k, t* + k] (k = ``wireless_window``)."""
    t, k, a = fail.slot, solver.window, fail.culprit
    return [_window(a, _node_of(node, a, t), t - k, t + k)]


def window_pair(solver, node, fail):
    """``window`` on i* and on the second robot, as siblings."""
    t, k = fail.slot, solver.window
    robots = [fail.culprit]
    b = _second(solver, node, fail)
    if b is not None:
        robots.append(b)
    return [_window(a, _node_of(node, a, t), t - k, t + k) for a in robots]


def run(solver, node, fail):
    """One child: i* not at its node over the whole run of consecutive failed slots, +- k."""
    t, k, a = fail.slot, solver.window, fail.culprit
    end = solver.validator.failed_run(node.P.tolist(), fail)
    return [_window(a, _node_of(node, a, t), t - k, end + k)]


def reserve_repair(solver, node, fail):
    """Prioritised planning with radio-checked reservations (``planning.reservation``), tried
    once per search, on the first Type-II rejection, with the solver's remaining time. The
    candidate's robots are ordered by their arrival slot, latest first (they cross the most
    slots of the others)."""
    if getattr(solver, "_reserve_tried", False):
        return None
    solver._reserve_tried = True
    from lucid_core.planning.reservation import plan_with_reservations

    import time

    lengths = [len(p) for p in node.paths]
    order = sorted(range(len(lengths)), key=lambda a: -lengths[a])
    left = solver.time_limit_s - (time.perf_counter() - solver.t0)
    paths, stats = plan_with_reservations(solver.graph, solver.starts, solver.goals, solver.h, solver.validator,
                                          near=solver.cm.near, order=order, time_limit_s=max(left, 0.0))
    solver.repair_stats = stats
    return paths


register(BranchingRule("paper", paper, doc=paper.__doc__))
register(BranchingRule("culprit_pair", culprit_pair, doc=culprit_pair.__doc__))
register(BranchingRule("window", window, doc=window.__doc__))
register(BranchingRule("window_pair", window_pair, doc=window_pair.__doc__))
register(BranchingRule("run", run, doc=run.__doc__))
# ECBS learns a focal penalty from each failure (ECBS.learn_failure); its children are the paper's
register(BranchingRule("penalty", paper, doc="ECBS: the paper's child plus a learned focal penalty on the failed window"))
register(BranchingRule("reserve", window, repair=reserve_repair,
                       doc="prioritised planning with radio-checked reservations on the first Type-II rejection; "
                           "then the window rule"))


def lns_repair_rule(solver, node, fail):
    """Large-neighbourhood repair of the rejected candidate (``planning.reservation.lns_repair``),
    tried once per search on the first Type-II rejection with the solver's remaining time."""
    if getattr(solver, "_lns_tried", False):
        return None
    solver._lns_tried = True
    import time

    from lucid_core.planning.reservation import lns_repair

    left = solver.time_limit_s - (time.perf_counter() - solver.t0)
    paths, stats = lns_repair(solver.graph, node.P.tolist(), solver.h, solver.validator, near=solver.cm.near,
                              time_limit_s=max(left, 0.0))
    solver.repair_stats = stats
    return paths


register(BranchingRule("lns", window, repair=lns_repair_rule,
                       doc="large-neighbourhood repair of the first rejected candidate (one robot at a time "
                           "through radio-checked reservations); then the window rule"))


register(BranchingRule("shadow", window,
                       doc="ECBS: a focal penalty on the weakest 10 % of nodes from the root on (paths avoid "
                           "shadows within the bound w), then the window rule; in CBS = window"))


def staged_repair_rule(solver, node, fail):
    """``planning.reservation.staged_repair`` of the first rejected candidate, then ``lns`` on it
    with the time left (both once per search)."""
    if getattr(solver, "_staged_tried", False):
        return None
    solver._staged_tried = True
    import time

    from lucid_core.planning.reservation import staged_repair

    left = solver.time_limit_s - (time.perf_counter() - solver.t0)
    paths, stats = staged_repair(solver.graph, node.P.tolist(), solver.h, solver.validator, near=solver.cm.near,
                                 time_limit_s=max(left, 0.0) / 2)
    solver.repair_stats = stats
    return paths if paths is not None else lns_repair_rule(solver, node, fail)


register(BranchingRule("staged", window, repair=staged_repair_rule,
                       doc="stage the robots that break the radio after the others (then lns, then the window rule)"))
