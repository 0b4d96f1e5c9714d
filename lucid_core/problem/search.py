"""Operating-point search of the paper (Sec. II), orchestration state kept apart from evaluations.

The search never looks inside an evaluation: it calls ``evaluate_point(robots, rate_mbps)`` (the
template P[env, cfg(u)] solved by wireless CBS + the RRM validator, or any stand-in) and reads
``.feasible``, ``.failure_mode``, ``.culprit``, ``.slot`` from the answer. Direction, bounds and
relaxation priority live in ``SearchState``; every evaluation is reported in ``SearchResult``.

* ``max_rate_fixed_count``: bisection over the rate grid r_k = rate_min + k * grid for the fixed
  count. Feasibility is taken to be monotone in the rate (a lower rate needs less bandwidth and
  power), so the highest feasible level of L levels is found in ceil(log2(L + 1)) <=
  ceil(log2 L) + 1 evaluations.
* ``max_count_fixed_rate``: descending count from the upper bound; the first feasible count wins.
* ``check_point``: the requested point; if infeasible, relax the fields of
  ``relaxation_priority`` in order: ``rate`` = highest grid rate below the request (bisection),
  ``robots`` = largest count below the request (descending). When the first relaxed field
  alone cannot make it feasible, it stays at its floor while the next one is relaxed, then the
  first is re-optimised. ``reroute`` is not a search move: rerouting happens inside every
  evaluation (wireless CBS detours around the culprit); the caller binds it into
  ``evaluate_point`` (wireless-aware planner when ``state.reroute_allowed``).
* ``screen`` (FastConfigNet hook): given candidate (robots, rate_mbps) points, returns their
  predicted feasibility probabilities. The search then sends the best candidate whose
  probability reaches ``screen_threshold`` to the solver first, and one neighbour to confirm it
  is the best; bisection/descent continues from there only if the prediction was wrong.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Optional, Sequence

EvaluatePoint = Callable[[int, float], Any]
Screen = Callable[[Sequence[tuple[int, float]]], Sequence[float]]

_SCHEMAS = ("max_rate_fixed_count", "max_count_fixed_rate", "check_point")


@dataclass(frozen=True)
class SearchState:
    """Orchestration state: what is fixed, what is searched, its bounds, the relaxation order.

    ``robots``: fixed count (max_rate_fixed_count, check_point) or upper bound of the count search
    (max_count_fixed_rate). ``rate_mbps``: fixed / requested rate in Mbit/s (None when searched).
    ``robots_min``: lowest count the search may go to. Rates in Mbit/s on a ``rate_grid_mbps`` grid
    from ``rate_min_mbps`` to ``rate_max_mbps``.
    """

    schema: str
    robots: int
    rate_mbps: Optional[float] = None
    robots_min: int = 1
    rate_min_mbps: float = 0.5
    rate_max_mbps: float = 30.0
    rate_grid_mbps: float = 0.5
    relaxation_priority: tuple[str, ...] = ("reroute",)
    max_evaluations: int = 256

    def __post_init__(self) -> None:
        if self.schema not in _SCHEMAS:
            raise ValueError(f"schema: unknown {self.schema!r}")
        if not (1 <= self.robots_min <= self.robots):
            raise ValueError(f"robots: need 1 <= robots_min <= robots, got {self.robots_min}, {self.robots}")
        if not (0 < self.rate_min_mbps <= self.rate_max_mbps) or self.rate_grid_mbps <= 0:
            raise ValueError("rate bounds: need 0 < rate_min <= rate_max and grid > 0")
        if self.schema != "max_rate_fixed_count" and (self.rate_mbps is None or not self.rate_mbps > 0):
            raise ValueError(f"rate_mbps: required and > 0 for {self.schema}")
        bad = [f for f in self.relaxation_priority if f not in ("reroute", "rate", "robots")]
        if bad:
            raise ValueError(f"relaxation_priority: unknown field(s) {bad}")

    @property
    def reroute_allowed(self) -> bool:
        return "reroute" in self.relaxation_priority

    def rate_levels(self, below: float | None = None) -> list[float]:
        """Grid rates rate_min + k*grid <= rate_max (and < ``below`` if given), ascending, Mbit/s."""
        top = self.rate_max_mbps if below is None else min(self.rate_max_mbps, below - 1e-9)
        if top < self.rate_min_mbps:
            return []
        n = int(math.floor((top - self.rate_min_mbps) / self.rate_grid_mbps + 1e-9)) + 1
        return [round(self.rate_min_mbps + k * self.rate_grid_mbps, 9) for k in range(n)]


@dataclass
class EvaluationRecord:
    """One solver call as the search saw it."""

    robots: int
    rate_mbps: float
    feasible: bool
    failure_mode: Optional[str]
    culprit: Optional[int]
    slot: Optional[int]
    stage: str                      # requested | bisect_rate | descend_count | confirm | relax:<field>
    predicted: Optional[float] = None   # screening probability, when a screen ranked this point
    evaluation: Any = field(default=None, repr=False)  # the evaluator's own object

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("evaluation")
        return d


@dataclass
class SearchResult:
    """Chosen point (None when nothing feasible), every evaluation, and what was relaxed."""

    feasible: bool
    robots: Optional[int]
    rate_mbps: Optional[float]
    evaluations: list[EvaluationRecord]
    relaxed: list[str]
    reason: str
    screened: int = 0   # candidates ranked by the screen

    @property
    def n_evaluations(self) -> int:
        return len(self.evaluations)

    @property
    def rejected(self) -> list[EvaluationRecord]:
        return [e for e in self.evaluations if not e.feasible]

    @property
    def chosen(self) -> Optional[EvaluationRecord]:
        for e in self.evaluations:
            if e.feasible and e.robots == self.robots and e.rate_mbps == self.rate_mbps:
                return e
        return None

    def to_dict(self) -> dict[str, Any]:
        return {"feasible": self.feasible, "robots": self.robots, "rate_mbps": self.rate_mbps,
                "n_evaluations": self.n_evaluations, "relaxed": self.relaxed, "reason": self.reason,
                "screened": self.screened, "evaluations": [e.to_dict() for e in self.evaluations]}


class SearchBudgetExceeded(RuntimeError):
    pass


class _Run:
    """Evaluation bookkeeping of one search: cache, records, budget, screening."""

    def __init__(self, st: SearchState, evaluate_point: EvaluatePoint, screen: Optional[Screen],
                 threshold: float):
        self.st, self.f, self.screen, self.threshold = st, evaluate_point, screen, threshold
        self.records: list[EvaluationRecord] = []
        self.cache: dict[tuple[int, float], bool] = {}
        self.pred: dict[tuple[int, float], float] = {}
        self.screened = 0

    def feasible(self, n: int, r: float, stage: str) -> bool:
        key = (int(n), float(r))
        if key in self.cache:
            return self.cache[key]
        if len(self.records) >= self.st.max_evaluations:
            raise SearchBudgetExceeded(f"stopped after {self.st.max_evaluations} evaluations")
        ev = self.f(int(n), float(r))
        ok = bool(ev.feasible)
        self.records.append(EvaluationRecord(
            robots=int(n), rate_mbps=float(r), feasible=ok,
            failure_mode=getattr(ev, "failure_mode", None), culprit=_opt_int(getattr(ev, "culprit", None)),
            slot=_opt_int(getattr(ev, "slot", None)), stage=stage, predicted=self.pred.get(key), evaluation=ev))
        self.cache[key] = ok
        return ok

    def rank(self, cands: list[tuple[int, float]]) -> Optional[int]:
        """Candidates are ordered worst to best objective. Index of the best one whose predicted
        feasibility reaches the threshold, -1 if none does; None without a screen."""
        if self.screen is None or not cands:
            return None
        probs = [float(p) for p in self.screen(list(cands))]
        if len(probs) != len(cands):
            raise ValueError(f"screen returned {len(probs)} probabilities for {len(cands)} candidates")
        self.screened += len(cands)
        for c, p in zip(cands, probs):
            self.pred[(int(c[0]), float(c[1]))] = p
        ok = [i for i, p in enumerate(probs) if p >= self.threshold]
        return ok[-1] if ok else -1

    # -- the two primitive searches ------------------------------------------------------------

    def max_level(self, cands: list[tuple[int, float]], stage: str) -> Optional[int]:
        """Highest index i of a monotone feasible prefix of ``cands`` (feasible at i implies at all
        lower), by bisection; None if none is feasible. ``lo`` is a known-feasible index (-1 =
        sentinel), ``hi`` a known-infeasible one (len = sentinel)."""
        lo, hi = -1, len(cands)
        guess = self.rank(cands)
        if guess is not None and guess >= 0:
            # Screened start: try the best predicted-feasible candidate, then confirm its neighbour.
            if self.feasible(*cands[guess], stage=f"{stage}:screened"):
                lo = guess
                if guess + 1 < hi:
                    if self.feasible(*cands[guess + 1], stage="confirm"):
                        lo = guess + 1
                    else:
                        hi = guess + 1
            elif guess - 1 >= 0 and self.feasible(*cands[guess - 1], stage="confirm"):
                lo, hi = guess - 1, guess  # near miss: the neighbour below settles it
            else:
                hi = max(guess - 1, 0)
        while hi - lo > 1:
            mid = (lo + hi + 1) // 2
            if self.feasible(*cands[mid], stage=stage):
                lo = mid
            else:
                hi = mid
        return lo if lo >= 0 else None

    def first_feasible_desc(self, cands: list[tuple[int, float]], stage: str) -> Optional[int]:
        """Walk ``cands`` from the last (largest count) down; the first feasible index, or None.
        With a screen, start at the best predicted-feasible candidate and confirm the one above."""
        start = len(cands) - 1
        guess = self.rank(cands)
        if guess is not None and guess >= 0 and guess < start:
            if self.feasible(*cands[guess], stage=f"{stage}:screened"):
                # confirm the next larger count is infeasible; if the screen was pessimistic, climb
                # (feasibility is monotone in the count) until the first infeasible one
                i = guess
                while i + 1 <= start and self.feasible(*cands[i + 1], stage="confirm"):
                    i += 1
                return i
            else:
                start = guess - 1
        for i in range(start, -1, -1):
            if self.feasible(*cands[i], stage=stage):
                return i
        return None


def _opt_int(v: Any) -> Optional[int]:
    return None if v is None else int(v)


def search(state: SearchState, evaluate_point: EvaluatePoint, screen: Optional[Screen] = None, *,
           screen_threshold: float = 0.5) -> SearchResult:
    """Run the operating-point search for ``state`` (see the module docstring)."""
    run = _Run(state, evaluate_point, screen, screen_threshold)
    relaxed: list[str] = []
    try:
        best = _dispatch(state, run, relaxed)
    except SearchBudgetExceeded as e:
        return SearchResult(False, None, None, run.records, relaxed, str(e), run.screened)
    if best is None:
        return SearchResult(False, None, None, run.records, relaxed,
                            _why_none(state, run.records), run.screened)
    n, r = best
    why = {"max_rate_fixed_count": "highest feasible grid rate for the fixed count",
           "max_count_fixed_rate": "largest feasible count for the fixed rate",
           "check_point": "requested point feasible"}[state.schema]
    if relaxed:
        why = "feasible after relaxing " + ", then ".join(relaxed)
    return SearchResult(True, n, r, run.records, relaxed, why, run.screened)


def _why_none(st: SearchState, recs: list[EvaluationRecord]) -> str:
    modes = sorted({r.failure_mode or "infeasible" for r in recs if not r.feasible})
    allowed = [f for f in st.relaxation_priority if f != "reroute"]
    return (f"no feasible point within the bounds (relaxations allowed: {allowed or 'none'}; "
            f"failure modes seen: {', '.join(modes) or 'none'})")


def _max_rate(st: SearchState, run: _Run, n: int, below: float | None, stage: str) -> Optional[float]:
    levels = st.rate_levels(below)
    i = run.max_level([(n, r) for r in levels], stage)
    return None if i is None else levels[i]


def _max_count(st: SearchState, run: _Run, r: float, hi: int, stage: str) -> Optional[int]:
    counts = list(range(st.robots_min, hi + 1))
    i = run.first_feasible_desc([(c, r) for c in counts], stage)
    return None if i is None else counts[i]


def _dispatch(st: SearchState, run: _Run, relaxed: list[str]) -> Optional[tuple[int, float]]:
    order = [f for f in st.relaxation_priority if f in ("rate", "robots")]
    if st.schema == "max_rate_fixed_count":
        r = _max_rate(st, run, st.robots, None, "bisect_rate")
        if r is not None:
            return st.robots, r
        if "robots" in order and st.robots > st.robots_min:
            relaxed.append("robots")
            n = _max_count(st, run, st.rate_min_mbps, st.robots - 1, "relax:robots")
            if n is not None:
                r = _max_rate(st, run, n, None, "bisect_rate")
                return n, r if r is not None else st.rate_min_mbps
        return None

    assert st.rate_mbps is not None
    R = float(st.rate_mbps)
    if st.schema == "max_count_fixed_rate":
        n = _max_count(st, run, R, st.robots, "descend_count")
        if n is not None:
            return n, R
        if "rate" in order:
            relaxed.append("rate")
            r = _max_rate(st, run, st.robots_min, R, "relax:rate")
            if r is not None:
                n = _max_count(st, run, r, st.robots, "descend_count")
                return (n if n is not None else st.robots_min), r
        return None

    # check_point
    if run.feasible(st.robots, R, "requested"):
        return st.robots, R
    floor_r = st.rate_min_mbps
    for k, fld in enumerate(order):
        relaxed.append(fld)
        first = k == 0
        if fld == "rate":
            n = st.robots if first else st.robots_min
            # later in the order: robots already at their floor, the rate goes down from there
            r = _max_rate(st, run, n, R, "relax:rate")
            if r is not None:
                if first:
                    return st.robots, r
                m = _max_count(st, run, r, st.robots, "relax:robots")
                return (m if m is not None else n), r
        else:  # robots
            r = R if first else floor_r
            if st.robots > st.robots_min:
                n = _max_count(st, run, r, st.robots - 1, "relax:robots")
                if n is not None:
                    if first:
                        return n, R
                    r2 = _max_rate(st, run, n, R, "relax:rate")
                    return n, (r2 if r2 is not None else r)
    return None
