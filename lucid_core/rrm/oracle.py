"""Exhaustive association oracle for small slots (I <= 8 robots, B <= 4 BSs by contract).

Enumerates every association with the same alternating bandwidth/power steps as
``solve_slot(method="alternating")`` and returns the lowest sum-PSD feasible allocation; used to
measure how often the local search of Alg. 1 misses feasibility and by how much power.
"""

from __future__ import annotations

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.rrm import _kernels as K
from lucid_core.rrm.association import (
    ALT_MAX_ITER,
    ALT_TOL,
    _unreachable,
    finish,
    usable_gains,
    validate_inputs,
)
from lucid_core.rrm.result import RrmResult

MAX_ASSOCIATIONS = 4**8  # the contract's I <= 8, B <= 4; any B^I up to this is accepted


def oracle(
    gains: np.ndarray,
    rates_bps: np.ndarray,
    *,
    bandwidth_hz: float,
    rho_max: float,
    noise_psd: float,
    validate: bool = True,
    **_ignored,
) -> RrmResult:
    """Exhaustive minimum of sum PSD over all B^I associations (units as ``solve_slot``).

    Infeasible: the strongest-link association judged as ``solve_slot`` judges its first seed,
    so both report the same diagnosis. Extra keyword arguments (k_init, l_max, seed, method)
    are accepted and ignored so one instance dict drives both.
    """
    if validate:
        gains, rates_bps, bandwidth_hz, rho_max, noise_psd = validate_inputs(
            gains, rates_bps, bandwidth_hz, rho_max, noise_psd)
    else:
        gains = np.ascontiguousarray(gains, np.float64)
        rates_bps = np.ascontiguousarray(rates_bps, np.float64)
    gains = usable_gains(gains)
    n, n_bs = gains.shape
    if n_bs**n > MAX_ASSOCIATIONS:
        raise LucidInputError("gains", f"oracle enumerates B^I associations; {n_bs}^{n} exceeds "
                              f"{MAX_ASSOCIATIONS} (use I <= 8 robots with B <= 4 BSs)")
    dead = ~(gains > 0.0).any(axis=1)
    if dead.any():
        return _unreachable(gains, rates_bps, dead, float(bandwidth_hz), float(rho_max),
                            float(noise_psd))
    st, a, beta, rho = K.oracle_kernel(gains, rates_bps, float(bandwidth_hz), float(rho_max),
                                       float(noise_psd), ALT_MAX_ITER, ALT_TOL)
    return finish(st, gains, rates_bps, a, beta, rho, float(rho_max), float(noise_psd),
                  float(bandwidth_hz))
