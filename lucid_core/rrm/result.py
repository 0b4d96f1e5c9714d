"""``RrmResult``: the answer of one per-slot validation, and its JSON form."""

from __future__ import annotations

import math

import numpy as np

from lucid_core.rrm.diagnostics import Diagnosis


class RrmResult:
    """One slot's allocation (feasible) or the allocation the diagnosis was made on.

    feasible: bool; association: int64[I] (BS index per robot, -1 = no usable link);
    bandwidth_hz: float64[I] (Hz); power_psd: float64[I] (W/Hz); objective: sum of PSDs (W/Hz)
    or None when infeasible; spectral_radius: rho(TS) of that allocation (computed on first
    access, so the planner's hot loop does not pay an eigen-decomposition); diagnosis.
    """

    __slots__ = ("feasible", "association", "bandwidth_hz", "power_psd", "objective",
                 "diagnosis", "_radius", "_gains", "_rates")

    def __init__(self, feasible, association, bandwidth_hz, power_psd, objective, diagnosis,
                 spectral_radius=..., gains=None, rates=None):
        self.feasible: bool = bool(feasible)
        self.association: np.ndarray = association
        self.bandwidth_hz: np.ndarray = bandwidth_hz
        self.power_psd: np.ndarray = power_psd
        self.objective: float | None = objective
        self.diagnosis: Diagnosis = diagnosis
        self._radius = spectral_radius
        self._gains = gains
        self._rates = rates

    @property
    def spectral_radius(self) -> float | None:
        if self._radius is ...:
            from lucid_core.rrm.power import spectral_radius

            if np.any(self.association < 0):
                self._radius = None
            else:
                r = spectral_radius(self._gains, self._rates, self.association, self.bandwidth_hz)
                self._radius = r if math.isfinite(r) else None
        return self._radius

    def to_dict(self) -> dict:
        """The JSON answer of ``lucid rrm check`` (non-finite numbers become null)."""
        return {
            "feasible": self.feasible,
            "association": [int(b) for b in self.association],
            "bandwidth_hz": _floats(self.bandwidth_hz),
            "power_psd": _floats(self.power_psd),
            "objective": self.objective,
            "spectral_radius": self.spectral_radius,
            "diagnosis": self.diagnosis.to_dict(),
        }

    def __repr__(self) -> str:
        return (f"RrmResult(feasible={self.feasible}, association={self.association.tolist()}, "
                f"objective={self.objective}, diagnosis={self.diagnosis})")


def _floats(x: np.ndarray) -> list:
    return [float(v) if math.isfinite(v) else None for v in np.asarray(x, float)]
