"""Lake rows of LUCID's objects, so every writer (flows, sample generation, the agent) archives
evaluations the same way (paper Sec. IV: intent, cfg(u), env, trajectories, RRM variables, outcome).
"""

from __future__ import annotations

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
