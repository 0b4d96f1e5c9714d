"""Operating-point search on a synthetic feasibility model (feasible iff robots * rate <= capacity)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest

from lucid_core.problem.search import SearchState, search


def model(cap):
    def ev(n, r):
        ok = n * r <= cap + 1e-9
        return SimpleNamespace(feasible=ok, failure_mode=None if ok else "power_cap",
                               culprit=None if ok else n - 1, slot=None if ok else 2)
    return ev


@pytest.mark.parametrize("cap", [0.3, 1.0, 37.0, 120.0, 151.0, 299.0, 1000.0])
@pytest.mark.parametrize("n", [1, 7, 10])
def test_rate_bisection_hits_best_grid_rate_within_log_bound(cap, n):
    st = SearchState("max_rate_fixed_count", n, rate_min_mbps=0.5, rate_max_mbps=30.0, rate_grid_mbps=0.5)
    levels = st.rate_levels()
    res = search(st, model(cap))
    best = max((r for r in levels if n * r <= cap), default=None)
    assert res.rate_mbps == best and res.feasible == (best is not None)
    assert res.n_evaluations <= math.ceil(math.log2(len(levels))) + 1
    assert all(e.stage == "bisect_rate" for e in res.evaluations)


def test_descending_count_and_failure_reports():
    res = search(SearchState("max_count_fixed_rate", 15, rate_mbps=15.0), model(120.0))
    assert (res.robots, res.rate_mbps) == (8, 15.0)
    assert [e.robots for e in res.evaluations] == list(range(15, 7, -1))
    rej = res.rejected
    assert all(e.failure_mode == "power_cap" and e.culprit == e.robots - 1 and e.slot == 2 for e in rej)


def test_check_point_relaxes_in_the_stated_order():
    r1 = search(SearchState("check_point", 15, rate_mbps=15.0, relaxation_priority=("reroute", "rate")), model(120.0))
    assert (r1.robots, r1.rate_mbps, r1.relaxed) == (15, 8.0, ["rate"])
    assert r1.evaluations[0].stage == "requested"
    r2 = search(SearchState("check_point", 15, rate_mbps=15.0, relaxation_priority=("reroute", "robots")), model(120.0))
    assert (r2.robots, r2.rate_mbps, r2.relaxed) == (8, 15.0, ["robots"])
    r3 = search(SearchState("check_point", 15, rate_mbps=15.0, relaxation_priority=("reroute",)), model(120.0))
    assert not r3.feasible and r3.n_evaluations == 1 and "no feasible point" in r3.reason
    # rate first, then robots: even 0.5 Mbps fails for 15, so robots drop and the rate is re-maximised
    r4 = search(SearchState("check_point", 15, rate_mbps=15.0, relaxation_priority=("rate", "robots")), model(5.0))
    assert r4.feasible and r4.relaxed == ["rate", "robots"] and r4.robots * r4.rate_mbps <= 5.0
    assert (r4.robots, r4.rate_mbps) == (10, 0.5)


def test_requested_feasible_point_takes_one_evaluation():
    res = search(SearchState("check_point", 5, rate_mbps=10.0, relaxation_priority=("reroute", "robots")), model(120.0))
    assert res.feasible and res.n_evaluations == 1 and res.relaxed == []


def test_screen_ranks_candidates_before_the_solver():
    calls = []
    ev = model(120.0)

    def counted(n, r):
        calls.append((n, r))
        return ev(n, r)

    exact = lambda cands: [1.0 if n * r <= 120.0 else 0.0 for n, r in cands]  # noqa: E731
    res = search(SearchState("max_rate_fixed_count", 10), counted, screen=exact)
    assert res.rate_mbps == 12.0 and res.n_evaluations == 2 and res.screened == 60
    assert res.evaluations[0].predicted == 1.0
    # a wrong screen costs evaluations but never the answer
    for bias in (0.7, 1.3):
        wrong = lambda cands, b=bias: [1.0 if n * r <= 120.0 * b else 0.0 for n, r in cands]  # noqa: E731
        assert search(SearchState("max_rate_fixed_count", 10), ev, screen=wrong).rate_mbps == 12.0
        assert search(SearchState("max_count_fixed_rate", 15, rate_mbps=15.0), ev, screen=wrong).robots == 8


def test_bad_state_is_refused():
    with pytest.raises(ValueError):
        SearchState("check_point", 5)
    with pytest.raises(ValueError):
        SearchState("max_rate_fixed_count", 0)
    with pytest.raises(ValueError):
        SearchState("max_count_fixed_rate", 5, rate_mbps=5.0, relaxation_priority=("teleport",))
