"""The ``Environment`` of a radio map in the lake: nav graph + ray-traced channel, by id or prefix."""

from __future__ import annotations

import threading
from typing import Any

from lucid_core.errors import LucidInputError


def resolve_radio_map(lake, ref: str, field: str = "twin") -> dict:
    """The ``radio_maps`` row named by ``ref``: a twin name, a twin or radio-map id, a unique id
    prefix or a twin folder (``lucid_core.lake.names.resolve_radio_map``)."""
    from lucid_core.lake.names import resolve_radio_map as resolve

    return resolve(lake, ref, field)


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


_ENV_CACHE: dict[tuple[str, str], Any] = {}
_ENV_LOCK = threading.Lock()


def cached_environment(cfg: Any, lake, ref: str, field: str = "twin"):
    """``environment_from_row`` of ``resolve_radio_map(lake, ref)``, loaded once per process and
    radio-map id (the arrays are content-addressed, so a cached environment never goes stale)."""
    floor = float(cfg.radio.gain_floor_db)
    with _ENV_LOCK:  # a full id is looked up without reading the lake (a search asks many times)
        env = _ENV_CACHE.get((lake.root, str(ref), floor))
    if env is not None:
        return env
    row = resolve_radio_map(lake, ref, field)
    key = (lake.root, row["radio_map_id"], floor)
    with _ENV_LOCK:
        env = _ENV_CACHE.get(key)
        if env is None:
            env = _ENV_CACHE[key] = environment_from_row(cfg, lake, row)
        return env
