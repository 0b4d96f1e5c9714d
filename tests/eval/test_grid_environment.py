"""One MovingAI grid environment for ``lucid mapf`` and the agent's ``grid:`` scenes, its analytic
channel from ``planner.analytic_*``."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from lucid_core.channel import grid_bs_layout
from lucid_core.config import load_config
from lucid_core.errors import LucidInputError
from lucid_core.eval.environment import grid_environment, parse_grid_spec

MAP = Path(__file__).parents[1] / "planning" / "assets" / "warehouse_small.map"  # 13 x 24, racks as 'T'


def test_channel_parameters_come_from_the_planner_config():
    cfg = load_config(None, ["planner.analytic_wall_loss_db=4.5", "planner.analytic_exponent=2.5",
                             "planner.analytic_n_bs=2", "nav.cell_size_m=0.5"])
    env = grid_environment(cfg, MAP)
    ch = env.channel
    assert (ch.wall_loss_db, ch.exponent, ch.ref_loss_db, ch.dz) == (4.5, 2.5, cfg.planner.analytic_ref_loss_db,
                                                                     cfg.planner.analytic_dz_m)
    np.testing.assert_allclose(ch.bs, grid_bs_layout(24 * 0.5, 13 * 0.5, 2))
    assert ch.blocked.shape == (13, 24) and ch.blocked[3, 3] and not ch.blocked[0, 0]
    assert len(env.graph.positions) == int((~ch.blocked).sum())
    # a path behind a rack loses exactly one wall's worth more than with 0 dB walls
    lossless = grid_environment(load_config(None, ["planner.analytic_wall_loss_db=0", "planner.analytic_exponent=2.5",
                                                   "planner.analytic_n_bs=2", "nav.cell_size_m=0.5"]), MAP)
    p = np.array([[0.25, 2.25]])  # free cell (row 4, column 0), beside the first rack (columns 3-9)
    walls = ch.walls(p)
    assert walls.max() >= 1
    ratio_db = 10 * np.log10(lossless.channel.gains(p) / ch.gains(p))
    np.testing.assert_allclose(ratio_db, 4.5 * walls, atol=1e-9)


def test_crop_bs_and_errors(tmp_path):
    cfg = load_config(None, ["nav.cell_size_m=1.0"])
    path, crop = parse_grid_spec(f"{MAP}@0:5,10:24")
    assert (path, crop) == (str(MAP), (0, 5, 10, 24))
    env = grid_environment(cfg, path, crop, bs=[[1.0, 1.0]])
    assert env.channel.blocked.shape == (5, 14) and env.channel.n_bs == 1 and env.env_id.endswith("@0:5,10:24")
    with pytest.raises(LucidInputError, match="crop must be"):
        parse_grid_spec(f"{MAP}@0:5")
    with pytest.raises(LucidInputError, match="no free cells"):
        grid_environment(cfg, MAP, (3, 5, 3, 10))  # inside a rack
    with pytest.raises(LucidInputError, match="not found"):
        grid_environment(cfg, tmp_path / "none.map")
