"""One core function per stage of the pipeline (ARCHITECTURE.md, "one path").

    generate_scene  procedural USD warehouse            -> a stage file
    convert_scene   USD -> tags -> decimation -> XML/PLY -> ``scenes``, ``assets``, ``twins`` rows
    build_twin      twin -> nav graph + radio maps + figures -> a ``radio_maps`` row
    evaluate_point  one cfg(u) on a radio map -> an ``evaluations`` row

Search and comparison are ``lucid_core.problem.search.search`` and
``lucid_core.eval.compare.run_comparison``. The ``lucid`` CLI commands and the Prefect tasks both
call these functions and add only I/O (progress bars, caching, the lake commit through
``register``), so an artifact made by one path is usable by the other.
"""

from lucid_core.stages.convert import ConvertedScene, convert_scene, scene_content_hash, scene_name
from lucid_core.stages.evaluate import evaluate_point
from lucid_core.stages.generate import generate_scene
from lucid_core.stages.register import register
from lucid_core.stages.twin import BUILD_PRODUCTS, BuiltTwin, build_twin

__all__ = ["BUILD_PRODUCTS", "BuiltTwin", "ConvertedScene", "build_twin", "convert_scene", "evaluate_point",
           "generate_scene", "register", "scene_content_hash", "scene_name"]
