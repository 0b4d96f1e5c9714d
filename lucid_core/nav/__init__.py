"""Navigation graphs: ``NavGraph`` (CSR, metres) from grids or explicit edges; MovingAI I/O.

Builders from other sources live in their own modules (``from_twin`` builds one from the
digital twin's height map) and are imported from there, keeping this package light.
"""

from lucid_core.nav.graph import GridInfo, NavGraph
from lucid_core.nav.movingai import (
    MovingAIMap,
    MovingAIScenario,
    load_movingai_map,
    load_movingai_scen,
    scenario_nodes,
)

__all__ = [
    "GridInfo",
    "MovingAIMap",
    "MovingAIScenario",
    "NavGraph",
    "load_movingai_map",
    "load_movingai_scen",
    "scenario_nodes",
]
