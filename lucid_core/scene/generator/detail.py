"""Asset detail levels of the generator (``scene.detail``, ``lucid scene generate --detail``).

A level is a name in ``DETAIL_LEVELS`` (a registry: a new level is one more entry):

* ``base``: the assets as the radio sees them: each solid with the tessellation of the size's own
  level of detail (small 0, medium 1, paper 2).
* ``render``: the same solids, same placements, with the tessellation real render assets carry
  (rounded and chamfered edges, many-segment cylinders, subdivided flat panels:
  ``geometry.render_detail``). Bounding box and surface area per asset within 1 % of ``base``.

The numeric levels ``0``, ``1``, ``2`` (``-1`` = the size's own) are the earlier tessellation
levels of the base kind (the fidelity study's ``--detail 2``: nail heads, bolts, finer slots), kept
so existing configs and commands still mean what they meant.
"""

from __future__ import annotations

from lucid_core.errors import LucidInputError

# name -> whether render tessellation is added
DETAIL_LEVELS: dict[str, bool] = {"base": False, "render": True}
LOD_LEVELS = ("0", "1", "2")


def parse_detail(detail, field: str = "scene.detail") -> tuple[int | None, bool]:
    """``detail`` (None, a level name, or a level of detail 0-2 / -1 as int or text) ->
    (level of detail or None for the size's own, render tessellation on?). Unknown values raise
    ``LucidInputError(field, ...)`` listing the known ones."""
    if detail is None:
        return None, False
    key = str(detail).strip().lower()
    if key in DETAIL_LEVELS:
        return None, DETAIL_LEVELS[key]
    if key == "-1":
        return None, False
    if key in LOD_LEVELS:
        return int(key), False
    raise LucidInputError(field, f"unknown detail level {detail!r}; known: {', '.join([*DETAIL_LEVELS, *LOD_LEVELS])}")


def detail_name(render: bool) -> str:
    """The registry name of a parsed level's kind."""
    return next(k for k, v in DETAIL_LEVELS.items() if v == render)
