"""Independent checks written from the paper's formulas (not from lucid_core.rrm)."""

import numpy as np

TOL = 1e-9


def rates_eq2(gains, association, bandwidth, power, n0):
    """gamma_i = beta_i log2(1 + rho_i g_{i,b_i} / (sum_{j: b_j != b_i} rho_j g_{j,b_i} + N0))."""
    n = len(association)
    out = np.empty(n)
    for i in range(n):
        b = association[i]
        interf = sum(power[j] * gains[j, b] for j in range(n) if j != i and association[j] != b)
        out[i] = bandwidth[i] * np.log2(1 + power[i] * gains[i, b] / (interf + n0))
    return out


def assert_feasible_allocation(res, gains, rates, W, rho_max, n0):
    a = np.asarray(res.association)
    beta = np.asarray(res.bandwidth_hz)
    p = np.asarray(res.power_psd)
    assert a.shape == (gains.shape[0],) and np.all((a >= 0) & (a < gains.shape[1]))
    assert np.all(gains[np.arange(len(a)), a] > 0), "associated over a zero-gain link"
    got = rates_eq2(gains, a, beta, p, n0)
    assert np.all(got >= rates * (1 - TOL)), (got, rates)
    for b in range(gains.shape[1]):
        assert beta[a == b].sum() <= W * (1 + TOL)
    assert np.all(beta > 0)
    assert np.all(p >= 0) and np.all(p <= rho_max * (1 + TOL))
    assert abs(res.objective - p.sum()) <= 1e-12 * p.sum()


def spectral_radius_ts(gains, rates, association, bandwidth):
    """rho(TS) with T = diag(tau_i / g_{i,b_i}), S_ij = (1 - a_{j,b_i}) g_{j,b_i}."""
    n = len(association)
    ts = np.zeros((n, n))
    for i in range(n):
        b = association[i]
        tau = 2.0 ** (rates[i] / bandwidth[i]) - 1
        for j in range(n):
            if association[j] != b:
                ts[i, j] = tau / gains[i, b] * gains[j, b]
    return max(abs(np.linalg.eigvals(ts))) if n else 0.0
