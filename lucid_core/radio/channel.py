"""``SionnaChannel``: the digital twin's ``ChannelModel`` — linear |h|^2 at any robot position.

Gains are bilinearly interpolated *in dB* between cell centres of the ray-traced radio map (path
gain varies smoothly in dB, not in linear scale). Cells no ray reached get ``floor_db`` before the
interpolation (default ``radio.gain_floor_db`` = -150 dB: far below any usable link, so such a
position can only be served by another BS). Positions outside the map are clamped to the edge
cells (the map covers the scene footprint, so only robots on the border are affected).
"""

from __future__ import annotations

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.radio.radio_map import RadioMap


class SionnaChannel:
    """Implements ``lucid_core.channel.ChannelModel`` on a ``RadioMap``."""

    def __init__(self, radio_map: RadioMap, floor_db: float = -150.0):
        self.radio_map = radio_map
        self.floor_db = float(floor_db)
        self._db = radio_map.path_gain_db(self.floor_db)  # [B, ny, nx]

    @property
    def n_bs(self) -> int:
        return self.radio_map.n_bs

    @property
    def bs_positions(self) -> np.ndarray:
        return self.radio_map.bs_positions

    def gains_db(self, positions: np.ndarray) -> np.ndarray:
        """Path gain in dB [I, B] at positions [I, 2] (m)."""
        p = np.asarray(positions, dtype=np.float64)
        if p.ndim == 1 and p.shape[0] == 2:
            p = p[None]
        if p.ndim != 2 or p.shape[1] < 2:
            raise LucidInputError("positions", f"expected [I, 2] metres, got shape {p.shape}")
        bad = np.flatnonzero(~np.isfinite(p[:, :2]).all(axis=1))
        if bad.size:
            raise LucidInputError("positions", "non-finite position", index=int(bad[0]))
        rm = self.radio_map
        ny, nx = rm.shape
        fx = np.clip((p[:, 0] - rm.x0) / rm.cell_size - 0.5, 0.0, nx - 1.0)
        fy = np.clip((p[:, 1] - rm.y0) / rm.cell_size - 0.5, 0.0, ny - 1.0)
        c0 = np.minimum(np.floor(fx).astype(np.int64), max(nx - 2, 0))
        r0 = np.minimum(np.floor(fy).astype(np.int64), max(ny - 2, 0))
        c1 = np.minimum(c0 + 1, nx - 1)
        r1 = np.minimum(r0 + 1, ny - 1)
        wx = (fx - c0)[:, None]
        wy = (fy - r0)[:, None]
        g = self._db  # [B, ny, nx]
        v00 = g[:, r0, c0].T
        v01 = g[:, r0, c1].T
        v10 = g[:, r1, c0].T
        v11 = g[:, r1, c1].T
        return (1 - wy) * ((1 - wx) * v00 + wx * v01) + wy * ((1 - wx) * v10 + wx * v11)

    def gains(self, positions: np.ndarray) -> np.ndarray:
        """Linear |h|^2 [I, B] at positions [I, 2] (m)."""
        return 10.0 ** (self.gains_db(positions) / 10.0)
