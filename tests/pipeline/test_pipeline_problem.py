"""The problem template: cfg(u) validation, seeded sampling, evaluate() on a grid."""

from __future__ import annotations

import numpy as np
import pytest

from lucid_core.config import LucidConfig
from lucid_core.errors import LucidInputError
from lucid_core.nav import NavGraph
from lucid_core.problem import OperatingPoint, largest_component, sample_starts_goals


def _grid(h=8, w=10, walls=()):
    free = np.ones((h, w), bool)
    for r, c in walls:
        free[r, c] = False
    return NavGraph.from_grid(free, cell_size=1.0)


def test_sampling_is_seeded_spread_and_reachable():
    free = np.ones((8, 10), bool)
    free[:, 5] = False  # two components: 8x5 each ...
    free[0, 5] = True   # ... joined by one cell
    free[:, 8:] = True
    g = NavGraph.from_grid(free, cell_size=1.0)
    a = sample_starts_goals(g, 6, seed=3, d_min_m=1.5)
    b = sample_starts_goals(g, 6, seed=3, d_min_m=1.5)
    c = sample_starts_goals(g, 6, seed=4, d_min_m=1.5)
    assert a == b and a != c
    starts, goals = a
    assert len(set(starts)) == 6 and len(set(goals)) == 6
    assert all(s != t for s, t in zip(starts, goals))
    for nodes in (starts, goals):
        p = g.positions[nodes]
        d = np.linalg.norm(p[:, None] - p[None], axis=2) + np.eye(6) * 99
        assert d.min() >= 1.5
    comp = set(largest_component(g).tolist())
    assert set(starts) <= comp and set(goals) <= comp


def test_impossible_robot_count_names_the_field():
    g = _grid(3, 3)
    with pytest.raises(LucidInputError, match=r"problem.robots: cannot place 5 robots"):
        sample_starts_goals(g, 5, seed=0)
    with pytest.raises(LucidInputError, match="problem.robots"):
        sample_starts_goals(g, 3, seed=0, d_min_m=2.5)


def test_operating_point_validation():
    cfg = LucidConfig()
    op = OperatingPoint.from_config(cfg, [0, 1], [5, 6], rate_mbps=6.0)
    assert op.robots == 2 and op.rate_mbps == 6.0
    assert np.allclose(op.rates_bps, 6e6)
    back = OperatingPoint.from_dict(op.to_dict())
    assert back.to_dict() == op.to_dict()
    with pytest.raises(LucidInputError, match=r"cfg.goals\[1\]"):
        OperatingPoint.from_config(cfg, [0, 1], [5, 5])
    with pytest.raises(LucidInputError, match=r"cfg.rates_bps\[1\]"):
        OperatingPoint(starts=[0, 1], goals=[2, 3], rates_bps=[1e6, -1], bandwidth_hz=1e6, rho_max=1e-8,
                       noise_psd=1e-20, lambda_power=0)
    with pytest.raises(LucidInputError, match="cfg.bandwidth_hz"):
        OperatingPoint(starts=[0], goals=[2], rates_bps=1e6, bandwidth_hz=0, rho_max=1e-8,
                       noise_psd=1e-20, lambda_power=0)
    with pytest.raises(LucidInputError, match=r"cfg.starts\[1\].*not in the nav graph"):
        OperatingPoint.from_config(cfg, [0, 500], [5, 6]).validate(graph=_grid())
    with pytest.raises(LucidInputError, match=r"cfg.bs\[0\]"):
        OperatingPoint.from_config(cfg, [0], [5], bs=[7]).validate(n_bs=4)
    with pytest.raises(LucidInputError, match="unknown field"):
        OperatingPoint.from_dict({**op.to_dict(), "colour": 1})
