"""``least_power_batch`` equals the reference ``least_power`` slot by slot (hypothesis), and the
planner's certificate built on it accepts exactly the slots whose reference PSD fits the cap."""

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from lucid_core.config.rrm import RrmConfig
from lucid_core.planning.wireless import RrmSlotValidator
from lucid_core.rrm import least_power, least_power_batch, spectral_radius

W, N0 = 20e6, 2e-20


@st.composite
def batches(draw, max_slots=5, max_users=6, max_bs=4):
    S = draw(st.integers(1, max_slots))
    I = draw(st.integers(1, max_users))
    B = draw(st.integers(1, max_bs))
    exps = draw(st.lists(st.floats(-11.0, -6.0), min_size=S * I * B, max_size=S * I * B))
    G = 10.0 ** np.array(exps).reshape(S, I, B)
    a = np.array(draw(st.lists(st.integers(0, B - 1), min_size=S * I, max_size=S * I))).reshape(S, I)
    beta = np.array(draw(st.lists(st.floats(1e5, W), min_size=S * I, max_size=S * I))).reshape(S, I)
    rates = np.array(draw(st.lists(st.floats(1e5, 4e7), min_size=I, max_size=I)))
    return G, rates, a, beta


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(batches())
def test_batch_equals_reference_per_slot(inst):
    G, rates, a, beta = inst
    # the reference decides rho(TS) >= 1 by eigenvalues, the batch by the sign of the solution:
    # identical in exact arithmetic, so keep instances off the boundary where rounding decides
    for k in range(len(G)):
        sr = spectral_radius(G[k], rates, a[k], beta[k])
        assume(not np.isfinite(sr) or abs(sr - 1.0) > 1e-6)
    rho = least_power_batch(G, rates, a, beta, N0)
    assert rho.shape == a.shape
    for k in range(len(G)):
        ref = least_power(G[k], rates, a[k], beta[k], N0)
        if ref is None or not np.isfinite(ref).all():
            assert np.isinf(rho[k]).all(), (k, ref, rho[k])
        else:
            np.testing.assert_allclose(rho[k], ref, rtol=1e-7, atol=0)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(batches(max_slots=6, max_users=5, max_bs=3), st.floats(1e-10, 1e-7))
def test_certificate_is_the_reference_at_equal_split(inst, rho_max):
    G, rates, _, _ = inst
    S, I, B = G.shape
    cfg = RrmConfig(bandwidth_hz=W, rho_max=rho_max, noise_psd=N0)
    v = RrmSlotValidator(None, None, rates, cfg, node_gains=G.reshape(S * I, B))
    slots = np.arange(S * I).reshape(S, I)
    got = v.certify(slots, rates)
    for k in range(S):
        a = G[k].argmax(axis=1)
        beta = W / np.bincount(a, minlength=B)[a]
        assume(abs(spectral_radius(G[k], rates, a, beta) - 1.0) > 1e-6)
        ref = least_power(G[k], rates, a, beta, N0)
        want = ref is not None and np.isfinite(ref).all() and bool((ref <= rho_max * (1 - 1e-9)).all())
        if want:
            # off the cap's edge only: rounding may put a PSD equal to the cap on either side
            assume(np.abs(ref / (rho_max * (1 - 1e-9)) - 1).min() > 1e-6)
        assert bool(got[k]) == want


def test_overflow_and_burst_rows_are_inf():
    G = np.array([[[1e-6, 1e-9], [1e-9, 1e-6]],    # two robots on two BSs, weak cross links
                  [[1e-6, 1e-6], [1e-6, 1e-6]]])   # cross links as strong as the own: burst
    a = np.array([[0, 1], [0, 1]])
    rates = np.array([[1e7, 1e7], [4e7, 4e7]])  # per slot: tau = 0.41 (fine), 3 (rho(TS) = 3)
    rho = least_power_batch(G, rates, a, np.full((2, 2), W), N0)
    assert np.isfinite(rho[0]).all() and np.isinf(rho[1]).all()
    assert least_power(G[1], rates[1], a[1], np.full(2, W), N0) is None
    tiny = least_power_batch(G[:1], np.array([4e7, 1e7]), a[:1], np.array([[10.0, W]]), N0)  # 2^4e6 overflows
    assert np.isinf(tiny).all()
