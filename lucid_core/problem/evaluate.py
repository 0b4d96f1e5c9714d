"""``evaluate(env, op, planner)``: one solver call on P[env, cfg(u)] (paper Secs. II-III).

Two pipelines share this entry point:

* wireless planners (``wcbs``, ``wecbs``): wireless CBS with the per-slot RRM validator in the
  loop; a returned plan is radio-feasible in every slot by construction (solver-verified).
* geometric planners (``cbs``, ``ecbs``): the paper's *Separated TP/RRM* baseline: plan without
  the radio, then run the same RRM (Alg. 1) on every slot of the fixed trajectories; slots the
  RRM cannot serve are counted, nothing is replanned.

Either way the per-slot (A, B, P) of the final trajectories are recomputed with
``lucid_core.rrm.solve_slot`` (deterministic for a seed, so they match what the validator saw)
and the objective of Eq. (5) is reported: sum_{i,t} ||x_i(t+1) - x_i(t)|| + lambda sum_{i,t} rho_i(t)
(metres + lambda x W/Hz). In an RRM-infeasible slot the robots still transmit: each at
min(rho*_i, rho_max) where the least-power solution is finite, else at rho_max (a best-effort,
power-capped uplink). This is how the baseline's "transmit power" is measured; the paper does
not say how it charges failed slots, and charging them zero would make failing look cheap.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.problem.operating_point import Environment, OperatingPoint

WIRELESS = ("wcbs", "wecbs")
GEOMETRIC = ("cbs", "ecbs")
PLANNERS = WIRELESS + GEOMETRIC


@dataclass(eq=False)
class Evaluation:
    """The answer of one solver call.

    feasible: trajectories and allocations verified for every slot.
    outcome: "verified" | "rrm_infeasible" (baseline: collision-free but some slot unservable) |
             "planner_failed" (no plan: reason in ``planner_reason``) | "horizon_exceeded".
    failure_mode: "interference_burst" | "power_cap" for radio failures, else the planner reason.
    culprit, slot: robot i* and earliest failed slot t* (None when feasible or unknown).
    paths: node ids per slot, one list per robot (padded to one length); [] when no plan.
    association [T, I] (BS index, -1 in a failed slot), bandwidth_hz [T, I] (Hz),
    power_psd [T, I] (W/Hz), slot_feasible [T] with T = number of slots incl. t = 0.
    distance_m: total travel distance; power_psd_sum: sum_{i,t} rho; objective: Eq. (5).
    runtime_s: wall time of the whole call; validator_calls: RRM slot checks (planner + final pass).
    """

    planner: str
    feasible: bool
    outcome: str
    failure_mode: str | None = None
    culprit: int | None = None
    slot: int | None = None
    planner_reason: str | None = None
    paths: list[list[int]] = field(default_factory=list)
    association: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), np.int16))
    bandwidth_hz: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    power_psd: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    slot_feasible: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    distance_m: float = 0.0
    power_psd_sum: float = 0.0
    objective: float | None = None
    runtime_s: float = 0.0
    validator_calls: int = 0
    plan_runtime_s: float = 0.0
    expanded: int = 0

    @property
    def n_slots(self) -> int:
        return int(self.slot_feasible.shape[0])

    @property
    def rrm_infeasible_slots(self) -> int:
        return int((~self.slot_feasible).sum())

    @property
    def rrm_infeasible_share(self) -> float:
        """Share of slots the RRM could not serve (0 when there is no plan)."""
        return self.rrm_infeasible_slots / self.n_slots if self.n_slots else 0.0

    def arrays(self) -> dict[str, np.ndarray]:
        """The per-slot RRM variables (what the lake stores as a file beside ``evaluations``)."""
        return {
            "association": self.association,
            "bandwidth_hz": self.bandwidth_hz,
            "power_psd": self.power_psd,
            "slot_feasible": self.slot_feasible,
        }

    def summary(self) -> dict[str, Any]:
        """Scalar fields, JSON-ready."""
        return {
            "planner": self.planner,
            "feasible": self.feasible,
            "outcome": self.outcome,
            "failure_mode": self.failure_mode,
            "culprit": self.culprit,
            "slot": self.slot,
            "planner_reason": self.planner_reason,
            "n_slots": self.n_slots,
            "rrm_infeasible_slots": self.rrm_infeasible_slots,
            "distance_m": self.distance_m,
            "power_psd_sum": self.power_psd_sum,
            "objective": self.objective,
            "runtime_s": self.runtime_s,
            "validator_calls": self.validator_calls,
        }


class _ActiveBs:
    """The channel restricted to the active BS set of cfg(u) (columns of h)."""

    def __init__(self, channel: Any, bs: list[int]):
        self._ch, self._bs = channel, np.asarray(bs, dtype=np.int64)
        self.n_bs = len(bs)

    def gains(self, positions: np.ndarray) -> np.ndarray:
        return self._ch.gains(positions)[:, self._bs]


class _Recording:
    """Wraps a wireless validator and remembers the last failure (for a failed plan's diagnosis)."""

    def __init__(self, inner: Any):
        self.inner, self.last = inner, None

    def validate(self, paths):
        f = self.inner.validate(paths)
        if f is not None:
            self.last = f
        return f

    def __getattr__(self, name):  # calls, caches, ... of the inner validator
        return getattr(self.inner, name)


def _rrm_config(rrm_cfg: Any, op: OperatingPoint):
    from lucid_core.config.rrm import RrmConfig

    base = rrm_cfg if rrm_cfg is not None else RrmConfig()
    return base.model_copy(update={"bandwidth_hz": op.bandwidth_hz, "rho_max": op.rho_max,
                                   "noise_psd": op.noise_psd})


def evaluate(env: Environment, op: OperatingPoint, planner: str = "wcbs", *,
             planner_cfg: Any = None, rrm_cfg: Any = None) -> Evaluation:
    """Solve P[env, cfg(u)] with ``planner`` and return the verified result or a diagnosed failure.

    planner_cfg: ``PlannerConfig`` (w, time_limit_s, node_limit; default values when None).
    rrm_cfg: ``RrmConfig`` for the algorithm knobs (k_init, l_max, method, seed); B, rho_max and
    N0 always come from ``op``. Bad input raises ``LucidInputError``.
    """
    from lucid_core.config.planner import PlannerConfig
    from lucid_core.planning import RrmSlotValidator, plan

    t0 = time.perf_counter()
    if planner not in PLANNERS:
        raise LucidInputError("planner", f"unknown planner {planner!r}; one of {', '.join(PLANNERS)}")
    graph = env.graph
    op.validate(graph=graph, n_bs=int(env.channel.n_bs))
    channel = env.channel if op.bs is None else _ActiveBs(env.channel, op.bs)
    pc = planner_cfg if planner_cfg is not None else PlannerConfig()
    rrm = _rrm_config(rrm_cfg, op)

    validator = None
    if planner in WIRELESS:
        validator = _Recording(RrmSlotValidator(graph, channel, op.rates_bps, rrm))
    res = plan(graph, op.starts, op.goals, planner, w=pc.w, validator=validator, d_min_m=op.d_min_m,
               time_limit_s=pc.time_limit_s, node_limit=pc.node_limit, branching=pc.branching,
               wireless_window=pc.wireless_window)
    ev = Evaluation(planner=planner, feasible=False, outcome="planner_failed",
                    validator_calls=int(res.validator_calls), plan_runtime_s=float(res.runtime_s),
                    expanded=int(res.expanded))
    if not res.solved:
        ev.planner_reason = res.reason
        last = validator.last if validator is not None else None
        ev.failure_mode = (last.mode if last is not None and last.mode else None) or res.reason
        if last is not None:
            ev.culprit, ev.slot = int(last.culprit), int(last.slot)
        ev.runtime_s = time.perf_counter() - t0
        return ev

    paths = [list(map(int, p)) for p in res.paths]
    length = max(len(p) for p in paths)
    if op.slots and length - 1 > op.slots:
        ev.outcome, ev.failure_mode = "horizon_exceeded", "horizon"
        ev.planner_reason = f"makespan {length - 1} > slots {op.slots}"
    horizon = max(length, op.slots + 1 if op.slots else 0)
    paths = [p + [p[-1]] * (horizon - len(p)) for p in paths]
    ev.paths = paths
    _allocate(ev, graph, channel, op, rrm, np.asarray(paths, dtype=np.int64))
    if ev.outcome != "horizon_exceeded":
        if ev.slot_feasible.all():
            ev.feasible, ev.outcome = True, "verified"
        else:
            ev.outcome = "rrm_infeasible"
    ev.runtime_s = time.perf_counter() - t0
    return ev


def _allocate(ev: Evaluation, graph: Any, channel: Any, op: OperatingPoint, rrm: Any, P: np.ndarray) -> None:
    """Per-slot RRM (Alg. 1) on fixed trajectories P [I, T]; fills A, B, P and the objective."""
    from lucid_core.rrm import solve_slot

    n_i, n_t = P.shape
    xy = np.asarray(graph.positions, float)[P]  # [I, T, 2]
    used = np.unique(P)
    node_gains = np.zeros((graph.n_nodes, channel.n_bs))
    node_gains[used] = channel.gains(np.asarray(graph.positions, float)[used])  # gains depend on position only
    A = np.full((n_t, n_i), -1, np.int16)
    Bw = np.zeros((n_t, n_i))
    Pw = np.zeros((n_t, n_i))
    ok = np.zeros(n_t, bool)
    cache: dict[bytes, Any] = {}
    first_fail = None
    for t in range(n_t):
        key = P[:, t].tobytes()
        r = cache.get(key)
        if r is None:
            gains = node_gains[P[:, t]]
            r = solve_slot(gains, op.rates_bps, bandwidth_hz=op.bandwidth_hz, rho_max=op.rho_max,
                           noise_psd=op.noise_psd, k_init=rrm.k_init, l_max=rrm.l_max, seed=rrm.seed,
                           method=rrm.method)
            cache[key] = r
            ev.validator_calls += 1
        ok[t] = bool(r.feasible)
        if r.feasible:
            A[t] = np.asarray(r.association)
            Bw[t] = np.asarray(r.bandwidth_hz, float)
            Pw[t] = np.asarray(r.power_psd, float)
        else:
            p = np.asarray(r.power_psd, float) if r.power_psd is not None else np.full(n_i, np.nan)
            if p.shape != (n_i,):
                p = np.full(n_i, np.nan)
            Pw[t] = np.where(np.isfinite(p) & (p >= 0), np.minimum(p, op.rho_max), op.rho_max)
            if first_fail is None:
                first_fail = (t, r.diagnosis)
    ev.association, ev.bandwidth_hz, ev.power_psd, ev.slot_feasible = A, Bw, Pw, ok
    ev.distance_m = float(np.linalg.norm(np.diff(xy, axis=1), axis=2).sum())
    ev.power_psd_sum = float(Pw.sum())
    ev.objective = ev.distance_m + op.lambda_power * ev.power_psd_sum
    if first_fail is not None and ev.outcome != "horizon_exceeded":
        t, d = first_fail
        ev.slot = int(t)
        ev.failure_mode = getattr(d, "mode", None)
        c = getattr(d, "culprit", None)
        ev.culprit = None if c is None else int(c)
