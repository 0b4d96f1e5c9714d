"""What the solvers see of the radio: a ``ChannelModel`` maps robot positions to uplink gains.

``AnalyticChannel`` is a log-distance path-loss model with a penetration loss per wall crossed on
the straight line to each BS, walls read from an occupancy grid. It lets the wireless planners be
tested and benchmarked without ray tracing; ``lucid_core.radio.SionnaChannel`` implements the
same protocol from Sionna RT radio maps.

    PL_dB(x, b) = PL0_dB + 10 n log10(max(d, d0) / d0) + L_wall * walls(x, b)
    g = 10 ** (-PL_dB / 10)         (linear |h|^2)

with d the 3-D distance (horizontal distance and the BS-robot antenna height difference dz),
PL0 the loss at d0 = 1 m (free space at 5.8 GHz: 20 log10(4 pi f d0 / c) = 47.7 dB), n the
path-loss exponent, and walls(x, b) the number of separate obstacle runs the horizontal segment
x -> b passes through (a 2-cell shelf is one wall).
"""

from __future__ import annotations

import math
from typing import Protocol, runtime_checkable

import numpy as np

from lucid_core.errors import LucidInputError

C_LIGHT = 299_792_458.0


@runtime_checkable
class ChannelModel(Protocol):
    """Uplink channel gains: positions [I, 2] in metres -> linear |h|^2 [I, B]."""

    n_bs: int

    def gains(self, positions: np.ndarray) -> np.ndarray: ...


def free_space_loss_db(frequency_hz: float, distance_m: float = 1.0) -> float:
    """Friis free-space path loss in dB at ``distance_m`` metres."""
    return 20.0 * math.log10(4.0 * math.pi * frequency_hz * distance_m / C_LIGHT)


class AnalyticChannel:
    """Log-distance path loss plus per-wall penetration loss (see module docstring).

    bs_positions: [B, 2] metres. blocked: [H, W] bool grid (True = obstacle) whose cell (r, c)
    spans x in [c, c+1) * cell_size, y in [r, r+1) * cell_size; None = no walls.
    exponent: path-loss exponent n; ref_loss_db: PL0 at 1 m (default free space at
    frequency_hz); wall_loss_db: dB per wall; dz_m: BS-robot antenna height difference (m).
    """

    def __init__(self, bs_positions, *, frequency_hz: float = 5.8e9, exponent: float = 3.0,
                 ref_loss_db: float | None = None, wall_loss_db: float = 6.0,
                 blocked: np.ndarray | None = None, cell_size: float = 1.0, dz_m: float = 3.5):
        bs = np.asarray(bs_positions, dtype=np.float64)
        if bs.ndim != 2 or bs.shape[1] != 2 or bs.shape[0] < 1:
            raise LucidInputError("bs_positions", f"expected shape [B, 2] with B >= 1, got {bs.shape}")
        if not exponent > 0:
            raise LucidInputError("exponent", f"must be > 0, got {exponent}")
        if wall_loss_db < 0:
            raise LucidInputError("wall_loss_db", f"must be >= 0 dB, got {wall_loss_db}")
        if not cell_size > 0:
            raise LucidInputError("cell_size", f"must be > 0 m, got {cell_size}")
        self.bs = bs
        self.n_bs = int(bs.shape[0])
        self.frequency_hz = float(frequency_hz)
        self.exponent = float(exponent)
        self.ref_loss_db = free_space_loss_db(frequency_hz) if ref_loss_db is None else float(ref_loss_db)
        self.wall_loss_db = float(wall_loss_db)
        self.blocked = None if blocked is None else np.asarray(blocked, dtype=bool)
        self.cell_size = float(cell_size)
        self.dz = float(dz_m)

    def walls(self, positions: np.ndarray) -> np.ndarray:
        """Walls crossed [I, B] on the horizontal segment from each position to each BS."""
        pos = np.asarray(positions, dtype=np.float64).reshape(-1, 2)
        out = np.zeros((pos.shape[0], self.n_bs), dtype=np.int64)
        if self.blocked is None or pos.shape[0] == 0:
            return out
        H, W = self.blocked.shape
        span = np.linalg.norm(np.array([W, H], float)) * self.cell_size
        # sample at a quarter cell so no crossed cell is skipped on a diagonal
        S = int(math.ceil(span / (0.25 * self.cell_size))) + 2
        s = np.linspace(0.0, 1.0, S)
        chunk = max(1, 2_000_000 // (S * self.n_bs))
        for lo in range(0, pos.shape[0], chunk):
            p = pos[lo: lo + chunk]
            d = self.bs[None, :, :] - p[:, None, :]                      # [i, B, 2]
            L = np.linalg.norm(d, axis=2)                                # [i, B]
            # only sample as far as each segment reaches
            n_s = np.minimum(S, np.ceil(L / (0.25 * self.cell_size)).astype(np.int64) + 2)
            frac = s[None, None, :] * (S - 1) / np.maximum(n_s[..., None] - 1, 1)
            frac = np.minimum(frac, 1.0)
            x = p[:, None, None, 0] + frac * d[:, :, None, 0]
            y = p[:, None, None, 1] + frac * d[:, :, None, 1]
            c = np.clip((x / self.cell_size).astype(np.int64), 0, W - 1)
            r = np.clip((y / self.cell_size).astype(np.int64), 0, H - 1)
            b = self.blocked[r, c]
            rising = b[..., 1:] & ~b[..., :-1]
            out[lo: lo + chunk] = rising.sum(-1) + b[..., 0]
        return out

    def path_loss_db(self, positions: np.ndarray) -> np.ndarray:
        """Path loss [I, B] in dB."""
        pos = np.asarray(positions, dtype=np.float64).reshape(-1, 2)
        dh = np.linalg.norm(pos[:, None, :] - self.bs[None, :, :], axis=2)
        d = np.maximum(np.sqrt(dh**2 + self.dz**2), 1.0)
        return self.ref_loss_db + 10.0 * self.exponent * np.log10(d) + self.wall_loss_db * self.walls(pos)

    def gains(self, positions: np.ndarray) -> np.ndarray:
        """Linear |h|^2 [I, B] for robots at ``positions`` [I, 2] (metres)."""
        return 10.0 ** (-self.path_loss_db(positions) / 10.0)


def grid_bs_layout(width_m: float, height_m: float, n_bs: int = 4) -> np.ndarray:
    """``n_bs`` BS positions (m) at the centres of a near-square tiling of the floor."""
    cols = int(math.ceil(math.sqrt(n_bs * width_m / max(height_m, 1e-9))))
    cols = max(1, min(cols, n_bs))
    rows = int(math.ceil(n_bs / cols))
    pts = [((c + 0.5) * width_m / cols, (r + 0.5) * height_m / rows) for r in range(rows) for c in range(cols)]
    return np.asarray(pts[:n_bs], dtype=np.float64)
