"""Lake rows of LUCID's objects, so every writer (flows, sample generation, the agent) archives
evaluations the same way (paper Sec. IV: intent, cfg(u), env, trajectories, RRM variables, outcome).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lucid_core.lake.hashing import content_hash
from lucid_core.lake.store import Lake, dumps


def evaluation_id(env_id: str, op_dict: dict, planner: str, solver: Any = None, intent_id: str | None = None) -> str:
    """Content key of one solver call: same env, cfg(u), planner and solver settings -> same id."""
    return content_hash("evaluation", env_id, op_dict, planner, solver, intent_id)


def evaluation_record(lake: Lake, ev: Any, op: Any, env: Any, *, source: str = "", intent_id: str | None = None,
                      solver: Any = None) -> dict:
    """The ``evaluations`` row of ``ev`` (an ``Evaluation``) with its per-slot (A, B, P) stored as
    a file beside the table. ``solver``: the planner/RRM settings that shaped the result (hashed
    into the id)."""
    opd = op.to_dict()
    ref = lake.write_arrays("evaluations", ev.arrays()) if ev.n_slots else None
    return {
        "evaluation_id": evaluation_id(env.env_id, opd, ev.planner, solver, intent_id),
        "intent_id": intent_id,
        "scene_id": env.scene_id,
        "twin_id": env.twin_id,
        "radio_map_id": env.radio_map_id,
        "env_id": env.env_id,
        "planner": ev.planner,
        "source": source,
        "cfg_json": dumps(opd),
        "n_robots": op.robots,
        "rate_mbps": op.rate_mbps,
        "starts": list(op.starts),
        "goals": list(op.goals),
        "feasible": bool(ev.feasible),
        "outcome": ev.outcome,
        "failure_mode": ev.failure_mode,
        "culprit": ev.culprit,
        "slot": ev.slot,
        "paths": [list(map(int, p)) for p in ev.paths],
        "n_slots": ev.n_slots,
        "rrm_infeasible_slots": ev.rrm_infeasible_slots,
        "distance_m": ev.distance_m,
        "power_psd_sum": ev.power_psd_sum,
        "objective": ev.objective,
        "runtime_s": ev.runtime_s,
        "validator_calls": ev.validator_calls,
        "rrm_uri": ref.uri if ref else None,
        "rrm_sha256": ref.sha256 if ref else None,
    }


def conversion_records(scene_id: str, source: Any, res: Any, *, twin_uri: str, xml_sha256: str,
                       scene_params: dict, frequency_hz: float, name: str | None = None) -> dict:
    """The ``scenes`` row, the ``assets`` rows and the ``twins`` row of one conversion.

    ``res``: a ``lucid_core.scene.convert.ConvertResult`` (read by attribute, so the lake does not
    import the scene package); ``source``: the USD stage path; ``twin_uri``: where the twin folder
    lives now; ``scene_params``: the ``scene`` config section as JSON-ready dict, secrets removed;
    ``frequency_hz``: carrier (Hz); ``name``: the human name of the scene and its twin (default the
    stage file's stem). Returns ``{"scene_row", "asset_rows", "twin_row"}``.
    """
    sc, tags, dec, ex = res.scene, res.tags, res.decimation, res.export
    counts = sc.counts.to_dict()
    scene_row = {
        "scene_id": scene_id, "source_uri": str(Path(source).resolve()), "name": name or Path(source).stem,
        "n_prims": counts.get("prims"), "n_meshes": counts.get("meshes"), "n_vertices": counts.get("vertices"),
        "n_faces": counts.get("faces"), "n_assets": len(sc.assets),
        "bbox_min_m": [float(v) for v in sc.bbox[0]], "bbox_max_m": [float(v) for v in sc.bbox[1]],
        "params_json": dumps({"meters_per_unit": sc.meters_per_unit, "up_axis": sc.up_axis,
                              "missing_assets": list(getattr(sc, "missing", [])),
                              "payloads_loaded": bool(getattr(sc, "payloads_loaded", True))}),
    }
    asset_rows = [
        {"scene_id": scene_id, "asset_path": t.asset, "n_prims": int(t.prims), "material": t.material,
         "confidence": float(t.confidence), "backend": t.backend, "raw_answer": t.raw_answer,
         "low_confidence": bool(t.low_confidence), "needs_review": bool(getattr(t, "needs_review", False)),
         "tag_source": getattr(t, "source", "")}
        for t in sorted(tags.values(), key=lambda t: t.asset)
    ]
    twin_row = {
        "twin_id": ex.twin_id, "scene_id": scene_id, "name": name or Path(source).stem, "twin_uri": twin_uri, "xml_sha256": xml_sha256,
        "n_faces_in": int(dec.input_faces), "n_faces_out": int(dec.output_faces), "materials": sorted(dec.meshes),
        "params_json": dumps({"scene": scene_params, "frequency_hz": frequency_hz, "voxel_m": dec.voxel_m}),
    }
    return {"scene_row": scene_row, "asset_rows": asset_rows, "twin_row": twin_row}


def intent_record(request: str, state: dict, parsed: dict, *, status: str, reason: Any, backend: str,
                  model: str) -> dict:
    """The ``intents`` row of one guarded request. ``intent_id`` is a content hash of the request,
    the operating state it was read against, the parsed verdict and the backend/model, so the
    same request read the same way is archived once."""
    return {"intent_id": content_hash(request, state, parsed, backend, model), "request": request,
            "parsed_json": dumps(parsed), "guard_verdict": status, "guard_reason": reason,
            "backend": backend, "model": model}
