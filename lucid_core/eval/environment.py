"""The ``Environment`` of a radio map in the lake: nav graph + ray-traced channel, by id or prefix."""

from __future__ import annotations

from typing import Any

from lucid_core.errors import LucidInputError


def resolve_radio_map(lake, ref: str, field: str = "twin") -> dict:
    """The ``radio_maps`` row named by a full id or a unique id prefix (at least 6 characters).

    Raises ``LucidInputError(field)`` for an unknown or ambiguous reference."""
    ref = str(ref or "").strip()
    if not ref:
        raise LucidInputError(field, "empty radio map id")
    row = lake.get("radio_maps", radio_map_id=ref) if lake.exists("radio_maps") else None
    if row is not None:
        return row
    if len(ref) < 6 or not lake.exists("radio_maps"):
        raise LucidInputError(field, f"no radio map {ref!r} in the lake at {lake.root}; build a twin first")
    ids = [i for i in lake.read("radio_maps", columns=["radio_map_id"]).column("radio_map_id").to_pylist()
           if i.startswith(ref)]
    if len(ids) != 1:
        what = "no" if not ids else f"{len(ids)}"
        raise LucidInputError(field, f"{what} radio maps match {ref!r} in the lake at {lake.root}")
    return lake.get("radio_maps", radio_map_id=ids[0])


def environment_from_row(cfg: Any, lake, row: dict):
    """Build the ``Environment`` (NavGraph + SionnaChannel) of one ``radio_maps`` row; the array
    files are checked against their SHA-256."""
    from lucid_core.nav import NavGraph
    from lucid_core.problem import Environment
    from lucid_core.radio import RadioMap, SionnaChannel

    t = lake.read_arrays(row["tensor_uri"], row["tensor_sha256"])
    n = lake.read_arrays(row["nav_graph_uri"], row["nav_graph_sha256"])
    x0, y0, cs, z = (float(v) for v in t["grid"])
    rm = RadioMap(path_gain=t["path_gain"], x0=x0, y0=y0, cell_size=cs, z_m=z, bs_positions=t["bs_positions"],
                  frequency_hz=float(row["frequency_hz"] or cfg.radio.frequency_hz))
    graph = NavGraph(positions=n["positions"], indptr=n["indptr"], indices=n["indices"], lengths=n["lengths"])
    rid = row["radio_map_id"]
    return Environment(graph=graph, channel=SionnaChannel(rm, floor_db=cfg.radio.gain_floor_db), env_id=rid,
                       scene_id=row["scene_id"], twin_id=row["twin_id"], radio_map_id=rid)


def environment_from_lake(cfg: Any, ref: str, field: str = "twin"):
    """``environment_from_row`` of ``resolve_radio_map(ref)`` in the configured lake."""
    from lucid_core.lake import Lake

    lake = Lake.from_config(cfg)
    return environment_from_row(cfg, lake, resolve_radio_map(lake, ref, field))
