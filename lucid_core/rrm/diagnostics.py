"""Feasibility diagnostics (paper Sec. III-A, Fig. 4): failure mode and culprit robot.

``interference_burst``: rho(TS) >= 1, no finite PSD vector meets the SINR targets; culprit = the
largest entry of the dominant right eigenvector of TS (participation score).
``power_cap``: rho(TS) < 1 but some rho*_i > rho_max; culprit = argmax rho*_i / rho_max.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from lucid_core.rrm.power import coupling

Mode = Literal["interference_burst", "power_cap"]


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
        culprit = int(np.argmax(np.where(np.isfinite(t), -np.inf, rates_bps / bandwidth_hz)))
        return Diagnosis("power_cap", culprit), power, None
    ts = t[:, None] * s
    # One eigen-decomposition serves both the radius and the Perron vector.
    w, v = np.linalg.eig(ts)
    radius = float(np.max(np.abs(w))) if n else 0.0
    if radius >= 1.0:
        vec = np.abs(v[:, int(np.argmax(w.real))].real)
        culprit = int(np.argmax(vec))
        return Diagnosis("interference_burst", culprit), np.full(n, float(rho_max)), radius
    power = np.linalg.solve(np.eye(n) - ts, t * noise_psd)
    ratio = power / rho_max
    if np.any(ratio > 1.0) or not np.all(power > 0):
        return Diagnosis("power_cap", int(np.argmax(ratio))), power, radius
    return FEASIBLE, power, radius
