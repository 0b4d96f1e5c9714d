"""Figures of an evaluation: the radio map (best-server path gain, dB) with robot trajectories."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np


def plot_radio_map_paths(
    out_path: str | Path,
    gain_db: np.ndarray,
    extent_m: Sequence[float],
    positions: np.ndarray,
    paths: Sequence[Sequence[int]],
    *,
    bs_xy: np.ndarray | None = None,
    slot_feasible: np.ndarray | None = None,
    title: str = "",
) -> Path:
    """Write a PNG: max over BSs of ``gain_db`` [B, ny, nx] (or [ny, nx]) on ``extent_m``
    (x0, x1, y0, y1 in metres), one line per robot path (node ids into ``positions`` [N, 2] m),
    start o / goal *, BSs as triangles, RRM-infeasible slots marked with red x."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = np.asarray(gain_db, float)
    best = g.max(axis=0) if g.ndim == 3 else g
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
    im = ax.imshow(best, origin="lower", extent=tuple(extent_m), cmap="viridis", aspect="equal",
                   vmin=np.percentile(best, 2), vmax=best.max())
    fig.colorbar(im, ax=ax, label="best-server path gain (dB)")
    pos = np.asarray(positions, float)
    cmap = plt.get_cmap("tab10")
    for i, p in enumerate(paths):
        xy = pos[np.asarray(p, int)]
        c = cmap(i % 10)
        ax.plot(xy[:, 0], xy[:, 1], "-", color=c, lw=1.8)
        ax.plot(xy[0, 0], xy[0, 1], "o", color=c, ms=6, mec="k")
        ax.plot(xy[-1, 0], xy[-1, 1], "*", color=c, ms=11, mec="k")
        if slot_feasible is not None and len(slot_feasible) == len(p):
            bad = ~np.asarray(slot_feasible, bool)
            ax.plot(xy[bad, 0], xy[bad, 1], "x", color="red", ms=5)
    if bs_xy is not None and len(bs_xy):
        b = np.asarray(bs_xy, float)
        ax.plot(b[:, 0], b[:, 1], "^", color="white", ms=10, mec="k", label="BS")
        ax.legend(loc="upper right", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=10)
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out
