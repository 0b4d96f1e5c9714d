"""Synthetic but realistic indoor per-slot instances for tests and benchmarks.

A warehouse hall at 5.8 GHz: BSs on a regular grid under the ceiling, robots anywhere on the
floor, log-distance path loss from the 1 m free-space loss, a per-instance exponent, shelving
walls crossed at a random count per link (dB each), log-normal shadowing. This is a stand-in for
the ray-traced digital twin (the radio issue), written so that solver tests see the same scale
of numbers: |h|^2 roughly 1e-11 .. 1e-6 (linear), rates 3-15 Mbit/s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lucid_core.channel import free_space_loss_db, grid_bs_layout


@dataclass(frozen=True)
class IndoorSpec:
    """Geometry and propagation parameters (metres, Hz, dB)."""

    hall_m: tuple[float, float] = (60.0, 40.0)
    freq_hz: float = 5.8e9
    bs_height_m: float = 4.0
    robot_height_m: float = 0.5
    exponent: tuple[float, float] = (2.0, 3.0)  # drawn per instance
    wall_loss_db: float = 5.0
    walls_per_m: float = 1.0 / 15.0  # Poisson mean of walls crossed per metre of link
    shadow_db: float = 3.0
    gain_cap: float = 1e-6  # near-field saturation: no |h|^2 above this
    rate_bps: tuple[float, float] = (3e6, 15e6)


def bs_grid(n_bs: int, hall_m: tuple[float, float]) -> np.ndarray:
    """BS positions (metres, [B, 2]) on a near-square grid covering the hall."""
    return grid_bs_layout(hall_m[0], hall_m[1], n_bs)


def indoor_gains(
    rng: np.random.Generator, robots_xy: np.ndarray, bs_xy: np.ndarray, spec: IndoorSpec
) -> np.ndarray:
    """Linear |h|^2 [I, B] for robots at ``robots_xy`` (m) and BSs at ``bs_xy`` (m)."""
    d2 = np.linalg.norm(robots_xy[:, None, :] - bs_xy[None, :, :], axis=-1)
    d = np.sqrt(d2**2 + (spec.bs_height_m - spec.robot_height_m) ** 2)
    fspl_1m = free_space_loss_db(spec.freq_hz)  # 47.7 dB at 5.8 GHz
    n = rng.uniform(*spec.exponent)
    walls = rng.poisson(spec.walls_per_m * d2)
    pl_db = fspl_1m + 10 * n * np.log10(d) + spec.wall_loss_db * walls
    pl_db += rng.normal(0.0, spec.shadow_db, size=d.shape)
    return np.minimum(10 ** (-pl_db / 10), spec.gain_cap)


def random_instance(
    rng: np.random.Generator,
    n_users: int,
    n_bs: int,
    spec: IndoorSpec | None = None,
    rate_scale: float = 1.0,
) -> tuple[np.ndarray, np.ndarray]:
    """One random slot: (gains [I, B] linear, rates_bps [I]). Rates U(spec.rate_bps) * scale."""
    spec = spec or IndoorSpec()
    robots = rng.uniform((0.0, 0.0), spec.hall_m, size=(n_users, 2))
    gains = indoor_gains(rng, robots, bs_grid(n_bs, spec.hall_m), spec)
    rates = rng.uniform(*spec.rate_bps, size=n_users) * rate_scale
    return gains, rates
