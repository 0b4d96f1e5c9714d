"""Stage 2: a USD stage -> a wireless-ready twin folder and its lake rows
(``lucid scene convert``, the ``convert_scene`` flow)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional


def tag_overrides_hash(scene_cfg: Any) -> Optional[str]:
    """SHA-256 of the ``scene.tag_overrides`` file's bytes (None when unset or missing): a cache key
    that holds only the path would reuse stale tags after the file is edited in place."""
    from lucid_core.lake import file_hash

    ov = scene_cfg.tag_overrides
    return file_hash(Path(ov)) if ov is not None and Path(ov).is_file() else None


def scene_content_hash(scene: Path | str) -> str:
    """SHA-256 over the stage file and every USD layer under its folder (names and bytes), so
    editing a referenced asset changes the scene id. Raises ``LucidInputError`` for a missing file."""
    from lucid_core.errors import LucidInputError
    from lucid_core.lake import content_hash, file_hash

    p = Path(scene)
    if not p.is_file():
        raise LucidInputError("scene", f"no such scene file: {p}")
    parts = {"stage": file_hash(p)}
    for q in sorted(p.parent.rglob("*.usd*")):
        if q != p and q.is_file():
            parts[str(q.relative_to(p.parent))] = file_hash(q)
    return content_hash(parts) if len(parts) > 1 else parts["stage"]


def scene_name(scene: Path | str, name: Optional[str] = None) -> str:
    """The human name of a scene and its twins: ``name`` when given, else the USD file's stem
    (``warehouse.usda`` -> ``warehouse``). Raises ``LucidInputError`` for a name that is empty,
    longer than 64 characters or holds characters other than letters, digits and ``._-``."""
    import re

    from lucid_core.errors import LucidInputError

    if name is None:
        return Path(scene).stem
    n = str(name).strip()
    if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}", n):
        raise LucidInputError("--name", f"a name is 1-64 letters, digits or ._- (starting with a letter or digit), "
                              f"got {name!r}")
    return n


@dataclass
class ConvertedScene:
    """What ``convert_scene`` produced: ids, the ``ConvertResult`` and the lake rows
    (``rows``: table -> rows, for ``lucid_core.stages.register``)."""

    scene_id: str
    twin_id: str
    name: str
    twin_dir: Path
    result: Any
    rows: dict

    def summary(self) -> dict:
        return {"scene_id": self.scene_id, "twin_id": self.twin_id, "name": self.name,
                "twin_uri": str(self.twin_dir)}


def convert_scene(cfg: Any, scene: Path | str, out_dir: Path | str, *, name: Optional[str] = None,
                  progress: Any = None, force: bool = False) -> ConvertedScene:
    """Convert ``scene`` into ``out_dir`` (``lucid_core.scene.convert.convert_stage``: tags,
    material-preserving decimation, Mitsuba XML + PLY, report.json) and build its ``scenes``,
    ``assets`` and ``twins`` rows, named ``scene_name(scene, name)``. Nothing is committed here.
    """
    from lucid_core.lake import conversion_records, file_hash
    from lucid_core.scene.convert import convert_stage
    from lucid_core.scene.tagging import tag_cache_dir

    label = scene_name(scene, name)
    scene_id = scene_content_hash(scene)
    res = convert_stage(scene, out_dir, cfg, tag_cache_dir=tag_cache_dir(cfg), progress=progress, force=force)
    final = Path(out_dir).resolve()
    rows = conversion_records(scene_id, scene, res, twin_uri=str(final), xml_sha256=file_hash(final / "scene.xml"),
                              scene_params=cfg.scene.model_dump(mode="json", exclude={"vlm_api_key"}),
                              frequency_hz=cfg.radio.frequency_hz, name=label)
    return ConvertedScene(scene_id, res.twin_id, label, final, res,
                          {"scenes": [rows["scene_row"]], "assets": rows["asset_rows"], "twins": [rows["twin_row"]]})
