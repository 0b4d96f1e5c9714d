"""One core function per stage of the pipeline (ARCHITECTURE.md, "one path").

    generate_scene  procedural USD warehouse            -> a stage file
    convert_scene   USD -> tags -> decimation -> XML/PLY -> ``scenes``, ``assets``, ``twins`` rows
    build_twin      twin -> nav graph + radio maps + figures -> a ``radio_maps`` row
                    (``twin_for``: the twin a name, id, prefix or folder means)
    evaluate_point  one cfg(u) on a radio map -> an ``evaluations`` row

Search and comparison are ``lucid_core.problem.search.search`` and
``lucid_core.eval.compare.run_comparison``. The ``lucid`` CLI commands and the Prefect tasks both
call these functions and add only I/O (progress bars, caching, the lake commit through
``register``), so an artifact made by one path is usable by the other.
"""

import importlib

# name -> module; loaded on first use (PEP 562), so importing one stage (a task's cache key hashes
# the modules it imports) does not import the others and their scene/radio dependencies. No
# module may share a name with an export: importing it would replace the export on the package.
_EXPORTS = {
    "ConvertedScene": "convert", "convert_scene": "convert", "scene_content_hash": "convert", "scene_name": "convert",
    "evaluate_point": "evaluate", "generate_scene": "generate", "register": "registration",
    "BUILD_PRODUCTS": "twin", "BuiltTwin": "twin", "build_twin": "twin", "twin_for": "twin",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'lucid_core.stages' has no attribute {name!r}")
    return getattr(importlib.import_module(f"lucid_core.stages.{_EXPORTS[name]}"), name)
