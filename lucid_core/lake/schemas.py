"""Explicit Arrow schemas and keys of LUCID's Delta Lake tables (ARCHITECTURE.md, paper Sec. IV).

Every table carries two bookkeeping columns the writer fills in:
``row_hash`` (SHA-256 of the row's content columns, so an identical retried write is detected and
skipped) and ``created_at`` (UTC, microseconds; excluded from ``row_hash``).
Large arrays (radio-map tensors, per-slot RRM variables, nav graphs) are not columns: they are
files beside the table (``lucid_core.lake.blobs``), referenced by a ``*_uri`` and ``*_sha256``.
Structured but small values (cfg(u), parameters) are JSON strings so every Delta client reads them.
"""

from __future__ import annotations

import pyarrow as pa

_TS = pa.timestamp("us", tz="UTC")
_BOOKKEEPING = [pa.field("row_hash", pa.string(), nullable=False), pa.field("created_at", _TS)]


def _schema(*fields: pa.Field) -> pa.Schema:
    return pa.schema(list(fields) + _BOOKKEEPING)


def _f(name: str, typ: pa.DataType, nullable: bool = True) -> pa.Field:
    return pa.field(name, typ, nullable=nullable)


_S, _F64, _I32, _I64, _B = pa.string(), pa.float64(), pa.int32(), pa.int64(), pa.bool_()
_VEC = pa.list_(_F64)

SCHEMAS: dict[str, pa.Schema] = {
    # One ingested USD stage. scene_id = SHA-256 of the USD file bytes.
    "scenes": _schema(
        _f("scene_id", _S, False),
        _f("source_uri", _S),
        _f("name", _S),
        _f("n_prims", _I64),
        _f("n_meshes", _I64),
        _f("n_vertices", _I64),
        _f("n_faces", _I64),
        _f("n_assets", _I64),
        _f("bbox_min_m", _VEC),
        _f("bbox_max_m", _VEC),
        _f("params_json", _S),
    ),
    # One asset file of a scene with its material tag (tagger backend, confidence).
    "assets": _schema(
        _f("scene_id", _S, False),
        _f("asset_path", _S, False),
        _f("n_prims", _I64),
        _f("material", _S),
        _f("confidence", _F64),
        _f("backend", _S),
        _f("raw_answer", _S),
        _f("low_confidence", _B),
        _f("needs_review", _B),   # confidence below scene.tag_review_below and not overridden
        _f("tag_source", _S),     # an override's FILE:PATTERN; empty for a tagger's answer
    ),
    # A decimated, exported wireless-ready scene (Mitsuba XML + PLY folder).
    "twins": _schema(
        _f("twin_id", _S, False),
        _f("scene_id", _S),
        _f("name", _S),           # a human name: the scene file's stem, or --name (lucid_core.lake.names)
        _f("twin_uri", _S),
        _f("xml_sha256", _S),
        _f("n_faces_in", _I64),
        _f("n_faces_out", _I64),
        _f("materials", pa.list_(_S)),
        _f("params_json", _S),
    ),
    # A radio-map set (one map per BS) for a twin and BS layout, plus the twin's nav graph.
    "radio_maps": _schema(
        _f("radio_map_id", _S, False),
        _f("twin_id", _S),
        _f("scene_id", _S),
        _f("bs_positions_m", pa.list_(_VEC)),
        _f("frequency_hz", _F64),
        _f("cell_size_m", _F64),
        _f("shape", pa.list_(_I64)),
        _f("tensor_uri", _S),
        _f("tensor_sha256", _S),
        _f("nav_graph_uri", _S),
        _f("nav_graph_sha256", _S),
        _f("n_nodes", _I64),
        _f("n_edges", _I64),
        _f("params_json", _S),
    ),
    # An operator request, its parsed schema, the guard verdict and the backend that parsed it.
    "intents": _schema(
        _f("intent_id", _S, False),
        _f("request", _S),
        _f("parsed_json", _S),
        _f("guard_verdict", _S),
        _f("guard_reason", _S),
        _f("backend", _S),
        _f("model", _S),
    ),
    # One solver call P[env, cfg(u)] (paper Sec. IV, "Data Lake").
    "evaluations": _schema(
        _f("evaluation_id", _S, False),
        _f("intent_id", _S),
        _f("scene_id", _S),
        _f("twin_id", _S),
        _f("radio_map_id", _S),
        _f("env_id", _S),
        _f("planner", _S),
        _f("source", _S),
        _f("cfg_json", _S),
        _f("n_robots", _I32),
        _f("rate_mbps", _F64),
        _f("starts", pa.list_(_I32)),
        _f("goals", pa.list_(_I32)),
        _f("feasible", _B),
        _f("outcome", _S),
        _f("failure_mode", _S),
        _f("culprit", _I32),
        _f("slot", _I32),
        _f("paths", pa.list_(pa.list_(_I32))),
        _f("n_slots", _I32),
        _f("rrm_infeasible_slots", _I32),
        _f("distance_m", _F64),
        _f("power_psd_sum", _F64),
        _f("objective", _F64),
        _f("runtime_s", _F64),
        _f("validator_calls", _I64),
        _f("rrm_uri", _S),
        _f("rrm_sha256", _S),
    ),
    # One closed-loop trial of the design comparison (lucid_core.eval.compare).
    "trials": _schema(
        _f("trial_id", _S, False),
        _f("radio_map_id", _S),
        _f("design", _S),
        _f("robots", _I32),
        _f("rate_mbps", _F64),
        _f("seed", _I32),
        _f("committed", pa.list_(_I32)),
        _f("outcome", _S),
        _f("planner_reason", _S),
        _f("paths", pa.list_(pa.list_(_I32))),
        _f("plan_runtime_s", _F64),
        _f("metrics_json", _S),
        _f("cfg_json", _S),
    ),
    # One phase x design of a multi-phase scenario (lucid_core.eval.phases): the operating point the
    # design ran at and its closed-loop metrics. run_id = content hash of the scenario's inputs.
    "phases": _schema(
        _f("run_id", _S, False),
        _f("phase", _I32, False),
        _f("design", _S, False),
        _f("phase_label", _S),
        _f("request", _S),
        _f("scene", _S),
        _f("radio_map_id", _S),        # the twin the design was executed on
        _f("plan_radio_map_id", _S),   # the twin the design planned on (the original one for the baselines)
        _f("schema", _S),
        _f("requested_robots", _I32),
        _f("requested_rate_mbps", _F64),
        _f("chosen_robots", _I32),
        _f("chosen_rate_mbps", _F64),
        _f("search_feasible", _B),
        _f("committed", _I32),
        _f("outcome", _S),
        _f("goal_ratio", _F64),
        _f("job_throughput", _F64),
        _f("service_throughput_mbps", _F64),
        _f("rrm_failure_rate", _F64),
        _f("transmit_power_dbm", _F64),
        _f("trial_id", _S),
    ),
    # One phase of a multi-phase scenario as the agent saw it (the transcript): the request, the
    # ParsedIntent, the search's points with each rejected point's failure, the states around it.
    "phase_turns": _schema(
        _f("run_id", _S, False),
        _f("phase", _I32, False),
        _f("phase_label", _S),
        _f("request", _S),
        _f("edits_json", _S),
        _f("scene", _S),
        _f("radio_map_id", _S),
        _f("state_before_json", _S),
        _f("parsed_json", _S),
        _f("verdict", _S),
        _f("search_json", _S),
        _f("state_after_json", _S),
        _f("intent_id", _S),
    ),
}

KEYS: dict[str, tuple[str, ...]] = {
    "scenes": ("scene_id",),
    "assets": ("scene_id", "asset_path"),
    "twins": ("twin_id",),
    "radio_maps": ("radio_map_id",),
    "intents": ("intent_id",),
    "evaluations": ("evaluation_id",),
    "trials": ("trial_id",),
    "phases": ("run_id", "phase", "design"),
    "phase_turns": ("run_id", "phase"),
}

TABLES: tuple[str, ...] = tuple(SCHEMAS)
BOOKKEEPING: tuple[str, ...] = ("row_hash", "created_at")


def content_columns(table: str) -> list[str]:
    """The columns whose values define a row's content (everything but bookkeeping)."""
    return [f.name for f in SCHEMAS[table] if f.name not in BOOKKEEPING]
