"""Navigation-graph parameters (paper Sec. III-B): mask, clearance, motion bounds. Metres, seconds."""

from typing import Annotated, Optional

from pydantic import Field

from lucid_core.config.base import Section, none_for


class NavConfig(Section):
    cell_size_m: float = Field(0.5, gt=0, description="MovingAI grid cell size / height-map resolution, m")
    d_min_m: float = Field(0.5, gt=0, description="minimum robot-robot / robot-obstacle distance, m")
    v_max_mps: float = Field(1.0, gt=0, description="maximum robot speed, m/s")
    slot_s: float = Field(1.0, gt=0, description="slot duration dt, s")
    height_threshold_m: float = Field(0.15, ge=0, description="heights above the floor by more than this block, m")
    node_spacing_m: float = Field(1.0, gt=0, description="spacing of sampled nodes, m")
    min_component_nodes: int = Field(10, ge=1, description="components with fewer nodes are removed")
    heightmap_cell_m: float = Field(0.1, gt=0, description="resolution of the twin's top-down height map, m")
    scan_height_m: float = Field(
        2.0, gt=0, description="surfaces higher than this above the floor (roof, beams, lights) are ignored, m"
    )
    solid_probe_m: float = Field(
        4.0, gt=0, description="floor-standing solids up to this height are detected from inside, m"
    )
    max_hits: int = Field(16, ge=2, description="surfaces traced per downward ray to find the floor")
    wall_probe_m: Annotated[Optional[float], none_for(0)] = Field(
        1.0, gt=0, description="height above the floor of horizontal rays that block every cell a surface crosses "
        "(vertical walls thinner than the decimation voxel lose their top faces and are invisible to vertical rays), "
        "m; None (--set nav.wall_probe_m=none, or 0 as old files wrote it) = no wall probe")
