"""Registry of wireless branching rules: what wireless CBS/ECBS does with a Type-II conflict.

A rule gets the solver, the CT node whose collision-free candidate the validator rejected, and the
``WirelessFailure`` (t*, culprit i*), and returns the CT children as constraints: one
``Constraint``, or a tuple of constraints on one robot per child. A rule may also carry a
``repair``: called on the same failure before branching, it may return a complete plan; the search
returns it only after the validator has accepted every slot and it has no Type-I conflict.
Adding a rule is one function and one ``register`` call (docs/planning.md, "Wireless branching").

A rule states what it asks of the validator beyond ``validate`` (``planning.validator_protocol``):
``needs`` (it cannot work without them; the solver checks them at construction and refuses a
validator that lacks one, naming the rule and the ability) and ``uses`` (it degrades without
them: culprit-pair rules fall back to the paper's one child when no second robot is known, the
ECBS penalty learns from t* alone, the shadow penalty is off). Why both: a missing ``failed_run``
would make ``run`` silently equal ``window``, and a repair without a per-slot verdict cannot
work at all, so those are refused; a missing second culprit only removes a sibling.
ECBS-only hooks: ``learn`` (solver, node, fail) updates focal penalties on each Type-II failure,
``node_penalty`` (validator) -> per-node focal penalty list (or None) from the root on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from lucid_core.planning.constraints import Constraint
from lucid_core.planning.validator_protocol import ABILITIES, RESERVATION_ABILITIES


@dataclass(frozen=True)
class BranchingRule:
    """children(solver, node, fail) -> list of children; repair(solver, node, fail) -> paths | None.

    needs / uses: ability names (keys of ``validator_protocol.ABILITIES``) the rule requires /
    uses when present; learn, node_penalty: the ECBS hooks (module docstring)."""

    name: str
    children: Callable
    repair: Callable | None = None
    doc: str = ""
    needs: tuple[str, ...] = ()
    uses: tuple[str, ...] = ()
    learn: Callable | None = None
    node_penalty: Callable | None = None

    def __post_init__(self):
        unknown = [a for a in self.needs + self.uses if a not in ABILITIES]
        if unknown:
            raise ValueError(f"rule {self.name!r}: unknown abilities {unknown}; known: {', '.join(ABILITIES)}")


BRANCHING_RULES: dict[str, BranchingRule] = {}


def register(rule: BranchingRule) -> BranchingRule:
    BRANCHING_RULES[rule.name] = rule
    return rule


def rule_names(sep: str = " | ") -> str:
    """The registered rule names, joined (for help texts and error messages)."""
    return sep.join(BRANCHING_RULES)


def _node_of(node, a: int, t: int) -> int:
    return int(node.P[a, min(t, node.P.shape[1] - 1)])


def _second(solver, node, fail) -> int | None:
    """The second most involved robot (``WirelessFailure.second`` or the validator's explanation)."""
    second = fail.second
    if second is None and solver.can("explain_second"):
        second = solver.validator.explain_second(node.P.tolist(), fail)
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
    if "reserve" in solver.repairs_tried:
        return None
    solver.repairs_tried.add("reserve")
    from lucid_core.planning.reservation import plan_with_reservations

    import time

    lengths = [len(p) for p in node.paths]
    order = sorted(range(len(lengths)), key=lambda a: -lengths[a])
    left = solver.time_limit_s - (time.perf_counter() - solver.t0)
    paths, stats = plan_with_reservations(solver.graph, solver.starts, solver.goals, solver.h, solver.validator,
                                          near=solver.cm.near, order=order, time_limit_s=max(left, 0.0))
    solver.repair_stats = stats
    return paths


def learn_penalty(solver, node, fail) -> None:
    """ECBS: add the failed window of the culprit's t* node ([t* - k, t_end + k], t_end from
    ``failed_run`` when the validator has it, else t*) to its space-time focal penalty."""
    a, t = fail.culprit, fail.slot
    v = _node_of(node, a, t)
    end = solver.validator.failed_run(node.P.tolist(), fail) if solver.can("failed_run") else t
    pen, n = solver.wpen[a], solver.n
    for s in range(max(1, t - solver.window), end + solver.window + 1):
        pen[s * n + v] = pen.get(s * n + v, 0) + solver.penalty_weight


SHADOW_QUANTILE = 0.10
"""The nodes whose best-server gain is in the lowest 10 % of the graph count as shadow nodes."""


def shadow_penalty(validator) -> list[int] | None:
    """1 for every nav node in the weakest ``SHADOW_QUANTILE`` of best-server gains, else 0 (None
    without a validator that knows its node gains)."""
    import numpy as np

    from lucid_core.planning.validator_protocol import has_ability

    if not has_ability(validator, "node_gains"):
        return None
    best = np.asarray(validator.node_gains, float).max(axis=1)
    return (best <= np.quantile(best, SHADOW_QUANTILE)).astype(int).tolist()


register(BranchingRule("paper", paper, doc=paper.__doc__))
register(BranchingRule("culprit_pair", culprit_pair, doc=culprit_pair.__doc__, uses=("explain_second",)))
register(BranchingRule("window", window, doc=window.__doc__))
register(BranchingRule("window_pair", window_pair, doc=window_pair.__doc__, uses=("explain_second",)))
register(BranchingRule("run", run, doc=run.__doc__, needs=("failed_run",)))
# ECBS learns a focal penalty from each failure (learn_penalty); its children are the paper's
register(BranchingRule("penalty", paper, doc="ECBS: the paper's child plus a learned focal penalty on the failed window",
                       uses=("failed_run",), learn=learn_penalty))
register(BranchingRule("reserve", window, repair=reserve_repair, needs=RESERVATION_ABILITIES,
                       doc="prioritised planning with radio-checked reservations on the first Type-II rejection; "
                           "then the window rule"))


def lns_repair_rule(solver, node, fail):
    """Large-neighbourhood repair of the rejected candidate (``planning.reservation.lns_repair``),
    tried once per search on the first Type-II rejection with the solver's remaining time."""
    if "lns" in solver.repairs_tried:
        return None
    solver.repairs_tried.add("lns")
    import time

    from lucid_core.planning.reservation import lns_repair

    left = solver.time_limit_s - (time.perf_counter() - solver.t0)
    paths, stats = lns_repair(solver.graph, node.P.tolist(), solver.h, solver.validator, near=solver.cm.near,
                              time_limit_s=max(left, 0.0))
    solver.repair_stats = stats
    return paths


register(BranchingRule("lns", window, repair=lns_repair_rule, needs=RESERVATION_ABILITIES + ("feasible_slots",),
                       doc="large-neighbourhood repair of the first rejected candidate (one robot at a time "
                           "through radio-checked reservations); then the window rule"))


register(BranchingRule("shadow", window, uses=("node_gains",), node_penalty=shadow_penalty,
                       doc="ECBS: a focal penalty on the weakest 10 % of nodes from the root on (paths avoid "
                           "shadows within the bound w), then the window rule; in CBS = window"))


def staged_repair_rule(solver, node, fail):
    """``planning.reservation.staged_repair`` of the first rejected candidate, then ``lns`` on it
    with the time left (both once per search)."""
    if "staged" in solver.repairs_tried:
        return None
    solver.repairs_tried.add("staged")
    import time

    from lucid_core.planning.reservation import staged_repair

    left = solver.time_limit_s - (time.perf_counter() - solver.t0)
    paths, stats = staged_repair(solver.graph, node.P.tolist(), solver.h, solver.validator, near=solver.cm.near,
                                 time_limit_s=max(left, 0.0) / 2)
    solver.repair_stats = stats
    return paths if paths is not None else lns_repair_rule(solver, node, fail)


register(BranchingRule("staged", window, repair=staged_repair_rule, needs=RESERVATION_ABILITIES + ("feasible_slots",),
                       doc="stage the robots that break the radio after the others (then lns, then the window rule)"))
