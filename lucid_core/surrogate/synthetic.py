"""Small analytic twins for tests and benchmarks: a rack-grid warehouse, a radio map, a nav graph.

Used where a Sionna twin would take minutes to build: the channel is ``LogDistanceChannel``
below (log-distance path loss plus a fixed loss per blocked cell the ray crosses). The radio map is *rendered* from the channel on the map grid (``render_gain_db``), so the surrogate
sees exactly the gains the solver sees at every node. ``edit`` blocks a rectangle of the floor
(an obstacle added by a scene edit): its cells leave the nav graph and attenuate rays through it.

Why not ``lucid_core.channel.AnalyticChannel``: that model charges a fixed loss per *wall entered*
(one value for every obstacle); the surrogate's edits need a per-cell loss map (an edit attenuates
more than a rack row) and a saturating obstacle loss. Folding both into ``AnalyticChannel`` would
change every label the surrogate benchmark was measured on, so it is left for a release that
re-labels the data; ``default_bs`` likewise keeps its 2 x (B/2) lattice instead of ``grid_bs_layout``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from lucid_core.surrogate.features import SurrogateEnv


def rack_grid(ny: int = 16, nx: int = 24, *, rack_every: int = 4, margin: int = 2) -> np.ndarray:
    """Free mask [ny, nx]: horizontal rack rows every ``rack_every`` cells, aisles at the ends."""
    free = np.ones((ny, nx), bool)
    for r in range(2, ny - 1, rack_every):
        free[r, margin : nx - margin] = False
    return free


@dataclass(eq=False)
class LogDistanceChannel:
    """|h|^2 = -pl0_db - 10 n log10(d / 1 m) - loss_db * (blocked cells crossed), linear.

    ``bs_xy`` [B, 2] m, ``bs_height_m`` above the robots; ``blocked`` [ny, nx] mask of cells that
    attenuate (racks, edits) on a grid of ``cell_m`` metres; losses counted on ``samples`` points
    along each ray (vectorised over positions and BSs).
    """

    bs_xy: np.ndarray
    blocked: np.ndarray
    cell_m: float
    pl0_db: float = 47.0
    exponent: float = 2.2
    loss_db: float = 3.0
    bs_height_m: float = 3.5
    samples: int = 24
    # Obstacle loss saturates (diffraction around an obstacle bounds its shadow); without a cap a
    # large edit yields ~1e-25 gains whose SNR underflows log2(1 + SNR) to 0 in the RRM kernels.
    max_obstacle_loss_db: float = 60.0

    @property
    def n_bs(self) -> int:
        return int(len(self.bs_xy))

    def gains_db(self, positions: np.ndarray) -> np.ndarray:
        p = np.asarray(positions, float).reshape(-1, 2)
        bs = np.asarray(self.bs_xy, float)
        d = np.sqrt(((p[:, None, :] - bs[None]) ** 2).sum(-1) + self.bs_height_m**2)
        t = (np.arange(self.samples) + 0.5) / self.samples
        pts = p[:, None, None, :] + (bs[None, :, None, :] - p[:, None, None, :]) * t[None, None, :, None]
        ny, nx = self.blocked.shape
        c = np.clip((pts[..., 0] / self.cell_m).astype(int), 0, nx - 1)
        r = np.clip((pts[..., 1] / self.cell_m).astype(int), 0, ny - 1)
        # cells crossed ~ blocked samples x (ray length / cells per sample)
        frac = self.blocked[r, c].mean(-1)
        cells = frac * np.sqrt(((p[:, None, :] - bs[None]) ** 2).sum(-1)) / self.cell_m
        return -self.pl0_db - 10 * self.exponent * np.log10(d) - np.minimum(self.loss_db * cells, self.max_obstacle_loss_db)

    def gains(self, positions: np.ndarray) -> np.ndarray:
        """Linear |h|^2 [I, B] at positions [I, 2] (m)."""
        return 10.0 ** (self.gains_db(positions) / 10.0)


def render_gain_db(channel: Any, shape: tuple[int, int], cell_m: float, origin_m=(0.0, 0.0)) -> np.ndarray:
    """Path gain in dB [B, ny, nx] of any ``ChannelModel`` sampled at the cell centres."""
    ny, nx = shape
    yy, xx = np.mgrid[0:ny, 0:nx]
    xy = np.stack([origin_m[0] + (xx.ravel() + 0.5) * cell_m, origin_m[1] + (yy.ravel() + 0.5) * cell_m], 1)
    g = np.asarray(channel.gains(xy), float)  # [ny*nx, B]
    return (10.0 * np.log10(np.maximum(g, 1e-30))).T.reshape(-1, ny, nx).astype(np.float32)


def default_bs(shape: tuple[int, int], cell_m: float, n_bs: int = 4) -> np.ndarray:
    """BS positions on a 2 x (n_bs/2) lattice over the floor (m)."""
    ny, nx = shape
    W, H = nx * cell_m, ny * cell_m
    cols = max(1, n_bs // 2)
    xs = (np.arange(cols) + 0.5) * W / cols
    ys = np.array([0.25, 0.75]) * H if n_bs > 1 else np.array([0.5 * H])
    return np.array([(x, y) for y in ys for x in xs][:n_bs], float)


def grid_twin(env_id: str, *, shape: tuple[int, int] = (16, 24), cell_m: float = 1.0,
              bs_xy: Sequence[Sequence[float]] | None = None, n_bs: int = 4, rack_every: int = 4,
              edit: tuple[int, int, int, int] | None = None, loss_db: float = 3.0,
              edit_loss_db: float = 12.0, exponent: float = 2.2):
    """(``lucid_core.problem.Environment``, ``SurrogateEnv``) of an analytic rack warehouse.

    ``edit`` = (row0, col0, rows, cols) blocks that rectangle (racks/walls added by a scene edit);
    its cells attenuate with ``edit_loss_db`` per cell instead of ``loss_db``.
    """
    from lucid_core.nav.graph import NavGraph
    from lucid_core.problem import Environment

    free = rack_grid(*shape, rack_every=rack_every)
    loss = np.where(~free, loss_db, 0.0)
    if edit is not None:
        r0, c0, h, w = edit
        free[r0 : r0 + h, c0 : c0 + w] = False
        loss[r0 : r0 + h, c0 : c0 + w] = edit_loss_db
    bs = np.asarray(bs_xy, float) if bs_xy is not None else default_bs(shape, cell_m, n_bs)
    # Per-cell loss folded into the mask model: blocked = loss > 0 with the mean loss as weight.
    ch = LogDistanceChannel(bs_xy=bs, blocked=loss / max(loss_db, 1e-9), cell_m=cell_m, loss_db=loss_db,
                            exponent=exponent)
    graph = NavGraph.from_grid(free, cell_m)
    # Keep only the largest component so every start can reach every goal.
    from lucid_core.problem import largest_component

    comp = largest_component(graph)
    if len(comp) < graph.n_nodes:
        keep = np.zeros(free.shape, bool)
        keep[graph.grid.cells[comp, 0], graph.grid.cells[comp, 1]] = True
        graph = NavGraph.from_grid(keep, cell_m)
    gain_db = render_gain_db(ch, shape, cell_m)
    env = Environment(graph=graph, channel=ch, env_id=env_id, radio_map_id=env_id)
    senv = SurrogateEnv(env_id, gain_db, (0.0, 0.0), cell_m, graph.positions, graph.indptr, graph.indices, graph.lengths)
    return env, senv
