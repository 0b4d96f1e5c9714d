"""``RadioMap``: path gain per BS on a horizontal grid (the robots' antenna plane), with save/load.

``path_gain`` is linear |h|^2 (float32 [B, ny, nx]); 0 where no ray reached the cell. Cell (r, c)
is centred at (x0 + (c + 0.5) * cell_size, y0 + (r + 0.5) * cell_size) metres, at height z_m.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError


@dataclass
class RadioMap:
    path_gain: np.ndarray  # float32 [B, ny, nx], linear
    x0: float  # m, west edge of column 0
    y0: float  # m, south edge of row 0
    cell_size: float  # m
    z_m: float  # m, height of the measurement plane
    bs_positions: np.ndarray  # [B, 3] m
    frequency_hz: float = 5.8e9
    tx_power_dbm: float = 20.0
    key: str = ""
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        pg = np.asarray(self.path_gain, dtype=np.float32)
        if pg.ndim != 3:
            raise LucidInputError("path_gain", f"expected [B, ny, nx], got shape {pg.shape}")
        self.path_gain = pg
        self.bs_positions = np.asarray(self.bs_positions, dtype=np.float64).reshape(-1, 3)
        if self.bs_positions.shape[0] != pg.shape[0]:
            raise LucidInputError("bs_positions", f"{self.bs_positions.shape[0]} BSs for {pg.shape[0]} maps")

    @property
    def n_bs(self) -> int:
        return int(self.path_gain.shape[0])

    @property
    def shape(self) -> tuple[int, int]:
        return int(self.path_gain.shape[1]), int(self.path_gain.shape[2])

    def cell_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """x (m) of the column centres [nx] and y (m) of the row centres [ny]."""
        ny, nx = self.shape
        return (self.x0 + (np.arange(nx) + 0.5) * self.cell_size, self.y0 + (np.arange(ny) + 0.5) * self.cell_size)

    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, xmax, ymin, ymax) in metres, for plotting."""
        ny, nx = self.shape
        return (self.x0, self.x0 + nx * self.cell_size, self.y0, self.y0 + ny * self.cell_size)

    def path_gain_db(self, floor_db: float = -150.0) -> np.ndarray:
        """10 log10(path gain) [B, ny, nx]; cells no ray reached (gain 0) get ``floor_db``."""
        with np.errstate(divide="ignore"):
            db = 10.0 * np.log10(self.path_gain.astype(np.float64))
        return np.where(self.path_gain > 0, np.maximum(db, floor_db), floor_db)

    def coverage(self) -> np.ndarray:
        """Fraction of cells with signal, per BS [B]."""
        return (self.path_gain > 0).reshape(self.n_bs, -1).mean(axis=1)

    def save(self, path: str | Path) -> Path:
        """Write ``path`` (.npz: tensor, grid and metadata as JSON)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        info = {"x0": self.x0, "y0": self.y0, "cell_size": self.cell_size, "z_m": self.z_m,
                "frequency_hz": self.frequency_hz, "tx_power_dbm": self.tx_power_dbm, "key": self.key,
                "meta": self.meta}
        tmp = path.with_suffix(".tmp.npz")
        np.savez_compressed(tmp, path_gain=self.path_gain, bs_positions=self.bs_positions,
                            info=np.frombuffer(json.dumps(info, default=float).encode(), dtype=np.uint8))
        tmp.replace(path)  # atomic: a crashed write never leaves a half cache entry
        return path

    @classmethod
    def load(cls, path: str | Path) -> "RadioMap":
        with np.load(Path(path)) as z:
            info = json.loads(bytes(z["info"]).decode())
            return cls(path_gain=z["path_gain"], bs_positions=z["bs_positions"], x0=info["x0"], y0=info["y0"],
                       cell_size=info["cell_size"], z_m=info["z_m"], frequency_hz=info["frequency_hz"],
                       tx_power_dbm=info["tx_power_dbm"], key=info["key"], meta=info.get("meta", {}))
