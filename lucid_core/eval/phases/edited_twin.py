"""Phase III's scene change: edit the twin's source stage, convert it and ray-trace it again.

Every step is content-addressed, so the same base scene, edits and parameters never recompute:

1. the edited stage lives in ``<data_dir>/scenes/edits/<hash(base scene id, edits so far)>``
   (``lucid scene edit``'s functions, one folder per cumulative edit);
2. its twin folder is ``<data_dir>/twins/<hash(stage content, [scene], frequency)>`` (the key of
   the ``convert_scene`` flow's task, ``tasks.scene.convert_usd``), reused when its ``scene.xml``
   is there and the lake knows the twin; else ``lucid_core.stages.convert_scene`` + ``register``;
3. its radio map is reused when the lake holds one for that twin with the same BS positions and
   ``[radio]``/``[nav]`` parameters; else ``lucid_core.stages.build_twin`` (whose ray tracer caches
   per-BS maps under ``radio.cache_subdir``) + ``register``.

The access points stay where they were: the base radio map's BS positions are passed to the
build, a moved rack does not move the ceiling APs.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

from lucid_core.errors import LucidInputError


def _source_stage(lake: Any, radio_map_row: dict, field: str) -> tuple[str, Path, str]:
    """(scene id, source stage path, twin name) of the radio map's twin."""
    twin = lake.get("twins", twin_id=radio_map_row["twin_id"]) if radio_map_row.get("twin_id") else None
    scene_id = (twin or {}).get("scene_id") or radio_map_row.get("scene_id")
    scene = lake.get("scenes", scene_id=scene_id) if scene_id else None
    if scene is None or not scene.get("source_uri"):
        raise LucidInputError(field, f"twin {str(radio_map_row.get('twin_id'))[:12]} has no source stage in the lake; "
                                     "a scene edit needs the converted USD stage (`lucid scene convert`)")
    stage = Path(scene["source_uri"])
    if not stage.is_file():
        raise LucidInputError(field, f"the twin's source stage {stage} is gone; a scene edit needs it")
    return scene_id, stage, (twin or {}).get("name") or stage.stem


def edited_stage(cfg: Any, scene_id: str, stage: Path, edits: Sequence[Any], field: str = "--requests") -> Path:
    """The stage after ``edits`` (``SceneEdit``s, in order) of ``stage``; each cumulative step is
    written once under ``<data_dir>/scenes/edits/`` and reused after."""
    from lucid_core.lake import content_hash
    from lucid_core.scene.generator import edits as ed

    root = Path(cfg.pipeline.data_dir) / "scenes" / "edits"
    cur = stage
    for k in range(len(edits)):
        key = content_hash("scene-edit", scene_id, [e.to_dict() for e in edits[:k + 1]], length=24)
        dst = root / key
        if not (dst / stage.name).is_file():
            e = edits[k]
            try:
                if e.op == "move_rack":
                    ed.move_rack_row(cur, e.row, e.dx_m, e.dy_m, dst, force=True)
                else:
                    ed.remove_boxes(cur, e.region, dst, force=True)
            except LucidInputError as err:
                raise LucidInputError(field, f"edit {e.label()}: {err.message}") from None
        cur = dst / stage.name
    return cur


def _same_params(row: dict, cfg: Any, bs: list) -> bool:
    try:
        p = json.loads(row.get("params_json") or "{}")
    except json.JSONDecodeError:
        return False
    return (p.get("radio") == cfg.radio.model_dump(mode="json") and p.get("nav") == cfg.nav.model_dump(mode="json")
            and [list(map(float, b)) for b in (row.get("bs_positions_m") or [])] == bs)


def derive_edited_twin(cfg: Any, lake: Any, base: dict, edits: Sequence[Any], *, name: Optional[str] = None,
                       field: str = "--requests", say: Optional[Callable[[str], None]] = None) -> dict:
    """The ``radio_maps`` row of the base radio map's twin after ``edits`` (module docstring),
    registered in the lake. ``name``: the edited twin's name (default ``<base name>_e<hash>``)."""
    from lucid_core.lake import content_hash
    from lucid_core.stages import build_twin, convert_scene, register
    from lucid_core.stages.convert import scene_content_hash, tag_overrides_hash

    say = say or (lambda s: None)
    scene_id, stage, base_name = _source_stage(lake, base, field)
    say(f"scene edit: {'; '.join(e.label() for e in edits)}")
    new_stage = edited_stage(cfg, scene_id, stage, edits, field)
    stage_hash = scene_content_hash(new_stage)
    label = name or f"{base_name[:48]}_e{stage_hash[:8]}"
    twin_dir = Path(cfg.pipeline.data_dir) / "twins" / content_hash(stage_hash, cfg.scene, tag_overrides_hash(cfg.scene),
                                                                    cfg.radio.frequency_hz, length=24)
    known = [r for r in lake.read("twins").to_pylist() if Path(r.get("twin_uri") or "/").resolve() == twin_dir.resolve()] \
        if lake.exists("twins") else []
    if (twin_dir / "scene.xml").is_file() and known:
        twin_id, new_scene_id = known[0]["twin_id"], known[0]["scene_id"]
        say(f"convert: cached twin {twin_id[:12]}")
    else:
        say("convert: tags, decimation, Mitsuba XML/PLY")
        conv = convert_scene(cfg, new_stage, twin_dir, name=label, force=True)
        register(lake, conv.rows)
        twin_id, new_scene_id = conv.twin_id, conv.scene_id
    bs = [list(map(float, b)) for b in base["bs_positions_m"]]
    if lake.exists("radio_maps"):
        for r in lake.read("radio_maps", filters={"twin_id": twin_id}).to_pylist():
            if _same_params(r, cfg, bs):
                say(f"radio maps: cached {r['radio_map_id'][:12]}")
                return r
    say("radio maps: height map, nav graph, Sionna RT")
    built = build_twin(cfg, lake, twin_dir, twin_id=twin_id, scene_id=new_scene_id, bs=bs, progress=say)
    register(lake, built.rows)
    return built.row
