"""Closed-loop execution of a plan, slot by slot, on the twin's channel (paper Sec. VI).

Both designs of the comparison are executed by this one function:

* every slot, the per-slot RRM (Alg. 1 with the alternation, ``lucid_core.rrm.solve_slot``) runs
  on the robots' *current* positions;
* when the slot is infeasible, the largest subset the RRM can serve is found the way Separated
  TP/RRM "adjusts the allocation to meet the required QoS": the diagnosed culprit is removed and
  the RRM runs again, until the rest is feasible (``serve_largest_subset``);
* an unserved robot has lost its uplink; a cloud-controlled robot without its command stream halts
  for that slot and resumes its own plan afterwards;
* the other robots keep to their plans, but never enter a node occupied by, or come within d_min of,
  a robot that stays where it is (halted, blocked, or at its goal), and never swap with a robot:
  they wait;
* a trial is deadlocked when no robot advances along its plan for ``deadlock_slots`` consecutive
  slots while some robot has not reached its goal, and stops at a horizon of
  ``horizon_factor`` x the plan's makespan.

What counts as "advancing": stepping to the next entry of its own plan, which may be a planned wait.
A robot at the end of its plan (its goal) keeps transmitting: a parked cloud robot still streams.
Where the paper is silent these are the choices (docs/evaluation.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class SlotRecord:
    """One executed slot: node ids [I] at the start of the slot, who was served, and the RRM
    instance and allocation of the served robots (in robot order)."""

    t: int
    nodes: list[int]
    served: list[bool]
    association: list[int]
    bandwidth_hz: list[float]
    power_psd: list[float]


@dataclass
class Execution:
    """What ``execute_plan`` returns.

    slots: one record per executed slot (t = 0 .. n_slots - 1); final_nodes: node ids after the
    last slot; reached: robot at the end of its plan at the end; deadlocked / horizon_hit: why the
    trial stopped early; arrival_slot: slot index at whose end each robot first reached its goal
    (-1 never); travelled_m: metres per robot.
    """

    slots: list[SlotRecord] = field(default_factory=list)
    final_nodes: list[int] = field(default_factory=list)
    reached: list[bool] = field(default_factory=list)
    deadlocked: bool = False
    horizon_hit: bool = False
    arrival_slot: list[int] = field(default_factory=list)
    travelled_m: list[float] = field(default_factory=list)
    horizon: int = 0

    @property
    def n_slots(self) -> int:
        return len(self.slots)


def serve_largest_subset(gains: np.ndarray, rates: np.ndarray, rrm, *, bandwidth_hz: float, rho_max: float,
                         noise_psd: float):
    """(served bool [I], RrmResult of the served robots): the whole set when the slot is feasible,
    else the set left after removing the diagnosed culprit one at a time until Alg. 1 finds a
    feasible allocation (robots without a usable link go first)."""
    from lucid_core.rrm import solve_slot

    I = gains.shape[0]
    keep = np.ones(I, bool)
    while keep.any():
        idx = np.flatnonzero(keep)
        r = solve_slot(gains[idx], rates[idx], bandwidth_hz=bandwidth_hz, rho_max=rho_max, noise_psd=noise_psd,
                       k_init=rrm.k_init, l_max=rrm.l_max, seed=rrm.seed, method=rrm.method)
        if r.feasible:
            return keep, r
        c = r.diagnosis.culprit if r.diagnosis is not None else None
        keep[idx[int(c) if c is not None and 0 <= int(c) < idx.size else 0]] = False
    return keep, None


def _move(cur: np.ndarray, want: np.ndarray, stay: np.ndarray, pos: np.ndarray, d_min: float) -> np.ndarray:
    """End-of-slot nodes: robots with ``want != cur`` that are not forced to ``stay`` move unless
    their target is taken (same node, or within d_min of another robot's end position) or they
    would swap with a robot; blocked robots stay, which may block others (iterated to a fixpoint).
    Two movers contesting a target: the lower index keeps it. Conservative: a robot blocked once in
    a slot is not reconsidered in that slot."""
    end = np.where(stay, cur, want)
    moving = (end != cur)
    ids = np.arange(len(cur))
    changed = True
    while changed:
        changed = False
        for i in np.flatnonzero(moving):
            # staying robots, and movers of lower index, hold their end positions against robot i
            others = (ids != i) & (~moving | (ids < i))
            dx = pos[end[others]] - pos[end[i]]
            clash = (end[others] == end[i]) | ((dx ** 2).sum(axis=1) < d_min ** 2 - 1e-12)
            swap = (cur[ids != i] == end[i]) & (end[ids != i] == cur[i])
            if clash.any() or swap.any():
                end[i] = cur[i]
                moving[i] = False
                changed = True
    return end


def execute_plan(graph, node_gains: np.ndarray, paths: list[list[int]], rates_bps: np.ndarray, rrm, *,
                 bandwidth_hz: float, rho_max: float, noise_psd: float, d_min_m: float,
                 deadlock_slots: int = 10, horizon_factor: float = 3.0) -> Execution:
    """Execute ``paths`` (node ids per slot, one list per robot) on the channel ``node_gains``
    ([N, B] linear |h|^2 per nav node) with the rules of the module docstring.

    rates_bps: R_i [I] bit/s; bandwidth_hz, rho_max (W/Hz), noise_psd (W/Hz) as in Alg. 1;
    d_min_m: safe distance (m); the horizon is ceil(horizon_factor * makespan) slots (at least
    deadlock_slots + 1).
    """
    rates = np.asarray(rates_bps, float)
    plans = [list(map(int, p)) for p in paths]
    for p in plans:  # trailing waits at the goal are not part of the job
        while len(p) > 1 and p[-1] == p[-2]:
            p.pop()
    I = len(plans)
    pos = np.asarray(graph.positions, float)
    makespan = max(len(p) for p in plans) - 1
    horizon = max(int(np.ceil(horizon_factor * max(makespan, 1))), deadlock_slots + 1)
    idx = np.zeros(I, np.int64)
    last = np.array([len(p) - 1 for p in plans])
    cur = np.array([p[0] for p in plans], np.int64)
    ex = Execution(arrival_slot=[0 if last[i] == 0 else -1 for i in range(I)], horizon=horizon)
    travelled = np.zeros(I)
    still = 0
    for t in range(horizon):
        if (idx >= last).all():
            break
        served, r = serve_largest_subset(node_gains[cur], rates, rrm, bandwidth_hz=bandwidth_hz,
                                         rho_max=rho_max, noise_psd=noise_psd)
        assoc = [-1] * I
        bw = [0.0] * I
        psd = [0.0] * I
        if r is not None:
            for j, i in enumerate(np.flatnonzero(served).tolist()):
                assoc[i] = int(r.association[j])
                bw[i] = float(r.bandwidth_hz[j])
                psd[i] = float(r.power_psd[j])
        ex.slots.append(SlotRecord(t, cur.tolist(), served.tolist(), assoc, bw, psd))
        done = idx >= last
        want = np.array([plans[i][min(idx[i] + 1, last[i])] for i in range(I)], np.int64)
        stay = ~served | done
        end = _move(cur, want, stay, pos, d_min_m)
        # a robot advances when it was free to take its next plan step (a move or a planned wait)
        adv = ~stay & ((end == want) | (want == cur))
        adv &= ~done
        travelled += np.linalg.norm(pos[end] - pos[cur], axis=1)
        idx = np.where(adv, idx + 1, idx)
        for i in np.flatnonzero(adv & (idx >= last)).tolist():
            if ex.arrival_slot[i] < 0:
                ex.arrival_slot[i] = t
        cur = end
        still = 0 if adv.any() else still + 1
        if still >= deadlock_slots and not (idx >= last).all():
            ex.deadlocked = True
            break
    else:
        ex.horizon_hit = not (idx >= last).all()
    ex.final_nodes = cur.tolist()
    ex.reached = (idx >= last).tolist()
    ex.travelled_m = travelled.tolist()
    return ex
