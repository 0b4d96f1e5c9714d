"""Procedural USD warehouses with known radio materials (``generate_warehouse``; one generator
profile per kind of warehouse, ``profiles.py``) and the paper's Phase III scene edits
(``remove_boxes``, ``move_rack_row``)."""

from lucid_core.scene.generator.layout import MIN_AISLE_M, Layout, make_layout
from lucid_core.scene.generator.warehouse import GT_NAME, STAGE_NAME, generate_warehouse, load_ground_truth
from lucid_core.scene.generator import highbay  # noqa: F401,E402  (registers the "highbay" profile)
from lucid_core.scene.generator.profiles import get_profile, profile_names, register_profile

__all__ = ["GT_NAME", "MIN_AISLE_M", "STAGE_NAME", "Layout", "generate_warehouse", "get_profile", "load_ground_truth",
           "make_layout", "profile_names", "register_profile"]
