"""Property tests (hypothesis): feasible answers meet eq. (2)-(5); bursts really have rho >= 1."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lucid_core.rrm import oracle, solve_slot

from rrm_independent_check import assert_feasible_allocation, spectral_radius_ts

W, RHO_MAX, N0 = 20e6, 1e-8, 2e-20


@st.composite
def slots(draw, max_users=7, max_bs=4):
    n = draw(st.integers(1, max_users))
    b = draw(st.integers(1, max_bs))
    exps = draw(st.lists(st.floats(-11.0, -6.0), min_size=n * b, max_size=n * b))
    gains = 10.0 ** np.array(exps).reshape(n, b)
    zero = draw(st.lists(st.booleans(), min_size=n * b, max_size=n * b))
    gains[np.array(zero).reshape(n, b) & (np.arange(b)[None, :] > 0)] = 0.0  # keep column 0
    rates = np.array(draw(st.lists(st.floats(1e6, 4e7), min_size=n, max_size=n)))
    return gains, rates


def _check(res, gains, rates):
    if res.feasible:
        assert_feasible_allocation(res, gains, rates, W, RHO_MAX, N0)
        assert res.diagnosis.mode is None and res.diagnosis.culprit is None
    else:
        assert res.objective is None
        assert 0 <= res.diagnosis.culprit < len(rates)
        if res.diagnosis.mode == "interference_burst":
            sr = spectral_radius_ts(gains, rates, res.association, res.bandwidth_hz)
            assert sr >= 1 - 1e-9
        else:
            assert res.diagnosis.mode == "power_cap"
            p = np.asarray(res.power_psd, float)
            k = res.diagnosis.culprit
            assert p[k] > RHO_MAX and p[k] / RHO_MAX == np.nanmax(p / RHO_MAX)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(slots(), st.sampled_from(["alternating", "paper"]), st.integers(0, 3))
def test_solve_slot_answers_are_verified(slot, method, seed):
    gains, rates = slot
    res = solve_slot(gains, rates, bandwidth_hz=W, rho_max=RHO_MAX, noise_psd=N0, method=method,
                     seed=seed)
    _check(res, gains, rates)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(slots(max_users=5, max_bs=3))
def test_oracle_answers_are_verified_and_bound_the_search(slot):
    gains, rates = slot
    o = oracle(gains, rates, bandwidth_hz=W, rho_max=RHO_MAX, noise_psd=N0)
    _check(o, gains, rates)
    ls = solve_slot(gains, rates, bandwidth_hz=W, rho_max=RHO_MAX, noise_psd=N0)
    if ls.feasible:
        assert o.feasible  # the oracle enumerates every association the search can reach
        # Same inner solver: the search can beat the oracle only by alternation tolerance.
        assert ls.objective >= o.objective * (1 - 1e-2)
