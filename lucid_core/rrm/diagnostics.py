"""Feasibility diagnostics (paper Sec. III-A, Fig. 4): failure mode and culprit robot.

``interference_burst``: rho(TS) >= 1, no finite PSD vector meets the SINR targets; culprit = the
largest entry of the dominant right eigenvector of TS (participation score).
``power_cap``: rho(TS) < 1 but some rho*_i > rho_max; culprit = argmax rho*_i / rho_max.
``rate_unreachable`` (beyond the paper's two modes): some robot's rate needs an SINR, or a PSD,
beyond float64 even alone on its strongest link with the whole band, so no allocation can meet it
(``_kernels.unreachable``); culprit = the robot with the largest such demand. The paper never
meets these rates (its are Mbit/s); a separate mode keeps "raise the power cap" advice away from
a rate that no power cap can serve.

Every function here is total on finite inputs: products that overflow are scaled or reported as
infinite demand, never passed to LAPACK (which refuses inf/NaN).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from lucid_core.rrm.power import coupling

Mode = Literal["interference_burst", "power_cap", "rate_unreachable"]


@dataclass(frozen=True)
class Diagnosis:
    """Why a slot is infeasible (both None when it is feasible)."""

    mode: Mode | None = None
    culprit: int | None = None

    def to_dict(self) -> dict:
        return {"mode": self.mode, "culprit": self.culprit}


FEASIBLE = Diagnosis()


def diagnose(
    gains: np.ndarray,
    rates_bps: np.ndarray,
    association: np.ndarray,
    bandwidth_hz: np.ndarray,
    noise_psd: float,
    rho_max: float,
) -> tuple[Diagnosis, np.ndarray, float | None]:
    """RrmCheck's ordered tests for one allocation: (diagnosis, power_psd W/Hz, rho(TS)).

    For a burst the power vector is rho_max for every robot (no finite vector exists); for a
    power-cap violation it is rho* itself (uncapped, so callers see the deficit; entries that
    are infinite mean a rate no finite PSD reaches). A feasible allocation gives FEASIBLE.
    """
    t, s = coupling(gains, rates_bps, association, bandwidth_hz)
    n = len(t)
    if not np.all(np.isfinite(t)):
        power = np.where(np.isfinite(t), np.nan, np.inf)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            demand = np.asarray(rates_bps, float) / np.asarray(bandwidth_hz, float)
        culprit = int(np.argmax(np.where(np.isfinite(t), -np.inf, np.nan_to_num(demand, posinf=1e308))))
        return Diagnosis("power_cap", culprit), power, None
    if n == 0:
        return FEASIBLE, np.zeros(0), 0.0
    # One eigen-decomposition serves both the radius and the Perron vector. When t_i times a gain
    # overflows (t_i reaches ~1e308 near the float64 limit of 2^(R/beta)), eig would refuse inf:
    # TS is then scaled by its largest factors first (the spectrum and eigenvectors scale exactly).
    with np.errstate(over="ignore", invalid="ignore"):
        full = t[:, None] * s
    finite = bool(np.isfinite(full).all())
    if finite:
        w, v = np.linalg.eig(full)
        radius = float(np.max(np.abs(w)))
    else:
        ts = (t / t.max())[:, None] * (s / s.max())
        w, v = np.linalg.eig(ts)
        r_scaled = float(np.max(np.abs(w)))
        with np.errstate(over="ignore"):
            radius = r_scaled * float(t.max()) * float(s.max()) if r_scaled > 0 else 0.0
    if radius >= 1.0:
        vec = np.abs(v[:, int(np.argmax(w.real))].real)
        culprit = int(np.argmax(vec))
        return Diagnosis("interference_burst", culprit), np.full(n, float(rho_max)), radius
    if not finite:
        # rho(TS) < 1 with an overflowing entry (one-way coupling): rho*_i >= t_i N0 and the
        # coupled terms overflow, so the demand is beyond float64: a power-cap violation.
        power = np.where(np.isfinite(full).all(axis=1), t * noise_psd, np.inf)
        return Diagnosis("power_cap", int(np.argmax(power))), power, radius
    try:
        power = np.linalg.solve(np.eye(n) - full, t * noise_psd)
    except np.linalg.LinAlgError:  # I - TS singular to working precision: rho(TS) is 1
        vec = np.abs(v[:, int(np.argmax(w.real))].real)
        return Diagnosis("interference_burst", int(np.argmax(vec))), np.full(n, float(rho_max)), 1.0
    with np.errstate(over="ignore", invalid="ignore"):
        ratio = power / rho_max
    if np.any(ratio > 1.0) or not np.all(power > 0):
        return Diagnosis("power_cap", int(np.argmax(np.where(np.isnan(ratio), np.inf, ratio)))), power, radius
    return FEASIBLE, power, radius


def unreachable_culprit(gains: np.ndarray, rates_bps: np.ndarray, bandwidth_hz: float,
                        noise_psd: float) -> int:
    """The robot with the largest interference-free PSD demand on its strongest link with the
    whole band (in log form, so it never overflows): the culprit of ``rate_unreachable``."""
    g = np.asarray(gains, float).max(axis=1)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        log_need = np.asarray(rates_bps, float) / bandwidth_hz * np.log(2) + np.log(noise_psd) - np.log(g)
    return int(np.argmax(log_need))
