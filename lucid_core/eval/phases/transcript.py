"""The transcript of a multi-phase run, as plain text, from its ``phase_turns`` rows (the lake's
copy or a fresh run's): each request, the ParsedIntent, every evaluated point and why each
rejected point failed, then what LUCID chose."""

from __future__ import annotations

import json
from typing import Any

from lucid_core.errors import LucidInputError


def format_transcript(turns: list[dict]) -> str:
    """Plain-text transcript of ``phase_turns`` rows (sorted by phase)."""
    out: list[str] = []
    for t in sorted(turns, key=lambda r: r["phase"]):
        v = json.loads(t["parsed_json"] or "{}")
        st = json.loads(t["state_before_json"] or "{}")
        edits = json.loads(t["edits_json"] or "[]")
        out.append(f"Phase {t['phase_label']}: > {t['request']}")
        if edits:
            out.append(f"  scene edit: {edits} -> twin {t['scene']} (radio map {str(t['radio_map_id'])[:12]})")
        out.append(f"  state: {st.get('robots')} robots, {st.get('rate_mbps')} Mbps, scene {st.get('scene')}")
        out.append(f"  intent: {t['verdict']} schema={v.get('schema')} robots={v.get('robots')} "
                   f"rate_mbps={v.get('rate_mbps')} searched={v.get('searched')} "
                   f"relax={v.get('relaxation_priority')} scene={v.get('scene')} ({v.get('reason')})")
        s = json.loads(t["search_json"] or "null")
        if s is None:
            out.append("  not searched")
            continue
        for j, e in enumerate(s["evaluations"], start=1):
            why = "feasible" if e["feasible"] else (f"rejected: {e['failure_mode']}"
                                                    + (f", culprit robot {e['culprit']}" if e.get("culprit") is not None else "")
                                                    + (f" at slot {e['slot']}" if e.get("slot") is not None else ""))
            out.append(f"  {j:2d}. {e['robots']:3d} robots @ {e['rate_mbps']:g} Mbps [{e['stage']}] {why}")
        out.append(f"  chosen: {s['robots']} robots @ {s['rate_mbps']} Mbps ({s['reason']})" if s["feasible"]
                   else f"  no feasible point ({s['reason']})")
    return "\n".join(out)


def read_run(lake: Any, run_id: str, field: str = "RUN") -> tuple[list[dict], list[dict]]:
    """(``phases`` rows, ``phase_turns`` rows) of the run ``run_id`` (full id or unique prefix of
    at least 6 characters). Raises ``LucidInputError(field)`` for an unknown or ambiguous id."""
    ref = str(run_id).strip().lower()
    if len(ref) < 6:
        raise LucidInputError(field, f"give at least 6 characters of the run id, got {run_id!r}")
    if not lake.exists("phase_turns"):
        raise LucidInputError(field, "the lake holds no multi-phase run yet (`lucid eval phases --twin ...`)")
    ids = sorted({r["run_id"] for r in lake.read("phase_turns", columns=["run_id"]).to_pylist()
                  if r["run_id"].startswith(ref)})
    if not ids:
        raise LucidInputError(field, f"no multi-phase run {run_id!r} in the lake")
    if len(ids) > 1:
        raise LucidInputError(field, f"{run_id!r} is ambiguous: {', '.join(i[:12] for i in ids)}")
    rows = sorted(lake.read("phases", filters={"run_id": ids[0]}).to_pylist(), key=lambda r: (r["phase"], r["design"]))
    turns = sorted(lake.read("phase_turns", filters={"run_id": ids[0]}).to_pylist(), key=lambda r: r["phase"])
    return rows, turns
