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


def least_power_batch(
    gains: np.ndarray,
    rates_bps: np.ndarray,
    association: np.ndarray,
    bandwidth_hz: np.ndarray,
    noise_psd: float,
) -> np.ndarray:
    """``least_power`` of S slots at once: rho* [S, I] in W/Hz, a row of ``inf`` where the reference
    gives no finite PSD vector (rho(TS) >= 1, or some tau_i / |h_{i,b_i}|^2 overflows).

    gains: linear |h|^2 [S, I, B]; rates_bps: R_i bit/s, broadcast to [S, I]; association: serving
    BS [S, I]; bandwidth_hz: beta_i Hz, broadcast to [S, I]; noise_psd: N0 W/Hz (> 0).

    Why the sign test replaces the eigenvalues of the reference: for a nonnegative TS and Tn >= 0,
    (I - TS) rho = Tn has a finite solution rho >= 0 exactly when rho(TS) < 1 (then
    (I - TS)^-1 = sum_k (TS)^k >= 0; conversely rho = Tn + TS rho >= 0 with Tn > 0 gives
    TS rho < rho, so rho(TS) < 1 by Collatz-Wielandt, and robots with tau_i = 0 are zero rows
    that do not change the spectrum). One batched LU solve instead of an eigen-decomposition per
    slot; a singular slot (rho(TS) = 1 exactly) is solved alone and gets ``inf``.
    """
    G = np.asarray(gains, float)
    S, I, _ = G.shape
    a = np.asarray(association, np.int64)
    if S == 0 or I == 0:
        return np.full((S, I), np.inf)
    # s[k, i, j] = |h_{j, b_i}|^2 for j served by another BS than i, else 0 (as ``coupling``)
    # (rows of G^T gathered whole: 3x faster than an element-wise gather)
    s = np.ascontiguousarray(G.transpose(0, 2, 1))[np.arange(S)[:, None], a]  # [S, I, I]
    s[a[:, :, None] == a[:, None, :]] = 0.0
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        tau = np.expm1(np.asarray(rates_bps, float) / np.asarray(bandwidth_hz, float) * np.log(2))
        # C order throughout: a transposed input would make M and the batched LU strided (25 % slower)
        t = np.ascontiguousarray(np.broadcast_to(tau, (S, I)) / np.take_along_axis(G, a[..., None], axis=2)[..., 0])
        bad = ~np.isfinite(t).all(axis=1)
        if bad.any():  # no finite T: solve the identity there (no copies of the batch), answer inf
            t = np.where(bad[:, None], 0.0, t)
        M = t[:, :, None] * s
        b = t * noise_psd
        A = np.eye(I) - M
        try:
            rho = np.linalg.solve(A, b[..., None])[..., 0]
        except np.linalg.LinAlgError:  # one singular slot fails the whole batch: solve them one by one
            rho = np.full((S, I), np.nan)
            for k in range(S):
                try:
                    rho[k] = np.linalg.solve(A[k], b[k])
                except np.linalg.LinAlgError:
                    pass
        # a product t_i s_ij that overflowed leaves a non-finite solution: inf as well
        good = ~bad & (rho >= 0).all(axis=1) & np.isfinite(rho).all(axis=1)
    if good.all():
        return rho
    rho[~good] = np.inf
    return rho
