"""Power control of the RRM validator (paper Sec. III-A, eqs. 4-6), reference numpy form.

For a fixed association ``b_i`` and bandwidth ``beta_i`` (Hz):
tau_i = 2^(R_i / beta_i) - 1, T = diag(tau_i / |h_{i,b_i}|^2), S[i, j] = |h_{j,b_i}|^2 when j is
served by another BS than i (0 otherwise: users of one BS share its band orthogonally, eq. 2),
n = N0 * 1. The least PSD vector is rho* = (I - TS)^-1 T n, finite and nonnegative exactly when
the spectral radius rho(TS) < 1.

These functions are the readable reference used for diagnosis and by tests; the hot path uses
the compiled ``_kernels.power_step`` (same maths, LU without pivoting).
"""

from __future__ import annotations

import numpy as np


def coupling(
    gains: np.ndarray, rates_bps: np.ndarray, association: np.ndarray, bandwidth_hz: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(t, S): t_i = tau_i / |h_{i,b_i}|^2 (the diagonal of T) and S (linear gains)."""
    gains = np.asarray(gains, float)
    a = np.asarray(association, np.int64)
    n = gains.shape[0]
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        tau = np.expm1(np.asarray(rates_bps, float) / np.asarray(bandwidth_hz, float) * np.log(2))
        t = tau / gains[np.arange(n), a]
    s = gains[:, a].T.copy()  # s[i, j] = |h_{j, b_i}|^2
    s[a[:, None] == a[None, :]] = 0.0
    return t, s


def spectral_radius(
    gains: np.ndarray, rates_bps: np.ndarray, association: np.ndarray, bandwidth_hz: np.ndarray
) -> float:
    """rho(TS) (dimensionless); inf when some tau_i overflows."""
    t, s = coupling(gains, rates_bps, association, bandwidth_hz)
    if not np.all(np.isfinite(t)):
        return float("inf")
    if not len(t) or not (t.max() > 0 and s.max() > 0):
        return 0.0
    # scaled so that the eigen-solver never sees an overflowed product (the spectrum scales exactly)
    ts = (t / t.max())[:, None] * (s / s.max())
    with np.errstate(over="ignore"):
        return float(np.max(np.abs(np.linalg.eigvals(ts))) * t.max() * s.max())


def dominant_eigenvector(ts: np.ndarray) -> np.ndarray:
    """Nonnegative dominant right eigenvector of the nonnegative matrix TS (Perron vector)."""
    w, v = np.linalg.eig(ts)
    k = int(np.argmax(w.real))
    vec = np.abs(v[:, k].real)
    return vec / max(vec.max(), 1e-300)


def least_power(
    gains: np.ndarray,
    rates_bps: np.ndarray,
    association: np.ndarray,
    bandwidth_hz: np.ndarray,
    noise_psd: float,
) -> np.ndarray | None:
    """rho* = (I - TS)^-1 T n in W/Hz (eq. 6), or None when rho(TS) >= 1 (interference burst)."""
    t, s = coupling(gains, rates_bps, association, bandwidth_hz)
    if not np.all(np.isfinite(t)):
        return np.where(np.isfinite(t), np.nan, np.inf)
    ts = t[:, None] * s
    if len(t) and np.max(np.abs(np.linalg.eigvals(ts))) >= 1.0:
        return None
    return np.linalg.solve(np.eye(len(t)) - ts, t * noise_psd)
