"""Fixtures of the planning tests (helpers live in plan_check.py)."""

from pathlib import Path

import numpy as np
import pytest

ASSETS = Path(__file__).parent / "assets"


@pytest.fixture(scope="session")
def assets() -> Path:
    return ASSETS


@pytest.fixture(scope="module")
def world(assets):
    """warehouse_small with two BSs behind 3 dB walls and its first 5 agents: (graph, channel,
    starts, goals). CBS's plan for them is radio-infeasible at 50 Mbit/s."""
    from lucid_core.channel import AnalyticChannel
    from lucid_core.nav import NavGraph, load_movingai_map, load_movingai_scen, scenario_nodes

    m = load_movingai_map(assets / "warehouse_small.map")
    g = NavGraph.from_grid(m.free, 1.0)
    ch = AnalyticChannel(np.array([[6.0, 6.5], [18.0, 6.5]]), blocked=~m.free, cell_size=1.0, wall_loss_db=3.0)
    starts, goals = scenario_nodes(g, load_movingai_scen(assets / "warehouse_small.scen", 5))
    return g, ch, starts, goals
