"""Bandwidth allocation of the RRM validator (paper Sec. III-A, eq. optimal_beta).

For one BS with users i (costs q_i in W/Hz per unit SINR, rates R_i bit/s) and budget W Hz,
minimise sum_i q_i (2^(R_i/beta_i) - 1) subject to sum_i beta_i = W. KKT gives
beta_i(mu) = R_i ln2 / (2 W0(sqrt(mu R_i ln2 / q_i) / 2)) (principal Lambert-W branch), and the
multiplier mu is chosen so the BS uses exactly W (``_kernels.alloc_bs``).
"""

from __future__ import annotations

import numpy as np

from lucid_core.rrm import _kernels as K


def optimal_beta(mu: float, q: np.ndarray, rates_bps: np.ndarray) -> np.ndarray:
    """The closed form beta_i(mu) in Hz (reference implementation with scipy's Lambert W)."""
    from scipy.special import lambertw

    c = np.asarray(rates_bps, float) * np.log(2)
    return c / (2 * lambertw(np.sqrt(mu * c / np.asarray(q, float)) / 2, 0).real)


def allocate_bandwidth(q: np.ndarray, rates_bps: np.ndarray, bandwidth_hz: float) -> np.ndarray:
    """Sum-PSD-optimal split (Hz) of ``bandwidth_hz`` among one BS's users; sums to it exactly."""
    q = np.ascontiguousarray(q, np.float64)
    r = np.ascontiguousarray(rates_bps, np.float64)
    n = len(q)
    beta = np.empty(n)
    K.alloc_bs(np.arange(n, dtype=np.int64), n, q, r, float(bandwidth_hz), beta, np.empty(n),
               np.empty(n))
    return beta


def multiplier(q: np.ndarray, rates_bps: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """mu_b implied by each user's beta via stationarity (eq. 7): equal entries at the optimum."""
    x = np.asarray(rates_bps, float) * np.log(2) / np.asarray(beta, float)
    return np.asarray(q, float) * x**2 * np.exp(x) / (np.asarray(rates_bps, float) * np.log(2))
