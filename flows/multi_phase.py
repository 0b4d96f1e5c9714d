"""``multi_phase``: the paper's four phases (or an operator's own requests) on one twin, LUCID against
Separated TP/RRM and Fixed UE/QoS in closed-loop execution, with a real scene edit where a request
asks for one. The same stage as ``lucid eval phases``."""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger
from pydantic import Field
from typing_extensions import Annotated

from flows._config import flow_config, radio_map_id_of
from flows._errors import fails_cleanly


@flow(name="multi_phase", log_prints=True)
@fails_cleanly
def multi_phase(
    radio_map_id: Annotated[str, Field(description="the twin: twin name, radio-map id or unique id prefix "
                                                   "(see `lucid twin list`)")],
    requests: Annotated[Optional[list[str]], Field(
        description="the operator's requests, one per phase (at most 20); '[edit move-rack ROW DX DY] ...' or "
                    "'[edit remove-boxes X0,Y0,X1,Y1] ...' edits the scene before that phase; empty = the "
                    "paper's four phases")] = None,
    figure: Annotated[Optional[str], Field(description="path of the timeline PNG (default under the data "
                                                       "folder's figures/phases/)")] = None,
    config: Annotated[Optional[str], Field(description="path of a LUCID TOML config (internal)")] = None,
    sets: Annotated[Optional[list[str]], Field(description="config overrides section.key=value (internal)")] = None,
) -> list[dict]:
    """Build each edited twin as a cached task, run the phases, upsert the ``intents``, ``phases``
    and ``phase_turns`` rows, draw the timeline and publish the table as an artifact.

    Args:
        radio_map_id: the twin (name, radio-map id or unique prefix).
        requests: one request per phase; an ``[edit ...]`` prefix changes the scene first.
        figure: where to write the timeline PNG.
        config: LUCID TOML config path (internal).
        sets: config overrides (internal).
    """
    from flows._artifacts import publish_table
    from lucid_core.eval.phases import parse_requests, read_requests
    from tasks.lake import upsert_rows
    from tasks.phases import derive_twin_task, run_phases_task, timeline_figure

    log = get_run_logger()
    cfg = flow_config(config, sets)
    reqs = parse_requests("\n".join(requests), "requests") if requests else read_requests(None, "requests")
    if not radio_map_id.startswith("grid:"):  # a MovingAI map (no twin, no edits) is passed as it is
        radio_map_id = radio_map_id_of(cfg, radio_map_id)
    derived, edits = {}, []
    for i, r in enumerate(reqs):
        if r.edits:
            edits += [e.to_dict() for e in r.edits]
            derived[i] = derive_twin_task(cfg, radio_map_id, list(edits))["radio_map_id"]
            log.info("phase %d: edited twin, radio map %s", i + 1, derived[i])
    out = run_phases_task(cfg, radio_map_id, [r.to_dict() for r in reqs], derived)
    for table, key in (("intents", "intents"), ("phases", "rows"), ("phase_turns", "turns")):
        upsert_rows(cfg, table, out[key])  # intents first: a reader that finds a phase finds its intent
    png = timeline_figure(cfg, out["run_id"], out["rows"], figure)
    log.info("multi_phase %s: %d phases, figure %s", out["run_id"][:12], len(reqs), png)
    publish_table("multi-phase", out["rows"], f"multi-phase run {out['run_id']} on {radio_map_id}")
    return out["rows"]
