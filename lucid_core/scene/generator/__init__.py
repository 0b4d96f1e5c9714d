"""Procedural USD warehouses with known radio materials (``generate_warehouse``) and the paper's
Phase III scene edits (``remove_boxes``, ``move_rack_row``)."""

from lucid_core.scene.generator.layout import MIN_AISLE_M, Layout, make_layout
from lucid_core.scene.generator.warehouse import GT_NAME, STAGE_NAME, generate_warehouse, load_ground_truth

__all__ = ["GT_NAME", "MIN_AISLE_M", "STAGE_NAME", "Layout", "generate_warehouse", "load_ground_truth", "make_layout"]
