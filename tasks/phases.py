"""Multi-phase tasks: the Phase III edited twin (cached on the base radio map, the edits and the
conversion / radio parameters) and the phases themselves (``lucid_core.eval.phases``). The edited
twin's task commits its own rows (as ``lucid scene convert`` / ``lucid twin build`` commit theirs),
the phases task's search registers its evaluations as it goes (as ``lucid intent`` does), and the
flow upserts the phase rows."""

from __future__ import annotations

from typing import Any, Optional

from lucid_core.stages.convert import tag_overrides_hash
from tasks._common import lake_of, lucid_task


def _derive_key(p: dict) -> Any:
    cfg = p["cfg"]
    # the base radio map id is a content hash of its twin + BSs; the edits and the parameters of
    # conversion and ray tracing decide the rest
    return [p["radio_map_id"], p["edits"], cfg.scene, tag_overrides_hash(cfg.scene), cfg.radio, cfg.nav,
            str(cfg.pipeline.data_dir), cfg.pipeline.lake_root]


@lucid_task(name="edited-twin", key=_derive_key)
def derive_twin_task(cfg: Any, radio_map_id: str, edits: list[dict]) -> dict:
    """``lucid_core.eval.phases.edited_twin.derive_edited_twin``: the ``radio_maps`` row of the
    base twin after ``edits`` (``SceneEdit.to_dict`` dicts), registered in the lake."""
    from lucid_core.eval.phases import SceneEdit
    from lucid_core.eval.phases.edited_twin import derive_edited_twin
    from lucid_core.lake.names import resolve_radio_map

    lake = lake_of(cfg)
    base = resolve_radio_map(lake, radio_map_id, "radio_map_id")
    return derive_edited_twin(cfg, lake, base, [SceneEdit.from_dict(e) for e in edits])


@lucid_task(name="run-phases", cache=False)
def run_phases_task(cfg: Any, radio_map_id: str, requests: list[dict], derived: Optional[dict] = None) -> dict:
    """``lucid_core.eval.phases.run_phases`` without the final commit; returns
    ``{"run_id", "rows", "turns", "intents", "scenes", "twin_ids"}``. Not cached: its search
    registers evaluations as it goes and the phases are cheap beside the twins."""
    from lucid_core.eval.phases import PhaseRequest, run_phases

    run = run_phases(cfg, radio_map_id, [PhaseRequest.from_dict(r) for r in requests],
                     derived={int(k): v for k, v in (derived or {}).items()}, record=False, field_name="radio_map_id")
    return {"run_id": run.run_id, "rows": run.rows, "turns": run.turns, "intents": run.intents, "scenes": run.scenes,
            "twin_ids": run.twin_ids}


@lucid_task(name="phase-timeline-figure", cache=False)
def timeline_figure(cfg: Any, run_id: str, rows: list[dict], path: Optional[str] = None) -> str:
    """``lucid_core.eval.figures.plot_phase_timeline`` into ``path`` (default
    ``<data_dir>/figures/phases/<run_id>.png``); returns the PNG's path."""
    from pathlib import Path

    from lucid_core.eval.figures import plot_phase_timeline

    out = Path(path) if path else Path(cfg.pipeline.data_dir, "figures", "phases", f"{run_id}.png")
    return str(plot_phase_timeline(out, rows, title=f"multi-phase run {run_id[:12]}"))
