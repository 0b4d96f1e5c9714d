"""Input validation and the JSON instance format of ``lucid rrm check`` / ``lucid rrm oracle``.

An instance is ``{"gains": [[...B...] x I], "rates_bps": [...I...], "bandwidth_hz": ...,
"rho_max": ..., "noise_psd": ..., "k_init": 5, "l_max": 50, "seed": 0}`` (gains linear |h|^2,
rates bit/s, bandwidth Hz per BS, PSDs W/Hz). Keys other than gains and rates_bps default to
the ``rrm`` config section. Errors are ``LucidInputError`` naming the field and index.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from lucid_core.errors import LucidInputError

METHODS = ("alternating", "paper")
# Domain limits on the slot size: the power step keeps an I x I float64 workspace (4096 robots:
# 134 MB), far above any warehouse fleet (the paper plans tens of robots); beyond this a slot would
# exhaust memory instead of getting a verdict.
MAX_ROBOTS = 4096
MAX_BS = 4096
_KEYS = {"gains", "rates_bps", "bandwidth_hz", "rho_max", "noise_psd", "k_init", "l_max", "seed",
         "method"}


def check_gains(gains: Any, field: str = "gains") -> np.ndarray:
    """float64 [I, B], every entry finite and >= 0 (0 = unusable link), 1 <= I <= MAX_ROBOTS,
    1 <= B <= MAX_BS."""
    try:
        g = np.asarray(gains, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise LucidInputError(field, "must be an I x B array of finite numbers") from None
    if g.ndim != 2 or g.shape[0] < 1 or g.shape[1] < 1:
        raise LucidInputError(field, f"must be a non-empty I x B array, got shape {g.shape}")
    if g.shape[0] > MAX_ROBOTS or g.shape[1] > MAX_BS:
        raise LucidInputError(field, f"at most {MAX_ROBOTS} robots x {MAX_BS} BSs per slot, got {g.shape}")
    bad = ~np.isfinite(g) | (g < 0)
    if bad.any():
        i, b = (int(v) for v in np.argwhere(bad)[0])
        raise LucidInputError(field, f"must be finite and >= 0 (linear |h|^2), got {g[i, b]}",
                              (i, b))
    return np.ascontiguousarray(g)


def check_rates(rates: Any, n_users: int, field: str = "rates_bps") -> np.ndarray:
    """float64 [I], every entry finite and > 0 (bit/s)."""
    try:
        r = np.asarray(rates, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise LucidInputError(field, "must be a list of finite numbers (bit/s)") from None
    if r.ndim != 1 or r.shape[0] != n_users:
        raise LucidInputError(field, f"must have one rate per robot ({n_users}), got shape {r.shape}")
    bad = ~np.isfinite(r) | (r <= 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise LucidInputError(field, f"must be finite and > 0 bit/s, got {r[i]}", i)
    return np.ascontiguousarray(r)


def check_positive(value: Any, field: str) -> float:
    """A finite number > 0."""
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        raise LucidInputError(field, f"must be a number, got {_short(value)}") from None
    if isinstance(value, bool) or not math.isfinite(v) or v <= 0:
        raise LucidInputError(field, f"must be finite and > 0, got {_short(value)}")
    return v


def _short(value: Any, n: int = 60) -> str:
    """repr of a user value cut to ``n`` characters (errors stay one short line)."""
    r = repr(value)
    return r if len(r) <= n else r[: n - 3] + "..."


def check_int(value: Any, field: str, lo: int = 0, hi: int = 2**32 - 1) -> int:
    """An integer in [lo, hi]."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        if not (isinstance(value, float) and value.is_integer()):
            raise LucidInputError(field, f"must be an integer, got {_short(value)}")
    v = int(value)
    if not lo <= v <= hi:
        raise LucidInputError(field, f"must be in [{lo}, {hi}], got {v}")
    return v


def check_method(value: Any, field: str = "method") -> str:
    if value not in METHODS:
        raise LucidInputError(field, f"must be one of {METHODS}, got {_short(value)}")
    return value


@dataclass(frozen=True)
class RrmInstance:
    """One validated slot (units as in the module docstring)."""

    gains: np.ndarray
    rates_bps: np.ndarray
    bandwidth_hz: float
    rho_max: float
    noise_psd: float
    k_init: int = 5
    l_max: int = 50
    seed: int = 0
    method: str = "alternating"

    def solver_kwargs(self) -> dict:
        """Keyword arguments of ``solve_slot`` (without gains and rates)."""
        return {"bandwidth_hz": self.bandwidth_hz, "rho_max": self.rho_max,
                "noise_psd": self.noise_psd, "k_init": self.k_init, "l_max": self.l_max,
                "seed": self.seed, "method": self.method}


def parse_instance(obj: Any, defaults: Any = None, prefix: str = "") -> RrmInstance:
    """Validate one JSON object; ``defaults`` (an ``RrmConfig``) fills the optional keys."""
    if not isinstance(obj, dict):
        raise LucidInputError(prefix.rstrip(".") or "instance", "must be a JSON object")
    unknown = sorted(set(obj) - _KEYS)
    if unknown:
        raise LucidInputError(prefix + _short(unknown[0], 40).strip("'"), f"unknown key (allowed: {sorted(_KEYS)})")
    for key in ("gains", "rates_bps"):
        if key not in obj:
            raise LucidInputError(prefix + key, "is required")

    def get(key: str, fallback: Any) -> Any:
        if key in obj:
            return obj[key]
        if defaults is not None:
            return getattr(defaults, key)
        if fallback is None:
            raise LucidInputError(prefix + key, "is required (no config defaults given)")
        return fallback

    g = check_gains(obj["gains"], prefix + "gains")
    return RrmInstance(
        gains=g,
        rates_bps=check_rates(obj["rates_bps"], g.shape[0], prefix + "rates_bps"),
        bandwidth_hz=check_positive(get("bandwidth_hz", None), prefix + "bandwidth_hz"),
        rho_max=check_positive(get("rho_max", None), prefix + "rho_max"),
        noise_psd=check_positive(get("noise_psd", None), prefix + "noise_psd"),
        k_init=check_int(get("k_init", 5), prefix + "k_init", 0, 10_000),
        l_max=check_int(get("l_max", 50), prefix + "l_max", 0, 10_000_000),
        seed=check_int(get("seed", 0), prefix + "seed"),
        method=check_method(get("method", "alternating"), prefix + "method"),
    )


def parse_instances(obj: Any, defaults: Any = None) -> tuple[list[RrmInstance], bool]:
    """One instance or a JSON list of them: (instances, was_list)."""
    if isinstance(obj, list):
        if not obj:
            raise LucidInputError("instances", "the list is empty")
        return [parse_instance(o, defaults, f"instances[{k}].") for k, o in enumerate(obj)], True
    return [parse_instance(obj, defaults)], False
