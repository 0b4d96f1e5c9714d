"""Per-slot RRM validation, Algorithm 1 of the paper: association search + bandwidth + power.

``solve_slot`` is the hot path of wireless CBS (thousands of calls per plan): the search runs in
one compiled kernel; Python only validates (optionally), wraps and, for infeasible slots,
computes the diagnosis with an eigen-decomposition.
"""

from __future__ import annotations

import numpy as np

from lucid_core.rrm import _kernels as K
from lucid_core.rrm.diagnostics import FEASIBLE, Diagnosis, diagnose, unreachable_culprit
from lucid_core.rrm.instance import (
    check_gains,
    check_int,
    check_method,
    check_positive,
    check_rates,
)
from lucid_core.rrm.result import RrmResult

# Alternation of bandwidth and power steps: at most this many rounds, settled when the largest
# relative PSD change is below ALT_TOL (the returned pair is always exactly consistent).
ALT_MAX_ITER = 30
ALT_TOL = 1e-6


def validate_inputs(gains, rates_bps, bandwidth_hz, rho_max, noise_psd, k_init=5, l_max=50,
                    seed=0, method="alternating"):
    """Check everything once (raises ``LucidInputError`` naming field and index) and return
    (gains float64[I, B], rates float64[I], bandwidth_hz, rho_max, noise_psd) ready for
    ``solve_slot(..., validate=False)``."""
    g = check_gains(gains)
    r = check_rates(rates_bps, g.shape[0])
    check_int(k_init, "k_init", 0, 10_000)
    check_int(l_max, "l_max", 0, 10_000_000)
    check_int(seed, "seed")
    check_method(method)
    return (g, r, check_positive(bandwidth_hz, "bandwidth_hz"), check_positive(rho_max, "rho_max"),
            check_positive(noise_psd, "noise_psd"))


def solve_slot(
    gains: np.ndarray,
    rates_bps: np.ndarray,
    *,
    bandwidth_hz: float,
    rho_max: float,
    noise_psd: float,
    k_init: int = 5,
    l_max: int = 50,
    seed: int = 0,
    method: str = "alternating",
    validate: bool = True,
) -> RrmResult:
    """Validate one slot: find a feasible (association, bandwidth, PSD) minimising sum PSD.

    gains: |h_{i,b}|^2 linear [I robots, B BSs] (0 = unusable link); rates_bps: R_i bit/s;
    bandwidth_hz: B per BS (Hz); rho_max: PSD cap (W/Hz); noise_psd: N0 (W/Hz).
    k_init random restarts besides the strongest-link seed, at most l_max one-user moves,
    ``seed`` fixes the restarts. method "paper" = Alg. 1 as written; "alternating" (default) adds
    the alternating bandwidth/power steps, consolidation seeds and the repair search
    (docs/rrm.md). ``validate=False`` skips input checks for callers whose inputs are already
    checked (``validate_inputs``): gains/rates must then be float64 arrays.

    Feasible result: every rate met per eq. (2), per-BS bandwidth sums to bandwidth_hz, every
    PSD in (0, rho_max]. Infeasible: the allocation of the strongest-link seed that the
    diagnosis (mode, culprit robot) was made on.
    """
    if validate:
        gains, rates_bps, bandwidth_hz, rho_max, noise_psd = validate_inputs(
            gains, rates_bps, bandwidth_hz, rho_max, noise_psd, k_init, l_max, seed, method)
    else:
        gains = np.ascontiguousarray(gains, np.float64)
        rates_bps = np.ascontiguousarray(rates_bps, np.float64)
    if method not in ("alternating", "paper"):
        check_method(method)
    gains = usable_gains(gains)
    dead = ~(gains > 0.0).any(axis=1)
    if dead.any():
        return _unreachable(gains, rates_bps, dead, float(bandwidth_hz), float(rho_max),
                            float(noise_psd))
    st, a, beta, rho = K.solve_kernel(
        gains, rates_bps, float(bandwidth_hz), float(rho_max), float(noise_psd), int(k_init),
        int(l_max), int(seed), method == "paper", ALT_MAX_ITER, ALT_TOL)
    return finish(st, gains, rates_bps, a, beta, rho, float(rho_max), float(noise_psd),
                  float(bandwidth_hz))


MIN_USABLE_GAIN = 1e-30
"""|h|^2 below this (-300 dB) counts as an unusable link (0). It is far below any physical path
gain (the radio maps floor at -150 dB); such links underflow the power and bandwidth steps
(1 + snr rounds to 1, denormal divisions) and crashed the compiled kernel."""


def usable_gains(gains: np.ndarray) -> np.ndarray:
    """``gains`` with links weaker than ``MIN_USABLE_GAIN`` set to 0 (a copy only when needed)."""
    weak = gains < MIN_USABLE_GAIN
    if weak.any():
        return np.where(weak, 0.0, gains)
    return gains


def finish(st, gains, rates, a, beta, rho, rho_max, noise_psd, bandwidth_hz) -> RrmResult:
    """Wrap a kernel answer; an infeasible one gets its diagnosis (and exact mode) here."""
    if st == K.OK:
        return RrmResult(True, a, beta, rho, float(rho.sum()), FEASIBLE, gains=gains,
                         rates=rates)
    if st == K.UNREACH:
        culprit = unreachable_culprit(gains, rates, bandwidth_hz, noise_psd)
        return RrmResult(False, a, beta, rho, None, Diagnosis("rate_unreachable", culprit),
                         spectral_radius=None)
    diag, power, radius = diagnose(gains, rates, a, beta, noise_psd, rho_max)
    if diag.mode is None:  # kernel and eigen-solver disagree on a knife edge: stay infeasible
        diag = Diagnosis("power_cap", int(np.argmax(power)))
    return RrmResult(False, a, beta, power, None, diag, spectral_radius=radius)


def _unreachable(gains, rates, dead, W, rho_max, noise_psd) -> RrmResult:
    """A robot with no usable link (all gains 0) cannot meet any rate: power_cap, that robot.

    The others keep their strongest-link association with the equal per-BS split; the dead
    robot gets association -1, bandwidth 0 and infinite PSD (null in JSON)."""
    n, n_bs = gains.shape
    a = np.where(dead, -1, gains.argmax(axis=1)).astype(np.int64)
    beta = np.zeros(n)
    power = np.full(n, np.inf)
    live = ~dead
    if live.any():
        counts = np.bincount(a[live], minlength=n_bs)
        beta[live] = W / counts[a[live]]
        _, p, _ = diagnose(gains[live], rates[live], a[live], beta[live], noise_psd, rho_max)
        power[live] = p
    return RrmResult(False, a, beta, power, None, Diagnosis("power_cap", int(np.argmax(dead))),
                     spectral_radius=None)
